// The cycle table of whole runs: each range's energy is its own loop's (Masing's closed form on
// rings), the table adds up to the run's dissipation, every driven channel is counted, and a
// wear run's jumped cycles are rows of their own.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "axisym_scenes.hpp"
#include "cli_runner.hpp"
#include "run/loop_samples.hpp"
#include "torslip/analysis/cycle_balance.hpp"
#include "torslip/analysis/cycles.hpp"
#include "torslip/analysis/run_cycles.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/output/run_file.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/reference/scene_reference.hpp"

namespace torslip {
namespace {

using testing::num;

// The cycle table's series of a scene run through Simulation::run, as the program's recorder
// holds it.
LoopSeries record(const SceneConfig& scene) {
  Simulation sim(scene);
  LoopRecorder recorder(sim);
  std::string message;
  const RunStatus status = sim.run(std::ref(recorder), nullptr, message);
  EXPECT_EQ(status, RunStatus::done) << message;
  return recorder.series();
}

// Ramps of the moment through `points` (fractions of M_max), steps of at most `step` M_max each.
std::string ramps(const std::vector<double>& points, double M_max, double step) {
  std::string h = "  control: moment\n  segments:\n";
  double at = 0.0;
  for (double p : points) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(p - at) / step - 1e-9)));
    h += "    - ramp: {to: " + num(p * M_max) + ", steps: " + std::to_string(n) + "}\n";
    at = p;
  }
  return h;
}

// The seed paper's sphere pair in `rings` rings under the history.
SceneConfig rings_scene(const std::string& history, int rings) {
  return parse_scene(testing::spheres(history, rings), "cycles.yaml");
}

SceneReference pair_reference() {
  const auto ref = scene_reference(rings_scene(testing::moment_ramp(0.1, 2), 100));
  EXPECT_TRUE(ref.has_value());
  return *ref;
}

double table_energy(const std::vector<CycleRow>& rows) {
  double sum = 0.0;
  for (const CycleRow& r : rows) sum += r.cycle.count * (r.energy / r.cycle.count);
  return sum;
}

// Masing's loop energy of a cycle of moment range ΔM: W(ΔM/2) on the pair's virgin curve.
double masing(const SceneReference& ref, double moment_range) {
  return reference::cycle_dissipation(ref.virgin_twist, 0.5 * moment_range);
}

// Ring discretisation error of the loop energy. A ring sticks or slips whole, so a loop's slip
// annulus is resolved in whole rings; at 200 rings (graded finer toward the edge: the annulus
// 1 − c/a of a loop holds about 200 (1 − c/a)^(2/3) rings) the loops of the nested history
// measure −0.03 % (±0.45 M_max, 60 rings in the annulus), +0.01 % (±0.6 M_max; the Deresiewicz
// loop's 0.01 % in docs/VALIDATION.md) and −0.53 % for the smallest (±0.035 M_max, about 10 rings),
// the random record 0.14 % at worst. 2 % is the bound, four times the worst measured.
constexpr double ring_tolerance = 0.02;

// Ramp to 0.6 M_max and back to −0.6, then ±0.45 loops with a small reversal at a peak (like a
// plain history's start), one inside a falling branch and one inside a rising return, then up to
// 0.6: the loops of 0.9 M_max enclose the small ones, whose energy they must not count again.
TEST(CycleEnergy, NestedReversalsInRingsGiveEachLoopItsOwnEnergy) {
  const SceneReference ref = pair_reference();
  const std::vector<double> points = {0.6,   -0.6, 0.45, 0.38, 0.45,  0.10, 0.20,
                                      -0.45, 0.10, 0.0,  0.45, -0.45, 0.6};
  const LoopSeries s = record(rings_scene(ramps(points, ref.max_moment, 0.01), 200));
  const auto rows = cycle_table(s);
  int big = 0, outer = 0, small = 0;
  for (const CycleRow& r : rows) {
    ASSERT_EQ(r.channel, channel_torsion);
    const double W = masing(ref, r.moment_range), per_cycle = r.energy / r.cycle.count;
    const double amplitude = 0.5 * r.moment_range / ref.max_moment;
    if (r.cycle.count == 1.0) {
      std::cout << "[ info ] full cycle of ±" << amplitude << " M_max: " << 100 * (per_cycle - W) / W
                << " % from Masing\n";
      EXPECT_NEAR(per_cycle, W, ring_tolerance * W) << "full cycle of amplitude " << amplitude << " M_max";
      (amplitude > 0.4 ? big : small) += 1;
    } else if (std::abs(amplitude - 0.6) < 1e-3 && r.cycle.from > 1) {
      // The branches between ±0.6 M_max are Masing branches from a reversal: half the loop each.
      std::cout << "[ info ] half cycle of ±0.6 M_max: " << 100 * (per_cycle - W) / W << " % from Masing\n";
      EXPECT_NEAR(per_cycle, W, ring_tolerance * W) << "half cycle from sample " << r.cycle.from;
      ++outer;
    }
  }
  EXPECT_EQ(big, 2);
  EXPECT_EQ(small, 3);
  EXPECT_EQ(outer, 2);
  EXPECT_NEAR(table_energy(rows), s.dissipation.back(), 1e-12 * s.dissipation.back());
}

