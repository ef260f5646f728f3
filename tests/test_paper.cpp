// The seed paper's method: the restricted-basis simplex, paper-lp against the cone solver on the
// sphere pair and on the two squares, and paper-nlp's outcome.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_runner.hpp"
#include "torslip/solvers/paper.hpp"
#include "torslip/solvers/simplex.hpp"

using namespace torslip;
using torslip::testing::moments;
using torslip::testing::simulate;
using torslip::testing::table;

namespace {

struct Solved {
  StepReport rep;
  ContactState state;
  PaperDiagnostics diag;
};

Solved solve_with(StepSolver& s, const ContactProblem& p, double M) {
  Solved out;
  out.rep = s.solve(ContactState::unloaded(p.size()), {Control::moment, M}, out.state);
  if (const PaperDiagnostics* d = paper_diagnostics(s)) out.diag = *d;
  return out;
}

// The sphere pair on 10 elements across, loaded in one step to 0.3 N·m.
SceneConfig sphere_at_03() { return torslip::testing::spheres(10, moments({table({0.3})})); }

// The two squares of configs/paper/two_squares.yaml (centres ±22.5 mm: a 30 mm gap) on 20
// elements across, moments 33 … 87 N·m (tests/fixtures/two_squares.yaml), on the assembled operator.
SceneConfig squares_scene() {
  SceneConfig s = torslip::testing::fixture_scene("two_squares.yaml");
  s.solver.operator_kind = OperatorKind::dense;
  return s;
}

}  // namespace

// (i) a, b complementary. Rows a + b + c = 2, 2a − b + c = 1: phase 1 enters a, then the plain
// simplex enters b and ends at a = b = 1 (both basic); the restricted one refuses b while a is
// basic, enters c (a leaves) and ends at the complementary vertex b = 0.5, c = 1.5.
TEST(RestrictedSimplex, RefusesAComplementWhileItsPartnerIsBasic) {
  LinearProgram lp;
  lp.A.resize(2, 3);
  lp.A << 1, 1, 1, 2, -1, 1;
  lp.b = Eigen::Vector2d(2.0, 1.0);
  lp.complements = {{0, 1}};
  SimplexOptions plain;
  plain.restricted = false;
  const SimplexResult u = solve_simplex(lp, plain);
  ASSERT_EQ(u.status, SimplexStatus::optimal);
  EXPECT_TRUE(u.basic(0) && u.basic(1));
  EXPECT_NEAR(u.x[0], 1.0, 1e-12);
  EXPECT_NEAR(u.x[1], 1.0, 1e-12);

  const SimplexResult r = solve_simplex(lp);
  ASSERT_EQ(r.status, SimplexStatus::optimal);
  EXPECT_FALSE(r.basic(0) && r.basic(1));
  EXPECT_NEAR(r.x[0], 0.0, 1e-12);
  EXPECT_NEAR(r.x[1], 0.5, 1e-12);
  EXPECT_NEAR(r.x[2], 1.5, 1e-12);
  EXPECT_EQ(r.x[0] * r.x[1], 0.0);
}

// A pair that cannot be complementary: a + b = 2, a − b = 0 forces a = b = 1.
TEST(RestrictedSimplex, ReportsWhenOnlyANonComplementaryVertexExists) {
  LinearProgram lp;
  lp.A.resize(2, 2);
  lp.A << 1, 1, 1, -1;
  lp.b = Eigen::Vector2d(2.0, 0.0);
  lp.complements = {{0, 1}};
  const SimplexResult r = solve_simplex(lp);
  EXPECT_NE(r.status, SimplexStatus::optimal);
  EXPECT_GT(r.infeasibility, 0.1);
}

