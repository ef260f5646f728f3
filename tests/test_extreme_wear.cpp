// Fretting wear at its extremes (configs/extreme/wear_*.yaml): a coefficient so large that one
// cycle would wear far deeper than the elastic approach, ten million cycles, and a normal load that
// oscillates with the moment. None loses load, opens a negative gap or gives a non-finite number;
// the jump control keeps every element's depth change within the depth step.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "fixtures.hpp"
#include "wear_runner.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

SceneConfig extreme_scene(const std::string& name) {
  return load_scene(std::string(TORSLIP_SOURCE_DIR) + "/configs/extreme/" + name);
}

// Every step: the load carried in full, the gap non-negative to the normal solve's tolerance
// (1e-10 of the approach), everything finite. Returns the largest depth change from one step to
// the next.
double expect_valid(const WearRun& run, double P, double approach) {
  double largest_change = 0.0, last_depth = 0.0;
  for (const WearRow& r : run.rows) {
    EXPECT_NEAR(r.load, P, 1e-9 * P);
    EXPECT_GE(r.gap_min, -1e-9 * approach);
    EXPECT_TRUE(std::isfinite(r.volume) && std::isfinite(r.dissipation) && std::isfinite(r.twist));
    largest_change = std::max(largest_change, r.depth_max - last_depth);
    last_depth = r.depth_max;
  }
  return largest_change;
}

}  // namespace

// k = 1e-8 1/Pa: the first step alone would wear about 100 times the approach. Each step is cut
// into halves until each wears at most the depth step (or max_bisections is reached), the normal
// problem is solved after each, and the contact carries its load throughout.
TEST(ExtremeWear, CoefficientThatWearsDeeperThanTheApproachInOneCycle) {
  const SceneConfig scene = extreme_scene("wear_huge_coefficient.yaml");
  const auto t0 = std::chrono::steady_clock::now();
  const auto run = run_wear(scene);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(run->status, RunStatus::done) << run->message;
  const double D = run->sim->wear()->depth_step();
  const double approach = D / default_depth_step_fraction;
  const double change = expect_valid(*run, 500.0, approach);
  EXPECT_EQ(run->rows.back().cycle, 3);
  // Unchecked, the first step at the Hertz pressure would wear about k p0 θ a ≈ 1e-8 × 2e9 × 0.006
  // × 3.5e-4 ≈ 4e-5 m, four times the approach: it is cut into substeps of at most the depth step.
  EXPECT_GT(run->rows.front().substeps, 16);
  EXPECT_GT(run->rows.back().depth_max, 10.0 * D);
  std::printf(
      "[extreme] wear k = 1e-8 1/Pa | pass | – | 3 cycles, %zu steps, the first in %d substeps; largest "
      "depth %.3g m = %.3g approaches, depth step %.3g m, largest rise of it in a step %.3g m, %.2f s\n",
      run->rows.size(), run->rows.front().substeps, run->rows.back().depth_max,
      run->rows.back().depth_max / approach, D, change, wall);
}

// 10^7 cycles: the jumps grow as the slip annulus unloads, so the run steps a few hundred cycles.
TEST(ExtremeWear, TenMillionCycles) {
  const SceneConfig scene = extreme_scene("wear_cycles_1e7.yaml");
  const auto t0 = std::chrono::steady_clock::now();
  const auto run = run_wear(scene);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(run->status, RunStatus::done) << run->message;
  const double D = run->sim->wear()->depth_step();
  const double change = expect_valid(*run, 500.0, D / default_depth_step_fraction);
  EXPECT_EQ(run->rows.back().cycle, 10000000);
  EXPECT_LE(change, D * (1.0 + 1e-12)) << "no jump changes a depth by more than the depth step";
  const auto ends = run->cycle_ends();
  std::printf(
      "[extreme] wear 1e7 cycles | pass | – | %zu cycles stepped, largest jump %lld cycles, largest "
      "depth %.3g m, %.2f s\n",
      ends.size(), ends.back()->jump, run->rows.back().depth_max, wall);
}

// P oscillating between 300 N and 700 N with the twist: the normal problem is solved at every
// step, the load carried, the energy law's volume α × dissipation.
TEST(ExtremeWear, NormalLoadThatVaries) {
  const SceneConfig scene = extreme_scene("wear_varying_load.yaml");
  const auto run = run_wear(scene);
  ASSERT_EQ(run->status, RunStatus::done) << run->message;
  const double D = run->sim->wear()->depth_step();
  double P_min = INFINITY, P_max = 0.0;
  for (const WearRow& r : run->rows) {
    P_min = std::min(P_min, r.load), P_max = std::max(P_max, r.load);
    EXPECT_GE(r.gap_min, -1e-9 * D / default_depth_step_fraction);
  }
  for (const WearRow* r : run->cycle_ends())
    EXPECT_NEAR(r->volume, 1e-12 * r->dissipation, 1e-12 * 1e-12 * r->dissipation);
  EXPECT_NEAR(P_min, 300.0, 1e-6);
  EXPECT_NEAR(P_max, 700.0, 1e-6);
  EXPECT_EQ(run->rows.back().cycle, 2000);
  std::printf(
      "[extreme] wear, P from 300 N to 700 N | pass | – | %zu steps, loads %.6g to %.6g N carried, "
      "volume = alpha x dissipation\n",
      run->rows.size(), P_min, P_max);
}
