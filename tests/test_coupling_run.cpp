// The coupled runs: Spence's self-similar stick zone under monotonic loading of an elastic sphere
// on a rigid flat with friction, and for β = 0 the three couplings giving one series.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "cli_runner.hpp"
#include "hdf5_reading.hpp"
#include "scene_runner.hpp"
#include "torslip/coupling/coupling.hpp"
#include "torslip/normal/profile_contact.hpp"
#include "torslip/reference/closed_forms.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

// An elastic sphere (ν = 0.3: β = (1 − 2ν)/(2(1 − ν)) = 0.2857) on a rigid flat, P = 100 N, R = 10 mm:
// a = 0.2137 mm. `n` cells across the Hertz radius, window 2.6 a.
SceneConfig spence_scene(int n, double friction, const char* coupling, int steps) {
  const double E = 70e9, nu = 0.3, R = 0.01, P = 100.0;
  const double a = std::cbrt(3.0 * P * R * (1 - nu * nu) / (4.0 * E));
  const double h = a / n;
  const int cells = 2 * static_cast<int>(std::ceil(1.3 * n)) + 1;  // odd: a cell centred at the origin
  std::ostringstream t;
  t.precision(17);
  t << "bodies:\n  - {E: " << E << ", nu: " << nu << "}\n  - rigid\nfriction: " << friction << "\n"
    << "contact:\n  profile:\n    body1: {sphere: {R: " << R << "}}\n    body2: {flat: {}}\n"
    << "    P: " << P << "\n    window: {size: [" << cells * h << ", " << cells * h << "]}\n"
    << "grid: {h: " << h << "}\nsolver: {method: cone, operator: dense, coupling: " << coupling
    << ", loading_steps: " << steps << "}\nhistory:\n  control: twist\n  segments:\n"
    << "    - hold: {steps: 1}\n";
  return parse_scene(t.str(), "spence.yaml");
}

std::vector<LoadingStep> loading(const SceneConfig& s) {
  Simulation sim(s);
  EXPECT_NE(sim.loading(), nullptr);
  return sim.loading() ? sim.loading()->steps : std::vector<LoadingStep>{};
}

// The steel sphere pair (β = 0) as a sphere on a flat profile, 9600 N, run with solver.coupling
// none, goodman and full on the history `history` (its control and segments): the three series.
std::vector<std::vector<StepRow>> beta_zero_runs(const std::string& history) {
  std::vector<std::vector<StepRow>> runs;
  for (const char* c : {"none", "goodman", "full"}) {
    std::ostringstream t;
    t << "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
      << "contact:\n  profile:\n    body1: {sphere: {R: 0.025}}\n    body2: {flat: {}}\n    P: 9600.0\n"
      << "grid: {n: 24}\nsolver: {method: cone, operator: dense, coupling: " << c << "}\nhistory:\n"
      << history;
    auto r = simulate(parse_scene(t.str(), "beta0.yaml"));
    EXPECT_EQ(r->status, RunStatus::done) << c << ": " << r->message;
    runs.push_back(r->rows);
  }
  return runs;
}

}  // namespace

// Spence (1975): under monotonic loading the stick radius is a fixed fraction of the contact
// radius. A load step from P_(j-1) to P_j sticks where the increment does not slip, which tends to
// the continuous loading's stick zone as the increment's share of the load, 1/j, goes to 0. So c/a
// of the last steps of 8 (increments of at most a fifth of the load) agree to the grid's resolution
// (an element on a radius of n elements, 1/n, plus the increments' 1/5 of the slip annulus), and
// the spread shrinks from 8 to 16 elements across the radius.
TEST(Spence, StickRatioIsConstantDuringLoadingAndConverges) {
  double previous_spread = 1.0;
  for (int n : {8, 16}) {
    const auto steps = loading(spence_scene(n, 0.2, "full", 8));
    ASSERT_EQ(steps.size(), 8u);
    double lo = 1.0, hi = 0.0;
    for (std::size_t j = 4; j < steps.size(); ++j) {
      lo = std::min(lo, steps[j].stick_ratio), hi = std::max(hi, steps[j].stick_ratio);
      EXPECT_LE(steps[j].residual, 1e-10);
      EXPECT_LT(steps[j].load_outside, 1e-9 * 100.0);
    }
    std::printf("[spence] beta/f = 1.43, %d cells across a: c/a %.4f .. %.4f over steps 5-8 of the loading\n",
                n, lo, hi);
    EXPECT_LT(hi - lo, 1.0 / n + 0.2 * (1.0 - lo)) << "self-similar to the grid's resolution";
    EXPECT_LT(hi - lo, previous_spread);
    EXPECT_GT(lo, 0.05);
    EXPECT_LT(hi, 0.95);
    previous_spread = hi - lo;
  }
}

