// The cone solver's nested start: each step on a large FFT grid starts from the same step solved
// on a grid twice as coarse (recursively). The start changes where Newton begins, not the problem:
// with and without it the solver must reach the same unique solution, in fewer fine iterations.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "solvers/cone/coarse_grid.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/elastic/influence.hpp"
#include "torslip/history/history.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/solvers/factories.hpp"
#include "torslip/solvers/problem.hpp"

using namespace torslip;

namespace {

// Two disconnected regions, one with a Hertz pressure, on a lattice whose 2×2 blocks are cut by
// both boundaries.
const char* kTwoRegions = R"(bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.12
contact:
  regions:
    - {shape: rectangle, center: [-0.0225, 0.0], size: [0.015, 0.015], pressure: {uniform: 140.0e6}}
    - {shape: circle, center: [0.02, 0.004], radius: 0.008, pressure: {hertz: {p0: 100.0e6}}}
grid: {h: 0.0002}
history:
  control: moment
  segments:
    - ramp: {to: 50.0, steps: 1}
    - ramp: {to: -30.0, steps: 2}
solver: {method: cone, operator: fft, tolerance: 1.0e-10}
)";

// The seed paper's spheres, 110 elements across (9 500 elements): loaded in one step from the
// unloaded state, unloaded past zero, reloaded.
const char* kSpheres = R"(bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}
grid: {n: 110}
history:
  control: moment
  segments:
    - ramp: {to: 0.26, steps: 1}
    - ramp: {to: -0.2, steps: 2}
    - ramp: {to: 0.1, steps: 1}
solver: {method: cone, operator: fft, tolerance: 1.0e-10}
)";

// The scene with its history section (from "  control:" to "solver:") replaced; an empty string
// when the scene has no such section.
std::string with_history(const std::string& yaml, const std::string& history) {
  const auto from = yaml.find("  control:"), to = yaml.find("solver:");
  if (from == std::string::npos || to == std::string::npos || to < from) return {};
  std::string out = yaml;
  out.replace(from, to - from, history);
  return out;
}

struct Series {
  std::vector<ContactState> states;
  std::vector<int> iterations;
};

// Runs the scene's history with the nested start (the solver is given the compliance) or
// without it.
Series run(const SceneConfig& sc, const ContactProblem& problem, const Compliance* compliance) {
  auto solver = make_cone_solver(problem, sc.solver, compliance);
  Series out;
  ContactState state = ContactState::unloaded(problem.size());
  for (const Target& t : expand_history(sc.history)) {
    ContactState next;
    const StepReport r = solver->solve(state, {sc.history.control, t.value}, next);
    EXPECT_TRUE(r.converged) << r.why;
    if (!r.converged) break;
    state = next;
    out.states.push_back(state);
    out.iterations.push_back(r.iterations);
  }
  return out;
}

void expect_same_series(const char* yaml, int min_elements) {
  const SceneConfig sc = parse_scene(yaml, "t.yaml");
  const ContactGrid grid = build_grid(sc);
  ASSERT_GE(grid.size(), min_elements);  // large enough for the nested start
  const Compliance c = pair_compliance(sc.body1, sc.body2);
  const FftInfluence A(grid, c);
  const ContactProblem p(grid, A);
  const Series nested = run(sc, p, &c), plain = run(sc, p, nullptr);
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
  const SceneConfig sc = parse_scene(kTwoRegions, "t.yaml");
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

TEST(NestedStart, SameSeriesUnderMomentControlWithUnloading) { expect_same_series(kSpheres, 8000); }

TEST(NestedStart, SameSeriesOnTwoRegionsWithPartBlocks) { expect_same_series(kTwoRegions, 8000); }

// Under twist control an unloading step of 3e-5 rad puts every element of this contact in
// reverse slip at the plain start; the solver starts from the elastic predictor there, and
// without it the step stalled at the iteration limit (the driver had to bisect it).
TEST(NestedStart, TwistReversalOnTwoRegions) {
  const std::string yaml = with_history(kTwoRegions,
                                        "  control: twist\n  segments:\n    - ramp: {to: 4.0e-5, steps: 1}\n"
                                        "    - ramp: {to: -2.0e-5, steps: 2}\n");
  ASSERT_FALSE(yaml.empty());
  expect_same_series(yaml.c_str(), 8000);
}

TEST(NestedStart, SameSeriesUnderTwistControl) {
  // Loading, then unloading part of the way (0.0015 rad is below the 0.0021 rad of 0.26 N*m).
  const std::string yaml = with_history(kSpheres,
                                        "  control: twist\n  segments:\n    - ramp: {to: 0.0015, steps: 1}\n"
                                        "    - ramp: {to: 0.0012, steps: 1}\n");
  ASSERT_FALSE(yaml.empty());
  expect_same_series(yaml.c_str(), 8000);
}
