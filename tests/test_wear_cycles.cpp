// How a wear run walks its history: one stepped cycle is one period of the cycle segment
// (steps_per_cycle steps) whatever the segment's own `cycles` says, the ramps before and after the
// segment are stepped once, and the cycle column ends at wear.cycles; the log of a wear run.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "torslip/run/run_scene.hpp"
#include "wear_runner.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

// A steel ball (R = 10 mm) on a steel flat at 300 N, 12 cells across a 1.2 mm window, twisted up to
// a mean of 0.002 rad, cycled about it by ±0.004 rad (8 steps a cycle, `segment_cycles` cycles in
// the segment) and twisted back to zero; energy law with `wear`.
SceneConfig ramped_ball(int segment_cycles, const std::string& wear) {
  std::ostringstream t;
  t << "bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - {E: 210.0e9, nu: 0.3}\nfriction: 0.4\n"
    << "contact:\n  profile:\n    body1: {sphere: {R: 0.01}}\n    body2: {flat: {}}\n    P: 300.0\n"
    << "    window: {size: [1.2e-3, 1.2e-3]}\n"
    << "grid: {n: 12}\nhistory:\n  control: twist\n  segments:\n"
    << "    - ramp: {to: 0.002, steps: 2}\n"
    << "    - cycle: {mean: 0.002, amplitude: 0.004, cycles: " << segment_cycles << ", steps_per_cycle: 8}\n"
    << "    - ramp: {to: 0.0, steps: 3}\n"
    << "solver: {method: cone, tolerance: 1.0e-10}\n"
    << "wear: {law: energy, coefficient: 2.0e-12" << wear << "}\n";
  return parse_scene(t.str(), "ramped_ball.yaml");
}

// Every recorded value of two runs, and the worn depth at their ends, the same bit for bit.
void expect_same_run(const WearRun& a, const WearRun& b) {
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const WearRow &p = a.rows[i], &q = b.rows[i];
    EXPECT_EQ(p.cycle, q.cycle) << "row " << i;
    EXPECT_EQ(p.jump, q.jump) << "row " << i;
    EXPECT_EQ(p.M, q.M) << "row " << i;
    EXPECT_EQ(p.twist, q.twist) << "row " << i;
    EXPECT_EQ(p.dissipation, q.dissipation) << "row " << i;
    EXPECT_EQ(p.volume, q.volume) << "row " << i;
    EXPECT_EQ(p.depth_max, q.depth_max) << "row " << i;
  }
  EXPECT_EQ(a.sim->wear()->depth(), b.sim->wear()->depth());
}

}  // namespace

// The same scar from `cycles: 1` with wear.cycles: 40 as from `cycles: 7` (more periods than one,
// fewer than wear.cycles) and from `cycles: 40` with the segment's count alone: each stepped cycle
// is 8 steps, the ramps are stepped once, and the run ends at cycle 40 with the unloading ramp's
// 3 steps after it.
TEST(WearCycles, OneSteppedCycleIsOnePeriodOfTheSegment) {
  const auto one = run_wear(ramped_ball(1, ", cycles: 40"));
  ASSERT_EQ(one->status, RunStatus::done) << one->message;
  const auto ends = one->cycle_ends();
  ASSERT_GE(ends.size(), 3u) << "some cycles jumped over";
  ASSERT_LT(ends.size(), 40u);
  EXPECT_EQ(one->rows.size(), 2 + 8 * ends.size() + 3);
  EXPECT_EQ(ends.back()->cycle, 40);
  EXPECT_EQ(one->rows.back().cycle, 40);
  EXPECT_EQ(one->rows.back().twist, 0.0);  // the unloading ramp ran after the segment

  const auto seven = run_wear(ramped_ball(7, ", cycles: 40"));
  ASSERT_EQ(seven->status, RunStatus::done) << seven->message;
  expect_same_run(*one, *seven);
  const auto forty = run_wear(ramped_ball(40, ""));
  ASSERT_EQ(forty->status, RunStatus::done) << forty->message;
  expect_same_run(*one, *forty);
}

// wear.cycles below the segment's own count: the run ends at wear.cycles, the remaining periods
// of the segment are not stepped.
TEST(WearCycles, WearCyclesBelowTheSegmentsCountEndsThere) {
  const auto run = run_wear(ramped_ball(7, ", cycles: 3"));
  ASSERT_EQ(run->status, RunStatus::done) << run->message;
  const auto ends = run->cycle_ends();
  ASSERT_FALSE(ends.empty());
  EXPECT_EQ(ends.back()->cycle, 3);
  EXPECT_EQ(run->rows.size(), 2 + 8 * ends.size() + 3);
  long long jumped = 0;
  for (const WearRow* r : ends) jumped += r->jump;
  EXPECT_EQ(jumped, 3) << "the stepped cycles' jumps add up to wear.cycles";
  // The planned steps: the ramps and every cycle stepped (no jump) at 8 steps a cycle.
  EXPECT_EQ(run->sim->planned_steps(), 2u + 8u * 3u + 3u);
}

// The log of a wear run: the set-up's normal solve with its own CG iterations (not those of the
// same solve repeated from its own result, 0), and the summary's cycles against the stepped ones.
TEST(WearCycles, LogCountsTheNormalSolveAndTheSteppedCycles) {
  const SceneConfig scene = ramped_ball(1, ", cycles: 40");
  const int iterations = Simulation(scene).profile()->normal.iterations;  // before any step
  EXPECT_GT(iterations, 0);
  const auto run = run_wear(scene);
  ASSERT_EQ(run->status, RunStatus::done) << run->message;
  const auto d = torslip::testing::temp_dir("wear_cycles", "log");
  RunOptions options;
  options.hdf5_path = (d / "run.h5").string();
  options.csv_path = (d / "run.csv").string();
  std::ostringstream log, err;
  ASSERT_EQ(run_scene(scene, options, log, err), RunStatus::done) << err.str();
  std::smatch m;
  const std::string text = log.str();
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(, (\d+) CG iterations, )"))) << text;
  EXPECT_EQ(std::stoi(m[1]), iterations);
  EXPECT_GT(std::stoi(m[1]), 0) << text;
  const std::string summary =
      "  wear: 40 cycles in " + std::to_string(run->cycle_ends().size()) + " stepped cycles, worn volume ";
  EXPECT_NE(text.find(summary), std::string::npos) << text;
  EXPECT_NE(text.find("8 steps a stepped cycle over 40 cycles (jumped over) and 5 steps outside the cycle "
                      "segment"),
            std::string::npos)
      << text;
}