// The same sphere on a prescribed Hertz pressure under goodman: the assumptions of Goodman's closed
// form |β|/f = (c/a) K'(c/a) / artanh(c/a) (docs/REFERENCE_DERIVATIONS.md, "Goodman's
// approximation"; not Spence's solution, whose pressure the tractions change). The last loading
// step's c/a differs from it by the digitised stick and contact areas (bounded by half an element
// on the radius, h/(2a)) and by the finite last step (the contact radius grows by 1/(3N) of itself
// in the last of N steps); refining both, the error over three ratios shrinks.
TEST(Goodman, StickRatioConvergesToTheClosedForm) {
  const double beta = 0.4 / 1.4;
  double previous = 1.0;
  for (const auto& [across, steps] : {std::pair{48, 16}, std::pair{96, 32}}) {
    double error = 0.0;
    for (double ratio : {1.0, 1.4286, 2.0}) {
      std::ostringstream t;
      t.precision(17);
      t << "bodies:\n  - {E: 70.0e9, nu: 0.3}\n  - rigid\nfriction: " << beta / ratio << "\n"
        << "contact:\n  hertz: {R1: 0.01, P: 100.0}\ngrid: {n: " << across << "}\n"
        << "solver: {method: cone, coupling: goodman, loading_steps: " << steps << "}\n"
        << "history:\n  control: twist\n  segments:\n    - hold: {steps: 1}\n";
      const auto stage = loading(parse_scene(t.str(), "spence_hertz.yaml"));
      ASSERT_EQ(stage.size(), static_cast<std::size_t>(steps));
      const double c = stage.back().stick_ratio, exact = reference::goodman_stick_ratio(ratio);
      std::printf(
          "[goodman] Hertz pressure, %d across the contact, %d steps, beta/f = %.4g: c/a %.4f, "
          "Goodman closed form %.4f\n",
          across, steps, ratio, c, exact);
      EXPECT_NEAR(c, exact, 1.0 / across + 1.0 / (3.0 * steps));
      error += std::abs(c - exact);
    }
    EXPECT_LT(error, previous) << "the error shrinks with the grid and the loading steps";
    previous = error;
  }
}

// The stick zone shrinks as β/f grows (less friction against the same mismatch of the surfaces'
// tangential displacements), and goodman and full agree to the few per cent the pressure's
// response to the tractions makes.
TEST(Spence, StickRatioFallsWithBetaOverFriction) {
  double previous = 1.1;
  for (double f : {0.6, 0.2, 0.08}) {
    const auto full = loading(spence_scene(12, f, "full", 3));
    const auto goodman = loading(spence_scene(12, f, "goodman", 3));
    ASSERT_FALSE(full.empty());
    ASSERT_FALSE(goodman.empty());
    const double c_full = full.back().stick_ratio, c_goodman = goodman.back().stick_ratio;
    std::printf("[spence] beta/f = %.3f: c/a %.4f (full), %.4f (goodman)\n", 0.4 / 1.4 / f, c_full,
                c_goodman);
    EXPECT_LT(c_full, previous);
    EXPECT_NEAR(c_full, c_goodman, 0.1);
    previous = c_full;
  }
}

// For β = 0 (identical bodies) the cross influence vanishes: none, goodman and full run the same
// steps, to rounding (the normal solves are repeated, their FFT products may round differently).
TEST(Coupling, BetaZeroGivesOneSeries) {
  const auto runs = beta_zero_runs(
      "  control: moment\n  segments:\n    - ramp: {to: 0.4, steps: 4}\n"
      "    - ramp: {to: -0.3, steps: 3}\n");
  ASSERT_EQ(runs[0].size(), 7u);
  for (std::size_t i = 0; i < runs[0].size(); ++i)
    for (int m : {1, 2}) {
      EXPECT_NEAR(runs[m][i].twist, runs[0][i].twist, 1e-13 * std::abs(runs[0][i].twist)) << "step " << i;
      EXPECT_NEAR(runs[m][i].stick_area, runs[0][i].stick_area, 1e-12 * runs[0][i].stick_area + 1e-30);
    }
}

