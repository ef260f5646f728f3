// The axisymmetric ring path's kernel: the ring kernel and the influence coefficients against
// independent quadratures, and the rings' tiling of the disc.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "adaptive_quadrature.hpp"
#include "axisym_scenes.hpp"
#include "torslip/solvers/axisym.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

constexpr double pi = std::numbers::pi;

// W(r, s) by the angle integral of its definition, adaptive Gauss–Kronrod, split at φ = π where the
// integrand of cos φ/|x − x'| is smooth and peaked at φ = 0 (width |r − s|/r).
double kernel_by_angle(double r, double s) {
  const auto f = [&](double phi) {
    const double h = std::sin(0.5 * phi);
    return std::cos(phi) / std::sqrt((r - s) * (r - s) + 4.0 * r * s * h * h);  // ρ² without cancellation
  };
  const double scale = 1.0 / std::max(r, s);
  return 2.0 * torslip::testing::integrate(f, 0.0, pi, 1e-15 * scale);
}

// ∫_lo^hi W(r, s) s ds by swapping the integrals: the s integral of s/|x − x'| is elementary,
//   ∫ s ds/ρ = ρ + r cos φ asinh((s − r cos φ)/(r sin φ)) (+ a function of φ alone),
// ρ² = s² − 2 r s cos φ + r², which leaves one φ integral with at most a logarithmic singularity
// at φ = 0 (where the ring holds r), for adaptive Gauss–Kronrod. Independent of the elliptic
// integrals and of the library's s quadrature.
double ring_integral_by_angle(double r, double lo, double hi) {
  const auto f = [&](double phi) {
    const double c = std::cos(phi), b = r * std::sin(phi);
    const double x0 = lo - r * c, x1 = hi - r * c;
    const double rho0 = std::hypot(x0, b), rho1 = std::hypot(x1, b);
    // Both differences without cancellation for a narrow ring: ρ1 − ρ0 = (x1² − x0²)/(ρ1 + ρ0), and
    // asinh(x1/b) − asinh(x0/b) = asinh((x1² − x0²)/(x1 ρ0 + x0 ρ1)) where x0, x1 have one sign.
    const double dx2 = (hi - lo) * (x1 + x0);
    const double drho = dx2 / (rho1 + rho0);
    const double dasinh =
        x0 * x1 > 0.0 ? std::asinh(dx2 / (x1 * rho0 + x0 * rho1)) : std::asinh(x1 / b) - std::asinh(x0 / b);
    return c * (drho + r * c * dasinh);
  };
  const double scale = hi - lo;
  return 2.0 * torslip::testing::integrate(f, 0.0, pi, 1e-15 * scale);
}

}  // namespace

// ---- the kernel ------------------------------------------------------------------------------

// W from the series and the AGM against its definition (an angle integral) and, away from the
// singularity and from the cancellation at small m, against std::comp_ellint_1/2 (modulus k = √m).
TEST(RingKernel, MatchesItsDefinitionAndTheEllipticForm) {
  const double r = 1.0e-3;
  double worst_angle = 0.0, worst_std = 0.0;
  for (double alpha : {1e-3, 0.1, 0.3, 0.5, 0.5000001, 0.7, 0.9, 0.99, 0.999, 1.0 - 1e-6}) {
    for (double s : {alpha * r, r / alpha}) {
      const double W = ring_kernel(r, s);
      // The angle integral is resolved to about 1e-14; 1e-12 leaves room for its peaked integrand.
      EXPECT_NEAR(W, kernel_by_angle(r, s), 1e-12 * std::abs(W)) << "s/r = " << s / r;
      worst_angle = std::max(worst_angle, rel(W, kernel_by_angle(r, s)));
      const double m = 4.0 * r * s / ((r + s) * (r + s));
      if (alpha >= 0.3 && 1.0 - m >= 1e-4) {
        // std::comp_ellint_* take the modulus; 1 − m is rounded to about ε/(1 − m) relative.
        const double k = std::sqrt(m);
        const double W_std =
            4.0 * ((2.0 - m) * std::comp_ellint_1(k) - 2.0 * std::comp_ellint_2(k)) / ((r + s) * m);
        EXPECT_NEAR(W, W_std, 1e-11 * std::abs(W)) << "s/r = " << s / r;
        worst_std = std::max(worst_std, rel(W, W_std));
      }
    }
  }
  // Far from the ring: W → π s/r² (s ≪ r) with the relative correction (3/8)(s/r)².
  EXPECT_NEAR(ring_kernel(r, 1e-4 * r) / (pi * 1e-4 / r), 1.0, 1e-8);
  // Next to the singularity W ≈ (2/r)[ln(8r/|d|) − 2]: the offset form keeps it finite and right.
  for (double d : {1e-9 * r, -1e-12 * r, 1e-15 * r}) {
    const double W = ring_kernel_offset(r, d), lead = 2.0 / r * (std::log(8.0 * r / std::abs(d)) - 2.0);
    EXPECT_NEAR(W, lead, 1e-6 * lead) << "d/r = " << d / r;
  }
  std::printf(
      "[axisym] kernel: largest difference %.1e from the angle integral, %.1e from std::comp_ellint\n",
      worst_angle, worst_std);
}

