// The cone solver's two linear-algebra paths (Cholesky of the assembled reduced matrix, and
// projected conjugate gradients with operator products only) solve the same step problem.
#include <gtest/gtest.h>

#include <iostream>

#include "scene_runner.hpp"
#include "torslip/elastic/influence.hpp"
#include "torslip/history/history.hpp"
#include "torslip/solvers/factories.hpp"

using namespace torslip;

namespace {
// The same operator without its assembled matrix: the solver must use products only.
class ProductsOnly final : public InfluenceOperator {
 public:
  explicit ProductsOnly(const InfluenceOperator& A) : A_(A) {}
  int size() const override { return A_.size(); }
  void apply(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> u) const override {
    A_.apply(q, u);
  }
  Eigen::Matrix2d self_block(int k) const override { return A_.self_block(k); }

 private:
  const InfluenceOperator& A_;
};
}  // namespace

TEST(ConePaths, DirectAndProjectedCgGiveTheSameSeries) {
  // Loading, unloading past zero and a reload, on a disconnected two-region contact whose centre
  // of rotation moves.
  const SceneConfig sc = torslip::testing::fixture_scene("two_regions.yaml");
  const ContactGrid grid = build_grid(sc);
  const DenseInfluence A(grid, pair_compliance(sc.body1, sc.body2));
  const ProductsOnly B(A);
  const ContactProblem pa(grid, A), pb(grid, B);
  auto sa = make_cone_solver(pa, sc.solver), sb = make_cone_solver(pb, sc.solver);
  ContactState a = ContactState::unloaded(grid.size()), b = a;
  for (const Target& t : expand_history(sc.history)) {
    ContactState na, nb;
    const StepReport ra = sa->solve(a, {Control::moment, t.value}, na);
    const StepReport rb = sb->solve(b, {Control::moment, t.value}, nb);
    ASSERT_TRUE(ra.converged) << ra.why;
    ASSERT_TRUE(rb.converged) << rb.why;
    a = na, b = nb;
    // Both meet the tolerance on the same problem, whose solution is unique: they agree to it.
    EXPECT_NEAR(b.motion.twist / a.motion.twist, 1.0, 1e-8);
    EXPECT_LT((b.F - a.F).lpNorm<Eigen::Infinity>(), 1e-8 * pa.g.maxCoeff());
  }
}

TEST(ConePaths, FftAndDenseOperatorsGiveTheSameSeries) {
  // The Lubkin ramp with an unloading, once with the assembled matrix (Cholesky) and once with
  // FFT products (projected CG, preconditioned by the diagonal and by the lattice inverse): the
  // same series to 1e-10 relative.
  using namespace torslip::testing;
  const SceneConfig sc = spheres(16, moments({ramp(0.4, 4), ramp(-0.2, 3)}));
  const ContactGrid grid = build_grid(sc);
  const Compliance c = pair_compliance(sc.body1, sc.body2);
  const DenseInfluence A(grid, c);
  const FftInfluence B(grid, c);
  const ContactProblem pa(grid, A), pb(grid, B);
  for (const bool lattice : {false, true}) {
    SCOPED_TRACE(lattice ? "lattice inverse" : "diagonal");
    // The lattice inverse needs the compliance; without it the solver takes the diagonal.
    auto sa = make_cone_solver(pa, sc.solver), sb = make_cone_solver(pb, sc.solver, lattice ? &c : nullptr);
    ContactState a = ContactState::unloaded(grid.size()), b = a;
    for (const Target& t : expand_history(sc.history)) {
      ContactState na, nb;
      ASSERT_TRUE(sa->solve(a, {Control::moment, t.value}, na).converged);
      ASSERT_TRUE(sb->solve(b, {Control::moment, t.value}, nb).converged);
      a = na, b = nb;
      EXPECT_NEAR(b.motion.twist / a.motion.twist, 1.0, 1e-10) << "M = " << t.value;
      EXPECT_LT((b.F - a.F).lpNorm<Eigen::Infinity>(), 1e-10 * pa.g.maxCoeff());
      EXPECT_EQ((b.slip - a.slip).cwiseAbs().sum(), 0);
    }
  }
}

TEST(ConePaths, LatticePreconditionerKeepsCgIterationsFromGrowing) {
  // The spheres loaded in one step to half the largest moment, from every element in stick, at
  // 32, 64 and 128 elements across (nested start off, so that every CG iteration is on this
  // grid), counted as CG iterations per Newton iteration. A behaves like 1/|k|: under the
  // diagonal its condition number grows like the elements across and the CG iterations like its
  // square root, 2 times from 32 to 128 across; under the lattice inverse, an operator of the
  // opposite order, the condition number is bounded but for the contact's edges, and the
  // iterations grow far less: below 1.4 times here, against more than 1.5 under the diagonal
  // (docs/PERFORMANCE.md, "Preconditioner"). Both reach the same twist.
  std::vector<double> lattice_its, diagonal_its;
  for (const int n : {32, 64, 128}) {
    SceneConfig sc =
        torslip::testing::spheres(n, torslip::testing::moments({torslip::testing::ramp(0.26, 1)}));
    sc.solver.nested_start = false;
    const ContactGrid grid = build_grid(sc);
    const Compliance c = pair_compliance(sc.body1, sc.body2);
    const FftInfluence A(grid, c);
    const ContactProblem p(grid, A);
    double twist[2];
    for (const bool lattice : {false, true}) {
      sc.solver.lattice_preconditioner = lattice;
      auto solver = make_cone_solver(p, sc.solver, &c);
      ContactState next;
      const StepReport r = solver->solve(ContactState::unloaded(grid.size()), {Control::moment, 0.26}, next);
      ASSERT_TRUE(r.converged) << r.why;
      const double per_newton = static_cast<double>(r.linear_iterations) / r.iterations;
      (lattice ? lattice_its : diagonal_its).push_back(per_newton);
      std::cout << n << " across, " << (lattice ? "lattice inverse" : "diagonal") << ": " << r.iterations
                << " Newton, " << r.linear_iterations << " CG iterations\n";
      twist[lattice] = next.motion.twist;
    }
    EXPECT_NEAR(twist[1] / twist[0], 1.0, 1e-8) << n << " across";
  }
  for (std::size_t i = 0; i < lattice_its.size(); ++i) EXPECT_LT(2.0 * lattice_its[i], diagonal_its[i]);
  EXPECT_GT(diagonal_its[2] / diagonal_its[0], 1.5);
  EXPECT_LT(lattice_its[2] / lattice_its[0], 1.4);
}
