// The first jumps of a wear run from the unworn state: the first stepped cycle stands for itself
// and the jumps grow from there by at most doubling, so that the scar follows a careful run's
// (jumps of a few cycles) where an unbounded first jump would apply the run-in cycle's wear to
// thousands of cycles.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "fixtures.hpp"
#include "wear_runner.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

// A steel ball (R = 15 mm) on a steel flat at 400 N, `n` cells across a 1.4 mm window, in partial
// slip under a sine cycle of twist, ±0.005 rad in 8 steps (the first quarter a virgin loading from
// the unloaded state, the later cycles run the steady loop), Archard's law.
SceneConfig ball(int n, const std::string& wear) {
  std::ostringstream t;
  t << "bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - {E: 210.0e9, nu: 0.3}\nfriction: 0.5\n"
    << "contact:\n  profile:\n    body1: {sphere: {R: 0.015}}\n    body2: {flat: {}}\n    P: 400.0\n"
    << "    window: {size: [1.4e-3, 1.4e-3]}\n"
    << "grid: {n: " << n << "}\nhistory:\n  control: twist\n  segments:\n"
    << "    - cycle: {amplitude: 0.005, cycles: 1, steps_per_cycle: 8}\n"
    << "solver: {method: cone, tolerance: 1.0e-10}\n"
    << "wear: {law: archard, coefficient: 2.0e-13, cycles: 3000" << wear << "}\n";
  return parse_scene(t.str(), "ball.yaml");
}

}  // namespace

// From the unworn state the first stepped cycle stands for itself (jump 1) and each jump is at
// most twice the one before: the first cycle's wear (a virgin loading, less slip than the loop's)
// is not applied to hundreds of cycles. The scar after 3000 cycles is then compared with a careful
// run (jumps of at most 8 cycles): the jump control admits, at each of the K jumps, an error of
// jump_change_limit × D in the depth (its estimate of the last jump's: that jump times the change
// of a cycle's wear since), so the scar is within K × jump_change_limit × D of the careful one.
TEST(WearJumps, FirstJumpsRampUpFromOneCycle) {
  const auto run = run_wear(ball(16, ""));
  ASSERT_EQ(run->status, RunStatus::done) << run->message;
  const auto ends = run->cycle_ends();
  ASSERT_GE(ends.size(), 5u);
  EXPECT_EQ(ends[0]->jump, 1) << "the first stepped cycle stands for itself";
  for (std::size_t i = 1; i < ends.size(); ++i)
    EXPECT_LE(ends[i]->jump, 2 * ends[i - 1]->jump) << "stepped cycle " << i;
  EXPECT_EQ(ends.back()->cycle, 3000);

  const auto careful = run_wear(ball(16, ", max_jump: 8"));
  ASSERT_EQ(careful->status, RunStatus::done) << careful->message;
  const Eigen::VectorXd& w = run->sim->wear()->depth();
  const Eigen::VectorXd& wc = careful->sim->wear()->depth();
  const double off = (w - wc).cwiseAbs().maxCoeff() / wc.maxCoeff();
  const double bound =
      static_cast<double>(ends.size()) * jump_change_limit * run->sim->wear()->depth_step() / wc.maxCoeff();
  std::string jumps;
  for (std::size_t i = 0; i < ends.size() && i < 10; ++i) jumps += std::to_string(ends[i]->jump) + " ";
  std::printf(
      "[wear] first jumps %sof %zu stepped cycles (careful run: %zu); scar off the careful run's by %.4f of "
      "w_max (bound %.3f)\n",
      jumps.c_str(), ends.size(), careful->cycle_ends().size(), off, bound);
  EXPECT_LT(off, bound);
}