// A prescribed pressure cannot take full coupling: an input error at the key.
TEST(Coupling, FullIsRefusedOnAPrescribedPressure) {
  const std::string text =
      "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 70.0e9, nu: 0.22}\nfriction: 0.1\n"
      "contact:\n  hertz: {R1: 0.025, P: 9600.0}\ngrid: {n: 10}\nsolver: {coupling: full}\n"
      "history:\n  control: moment\n  segments:\n    - ramp: {to: 1.0, steps: 1}\n";
  try {
    Simulation sim(parse_scene(text, "hertz.yaml"));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hertz.yaml:8:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("solver.coupling"), std::string::npos) << e.what();
  }
}

// goodman on a prescribed Hertz pressure: the loading stage sees the same tangential displacements
// of the same pressure as on the profile contact, so its c/a agrees with the profile's to the
// grids' resolution (an element on 12 across the radius).
TEST(Coupling, GoodmanOnAPrescribedPressureMatchesTheProfile) {
  const double E = 70e9, nu = 0.3;
  std::ostringstream t;
  t << "bodies:\n  - {E: " << E << ", nu: " << nu << "}\n  - rigid\nfriction: 0.2\n"
    << "contact:\n  hertz: {R1: 0.01, P: 100.0}\ngrid: {n: 24}\n"
    << "solver: {coupling: goodman, loading_steps: 8}\nhistory:\n  control: twist\n  segments:\n"
    << "    - hold: {steps: 1}\n";
  Simulation hertz(parse_scene(t.str(), "hertz.yaml"));
  ASSERT_NE(hertz.loading(), nullptr);
  EXPECT_EQ(hertz.method(), Method::cone);
  const auto profile = loading(spence_scene(12, 0.2, "goodman", 8));
  ASSERT_FALSE(profile.empty());
  const double c_hertz = hertz.loading()->steps.back().stick_ratio, c_profile = profile.back().stick_ratio;
  std::printf("[spence] goodman, beta/f = 1.43: c/a %.4f (Hertz pressure), %.4f (profile)\n", c_hertz,
              c_profile);
  EXPECT_NEAR(c_hertz, c_profile, 1.5 / 12);
  EXPECT_LT(c_hertz, 0.95);
}

// The loading stage in the run file: /loading/<column>, one value per loading step, the same steps
// as the simulation's (the loads j P / N, their stick ratios and passes).
TEST(Coupling, RunFileRecordsTheLoadingStage) {
  const std::string text =
      "bodies:\n  - {E: 70.0e9, nu: 0.3}\n  - rigid\nfriction: 0.2\n"
      "contact:\n  hertz: {R1: 0.01, P: 100.0}\ngrid: {n: 24}\n"
      "solver: {method: cone, coupling: goodman, loading_steps: 6}\n"
      "history:\n  control: twist\n  segments:\n    - hold: {steps: 1}\n";
  const std::filesystem::path d = temp_dir("coupling", "loading");
  const std::string scene = write_file(d / "s.yaml", text), h5 = (d / "s.h5").string();
  const CommandResult r = capture(std::string(TORSLIP_BINARY) + " run " + scene + " -o " + h5 + " --csv " +
                                  (d / "s.csv").string() + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto steps = loading(parse_scene(text, "s.yaml"));
  ASSERT_EQ(steps.size(), 6u);
  const File f(h5);
  const std::vector<double> P = read_f64(f.id, "/loading/P"), c = read_f64(f.id, "/loading/stick_ratio"),
                            passes = read_f64(f.id, "/loading/passes");
  ASSERT_EQ(P.size(), 6u);
  ASSERT_EQ(c.size(), 6u);
  ASSERT_EQ(passes.size(), 6u);
  EXPECT_EQ(read_f64(f.id, "/loading/residual").size(), 6u);
  EXPECT_EQ(read_f64(f.id, "/loading/iterations").size(), 6u);
  EXPECT_EQ(read_f64(f.id, "/loading/load_outside").size(), 6u);
  EXPECT_EQ(string_attribute(f.id, "/loading/P", "units"), "N");
  EXPECT_NEAR(number_attribute(f.id, "/", "dundurs_beta"), 0.4 / 1.4, 1e-15);  // (1 − 2ν)/(2(1 − ν)), ν = 0.3
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_NEAR(P[j], 100.0 * static_cast<double>(j + 1) / 6.0, 1e-12);
    EXPECT_EQ(c[j], steps[j].stick_ratio) << "step " << j;
    EXPECT_EQ(passes[j], 1.0);  // goodman: one tangential solve per step
  }
  EXPECT_LT(c.back(), 0.95);
  std::filesystem::remove_all(d);
}

