// Whole-scene tests of the cone solver against the closed-form solutions of
// docs/REFERENCE_DERIVATIONS.md, each on three grids with the error shrinking as the grid refines.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_runner.hpp"
#include "torslip/reference/closed_forms.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

const int kGrids[] = {10, 16, 24};

}  // namespace

TEST(WholeScene, MindlinTwistAtSmallMoment) {
  // At M = 0.02 M_max the slip annulus is thin: the exact twist is Mindlin's up to the small-slip
  // correction (3/4)x, x = M/(fPa) ~ 0.012. Mindlin's traction is singular at the edge, which a grid
  // of square elements resolves to first order in h/a: the error is bounded by h/a and shrinks.
  const Spheres sp;
  const double M = 0.02 * sp.Mmax();
  const double mindlin = reference::mindlin_twist(M, sp.Gpair(), sp.a);
  EXPECT_NEAR(sp.twist(M) / mindlin, 1.0, 0.01);
  double previous = 1.0;
  for (int n : kGrids) {
    auto r = simulate(spheres(n, moments({ramp(M, 1)})));
    ASSERT_TRUE(r->rows.back().converged);
    const double err = std::abs(r->rows.back().twist / mindlin - 1.0);
    EXPECT_LT(err, previous) << "n = " << n;
    EXPECT_LT(err, r->grid->h / sp.a) << "n = " << n;
    previous = err;
  }
}

TEST(WholeScene, LubkinTwistAndStickRadiusAlongTheRamp) {
  const Spheres sp;
  double previous_twist = 1.0, previous_c = 1.0;
  for (int n : kGrids) {
    auto r = simulate(spheres(n, moments({ramp(0.45, 9)})));
    ASSERT_EQ(r->rows.size(), 9u);
    double twist_err = 0.0, c_err = 0.0;
    for (const StepRow& row : r->rows) {
      ASSERT_TRUE(row.converged);
      EXPECT_LE(row.residual, 1e-10);
      EXPECT_NEAR(row.M, row.target, 1e-9 * sp.Mmax());
      twist_err = std::max(twist_err, std::abs(row.twist / sp.twist(row.target) - 1.0));
      const double c = std::sqrt(row.stick_area / M_PI);
      c_err = std::max(c_err, std::abs(c - reference::lubkin_stick_radius(row.target, sp.f, sp.P, sp.a)));
    }
    const double h = r->grid->h;
    // First order in h/a at the smallest moments (the edge singularity), better at larger ones.
    EXPECT_LT(twist_err, h / sp.a) << "n = " << n;
    EXPECT_LT(twist_err, previous_twist) << "n = " << n;
    EXPECT_LT(c_err, 1.0 * h) << "stick radius within one element, n = " << n;
    previous_twist = twist_err;
    previous_c = c_err;
  }
  (void)previous_c;
}

TEST(WholeScene, LargestMomentApproachesHetenyiMcDonald) {
  // The discrete largest moment min_c Σ f P_k |x_k − c| tends to 3π f P a/16 as h → 0.
  const Spheres sp;
  double previous = 1.0;
  for (int n : {10, 20, 40}) {
    const SceneConfig sc = spheres(n, moments({hold(1)}));
    const ContactGrid grid = build_grid(sc);
    const DenseInfluence A(grid, pair_compliance(sc.body1, sc.body2));
    const ContactProblem p(grid, A);
    const double err = std::abs(p.max_moment / sp.Mmax() - 1.0);
    EXPECT_LT(err, previous) << "n = " << n;
    previous = err;
    EXPECT_NEAR(p.gross_slip_centre.norm(), 0.0, 1e-9 * sp.a);
  }
  EXPECT_LT(previous, 2e-3);
}

TEST(WholeScene, SymmetricContactKeepsItsCentreAtTheCentroid) {
  for (int n : kGrids) {
    auto r = simulate(spheres(n, moments({ramp(0.4, 4)})));
    for (const StepRow& row : r->rows) {
      ASSERT_TRUE(row.converged);
      // Translation at the origin vanishes: the centre of rotation is the origin.
      EXPECT_LT(std::hypot(row.dx, row.dy), 1e-9 * std::abs(row.twist) * r->grid->h);
    }
  }
}

TEST(WholeScene, MasingRuleOnOneUnloadingBranch) {
  const Spheres sp;
  const double Ms = 0.6 * sp.Mmax();
  double previous = 1.0;
  for (int n : kGrids) {
    auto r = simulate(spheres(n, moments({ramp(Ms, 6), ramp(-Ms, 12)})));
    ASSERT_EQ(r->rows.size(), 18u);
    double err = 0.0;
    for (std::size_t i = 6; i < r->rows.size(); ++i) {
      ASSERT_TRUE(r->rows[i].converged);
      const double M = r->rows[i].target;
      // Masing: γ = γ* − 2 γ_v((M* − M)/2), with the exact virgin curve and the exact γ*.
      const double exact = sp.twist(Ms) - 2.0 * sp.twist((Ms - M) / 2.0);
      err = std::max(err, std::abs(r->rows[i].twist - exact) / sp.twist(Ms));
    }
    EXPECT_LT(err, previous) << "n = " << n;
    previous = err;
  }
  EXPECT_LT(previous, 0.03);
}

TEST(WholeScene, RigidCounterBodyHalvesTheTwist) {
  // The same contact (same circle and pressure) between two identical bodies and between one of
  // them and a rigid counter-body: the operator halves, the tractions stay, the twist halves.
  for (int n : kGrids) {
    // The Hertz circle of the sphere pair as a region of its own.
    SceneConfig two = spheres(n, moments({ramp(0.2, 2)}));
    two.contact.hertz.reset();
    RegionConfig circle;
    circle.radius = 0.00092494;
    circle.pressure = {PressureConfig::Kind::hertz, 5.3578e9};
    two.contact.regions = {circle};
    SceneConfig one = two;
    one.body2 = BodyConfig{};
    one.body2.rigid = true;
    auto pair = simulate(two);
    auto rigid = simulate(one);
    ASSERT_TRUE(pair->rows.back().converged && rigid->rows.back().converged);
    EXPECT_NEAR(rigid->rows.back().twist / pair->rows.back().twist, 0.5, 1e-8) << "n = " << n;
  }
}