// A record of 60 random turning points within ±0.8 M_max, each at least 0.15 M_max from the last
// (so the smallest loop's slip annulus spans a few rings), in rings: every full cycle's energy
// within 2 % of Masing's W(ΔM/2), and the table's count-weighted energy within 2 % of the run's
// dissipation (it is equal to rounding: every step's dissipation goes to one range).
TEST(CycleEnergy, ARandomMomentRecordInRingsMatchesMasingCycleByCycle) {
  const SceneReference ref = pair_reference();
  std::uint64_t state = 20261224;
  const auto uniform = [&] {  // a fixed 64-bit LCG (Knuth's MMIX constants): the same record everywhere
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  std::vector<double> points;
  double at = 0.0;
  for (int k = 0; k < 60; ++k) {
    const bool up = k % 2 == 0;
    const double lo = up ? at + 0.15 : -0.8, hi = up ? 0.8 : at - 0.15;
    at = lo + (hi - lo) * uniform();
    points.push_back(at);
  }
  const LoopSeries s = record(rings_scene(ramps(points, ref.max_moment, 0.02), 200));
  const auto rows = cycle_table(s);
  int full = 0;
  double worst = 0.0;
  for (const CycleRow& r : rows) {
    if (r.cycle.count != 1.0) continue;
    const double W = masing(ref, r.moment_range);
    worst = std::max(worst, std::abs(r.energy - W) / W);
    EXPECT_NEAR(r.energy, W, ring_tolerance * W) << "full cycle of range " << r.moment_range << " N*m";
    ++full;
  }
  EXPECT_GE(full, 15);
  std::cout << "[ info ] " << full << " full cycles, largest difference from Masing " << 100 * worst
            << " %\n";
  const CycleEnergyBalance b = cycle_energy_balance(rows, s);
  EXPECT_NEAR(b.table_energy, b.run_dissipation, ring_tolerance * b.run_dissipation);
  EXPECT_LT(std::abs(b.relative_difference()), 1e-12);
}

// Runs `scene_text` through the program into `dir`; the run's file.
std::string run_program(const std::string& scene_text, const std::filesystem::path& dir) {
  const std::string scene = (dir / "scene.yaml").string(), h5 = (dir / "run.h5").string();
  std::ofstream(scene) << scene_text;
  const auto r = testing::capture(std::string(TORSLIP_BINARY) + " run " + scene + " -o " + h5 + " --csv " +
                                  (dir / "run.csv").string() + " --quiet 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
  return h5;
}

const std::string steel_pair =
    "bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - {E: 210.0e9, nu: 0.3}\nfriction: 0.5\n";

// Mindlin's fretting loop along y (Fy cycled between ±0.7 f P, M = 0) through `torslip run` and
// `torslip cycles`: the table counts the y channel's loops, each ±Q* branch half of the
// Cattaneo–Mindlin loop energy, and no torsion rows (the recorded moment is rounding, ~1e-19 N·m).
TEST(CycleChannels, AMindlinFrettingLoopCountsTheForceChannel) {
  const std::filesystem::path dir = testing::temp_dir("cycles", "mindlin");
  const double f = 0.5, P = 100.0, R = 0.01, Q = 35.0;
  const std::string h5 =
      run_program(steel_pair + "contact:\n  hertz: {R1: " + num(R) + ", P: " + num(P) +
                      "}\ngrid: {n: 24}\nhistory:\n  control: {torsion: moment, y: force}\n  segments:\n"
                      "    - ramp: {to: {Fy: 35.0}, steps: 12}\n"
                      "    - cycle: {amplitude: {Fy: 35.0}, phase: {Fy: 1.5707963267948966}, cycles: 2, "
                      "steps_per_cycle: 40, "
                      "shape: triangle}\nsolver: {method: cone, tolerance: 1.0e-10}\n",
                  dir);
  const auto table = read_cycles_group(h5);
  ASSERT_TRUE(table.count("channel"));
  BodyConfig steel;
  steel.E = 210.0e9;
  steel.nu = 0.3;
  const double a = hertz_spheres(steel, steel, R, HUGE_VAL, P).a;
  const double S = reference::tangential_compliance(steel.shear_modulus(), 0.3, steel.shear_modulus(), 0.3);
  const double W = reference::cycle_dissipation(
      [&](double q) { return reference::cattaneo_displacement(q, f, P, a, S); }, Q);
  int loops = 0;
  for (std::size_t i = 0; i < table.at("channel").size(); ++i) {
    EXPECT_EQ(table.at("channel")[i], double(channel_y));
    if (table.at("from_step")[i] < 0) continue;  // the first loading
    EXPECT_NEAR(table.at("range")[i], 2 * Q, 1e-12 * Q);
    // The grid's error: the loop energy measures +2.6 %, +2.1 %, +0.19 % off at 16, 24, 48
    // across (the slip annulus of 0.7 f P is 0.33 a wide, 4 elements at 24 across).
    EXPECT_NEAR(table.at("energy_per_cycle")[i], W, 0.05 * W);
    std::cout << "[ info ] Fy loop: " << 100 * (table.at("energy_per_cycle")[i] - W) / W
              << " % from Cattaneo-Mindlin\n";
    ++loops;
  }
  EXPECT_EQ(loops, 4);  // four reversals of 2 Q* in two cycles
  EXPECT_LT(std::abs(cycle_energy_balance(h5).relative_difference()), 1e-12);
  const std::string csv = (dir / "c.csv").string();
  const auto cli = testing::capture(std::string(TORSLIP_BINARY) + " cycles " + h5 + " -o " + csv + " 2>&1");
  ASSERT_EQ(cli.status, 0) << cli.output;
  EXPECT_NE(cli.output.find("5 ranges in y"), std::string::npos) << cli.output;
  std::stringstream text;
  text << std::ifstream(csv).rdbuf();
  EXPECT_NE(text.str().find(",y,"), std::string::npos);
  EXPECT_EQ(text.str().find("torsion"), std::string::npos);
  // A file without the table (written before there was one) is refused with the reason.
  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Ldelete(file, "cycles", H5P_DEFAULT), 0);
  H5Fclose(file);
  const auto refused =
      testing::capture(std::string(TORSLIP_BINARY) + " cycles " + h5 + " -o " + csv + " 2>&1");
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.output.find("no /cycles group"), std::string::npos) << refused.output;
  std::filesystem::remove_all(dir);
}