// The load channel continues the loading stage: 16 loading steps to 50 N and then the history's
// ramp to 100 N in 16 steps are the 32 equal increments of a loading stage to 100 N, solved the
// same way, so the stick zone they leave is the same to rounding; and it is Goodman's closed form's.
TEST(Goodman, LoadChannelContinuesTheLoadingStage) {
  const auto scene = [](double P, int steps, const char* history) {
    std::ostringstream t;
    t << "bodies:\n  - {E: 70.0e9, nu: 0.3}\n  - rigid\nfriction: 0.2\n"
      << "contact:\n  hertz: {R1: 0.01, P: " << P << "}\ngrid: {h: 5.0e-6}\n"
      << "solver: {method: cone, coupling: goodman, loading_steps: " << steps << "}\n"
      << "history:\n  control: twist\n  segments:\n"
      << history;
    return parse_scene(t.str(), "spence_channel.yaml");
  };
  Simulation whole(scene(100.0, 32, "    - hold: {steps: 1}\n"));
  ASSERT_NE(whole.loading(), nullptr);
  const double c_whole = whole.loading()->steps.back().stick_ratio;
  auto r = simulate(scene(50.0, 16, "    - ramp: {to: {P: 100.0}, steps: 16}\n"));
  ASSERT_EQ(r->status, RunStatus::done) << r->message;
  ASSERT_EQ(r->rows.size(), 16u);
  const double c_channel = stick_ratio(*r->grid, r->state);
  std::printf(
      "[goodman] beta/f = 1.43: c/a %.6f (32 loading steps), %.6f (16 loading steps and 16 "
      "steps of the P channel), Goodman closed form %.4f\n",
      c_whole, c_channel, reference::goodman_stick_ratio(1.4286));
  EXPECT_NEAR(c_channel, c_whole, 1e-9);
  EXPECT_NEAR(r->rows.back().twist, 0.0, 1e-15);
  // h = 5 µm: 43 elements across the radius at 100 N, the last increment 1/32 of the load.
  EXPECT_NEAR(c_channel, reference::goodman_stick_ratio(0.4 / 1.4 / 0.2), 1.0 / 43 + 1.0 / 96);
}

// For β = 0 the three couplings give one series also where the load rises and falls (under twist
// control). The coupled run solves its normal problem
// at each load itself, to a tenth of the tangential tolerance (10⁻¹⁰ here), so the moments agree to
// the solves' tolerances, not to rounding as at a constant load.
TEST(Coupling, BetaZeroWithAChangingLoadGivesOneSeries) {
  const auto runs = beta_zero_runs(
      "  control: twist\n  segments:\n    - ramp: {to: 1.0e-3, steps: 3}\n"
      "    - ramp: {to: {P: 14400.0}, steps: 3}\n    - ramp: {to: {P: 6000.0}, steps: 3}\n"
      "    - ramp: {to: -1.0e-3, steps: 3}\n");
  ASSERT_EQ(runs[0].size(), 12u);
  for (std::size_t i = 0; i < runs[0].size(); ++i)
    for (int m : {1, 2}) {
      EXPECT_NEAR(runs[m][i].M, runs[0][i].M, 1e-9 * std::abs(runs[0][i].M) + 1e-18) << "step " << i;
      EXPECT_NEAR(runs[m][i].stick_area, runs[0][i].stick_area, 1e-12 * runs[0][i].stick_area + 1e-30);
    }
}

