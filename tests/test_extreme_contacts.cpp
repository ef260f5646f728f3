// Extreme scenes (configs/extreme/), odd contacts: thin shapes at any angle, regions whose
// pressures differ by 1e4, a region of one element, a grid of two elements across.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "extreme_runner.hpp"

using namespace torslip;
using namespace torslip::testing;

// ---- contact areas of aspect ratio 100 at 0°, 30° and 90° ----------------------------------
// Thin shapes, two elements across. With t ≪ L the largest moment is f p ∫|x| dA about the
// centre: 4 f P a/(3π) for the ellipse (semi-axes a ≫ b), f P L/4 for the L × t rectangle, to
// O((t/L)²). Both are centrally symmetric and so is the lattice (centred on the bounding box):
// the solution is symmetric, no net translation, the centre of rotation stays at the centroid.
TEST(Extreme, ThinEllipseAndRectangleAtAnyAngle) {
  for (const char* shape : {"ellipse", "rectangle"}) {
    double twist0 = 0.0;
    for (int deg : {0, 30, 90}) {
      const std::string name = std::string("thin_") + shape + "_" + std::to_string(deg);
      SCOPED_TRACE(name);
      const auto s = load(name);
      const std::vector<double> targets = scene_targets(s->scene);
      expect_fractions(*s, targets, {0.25, 0.5, 0.9});
      const RegionConfig& rg = s->scene.contact.regions[0];
      const double p = rg.pressure.value, f = *s->scene.friction;
      const bool ellipse = rg.shape == Shape::ellipse;
      const double P =
          ellipse ? std::numbers::pi * rg.semi_axes.x() * rg.semi_axes.y() * p : rg.size.prod() * p;
      const double Mmax =
          ellipse ? 4.0 * f * P * rg.semi_axes.x() / (3.0 * std::numbers::pi) : f * P * rg.size.x() / 4.0;
      // Cut cells carry the exact load at their centres: an error of order (h/L)² in the lever.
      EXPECT_NEAR(s->grid.P.sum(), P, 1e-9 * P);
      EXPECT_NEAR(s->problem.max_moment, Mmax, 2e-3 * Mmax);
      EXPECT_LT(s->problem.gross_slip_centre.norm(), 1e-9 * rg.semi_axes.x() + 1e-9 * rg.size.x());
      const Outcome r = run(*s);
      ASSERT_TRUE(r.all_converged()) << r.rows.back().why;
      const double L = s->problem.lever, h = s->grid.h;
      for (const Row& row : r.rows) {
        EXPECT_LE(std::abs(row.M - row.target), 1e-9 * L);
        // Centre of rotation (−dy/θ, dx/θ): at the centroid to rounding of the symmetric solve.
        EXPECT_LT(std::abs(row.dy / row.twist), 1e-6 * h);
        EXPECT_LT(std::abs(row.dx / row.twist), 1e-6 * h);
      }
      const double twist = r.rows.back().twist;
      if (deg == 0) twist0 = twist;
      // 90°: the same lattice turned by a right angle, the same problem to rounding.
      if (deg == 90) {
        EXPECT_NEAR(twist, twist0, 1e-9 * twist0);
      }
      // 30°: a different cutting of the thin side into cut cells; the twist of a strip two
      // elements thick carries that discretisation error, bounded here by 15 %.
      if (deg == 30) {
        EXPECT_NEAR(twist, twist0, 0.15 * twist0);
      }
      double c = 0.0;
      for (const Row& row : r.rows) c = std::max(c, std::hypot(row.dx, row.dy) / std::abs(row.twist));
      summary(name, r,
              fmt("%.0f elements, M_max %+.2e rel. to the thin-strip value, twist/twist(0 deg) - 1 = %+.2e, "
                  "centre at %.1e h from the centroid",
                  s->grid.size(), rel(s->problem.max_moment, Mmax), twist / twist0 - 1.0, c / h));
    }
  }
}

// ---- two regions whose pressures differ by 1e4 ---------------------------------------------
// The light square slips at once (its friction bound is 1e-4 of the heavy one's); the heavy
// square carries the moment alone and the contact turns about its centre: the weighted
// Fermat–Weber point lies within microns of it, and so does the centre of rotation.
TEST(Extreme, RegionsWhosePressuresDifferByTenThousand) {
  const auto s = load("pressure_ratio_1e4");
  const std::vector<double> targets = scene_targets(s->scene);
  std::vector<double> fr;
  for (int k = 1; k <= 19; ++k) fr.push_back(0.05 * k);
  expect_fractions(*s, targets, fr);
  const Outcome r = run(*s);
  ASSERT_TRUE(r.all_converged()) << r.rows.back().why;
  const double h = s->grid.h, xh = -0.0225;
  EXPECT_NEAR(s->problem.gross_slip_centre.x(), xh, 0.01 * h);
  EXPECT_NEAR(s->problem.gross_slip_centre.y(), 0.0, 0.01 * h);
  double light_stick = 0.0, heavy_stick = 0.0;
  for (int k = 0; k < s->grid.size(); ++k) {
    if (r.state.slip[k]) continue;
    (s->grid.region[k] == 1 ? light_stick : heavy_stick) += s->grid.area[k];
  }
  EXPECT_EQ(light_stick, 0.0);
  EXPECT_GT(heavy_stick, 0.0);
  const Row& last = r.rows.back();
  const double xc = -last.dy / last.twist, yc = last.dx / last.twist;
  EXPECT_NEAR(xc, xh, 0.5 * h);    // at 0.95 M_max
  EXPECT_NEAR(yc, 0.0, 1e-6 * h);  // the scene is symmetric about y = 0
  const Row& first = r.rows.front();
  const double xc0 = -first.dy / first.twist;
  EXPECT_NEAR(xc0, xh, 0.5 * h);  // already at 0.05 M_max
  summary("pressure_ratio_1e4", r,
          fmt("centre of rotation at x = %.4g mm (0.05 M_max), %.4g mm (0.95 M_max); heavy square's centre "
              "-22.5 mm; "
              "light square all slip, heavy stick fraction %.3f",
              1e3 * xc0, 1e3 * xc, heavy_stick / s->grid.region_area[0]));
}