// Torsion cycles under an Fx preload (ramped first, then held): the x channel's one range is the
// ramp, with the ramp's dissipation exactly; the torsion cycles keep every step after it.
TEST(CycleChannels, APreloadKeepsItsRampAndTheTorsionCyclesTheRest) {
  const std::string text =
      steel_pair +
      "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: {n: 12}\nhistory:\n"
      "  control: {torsion: moment, x: force}\n  segments:\n"
      "    - ramp: {to: {Fx: 1200.0}, steps: 10}\n    - ramp: {to: {M: 1.0}, steps: 10}\n"
      "    - cycle: {amplitude: {M: 1.0}, phase: {M: 1.5707963267948966}, cycles: 1, "
      "steps_per_cycle: 20, shape: triangle}\nsolver: {method: cone, tolerance: 1.0e-10}\n";
  const LoopSeries s = record(parse_scene(text, "preload.yaml"));
  const auto rows = cycle_table(s);
  double torsion = 0.0, x = 0.0;
  int x_rows = 0;
  for (const CycleRow& r : rows) (r.channel == channel_x ? x : torsion) += r.energy;
  for (const CycleRow& r : rows) x_rows += r.channel == channel_x ? 1 : 0;
  ASSERT_EQ(x_rows, 1);
  ASSERT_GT(s.dissipation[10], 0.0);
  EXPECT_NEAR(x, s.dissipation[10], 1e-12 * s.dissipation.back());
  EXPECT_NEAR(torsion, s.dissipation.back() - s.dissipation[10], 1e-12 * s.dissipation.back());
  EXPECT_GT(torsion, 10 * x);
}