// Under moment control a coupled load may fall. Near gross slip on unloading the moment's Newton
// iteration can stall (the pressure's slip turns the annulus's radial tractions); the step is then
// solved as twist-controlled steps from the same start until the moment is met (docs/THEORY.md).
// Here the last step (80 N → 24 N at 0.3 N·mm, about 90 % of 3π f P a/16 at 24 N)
// stalls: the run reaches the end, and a twist-controlled run through its twists and loads gives
// back its moments to the tolerance on the moment (tolerance × Σ g|x − x̄|, N·m). auto couples such
// a history too (full on a profile, none on a prescribed Hertz pressure).
TEST(Coupling, FallingLoadUnderMomentControlIsSolved) {
  const auto text = [](const char* coupling, const char* contact, const std::string& history) {
    return std::string(
               "bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - {E: 70.0e9, nu: 0.22}\nfriction: 0.2\n"
               "contact:\n  ") +
           contact + "\ngrid: {n: 24}\nsolver: {method: cone, coupling: " + coupling + "}\nhistory:\n" +
           history;
  };
  const char* hertz = "hertz: {R1: 0.005, P: 80.0}";
  auto moment =
      simulate(parse_scene(text("goodman", hertz,
                                "  control: moment\n  segments:\n    - ramp: {to: 3.0e-4, steps: 3}\n"
                                "    - ramp: {to: {P: 24.0}, steps: 20}\n"),
                           "falling.yaml"));
  ASSERT_EQ(moment->status, RunStatus::done) << moment->message;
  ASSERT_EQ(moment->rows.size(), 23u);
  const double lever = moment->problem->lever;
  std::ostringstream table;
  table.precision(17);
  table << "  control: twist\n  segments:\n    - table: {values: [";
  for (std::size_t i = 0; i < moment->rows.size(); ++i)
    table << (i ? ", " : "") << "{twist: " << moment->rows[i].twist
          << ", P: " << moment->sim->targets()[i].side[side_normal] << "}";
  table << "]}\n";
  auto twist = simulate(parse_scene(text("goodman", hertz, table.str()), "twist.yaml"));
  ASSERT_EQ(twist->status, RunStatus::done) << twist->message;
  ASSERT_EQ(twist->rows.size(), 23u);
  int searched = 0;
  for (std::size_t i = 0; i < 23; ++i) {
    if (moment->rows[i].iterations > 100) ++searched;  // beyond the Newton limit: the twist search
    EXPECT_NEAR(moment->rows[i].M, moment->rows[i].target, 1e-10 * lever) << "step " << i;
    EXPECT_NEAR(twist->rows[i].M, moment->rows[i].M, 2e-10 * lever) << "step " << i;
  }
  int others = 0;
  for (std::size_t i = 0; i + 1 < 23; ++i) others = std::max(others, moment->rows[i].iterations);
  std::printf(
      "[falling] last step: twist %.6e rad in %d iterations (moment control; %d under twist control), "
      "the other steps at most %d\n",
      moment->rows.back().twist, moment->rows.back().iterations, twist->rows.back().iterations, others);
  EXPECT_GE(searched, 1) << "no step needed the twist search: the test no longer covers it";
  const std::string falling = "  control: moment\n  segments:\n    - ramp: {to: {P: 30.0}, steps: 2}\n";
  Simulation on_hertz(parse_scene(text("auto", hertz, falling), "auto.yaml"));
  EXPECT_EQ(on_hertz.coupling(), Coupling::none);
  Simulation on_profile(parse_scene(
      text("auto", "profile:\n    body1: {sphere: {R: 0.005}}\n    body2: {flat: {}}\n    P: 80.0", falling),
      "auto.yaml"));
  EXPECT_EQ(on_profile.coupling(), Coupling::full);
}