// Every coefficient of a 12-ring matrix, and the near and far ones of 100 rings, against the
// swapped-order angle quadrature. Both sides are accurate to about 1e-14 relative; 1e-9 is the
// tolerance the formulation needs (far below the discretisation error of 1e-5 and up).
TEST(RingKernel, InfluenceCoefficientsMatchAnIndependentQuadrature) {
  SceneConfig scene = parse_scene(spheres(moment_ramp(0.1, 1)), "t.yaml");
  double worst = 0.0;
  for (int n : {12, 100}) {
    const Rings R = build_rings(scene, n);
    std::vector<std::pair<int, int>> entries;
    if (n == 12) {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) entries.push_back({i, j});
    } else {
      for (int i : {0, 1, 2, 37, 50, 97, 98, 99})
        for (int j : {0, 1, 2, i - 1, i, i + 1, 49, 98, 99})
          if (j >= 0 && j < n) entries.push_back({i, j});
    }
    for (auto [i, j] : entries) {
      const double lib = ring_integral(R.r[i], R.lo[j], R.hi[j]);
      const double ref = ring_integral_by_angle(R.r[i], R.lo[j], R.hi[j]);
      EXPECT_NEAR(lib, ref, 1e-9 * std::abs(ref)) << "n = " << n << ", C(" << i << ", " << j << ")";
      worst = std::max(worst, rel(lib, ref));
    }
    // The matrix is these integrals times c/2π.
    const Eigen::MatrixXd C = ring_influence(R, 2.0);
    EXPECT_NEAR(C(n / 2, n / 2), ring_integral(R.r[n / 2], R.lo[n / 2], R.hi[n / 2]) / pi,
                1e-15 * C(n / 2, n / 2));
  }
  std::printf("[axisym] influence coefficients: largest relative difference %.1e\n", worst);
}

// The rings tile the disc and carry exactly the load: areas to π a², forces to P, and the graded
// edges r_k = a[1 − (1 − k/n)^{3/2}].
TEST(RingKernel, RingsTileTheDiscAndCarryTheLoad) {
  // The sphere on a rigid flat, and a uniformly loaded circle off the origin on it.
  SceneConfig sphere = fixture_scene("spheres.yaml");
  sphere.body2 = BodyConfig{};
  sphere.body2.rigid = true;
  SceneConfig circle = sphere;
  circle.contact.hertz.reset();
  RegionConfig region;
  region.radius = 1.0e-3;
  region.center = {2.0e-3, -1.0e-3};
  region.pressure = {PressureConfig::Kind::uniform, 1.0e9};
  circle.contact.regions = {region};
  for (const SceneConfig& scene : {sphere, circle}) {
    SCOPED_TRACE(scene.contact.hertz ? "sphere" : "circle");
    const Rings R = build_rings(scene, 50);
    const double a = R.a;
    EXPECT_NEAR(R.area.sum(), pi * a * a, 1e-14 * pi * a * a);
    EXPECT_NEAR(R.P.sum(), R.load, 1e-14 * R.load);
    EXPECT_EQ(R.lo[0], 0.0);
    EXPECT_EQ(R.hi[49], a);
    for (int i = 0; i < 50; ++i) {
      EXPECT_NEAR(R.hi[i], a * (1.0 - std::pow(1.0 - (i + 1) / 50.0, 1.5)), 1e-15 * a);
      if (i > 0) {
        EXPECT_EQ(R.lo[i], R.hi[i - 1]);
      }
      EXPECT_GT(R.r[i], R.lo[i]);
      EXPECT_LT(R.r[i], R.hi[i]);
      EXPECT_GT(R.P[i], 0.0);
    }
    const ContactGrid g = ring_grid(R);
    EXPECT_EQ(g.size(), 50);
    EXPECT_NEAR(g.x[10] - R.centre.x(), R.r[10], 1e-15 * a);
    EXPECT_EQ(g.y[10], R.centre.y());
    EXPECT_NEAR(g.region_load[0], R.load, 1e-14 * R.load);
  }
}