// A wear run (energy law, 300 cycles of a twist cycle after a ramp): the stepped cycles' ranges
// keep their own dissipation (every energy ≥ 0) and the jumped cycles are rows whose counts add up
// with the stepped cycles to `wear.cycles`; the table adds up to the run's dissipation.
TEST(CycleJumps, AWearRunsTableCountsItsJumpedCycles) {
  const std::filesystem::path dir = testing::temp_dir("cycles", "wear");
  const std::string h5 = run_program(
      steel_pair +
          "contact:\n  profile:\n    body1: {sphere: {R: 0.0127}}\n    body2: {flat: {}}\n    P: 500.0\n"
          "    window: {size: [1.4e-3, 1.4e-3]}\ngrid: {n: 12}\nhistory:\n  control: twist\n  segments:\n"
          "    - ramp: {to: 0.003, steps: 4}\n    - cycle: {amplitude: 0.006, cycles: 1, steps_per_cycle: "
          "8}\n"
          "wear: {law: energy, coefficient: 2.0e-12, cycles: 300}\nsolver: {method: cone, tolerance: "
          "1.0e-10}\n",
      dir);
  const auto table = read_cycles_group(h5);
  const RunFile run = read_run_file(h5);
  // The `cycle` column counts the jumped cycles at the step that stood for them.
  const std::vector<double>& cycle = run.series.at("cycle");
  double jumped = 0.0, expected = std::max(0.0, cycle[0] - 1.0);
  for (std::size_t i = 1; i < cycle.size(); ++i) expected += std::max(0.0, cycle[i] - cycle[i - 1] - 1.0);
  ASSERT_GT(expected, 0.0) << "some cycles were jumped over";
  for (std::size_t i = 0; i < table.at("count").size(); ++i) {
    EXPECT_EQ(table.at("channel")[i], double(channel_torsion)) << "row " << i;  // P is held: not a channel
    EXPECT_GE(table.at("energy")[i], 0.0) << "row " << i;
    if (table.at("jumped")[i] == 1.0) jumped += table.at("count")[i];
  }
  EXPECT_EQ(jumped, expected);
  EXPECT_EQ(run.series.at("cycle").back(), 300.0);
  EXPECT_LT(std::abs(cycle_energy_balance(h5).relative_difference()), 1e-12);
  std::filesystem::remove_all(dir);
}

// The Deresiewicz loop scene (±M* = ±0.6 M_max, two triangle cycles, 24 elements across) through
// the program: every range of 2 M* dissipates, per cycle, Masing's loop energy within the grid's
// error (2 % at 24 across in docs/VALIDATION.md's study table; 4 % allowed).
TEST(CycleEnergy, DeresiewiczLoopOnTheGridAgainstMasing) {
  const std::filesystem::path dir = testing::temp_dir("cycles", "deresiewicz");
  const std::string scene_path =
      std::string(TORSLIP_SOURCE_DIR) + "/configs/validation/deresiewicz_loop.yaml";
  std::stringstream text;
  text << std::ifstream(scene_path).rdbuf();
  const std::string h5 = run_program(text.str(), dir);
  const SceneConfig scene = load_scene(scene_path);
  const auto ref = scene_reference(scene);
  ASSERT_TRUE(ref.has_value());
  const double M_star = scene.history.segments[0].amplitude;
  const double W = reference::cycle_dissipation(ref->virgin_twist, M_star);
  const auto table = read_cycles_group(h5);
  int checked = 0;
  for (std::size_t i = 0; i < table.at("count").size(); ++i) {
    EXPECT_EQ(table.at("channel")[i], double(channel_torsion)) << "row " << i;
    if (std::abs(table.at("moment_range")[i] - 2 * M_star) > 1e-9 * M_star) continue;
    EXPECT_NEAR(table.at("energy_per_cycle")[i], W, 0.04 * W);
    EXPECT_LT(table.at("min_stick_fraction")[i], 1.0);
    ++checked;
  }
  EXPECT_EQ(checked, 3);  // three reversals of 2 M* in two cycles from the unloaded start
  EXPECT_LT(std::abs(cycle_energy_balance(h5).relative_difference()), 1e-12);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace torslip