// Uncoupled, an element's traction keeps its direction through a monotonic twisting from an
// unloaded contact (circumferential, up to the lattice's square cells), and the step problem, which
// takes a step's slip along its final traction, gives the same twist for any moment step. After a
// coupled loading the annulus's radial tractions turn towards the circumferential as the moment
// grows, and that step problem is a first-order (backward Euler) integration of the turn: the
// twist falls as the steps are refined, each halving of the step halving the change.
// Steel on glass, goodman on Hertz's pressure, 0 → 0.6 N·mm (0.68 of 3π f P a/16) in K steps.
TEST(Coupling, CoupledTwistConvergesInTheMomentStepAtFirstOrder) {
  const auto final_twist = [](const char* coupling, int steps) {
    std::ostringstream t;
    t << "bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - {E: 70.0e9, nu: 0.22}\nfriction: 0.2\n"
      << "contact:\n  hertz: {R1: 0.005, P: 50.0}\ngrid: {n: 24}\nsolver: {method: cone, coupling: "
      << coupling << "}\nhistory:\n  control: moment\n  segments:\n    - ramp: {to: 6.0e-4, steps: " << steps
      << "}\n";
    auto r = simulate(parse_scene(t.str(), "steps.yaml"));
    EXPECT_EQ(r->status, RunStatus::done) << coupling << ", " << steps << " steps: " << r->message;
    return r->rows.empty() ? 0.0 : r->rows.back().twist;
  };
  const std::vector<int> steps{8, 16, 32, 64};
  std::vector<double> none, goodman;
  for (int K : steps) none.push_back(final_twist("none", K)), goodman.push_back(final_twist("goodman", K));
  // Uncoupled: one twist for every step, to the lattice's departure from circular symmetry
  // (measured 2e-6 of the twist between 2 and 64 steps).
  for (std::size_t i = 1; i < steps.size(); ++i)
    EXPECT_NEAR(none[i], none[0], 1e-5 * std::abs(none[0])) << steps[i] << " steps";
  std::vector<double> change;
  for (std::size_t i = 1; i < steps.size(); ++i) change.push_back(goodman[i - 1] - goodman[i]);
  std::printf("[moment step] goodman twist %.6e %.6e %.6e %.6e rad at 8 to 64 steps; none %.6e\n", goodman[0],
              goodman[1], goodman[2], goodman[3], none[0]);
  for (std::size_t i = 0; i < change.size(); ++i) {
    // Each change far above the uncoupled spread: the step matters only when coupled.
    EXPECT_GT(change[i], 1e-3 * goodman[i]) << "halving " << i;
    if (i > 0) {
      const double ratio = change[i] / change[i - 1];
      EXPECT_GT(ratio, 0.4) << "halving " << i;  // first order: 1/2 as the step goes to 0
      EXPECT_LT(ratio, 0.65) << "halving " << i;
    }
  }
}