// (ii) known optima.
TEST(RestrictedSimplex, SolvesSmallProgramsToKnownOptima) {
  {  // max 3x + 5y, x <= 4, 2y <= 12, 3x + 2y <= 18: (2, 6), 36 (slacks s1..s3)
    LinearProgram lp;
    lp.A.resize(3, 5);
    lp.A << 1, 0, 1, 0, 0, 0, 2, 0, 1, 0, 3, 2, 0, 0, 1;
    lp.b = Eigen::Vector3d(4, 12, 18);
    lp.c.resize(5);
    lp.c << -3, -5, 0, 0, 0;
    const SimplexResult r = solve_simplex(lp);
    ASSERT_EQ(r.status, SimplexStatus::optimal);
    EXPECT_NEAR(r.x[0], 2.0, 1e-12);
    EXPECT_NEAR(r.x[1], 6.0, 1e-12);
    EXPECT_NEAR(r.objective, -36.0, 1e-12);
    // Restarting from the optimal basis: accepted as it stands, no pivot.
    const SimplexResult w = solve_simplex(lp, {}, {r.basis});
    EXPECT_TRUE(w.warm);
    EXPECT_EQ(w.pivots, 0);
    EXPECT_NEAR(w.objective, -36.0, 1e-12);
  }
  {  // min x0 + 2 x1 + 3 x2, x0 + x1 + x2 = 1, x0 − x1 = −0.5: (0.25, 0.75, 0), 1.75
    LinearProgram lp;
    lp.A.resize(2, 3);
    lp.A << 1, 1, 1, 1, -1, 0;
    lp.b = Eigen::Vector2d(1.0, -0.5);
    lp.c = Eigen::Vector3d(1, 2, 3);
    const SimplexResult r = solve_simplex(lp);
    ASSERT_EQ(r.status, SimplexStatus::optimal);
    EXPECT_NEAR(r.x[0], 0.25, 1e-12);
    EXPECT_NEAR(r.x[1], 0.75, 1e-12);
    EXPECT_NEAR(r.x[2], 0.0, 1e-12);
    EXPECT_NEAR(r.objective, 1.75, 1e-12);
  }
  {  // infeasible: x0 + x1 = −1
    LinearProgram lp;
    lp.A = Eigen::MatrixXd::Ones(1, 2);
    lp.b = Eigen::VectorXd::Constant(1, -1.0);
    EXPECT_EQ(solve_simplex(lp).status, SimplexStatus::infeasible);
  }
  {  // unbounded: min −x0, x0 − x1 = 1
    LinearProgram lp;
    lp.A.resize(1, 2);
    lp.A << 1, -1;
    lp.b = Eigen::VectorXd::Constant(1, 1.0);
    lp.c = Eigen::Vector2d(-1.0, 0.0);
    EXPECT_EQ(solve_simplex(lp).status, SimplexStatus::unbounded);
  }
}

// (iii) The seed paper's sphere example on the same grid as the cone solver (n = 10: 88 elements).
TEST(PaperLp, SphereAgreesWithConeOnTheSameGrid) {
  auto run = simulate(sphere_at_03());
  const ContactProblem& p = *run->problem;
  ASSERT_TRUE(run->rows.back().converged);
  EXPECT_GT(p.size(), 70);
  EXPECT_LT(p.size(), 100);
  auto lp = make_paper_lp_solver(p, SolverConfig{});
  EXPECT_EQ(lp->name(), "paper-lp");
  EXPECT_FALSE(lp->incremental());
  const Solved s = solve_with(*lp, p, 0.3);
  ASSERT_TRUE(s.rep.converged) << s.rep.why;
  EXPECT_NEAR(s.state.motion.twist / run->state.motion.twist, 1.0, 0.01);
  EXPECT_NEAR(s.state.M, 0.3, 1e-8);
  EXPECT_LE(s.rep.residual, 1e-6) << s.diag.details;
  EXPECT_GE(s.rep.iterations, 1);
  // The axisymmetric contact turns about its centre: the first centre is the answer.
  EXPECT_LT(s.diag.centre.norm(), 1e-9);
  // The increment is the rotation γ about c.
  EXPECT_DOUBLE_EQ(s.rep.increment.twist, s.diag.gamma);
  EXPECT_NEAR(s.rep.increment.dx, s.diag.gamma * s.diag.centre.y(), 1e-18);
  EXPECT_NEAR(s.rep.increment.dy, -s.diag.gamma * s.diag.centre.x(), 1e-18);
  // Stick/slip split: any disagreement sits at the stick/slip boundary of the cone solution.
  const auto& g = *run->grid;
  int differ = 0, slipping = 0;
  for (int k = 0; k < p.size(); ++k) {
    slipping += s.state.slip[k];
    if (s.state.slip[k] == run->state.slip[k]) continue;
    ++differ;
    bool boundary = false;
    for (int l = 0; l < p.size(); ++l)
      if (std::abs(g.ix[l] - g.ix[k]) + std::abs(g.iy[l] - g.iy[k]) == 1 &&
          run->state.slip[l] != run->state.slip[k])
        boundary = true;
    EXPECT_TRUE(boundary) << "element " << k << " differs away from the stick/slip boundary";
  }
  EXPECT_GT(slipping, 0);
  EXPECT_LE(differ, 4);

  // The mirror load gives the mirror state.
  const Solved m = solve_with(*lp, p, -0.3);
  ASSERT_TRUE(m.rep.converged) << m.rep.why;
  EXPECT_NEAR(m.state.motion.twist, -s.state.motion.twist, 1e-9 * s.state.motion.twist);

  // Twist control is not the paper's problem.
  ContactState next;
  const StepReport t = lp->solve(ContactState::unloaded(p.size()), {Control::twist, 1e-3}, next);
  EXPECT_FALSE(t.converged);
  EXPECT_EQ(t.why, "paper-lp/paper-nlp are moment-controlled");
}

