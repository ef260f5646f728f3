// The cone solver's nested start: each step on a large FFT grid starts from the same step solved
// on a grid twice as coarse (recursively). The start changes where Newton begins, not the problem:
// with and without it the solver must reach the same unique solution, in fewer fine iterations.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "scene_runner.hpp"
#include "solvers/cone/coarse_grid.hpp"
#include "torslip/elastic/influence.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/history/history.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/solvers/factories.hpp"
#include "torslip/solvers/problem.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

// Two disconnected regions, one with a Hertz pressure (tests/fixtures/two_regions.yaml), on a
// lattice of 0.2 mm whose 2×2 blocks are cut by both boundaries, with FFT products.
SceneConfig two_regions(HistoryConfig history) {
  SceneConfig s = fixture_scene("two_regions.yaml");
  s.grid.h = 0.0002;
  s.history = std::move(history);
  s.solver.operator_kind = OperatorKind::fft;
  return s;
}

// The seed paper's spheres, 110 elements across (9 500 elements), with FFT products.
SceneConfig spheres_110(HistoryConfig history) {
  SceneConfig s = spheres(110, std::move(history));
  s.solver.operator_kind = OperatorKind::fft;
  return s;
}

struct Series {
  std::unique_ptr<Simulation> sim;
  std::vector<ContactState> states;
  std::vector<int> iterations;
};

// Runs the scene through Simulation::run with the nested start (and the lattice preconditioner
// it comes with) or with neither, each step solved as it stands (no splitting).
Series run(SceneConfig sc, bool nested) {
  sc.solver.nested_start = sc.solver.lattice_preconditioner = nested;
  sc.solver.max_bisections = 0;
  Series out;
  out.sim = std::make_unique<Simulation>(sc);
  std::string message;
  const RunStatus status = out.sim->run(
      [&](const StepData& d) {
        out.states.push_back(*d.state);
        out.iterations.push_back(d.iterations);
      },
      nullptr, message);
  EXPECT_EQ(status, RunStatus::done) << message;
  return out;
}

void expect_same_series(const SceneConfig& sc, int min_elements) {
  ASSERT_GE(build_grid(sc).size(), min_elements);  // large enough for the nested start
  const Series nested = run(sc, true), plain = run(sc, false);
  const ContactProblem& p = *nested.sim->problem();
  ASSERT_EQ(nested.states.size(), plain.states.size());
  ASSERT_FALSE(nested.states.empty());
  for (std::size_t i = 0; i < nested.states.size(); ++i) {
    const ContactState &a = nested.states[i], &b = plain.states[i];
    // Both meet the tolerance 1e-10 on the same problem, whose solution is unique.
    EXPECT_LT((a.F - b.F).lpNorm<Eigen::Infinity>(), 1e-8 * p.g.maxCoeff()) << "step " << i;
    EXPECT_NEAR(a.motion.twist, b.motion.twist, 1e-8 * std::abs(b.motion.twist) + 1e-18) << "step " << i;
    EXPECT_NEAR(a.M, b.M, 1e-8 * p.max_moment) << "step " << i;
  }
  // The first step starts from the unloaded state: the plain start finds the slip annulus one
  // Newton iteration at a time, the nested start has it from the coarse grid.
  EXPECT_LT(nested.iterations[0], plain.iterations[0]) << "fine Newton iterations of the first step";
}

}  // namespace

TEST(Coarsen, KeepsTheLoadsAndPutsEachElementInItsBlock) {
  const SceneConfig sc = two_regions(moments({ramp(50.0, 1), ramp(-30.0, 2)}));
  const ContactGrid fine = build_grid(sc);
  const CoarseGrid cg = coarsen(fine);
  const ContactGrid& c = cg.grid;
  EXPECT_DOUBLE_EQ(c.h, 2.0 * fine.h);
  EXPECT_GE(4 * c.size(), fine.size());
  EXPECT_LT(c.size(), fine.size());
  const double tight = 1e-12;
  EXPECT_NEAR(c.P.sum(), fine.P.sum(), tight * fine.P.sum());
  EXPECT_NEAR(c.area.sum(), fine.area.sum(), tight * fine.area.sum());
  EXPECT_NEAR(c.friction.dot(c.P), fine.friction.dot(fine.P), tight * fine.friction.dot(fine.P));
  std::set<std::pair<int, int>> cells;
  for (int j = 0; j < c.size(); ++j) {
    EXPECT_TRUE(cells.insert({c.ix[j], c.iy[j]}).second) << "two coarse elements in one cell";
    EXPECT_EQ(cg.element_at(c.ix[j], c.iy[j]), j);
    EXPECT_NEAR(c.x[j], c.x0 + c.ix[j] * c.h, tight * c.h * (1 + std::abs(c.ix[j])));
  }
  ASSERT_EQ(static_cast<int>(cg.parent.size()), fine.size());
  for (int k = 0; k < fine.size(); ++k) {
    const int j = cg.parent[k];
    ASSERT_GE(j, 0);
    ASSERT_LT(j, c.size());
    // A fine centre lies half a fine element from its block's centre in each direction.
    EXPECT_NEAR(std::abs(fine.x[k] - c.x[j]), 0.5 * fine.h, 1e-9 * fine.h);
    EXPECT_NEAR(std::abs(fine.y[k] - c.y[j]), 0.5 * fine.h, 1e-9 * fine.h);
    EXPECT_EQ(c.region[j], fine.region[k]);  // the two regions are far apart
  }
}

// Loaded in one step from the unloaded state, unloaded past zero, reloaded.
TEST(NestedStart, SameSeriesUnderMomentControlWithUnloading) {
  expect_same_series(spheres_110(moments({ramp(0.26, 1), ramp(-0.2, 2), ramp(0.1, 1)})), 8000);
}

TEST(NestedStart, SameSeriesOnTwoRegionsWithPartBlocks) {
  expect_same_series(two_regions(moments({ramp(50.0, 1), ramp(-30.0, 2)})), 8000);
}

// Under twist control an unloading step of 3e-5 rad puts every element of this contact in
// reverse slip at the plain start; the solver starts from the elastic predictor there, and
// without it the step stalled at the iteration limit (the driver had to bisect it).
TEST(NestedStart, TwistReversalOnTwoRegions) {
  expect_same_series(two_regions(twists({ramp(4.0e-5, 1), ramp(-2.0e-5, 2)})), 8000);
}

TEST(NestedStart, SameSeriesUnderTwistControl) {
  // Loading, then unloading part of the way (0.0015 rad is below the 0.0021 rad of 0.26 N*m).
  expect_same_series(spheres_110(twists({ramp(0.0015, 1), ramp(0.0012, 1)})), 8000);
}