// Under full coupling the tractions change the pressure. The run file records the normal forces
// the tangential solve used: /grid/P and /grid/pressure those the loading stage left (the history's
// start), /fields/pressure those of every step (they held the frictionless solve's). The coupled
// forces differ from the frictionless ones (by up to 8 % of the largest here), so the test tells the
// two apart.
TEST(Coupling, RunFileRecordsTheCoupledPressure) {
  const std::string text =
      "bodies:\n  - {E: 70.0e9, nu: 0.3}\n  - rigid\nfriction: 0.2\n"
      "contact:\n  profile:\n    body1: {sphere: {R: 0.01}}\n    body2: {flat: {}}\n    P: 100.0\n"
      "grid: {n: 20}\nsolver: {method: cone, operator: dense, coupling: full, loading_steps: 3}\n"
      "history:\n  control: twist\n  segments:\n    - ramp: {to: 2.0e-3, steps: 2}\n"
      "output:\n  fields: [pressure]\n";
  const std::filesystem::path d = temp_dir("coupling", "pressure");
  const std::string scene = write_file(d / "s.yaml", text), h5 = (d / "s.h5").string();
  const CommandResult r = capture(std::string(TORSLIP_BINARY) + " run " + scene + " -o " + h5 + " --csv " +
                                  (d / "s.csv").string() + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  auto run = simulate(parse_scene(text, "s.yaml"));
  ASSERT_EQ(run->status, RunStatus::done) << run->message;
  const Simulation& sim = *run->sim;
  const ContactGrid& g = sim.grid();
  const int n = g.size();
  const Eigen::VectorXd& start = sim.loading()->state.P;
  const File f(h5);
  const std::vector<double> P = read_f64(f.id, "/grid/P"), p = read_f64(f.id, "/grid/pressure"),
                            fields = read_f64(f.id, "/fields/pressure");
  ASSERT_EQ(P.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(fields.size(), static_cast<std::size_t>(2 * n));  // one row per step
  const double top = start.maxCoeff();
  double frictionless_gap = 0.0;
  const WindowLattice& L = sim.profile()->lattice;
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(P[k], start[k], 1e-12 * top) << "element " << k;
    EXPECT_NEAR(p[k] * g.area[k], start[k], 1e-12 * top) << "element " << k;
    EXPECT_NEAR(fields[n + k] * g.area[k], run->state.P[k], 1e-12 * top) << "element " << k;
    const double frictionless =
        sim.profile()->normal.pressure[g.ix[k] + static_cast<long long>(L.nx) * g.iy[k]];
    frictionless_gap = std::max(frictionless_gap, std::abs(frictionless * g.area[k] - start[k]));
  }
  std::printf(
      "[coupling] full: largest change of an element's normal force by the tractions %.3g of the "
      "largest\n",
      frictionless_gap / top);
  EXPECT_GT(frictionless_gap, 1e-3 * top);
  // The log's final stick fraction is the series' last one, over the loaded elements (it counted the
  // widened grid's unloaded ring as stick).
  const std::size_t at = r.output.find("stick fraction ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const double logged = std::stod(r.output.substr(at + 15));
  const double series = read_f64(f.id, "/series/stick_fraction").back();
  std::printf("[coupling] full: final stick fraction %.6g in the log, %.6g in the series\n", logged, series);
  EXPECT_NEAR(logged, series, 1e-5) << r.output;
  std::filesystem::remove_all(d);
}

// Identical bodies (β = 0) have nothing to couple: a coupling asked of them is solved uncoupled,
// and says so in the log and the run file's `left_out`; where the scene is one circle under
// torsion, `auto` keeps the rings (before, the coupling moved it to the 2D grid without a word).
TEST(Coupling, BetaZeroIsSolvedUncoupledAndSaysSo) {
  for (const char* coupling : {"goodman", "full"}) {
    const std::string text =
        std::string("bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n") +
        "contact:\n  hertz: {R1: 0.025, P: 9600.0}\ngrid: {n: 16}\nsolver: {coupling: " + coupling +
        "}\nhistory:\n  control: moment\n  segments:\n    - ramp: {to: 0.3, steps: 2}\n";
    Simulation sim(parse_scene(text, "beta0.yaml"));
    EXPECT_EQ(sim.coupling(), Coupling::none) << coupling;
    EXPECT_EQ(sim.method(), Method::axisym) << coupling;
    EXPECT_EQ(sim.loading(), nullptr) << coupling;
    const std::filesystem::path d = temp_dir("coupling", std::string("beta0_") + coupling);
    const std::string scene = write_file(d / "s.yaml", text), h5 = (d / "s.h5").string();
    const CommandResult r = capture(std::string(TORSLIP_BINARY) + " run " + scene + " -o " + h5 + " --csv " +
                                    (d / "s.csv").string() + " 2>&1");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("the normal and tangential problems are uncoupled"), std::string::npos)
        << r.output;
    const File f(h5);
    EXPECT_NE(string_attribute(f.id, "/", "left_out").find("Dundurs' beta = 0"), std::string::npos);
    std::filesystem::remove_all(d);
  }
}

// Wear is not solved coupled: the worn gap's normal problem is solved again at every step without
// the tractions, so a coupling asked of a wear scene of dissimilar bodies is refused at the key
// with that reason; for identical bodies there is nothing to couple and the scene runs uncoupled.
TEST(Coupling, WearRefusesACouplingOfDissimilarBodies) {
  const auto text = [](const char* body2, const char* coupling) {
    return std::string("bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - ") + body2 +
           "\nfriction: 0.6\ncontact:\n  profile:\n    body1: {punch: {radius: 0.5e-3}}\n"
           "    body2: {flat: {}}\n    P: 100.0\n    window: {size: [1.2e-3, 1.2e-3]}\ngrid: {n: 12}\n"
           "history:\n  control: {torsion: moment, x: displacement}\n  segments:\n"
           "    - cycle: {amplitude: {dx: 5.0e-5}, cycles: 1, steps_per_cycle: 8, shape: triangle}\n"
           "wear: {law: archard, coefficient: 1.0e-14, cycles: 4}\nsolver: {method: cone, coupling: " +
           coupling + "}\n";
  };
  for (const char* coupling : {"goodman", "full"}) {
    try {
      Simulation sim(parse_scene(text("{E: 70.0e9, nu: 0.22}", coupling), "wear.yaml"));
      FAIL() << coupling << " accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("wear.yaml:17:34:"), std::string::npos) << m;  // the coupling key
      EXPECT_NE(m.find("solver.coupling"), std::string::npos) << m;
      EXPECT_NE(m.find("without the tractions' normal displacements"), std::string::npos) << m;
    }
  }
  Simulation identical(parse_scene(text("{E: 210.0e9, nu: 0.3}", "full"), "wear.yaml"));
  EXPECT_EQ(identical.coupling(), Coupling::none);
}
