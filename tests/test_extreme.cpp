// Extreme scenes (configs/extreme/), the laws of scale: friction, moduli and Poisson's ratio far
// from steel's, moments up to 0.99999 of the largest, steps of 1e-9 of it, and one step against a
// hundred. Each test runs its scene through the library and asserts the physical outcome against a
// law that theory makes exact or bounds (tests/extreme_runner.hpp prints the table of
// docs/STABILITY.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "extreme_runner.hpp"

using namespace torslip;
using namespace torslip::testing;

// ---- friction 1e-6 and 10 ------------------------------------------------------------------
// Forces, bounds and moments all scale with f while the compliance does not: the step problem
// at M/M_max fixed is the f = 0.1 problem scaled by f/0.1, so the twist is proportional to f
// exactly, on the same grid, and the stick zone is the same.
TEST(Extreme, FrictionScalesTheTwistExactly) {
  for (const char* name : {"friction_1e-6", "friction_10"}) {
    SCOPED_TRACE(name);
    const auto s = load(name);
    const std::vector<double> targets = scene_targets(s->scene);
    expect_fractions(*s, targets, {0.1, 0.2, 0.3, 0.4, 0.5});
    const Outcome r = run(*s);
    ASSERT_TRUE(r.all_converged()) << r.rows.back().why;

    SceneConfig ref_scene = s->scene;
    const double f = *s->scene.friction;
    ref_scene.friction = 0.1;
    std::vector<double> ref_targets;
    for (double t : targets) ref_targets.push_back(t * 0.1 / f);
    ref_scene.history = moments({table(ref_targets)});
    Prepared ref(ref_scene);
    const Outcome rr = run(ref);
    ASSERT_TRUE(rr.all_converged());
    double worst = 0.0;
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      // The solve stops at a relative residual of 1e-10: the two twists agree to about that.
      const double scaled = r.rows[i].twist * 0.1 / f;
      EXPECT_NEAR(scaled, rr.rows[i].twist, 1e-8 * std::abs(rr.rows[i].twist)) << "step " << i;
      EXPECT_EQ(r.rows[i].stick_elements, rr.rows[i].stick_elements) << "step " << i;
      worst = std::max(worst, rel(scaled, rr.rows[i].twist));
    }
    // And the scaled curve is Lubkin's within the grid error of n = 16 (h = a/8).
    const HertzSolution hs = hertz_of(s->scene);
    const double exact = reference::lubkin_twist(r.rows.back().M, f, hs.P, hs.a, pair_G(s->scene));
    EXPECT_NEAR(r.rows.back().twist, exact, 0.03 * exact);
    summary(name, r,
            fmt("twist*0.1/f equals the f = 0.1 twist to %.1e; final twist vs Lubkin %+.2f %%", worst,
                100.0 * (r.rows.back().twist - exact) / exact));
  }
}

// ---- moments at 0.99 ... 0.99999 of the largest --------------------------------------------
// Near gross slip the stick zone shrinks towards the centre: Lubkin gives
// 1 − M/M_max ≈ (64/9π²)(c/a)³, so c ≈ 0.11 a at 0.999 and 0.024 a at 0.99999, below one
// element (h = a/12). On the grid at least one element has to stick below M_max (all slipping
// about any centre carries at least min_c Σ g|x − c| = M_max), and the solve must converge.
TEST(Extreme, NearGrossSlipTheStickZoneShrinksToAFewElements) {
  const auto s = load("near_gross_slip");
  const std::vector<double> targets = scene_targets(s->scene);
  expect_fractions(*s, targets, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.99, 0.999, 0.9999, 0.99999});
  const Outcome r = run(*s);
  ASSERT_TRUE(r.all_converged()) << "step " << r.rows.size() - 1 << ": " << r.rows.back().why;
  ASSERT_EQ(r.rows.size(), targets.size());
  const HertzSolution hs = hertz_of(s->scene);
  const double h = s->grid.h, L = s->problem.lever;
  std::string detail;
  for (std::size_t i = 9; i < r.rows.size(); ++i) {
    const Row& row = r.rows[i];
    EXPECT_LE(row.residual, s->scene.solver.tolerance);
    EXPECT_LE(std::abs(row.M - row.target), 1e-9 * L) << "moment equilibrium, step " << i;
    EXPECT_GE(row.stick_elements, 1) << "step " << i;
    EXPECT_GT(row.twist, r.rows[i - 1].twist) << "the twist grows with the moment, step " << i;
    // The stick zone's size follows Lubkin's c within about an element of rounding.
    const double c_exact = reference::lubkin_stick_radius(
        row.M / s->problem.max_moment * reference::lubkin_max_moment(0.1, hs.P, hs.a), 0.1, hs.P, hs.a);
    const double c_grid = std::sqrt(row.stick_area / std::numbers::pi);
    EXPECT_NEAR(c_grid, c_exact, 1.0 * h) << "step " << i;
    detail += fmt("%.5g M_max: %.0f stick elements; ", row.M / s->problem.max_moment, row.stick_elements);
  }
  // The last stick elements sit at the centre (the contact's symmetry centre).
  for (int k = 0; k < s->grid.size(); ++k)
    if (!r.state.slip[k]) {
      EXPECT_LT(std::hypot(s->grid.x[k], s->grid.y[k]), 1.5 * h);
    }
  EXPECT_LE(r.rows[10].stick_elements, 12);
  EXPECT_LE(r.rows.back().stick_elements, 4);
  summary("near_gross_slip", r, detail);
}