// (iv) Two squares, 140 and 70 MPa, f = 0.12, moments 33 … 87 N·m.
TEST(PaperLp, TwoSquaresCentreMovesTowardTheHeavierSquare) {
  auto run = simulate(squares_scene());
  const ContactProblem& p = *run->problem;
  ASSERT_EQ(run->rows.size(), 6u);
  EXPECT_LT(87.0, p.max_moment);  // ≈ 103 N·m: 87 is still below gross slip
  auto lp = make_paper_lp_solver(p, SolverConfig{});
  const std::vector<double> moments{33, 44, 55, 66, 77, 87};
  double last_x = INFINITY;
  for (std::size_t i = 0; i < moments.size(); ++i) {
    const Solved s = solve_with(*lp, p, moments[i]);
    ASSERT_TRUE(s.rep.converged) << "M = " << moments[i] << ": " << s.rep.why;
    EXPECT_LE(s.diag.force_residual, s.diag.force_tolerance);
    EXPECT_GE(s.diag.force_tolerance, 1e-8);
    EXPECT_NEAR(s.state.M, moments[i], 1e-6 * moments[i]);
    EXPECT_NEAR(std::abs(s.diag.centre.y()), 0.0, 1e-9);  // mirror symmetry about the x axis
    // Toward the 140 MPa square, at x = −22.5 mm.
    EXPECT_LT(s.diag.centre.x(), last_x + 1e-7) << "M = " << moments[i];
    last_x = s.diag.centre.x();
    ASSERT_TRUE(run->rows[i].converged);
    EXPECT_NEAR(s.state.motion.twist / run->rows[i].twist, 1.0, 0.03) << "M = " << moments[i];
    EXPECT_EQ(s.rep.iterations, s.diag.centre_iterations);
  }
  EXPECT_LT(last_x, -1e-3);
}

// (v) paper-nlp: converges to paper-lp's solution, or says that it did not.
TEST(PaperNlp, ConvergesToPaperLpOrSaysSo) {
  auto check = [](const ContactProblem& p, double M) {
    auto lp = make_paper_lp_solver(p, SolverConfig{});
    auto nlp = make_paper_nlp_solver(p, SolverConfig{});
    EXPECT_EQ(nlp->name(), "paper-nlp");
    EXPECT_FALSE(nlp->incremental());
    const Solved a = solve_with(*lp, p, M);
    const Solved b = solve_with(*nlp, p, M);
    ASSERT_TRUE(a.rep.converged) << a.rep.why;
    if (!b.rep.converged) {
      EXPECT_FALSE(b.rep.why.empty());
      return;
    }
    EXPECT_LE(b.rep.residual, b.diag.force_tolerance);
    EXPECT_NEAR(b.state.motion.twist / a.state.motion.twist, 1.0, 1e-5) << b.diag.details;
    EXPECT_NEAR((b.diag.centre - a.diag.centre).norm() / p.radius, 0.0, 1e-4);
    EXPECT_NEAR(b.state.M, M, 1e-6 * std::abs(M));
  };
  auto sphere = simulate(sphere_at_03());
  check(*sphere->problem, 0.3);
  auto squares = simulate(squares_scene());
  for (double M : {44.0, 87.0}) check(*squares->problem, M);
}