// ---- a region of a single element ----------------------------------------------------------
TEST(Extreme, RegionOfASingleElement) {
  const auto s = load("single_element_region");
  int in_b = 0, kb = -1;
  for (int k = 0; k < s->grid.size(); ++k)
    if (s->grid.region[k] == 1) ++in_b, kb = k;
  ASSERT_EQ(in_b, 1);
  EXPECT_EQ(s->grid.size(), 64 + 1);
  const std::vector<double> targets = scene_targets(s->scene);
  std::vector<double> fr;
  for (int k = 1; k <= 9; ++k) fr.push_back(0.1 * k);
  expect_fractions(*s, targets, fr);
  int first_slip = -1;
  const Outcome r = run(*s, [&](const StepData& d) {
    const ContactState& state = *d.state;
    const std::size_t i = d.index;
    const double gb = s->problem.g[kb];
    const double Fb = state.F.segment<2>(2 * kb).norm();
    EXPECT_LE(Fb, gb * (1.0 + 1e-10)) << "the lone element stays on its friction disc, step " << i;
    if (state.slip[kb] && first_slip < 0) first_slip = static_cast<int>(i);
    if (first_slip >= 0) {
      EXPECT_NEAR(Fb, gb, 1e-9 * gb) << "once slipping, on the circle";
    }
    double fx = 0.0, fy = 0.0;
    for (int k = 0; k < s->grid.size(); ++k) fx += state.F[2 * k], fy += state.F[2 * k + 1];
    EXPECT_LE(std::hypot(fx, fy), 1e-9 * s->problem.g.sum());
  });
  ASSERT_TRUE(r.all_converged()) << "step " << r.rows.size() - 1 << ": " << r.rows.back().why;
  const ContactState& state = r.state;
  // The lone element is the farthest from the heavy square's centre: it slips before the
  // square's own rim does, and at 0.9 M_max for certain.
  EXPECT_GE(first_slip, 0);
  EXPECT_TRUE(state.slip[kb]);
  summary("single_element_region", r,
          fmt("the single element slips from step %.0f (%.1f M_max) on, its force on the friction circle",
              first_slip, 0.1 * (first_slip + 1)));
}

// ---- a grid of 2 elements across -----------------------------------------------------------
// Four quarter-circle cells, equal by symmetry: they stick or slip together, so the contact
// sticks up to M_max and the twist is linear in M, with the four-element stiffness
// θ = M Σ_l e_θ,0ᵀ A_0l e_θ,l / (4 r²), r = h/√2; M_max = 4 (f P/4) r = f P a/√2.
TEST(Extreme, GridOfTwoElementsAcross) {
  const auto s = load("grid_n2");
  ASSERT_EQ(s->grid.size(), 4);
  const std::vector<double> targets = scene_targets(s->scene);
  expect_fractions(*s, targets, {0.25, 0.5, 0.99});
  const HertzSolution hs = hertz_of(s->scene);
  EXPECT_NEAR(s->problem.max_moment, 0.1 * hs.P * hs.a / std::sqrt(2.0), 1e-12 * s->problem.max_moment);
  const Outcome r = run(*s);
  ASSERT_TRUE(r.all_converged()) << r.rows.back().why;
  const Eigen::MatrixXd& A = *s->problem.A.dense();
  const double rr = s->grid.h / std::sqrt(2.0);
  double c = 0.0;
  const Eigen::Vector2d e0(-s->grid.y[0] / rr, s->grid.x[0] / rr);
  for (int l = 0; l < 4; ++l) {
    const Eigen::Vector2d el(-s->grid.y[l] / rr, s->grid.x[l] / rr);
    c += e0.dot(A.block<2, 2>(0, 2 * l) * el);
  }
  const double compliance = c / (4.0 * rr * rr);
  for (const Row& row : r.rows) {
    EXPECT_EQ(row.stick_elements, 4);
    EXPECT_NEAR(row.twist, compliance * row.M, 1e-9 * compliance * row.M);
    EXPECT_LT(std::hypot(row.dx, row.dy), 1e-9 * rr * row.twist);
  }
  summary("grid_n2", r,
          fmt("4 elements stick to 0.99 M_max, twist/M = %.6g rad/(N*m), four-element stiffness %.6g (%.1e)",
              r.rows.back().twist / r.rows.back().M, compliance,
              rel(r.rows.back().twist / r.rows.back().M, compliance)));
}