// ---- moment steps of 1e-9 M_max ------------------------------------------------------------
// An increment too small to move the stick boundary across an element: the response is that of
// the stick disc, dγ/dM = 3/(16 G_pair c³) (the tangent of Lubkin's curve, c its stick radius).
TEST(Extreme, TinyStepsFollowTheStickDiscStiffness) {
  const auto s = load("tiny_steps");
  const std::vector<double> targets = scene_targets(s->scene);
  std::vector<double> fr = {0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5};
  for (int k = 1; k <= 5; ++k) fr.push_back(0.5 + k * 1e-9);
  expect_fractions(*s, targets, fr);
  const Outcome r = run(*s);
  ASSERT_TRUE(r.all_converged()) << r.rows.back().why;
  ASSERT_EQ(r.rows.size(), targets.size());
  const HertzSolution hs = hertz_of(s->scene);
  const double Mmax_exact = reference::lubkin_max_moment(0.1, hs.P, hs.a);
  const double c = reference::lubkin_stick_radius(0.5 * Mmax_exact, 0.1, hs.P, hs.a);
  const double tangent = 3.0 / (16.0 * pair_G(s->scene) * c * c * c);
  std::vector<double> slope;
  // Each step meets its moment to tolerance·Σg|x − x̄| (about 5e-11 N·m here, a tenth of a step).
  const double dM_tol = 2.0 * s->scene.solver.tolerance * s->problem.lever;
  for (std::size_t i = 10; i < r.rows.size(); ++i) {
    const double dM = r.rows[i].M - r.rows[i - 1].M;
    EXPECT_GT(dM, 0.0);
    EXPECT_NEAR(dM, targets[i] - targets[i - 1], dM_tol);
    EXPECT_EQ(r.rows[i].stick_elements, r.rows[9].stick_elements) << "step " << i;
    slope.push_back((r.rows[i].twist - r.rows[i - 1].twist) / dM);
  }
  // The five increments are equal: nothing changes but the moment (1e-3: an increment is 1e-9
  // of the twist, resolved to about 1e-13 of it by the solve).
  for (double k : slope) EXPECT_NEAR(k, slope[0], 1e-3 * slope[0]);
  // And they match the stick disc within the grid error of the stick radius at n = 16.
  EXPECT_NEAR(slope[0], tangent, 0.10 * tangent);
  summary(
      "tiny_steps", r,
      fmt("dtwist/dM = %.4g rad/(N*m), stick disc 3/(16 G c^3) = %.4g (%+.1f %%); increments equal to %.1e",
          slope[0], tangent, 100.0 * (slope[0] - tangent) / tangent,
          (*std::max_element(slope.begin(), slope.end()) - *std::min_element(slope.begin(), slope.end())) /
              slope[0]));
}

// ---- one step from 0 to 0.95 M_max against a hundred ---------------------------------------
// Monotonic loading has a path-independent exact solution (Lubkin); on square elements the slip
// directions turn slightly from step to step, a small step-size dependence.
TEST(Extreme, OneLargeStepEqualsAHundredSmallOnes) {
  const auto one = load("single_step_095");
  const auto hundred = load("hundred_steps_095");
  const std::vector<double> t1 = scene_targets(one->scene), t100 = scene_targets(hundred->scene);
  expect_fractions(*one, t1, {0.95});
  ASSERT_EQ(t100.size(), 100u);
  EXPECT_NEAR(t100.back() / hundred->problem.max_moment, 0.95, 1e-9);
  const Outcome r1 = run(*one);
  const Outcome r100 = run(*hundred);
  ASSERT_TRUE(r1.all_converged()) << r1.rows.back().why;
  ASSERT_TRUE(r100.all_converged()) << r100.rows.back().why;
  const double g1 = r1.rows.back().twist, g100 = r100.rows.back().twist;
  EXPECT_NEAR(g1, g100, 1e-3 * std::abs(g100));
  EXPECT_NEAR(r1.rows.back().stick_elements, r100.rows.back().stick_elements, 2);
  Outcome both = r100;
  both.max_residual = std::max(r1.max_residual, r100.max_residual);
  both.max_iterations = std::max(r1.max_iterations, r100.max_iterations);
  summary("single_step_095", both,
          fmt("one step %.6g rad, 100 steps %.6g rad: %.1e relative; stick elements %.0f vs %.0f", g1, g100,
              rel(g1, g100), r1.rows.back().stick_elements, r100.rows.back().stick_elements));
}

// ---- ν = 0 and ν = 0.5 ---------------------------------------------------------------------
// Under torsion of a circle the exact traction is circumferential and the twist depends on G
// alone (Lubkin); ν enters the grid solution only through the non-circular element shapes.
// Both scenes have G = 80 GPa, the same circle (a = 1 mm) and Hertz pressure (p0 = 1 GPa).
TEST(Extreme, PoissonRatioZeroAndOneHalf) {
  std::vector<double> twist;
  Outcome worst;
  std::string detail;
  for (const char* name : {"poisson_0", "poisson_05"}) {
    SCOPED_TRACE(name);
    const auto s = load(name);
    EXPECT_NEAR(s->scene.body1.shear_modulus(), 80.0e9, 1.0);
    const std::vector<double> targets = scene_targets(s->scene);
    expect_fractions(*s, targets, {0.1, 0.2, 0.3, 0.4, 0.5});
    const Outcome r = run(*s);
    ASSERT_TRUE(r.all_converged()) << r.rows.back().why;
    const double a = 1.0e-3, P = 2.0 * std::numbers::pi * a * a * 1.0e9 / 3.0;
    const double exact = reference::lubkin_twist(r.rows.back().M, 0.1, P, a, pair_G(s->scene));
    EXPECT_NEAR(r.rows.back().twist, exact, 0.03 * exact);
    twist.push_back(r.rows.back().twist);
    detail += std::string(name) + fmt(" vs Lubkin %+.2f %%; ", 100.0 * (r.rows.back().twist - exact) / exact);
    worst.max_residual = std::max(worst.max_residual, r.max_residual);
    worst.max_iterations = std::max(worst.max_iterations, r.max_iterations);
    worst.rows = r.rows;
  }
  // The ν effect of square elements is a fraction of the discretisation error itself.
  EXPECT_NEAR(twist[0], twist[1], 0.01 * twist[1]);
  summary("poisson_0_and_05", worst, detail + fmt("nu effect %.2e relative", rel(twist[0], twist[1])));
}

// ---- E = 1 Pa and E = 1e15 Pa; moduli 1e6 apart --------------------------------------------
// The forces do not depend on the moduli (the pressure is prescribed); the compliance is
// Σ(1−ν)/G_i and Σν/G_i, so with ν equal the displacements and the twist scale as 1/G_pair:
// twist·G_pair is the steel value to rounding, whatever the moduli.
TEST(Extreme, TwistScalesAsOneOverTheShearModulus) {
  for (const char* name : {"modulus_1Pa", "modulus_1e15Pa", "moduli_ratio_1e6"}) {
    SCOPED_TRACE(name);
    const auto s = load(name);
    const std::vector<double> targets = scene_targets(s->scene);
    expect_fractions(*s, targets, {0.1, 0.2, 0.3, 0.4, 0.5});
    const Outcome r = run(*s);
    ASSERT_TRUE(r.all_converged()) << r.rows.back().why;
    SceneConfig steel = s->scene;
    steel.body1.E = steel.body2.E = 207.0e9;
    Prepared ref(steel);
    const Outcome rr = run(ref);
    ASSERT_TRUE(rr.all_converged());
    const double G = pair_G(s->scene), Gs = pair_G(steel);
    double worst = 0.0;
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      EXPECT_NEAR(r.rows[i].twist * G, rr.rows[i].twist * Gs, 1e-9 * std::abs(rr.rows[i].twist * Gs))
          << "step " << i;
      EXPECT_EQ(r.rows[i].stick_elements, rr.rows[i].stick_elements);
      worst = std::max(worst, rel(r.rows[i].twist * G, rr.rows[i].twist * Gs));
    }
    summary(name, r,
            fmt("twist = %.4g rad; twist*G_pair equals the steel value to %.1e", r.rows.back().twist, worst));
  }
}
