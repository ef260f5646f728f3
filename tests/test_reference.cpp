// Closed-form references: tabulated values and the identities that tie
// the Lubkin, uniform-pressure and Masing formulas together.
#include "torslip/reference/closed_forms.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "adaptive_quadrature.hpp"

namespace ref = torslip::reference;

namespace {

constexpr double pi = std::numbers::pi;

// Relative closeness with a readable failure message.
::testing::AssertionResult rel_near(double value, double expected, double tol) {
  const double err = std::abs(value - expected) / std::abs(expected);
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << value << " vs " << expected << ": relative error " << err << " > " << tol;
}

// n-point Gauss–Legendre nodes and weights on [-1, 1] (Newton on P_n).
struct GaussRule {
  std::vector<double> x, w;
};
GaussRule gauss_legendre(int n) {
  GaussRule g{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    double z = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    g.x[i] = z;
    g.w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
  return g;
}

// Composite Gauss–Legendre on [lo, hi].
double integrate(const std::function<double(double)>& f, double lo, double hi, int panels = 8) {
  static const GaussRule g = gauss_legendre(20);
  double sum = 0.0;
  const double h = (hi - lo) / panels;
  for (int p = 0; p < panels; ++p) {
    const double mid = lo + (p + 0.5) * h;
    for (std::size_t i = 0; i < g.x.size(); ++i) sum += g.w[i] * f(mid + 0.5 * h * g.x[i]);
  }
  return 0.5 * h * sum;
}

// Unit problem: results scale as M ∝ f P a, γ ∝ f P/(G a²).
struct Contact {
  double f = 0.3, P = 1234.0, a = 2.0e-3, G = 80.0e9;
  double fPa() const { return f * P * a; }
  double gamma_scale() const { return f * P / (G * a * a); }
  std::function<double(double)> virgin() const {
    return [*this](double M) { return ref::lubkin_twist(M, f, P, a, G); };
  }
};

}  // namespace

TEST(Reference, PairShearModulus) {
  EXPECT_DOUBLE_EQ(ref::pair_shear_modulus(80e9, 80e9), 40e9);
  EXPECT_DOUBLE_EQ(ref::pair_shear_modulus(80e9, INFINITY), 80e9);
  EXPECT_DOUBLE_EQ(ref::pair_shear_modulus(30e9, 60e9), 20e9);
}

// The Lubkin table (10 digits), and the same quantities from an independent 30-digit
// calculation (mpmath: quadrature of s² E(k_s), K − E), to 15 digits.
TEST(Lubkin, ExactTable) {
  struct Row {
    double c_over_a, moment, gamma, moment15, gamma15;
  };
  const Row rows[] = {
      {0.9, 0.1763453815, 0.0385138791, 0.176345381451617, 0.0385138790687052},
      {0.7, 0.4097384796, 0.1234362505, 0.409738479571157, 0.123436250489209},
      {0.5, 0.5285759656, 0.2257118580, 0.528575965564962, 0.225711858008749},
      {0.3, 0.5768680426, 0.3655699474, 0.576868042571878, 0.365569947366272},
  };
  const Contact k;
  for (const Row& row : rows) {
    SCOPED_TRACE(row.c_over_a);
    const double c = row.c_over_a * k.a;
    const double M = ref::lubkin_moment(c, k.f, k.P, k.a);
    EXPECT_TRUE(rel_near(M / k.fPa(), row.moment, 1e-9));
    EXPECT_TRUE(rel_near(M / k.fPa(), row.moment15, 1e-12));
    EXPECT_TRUE(rel_near(ref::lubkin_stick_radius(M, k.f, k.P, k.a), c, 1e-12));
    const double g = ref::lubkin_twist(M, k.f, k.P, k.a, k.G) / k.gamma_scale();
    EXPECT_TRUE(rel_near(g, row.gamma, 1e-9));
    EXPECT_TRUE(rel_near(g, row.gamma15, 1e-12));
    EXPECT_TRUE(rel_near(ref::lubkin_twist_at_stick_radius(c, k.f, k.P, k.a, k.G) / k.gamma_scale(),
                         row.gamma15, 1e-12));
    EXPECT_DOUBLE_EQ(ref::lubkin_twist(-M, k.f, k.P, k.a, k.G), -ref::lubkin_twist(M, k.f, k.P, k.a, k.G));
  }
}

// The seed paper's first example, recomputed (docs/VALIDATION.md), each to the digits given.
// The twist from K − E (std::comp_ellint_1/2) where the difference loses nothing.
TEST(Lubkin, TwistMatchesEllipticIntegrals) {
  const Contact k;
  for (double c_over_a : {0.05, 0.3, 0.6, 0.9}) {
    const double kk = std::sqrt(1.0 - c_over_a * c_over_a);
    const double expected =
        3.0 * k.f * k.P * (std::comp_ellint_1(kk) - std::comp_ellint_2(kk)) / (4.0 * pi * k.G * k.a * k.a);
    EXPECT_TRUE(
        rel_near(ref::lubkin_twist_at_stick_radius(c_over_a * k.a, k.f, k.P, k.a, k.G), expected, 1e-13));
  }
}

TEST(Lubkin, SeedPaperExample) {
  const double E = 207e9, nu = 0.3, R1 = 0.025, R2 = 0.025, P = 9600.0, f = 0.1, M = 0.3;
  const double R = 1.0 / (1.0 / R1 + 1.0 / R2);
  const double E_star = 1.0 / (2.0 * (1.0 - nu * nu) / E);
  const double a = std::cbrt(3.0 * P * R / (4.0 * E_star));
  const double G = E / (2.0 * (1.0 + nu));
  const double p0 = 3.0 * P / (2.0 * pi * a * a);
  EXPECT_NEAR(a, 0.92494e-3, 0.5e-8);
  EXPECT_NEAR(p0, 5357.8e6, 0.05e6);
  EXPECT_NEAR(ref::lubkin_max_moment(f, P, a), 0.52304, 0.5e-5);
  EXPECT_NEAR(ref::lubkin_stick_radius(M, f, P, a) / a, 0.77545, 0.5e-5);
  const double gamma = ref::lubkin_twist(M, f, P, a, G);
  EXPECT_NEAR(gamma, 1.26712e-3, 0.5e-8);
  const double beta = ref::lubkin_twist(M, f, P, a, ref::pair_shear_modulus(G, G));
  EXPECT_NEAR(beta, 2.53424e-3, 0.5e-8);
}

// γ/γ_Mindlin = 1 + (3/4)x + (13/16)x² + O(x³), x = M/(fPa): check the limits of the first and
// second coefficients as x → 0 (the series is poor at large x and is not checked there).
TEST(Lubkin, SmallSlipSeries) {
  const Contact k;
  double previous_err1 = INFINITY, previous_err2 = INFINITY;
  for (double x : {8e-3, 4e-3, 2e-3, 1e-3}) {
    SCOPED_TRACE(x);
    const double M = x * k.fPa();
    const double ratio = ref::lubkin_twist(M, k.f, k.P, k.a, k.G) / ref::mindlin_twist(M, k.G, k.a);
    const double c1 = (ratio - 1.0) / x;
    const double c2 = (c1 - 0.75) / x;
    const double err1 = std::abs(c1 - 0.75), err2 = std::abs(c2 - 13.0 / 16.0);
    EXPECT_LT(err1, 1.0 * x);
    EXPECT_LT(err2, 2.0 * x);
    EXPECT_LT(err1, 0.6 * previous_err1);  // O(x)
    EXPECT_LT(err2, 0.6 * previous_err2);  // O(x)
    previous_err1 = err1;
    previous_err2 = err2;
  }
}

TEST(Lubkin, MindlinLimit) {
  const Contact k;
  EXPECT_EQ(ref::lubkin_twist(0.0, k.f, k.P, k.a, k.G), 0.0);
  EXPECT_EQ(ref::lubkin_stick_radius(0.0, k.f, k.P, k.a), k.a);
  EXPECT_EQ(ref::lubkin_moment(k.a, k.f, k.P, k.a), 0.0);
  for (double x : {1e-6, 1e-9, 1e-12}) {
    SCOPED_TRACE(x);
    const double M = x * k.fPa();
    EXPECT_TRUE(rel_near(ref::lubkin_twist(M, k.f, k.P, k.a, k.G), ref::mindlin_twist(M, k.G, k.a), 1.0 * x));
  }
  // Near no slip the stick-disc traction tends to Mindlin's 3Mr/(4πa³ sqrt(a² − r²)).
  const double c = k.a * (1.0 - 1e-7);
  const double M = ref::lubkin_moment(c, k.f, k.P, k.a);
  for (double r_over_a : {0.2, 0.5, 0.9}) {
    const double r = r_over_a * k.a;
    const double mindlin = 3.0 * M * r / (4.0 * pi * std::pow(k.a, 3) * std::sqrt(k.a * k.a - r * r));
    EXPECT_TRUE(rel_near(ref::lubkin_traction(r, c, k.f, k.P, k.a), mindlin, 1e-5));
  }
}

TEST(Lubkin, GrossSlipLimit) {
  const Contact k;
  const double m_max = ref::lubkin_max_moment(k.f, k.P, k.a);
  EXPECT_DOUBLE_EQ(m_max, 3.0 * pi * k.fPa() / 16.0);
  EXPECT_EQ(ref::lubkin_moment(0.0, k.f, k.P, k.a), m_max);
  // M_max − M(c) → (8/9) f p0 c³ as c → 0 (E(k) → 1): the quadrature reaches M_max continuously.
  const double p0 = 3.0 * k.P / (2.0 * pi * k.a * k.a);
  for (double c_over_a : {1e-1, 3e-2}) {
    const double c = c_over_a * k.a;
    const double deficit = m_max - ref::lubkin_moment(c, k.f, k.P, k.a);
    EXPECT_TRUE(rel_near(deficit, 8.0 / 9.0 * k.f * p0 * c * c * c,
                         5.0 * c_over_a * c_over_a * std::log(1.0 / c_over_a)));
  }
  EXPECT_TRUE(rel_near(ref::lubkin_moment(1e-4 * k.a, k.f, k.P, k.a), m_max, 1e-12));
  EXPECT_EQ(ref::lubkin_stick_radius(m_max, k.f, k.P, k.a), 0.0);
  EXPECT_TRUE(rel_near(ref::lubkin_stick_radius(ref::lubkin_moment(0.05 * k.a, k.f, k.P, k.a), k.f, k.P, k.a),
                       0.05 * k.a, 1e-9));
  EXPECT_EQ(ref::lubkin_twist(m_max, k.f, k.P, k.a, k.G), INFINITY);
  EXPECT_EQ(ref::lubkin_twist(-1.5 * m_max, k.f, k.P, k.a, k.G), -INFINITY);
  EXPECT_TRUE(std::isfinite(ref::lubkin_twist(0.999 * m_max, k.f, k.P, k.a, k.G)));
}

// Uniform pressure: the formula derived in docs/REFERENCE_DERIVATIONS.md.
TEST(Uniform, LimitsAndInverse) {
  const Contact k;
  const double m_max = ref::uniform_max_moment(k.f, k.P, k.a);
  EXPECT_DOUBLE_EQ(m_max, 2.0 * k.fPa() / 3.0);
  EXPECT_TRUE(rel_near(ref::uniform_moment(0.0, k.f, k.P, k.a), m_max, 1e-15));
  EXPECT_EQ(ref::uniform_moment(k.a, k.f, k.P, k.a), 0.0);
  EXPECT_EQ(ref::uniform_twist(m_max, k.f, k.P, k.a, k.G), INFINITY);
  EXPECT_EQ(ref::uniform_twist(-m_max, k.f, k.P, k.a, k.G), -INFINITY);
  // Slip starts at once at the edge, but the first-order stiffness is Mindlin's.
  for (double x : {1e-4, 1e-6, 1e-8}) {
    const double M = x * k.fPa();
    EXPECT_TRUE(
        rel_near(ref::uniform_twist(M, k.f, k.P, k.a, k.G), ref::mindlin_twist(M, k.G, k.a), 2.0 * x));
  }
  for (double c_over_a : {0.999999, 0.9, 0.5, 0.1, 0.001}) {
    SCOPED_TRACE(c_over_a);
    const double c = c_over_a * k.a;
    const double M = ref::uniform_moment(c, k.f, k.P, k.a);
    EXPECT_TRUE(rel_near(ref::uniform_stick_radius(M, k.f, k.P, k.a), c, c_over_a > 0.01 ? 1e-12 : 1e-6));
    const double p = k.P / (pi * k.a * k.a);
    const double expected = k.f * p / (2.0 * k.G) * std::acosh(k.a / c);
    EXPECT_TRUE(rel_near(ref::uniform_twist_at_stick_radius(c, k.f, k.P, k.a, k.G), expected, 1e-9));
    EXPECT_TRUE(
        rel_near(ref::uniform_twist(-M, k.f, k.P, k.a, k.G), -expected, c_over_a > 0.01 ? 1e-9 : 1e-6));
  }
}

// At any partial-slip state the incremental stiffness is that of the stick disc, dM/dγ = 16 G c³/3:
// a check of the moment's normalisation against the twist, for both pressures.
TEST(Reference, IncrementalStiffnessOfStickDisc) {
  const Contact k;
  for (double c_over_a : {0.95, 0.8, 0.5, 0.2}) {
    SCOPED_TRACE(c_over_a);
    const double c = c_over_a * k.a, h = 1e-4 * c;
    const double stiffness = 16.0 * k.G * c * c * c / 3.0;
    const double dM_l = ref::lubkin_moment(c + h, k.f, k.P, k.a) - ref::lubkin_moment(c - h, k.f, k.P, k.a);
    const double dg_l = ref::lubkin_twist_at_stick_radius(c + h, k.f, k.P, k.a, k.G) -
                        ref::lubkin_twist_at_stick_radius(c - h, k.f, k.P, k.a, k.G);
    EXPECT_TRUE(rel_near(dM_l / dg_l, stiffness, 1e-7));
    // The same through the public moment → twist path.
    const double M = ref::lubkin_moment(c, k.f, k.P, k.a), dM = 1e-5 * M;
    const double dg =
        ref::lubkin_twist(M + dM, k.f, k.P, k.a, k.G) - ref::lubkin_twist(M - dM, k.f, k.P, k.a, k.G);
    EXPECT_TRUE(rel_near(2.0 * dM / dg, stiffness, 1e-6));

    const double dM_u = ref::uniform_moment(c + h, k.f, k.P, k.a) - ref::uniform_moment(c - h, k.f, k.P, k.a);
    const double dg_u = ref::uniform_twist_at_stick_radius(c + h, k.f, k.P, k.a, k.G) -
                        ref::uniform_twist_at_stick_radius(c - h, k.f, k.P, k.a, k.G);
    EXPECT_TRUE(rel_near(dM_u / dg_u, stiffness, 1e-7));
  }
}

namespace {

// ∫_0^c τ(r) r² dr over the stick disc with r = c(1 − u²), in which the sqrt(c − r) that τ has
// at r = c becomes smooth.
double stick_disc_integral(const std::function<double(double)>& tau, double c) {
  return integrate(
      [&](double u) {
        const double r = c * (1.0 - u * u);
        return tau(r) * r * r * 2.0 * c * u;
      },
      0.0, 1.0);
}

}  // namespace

// 2π ∫_0^a τ(r) r² dr = M(c), τ continuous at r = c.
TEST(Lubkin, TractionIntegratesToMoment) {
  const Contact k;
  const double p0 = 3.0 * k.P / (2.0 * pi * k.a * k.a);
  for (double c_over_a : {0.9, 0.6, 0.3, 0.05}) {
    SCOPED_TRACE(c_over_a);
    const double c = c_over_a * k.a;
    const double stick =
        stick_disc_integral([&](double r) { return ref::lubkin_traction(r, c, k.f, k.P, k.a); }, c);
    // r = a sin θ in the slip annulus: sqrt(a² − r²) becomes smooth.
    const double slip = integrate(
        [&](double th) {
          const double r = k.a * std::sin(th);
          return ref::lubkin_traction(r, c, k.f, k.P, k.a) * r * r * k.a * std::cos(th);
        },
        std::asin(c_over_a), pi / 2.0);
    EXPECT_TRUE(rel_near(2.0 * pi * (stick + slip), ref::lubkin_moment(c, k.f, k.P, k.a), 1e-10));

    // Continuity at r = c: the stick-disc integral approaches f p(c) as sqrt(c − r).
    const double tau_c = k.f * p0 * std::sqrt(1.0 - c_over_a * c_over_a);
    EXPECT_TRUE(rel_near(ref::lubkin_traction(c, c, k.f, k.P, k.a), tau_c, 1e-15));
    double previous = INFINITY;
    for (double eps : {1e-4, 1e-6, 1e-8, 1e-10}) {
      const double err = std::abs(ref::lubkin_traction(c * (1.0 - eps), c, k.f, k.P, k.a) / tau_c - 1.0);
      EXPECT_LT(err, 10.0 * std::sqrt(eps));
      EXPECT_LT(err, previous);
      previous = err;
    }
  }
  EXPECT_EQ(ref::lubkin_traction(0.0, 0.5 * k.a, k.f, k.P, k.a), 0.0);
  EXPECT_EQ(ref::lubkin_traction(1.1 * k.a, 0.5 * k.a, k.f, k.P, k.a), 0.0);
}

// The uniform pressure's stick-disc traction, Jäger's sum in closed form: 2π ∫_0^a τ r² dr = M(c),
// f p at r = c, nothing at the centre or outside.
TEST(Uniform, TractionIntegratesToMoment) {
  const Contact k;
  const double fp = k.f * k.P / (pi * k.a * k.a);
  for (double c_over_a : {0.9, 0.6, 0.3, 0.05}) {
    SCOPED_TRACE(c_over_a);
    const double c = c_over_a * k.a;
    const double stick =
        stick_disc_integral([&](double r) { return ref::uniform_traction(r, c, k.f, k.P, k.a); }, c);
    const double slip =
        integrate([&](double r) { return ref::uniform_traction(r, c, k.f, k.P, k.a) * r * r; }, c, k.a);
    EXPECT_TRUE(rel_near(2.0 * pi * (stick + slip), ref::uniform_moment(c, k.f, k.P, k.a), 1e-10));
    EXPECT_DOUBLE_EQ(ref::uniform_traction(c, c, k.f, k.P, k.a), fp);
    EXPECT_TRUE(rel_near(ref::uniform_traction(c * (1.0 - 1e-10), c, k.f, k.P, k.a), fp, 1e-4));
  }
  EXPECT_EQ(ref::uniform_traction(0.0, 0.5 * k.a, k.f, k.P, k.a), 0.0);
  EXPECT_DOUBLE_EQ(ref::uniform_traction(k.a, 0.5 * k.a, k.f, k.P, k.a), fp);
  EXPECT_EQ(ref::uniform_traction(1.1 * k.a, 0.5 * k.a, k.f, k.P, k.a), 0.0);
}

// Twist control's inverses, for both pressures: the stick radius and the moment of the twist of a
// stick radius are that stick radius and its moment, odd in the twist, to the limits.
TEST(Reference, TwistInversesRoundTrip) {
  const Contact k;
  for (double c_over_a : {0.999, 0.9, 0.5, 0.1, 0.01}) {
    SCOPED_TRACE(c_over_a);
    const double c = c_over_a * k.a;
    const double gl = ref::lubkin_twist_at_stick_radius(c, k.f, k.P, k.a, k.G);
    EXPECT_TRUE(rel_near(ref::lubkin_stick_radius_at_twist(gl, k.f, k.P, k.a, k.G), c, 1e-12));
    const double Ml = ref::lubkin_moment(c, k.f, k.P, k.a);
    EXPECT_TRUE(rel_near(ref::lubkin_moment_at_twist(gl, k.f, k.P, k.a, k.G), Ml, 1e-12));
    EXPECT_EQ(ref::lubkin_moment_at_twist(-gl, k.f, k.P, k.a, k.G),
              -ref::lubkin_moment_at_twist(gl, k.f, k.P, k.a, k.G));
    const double gu = ref::uniform_twist_at_stick_radius(c, k.f, k.P, k.a, k.G);
    EXPECT_TRUE(rel_near(ref::uniform_stick_radius_at_twist(gu, k.f, k.P, k.a, k.G), c, 1e-12));
    EXPECT_TRUE(rel_near(ref::uniform_moment_at_twist(gu, k.f, k.P, k.a, k.G),
                         ref::uniform_moment(c, k.f, k.P, k.a), 1e-12));
  }
  EXPECT_EQ(ref::lubkin_stick_radius_at_twist(0.0, k.f, k.P, k.a, k.G), k.a);
  EXPECT_EQ(ref::lubkin_stick_radius_at_twist(INFINITY, k.f, k.P, k.a, k.G), 0.0);
  EXPECT_TRUE(rel_near(ref::lubkin_moment_at_twist(1e3, k.f, k.P, k.a, k.G),
                       ref::lubkin_max_moment(k.f, k.P, k.a), 1e-12));
  EXPECT_EQ(ref::uniform_stick_radius_at_twist(0.0, k.f, k.P, k.a, k.G), k.a);
  EXPECT_TRUE(rel_near(ref::uniform_moment_at_twist(1e3, k.f, k.P, k.a, k.G),
                       ref::uniform_max_moment(k.f, k.P, k.a), 1e-15));
}

// The dissipation per cycle from the stick radius at the amplitude is cycle_dissipation of the
// virgin curve at the amplitude's moment M(c), for both pressures; unbounded at gross slip.
TEST(Masing, DissipationPerCycleFromTheStickRadius) {
  const Contact k;
  const auto uniform = [&](double M) { return ref::uniform_twist(M, k.f, k.P, k.a, k.G); };
  for (double c_over_a : {0.95, 0.7, 0.4, 0.1}) {
    SCOPED_TRACE(c_over_a);
    const double c = c_over_a * k.a;
    EXPECT_TRUE(rel_near(ref::lubkin_cycle_dissipation(c, k.f, k.P, k.a, k.G),
                         ref::cycle_dissipation(k.virgin(), ref::lubkin_moment(c, k.f, k.P, k.a)), 1e-9));
    EXPECT_TRUE(rel_near(ref::uniform_cycle_dissipation(c, k.f, k.P, k.a, k.G),
                         ref::cycle_dissipation(uniform, ref::uniform_moment(c, k.f, k.P, k.a)), 1e-9));
  }
  EXPECT_EQ(ref::lubkin_cycle_dissipation(0.0, k.f, k.P, k.a, k.G), INFINITY);
  EXPECT_EQ(ref::uniform_cycle_dissipation(0.0, k.f, k.P, k.a, k.G), INFINITY);
}

TEST(Masing, BranchAndDissipationOfAnalyticCurve) {
  // γ_v = M + M³: W = 4M*(M* + M*³) − 8(M*²/2 + M*⁴/4) = 2 M*⁴.
  const auto virgin = [](double M) { return M + M * M * M; };
  EXPECT_NEAR(ref::cycle_dissipation(virgin, 0.7), 2.0 * std::pow(0.7, 4), 1e-14);
  EXPECT_NEAR(ref::masing_branch(virgin, 0.7, virgin(0.7), 0.3), virgin(0.7) - 2.0 * virgin(0.2), 1e-15);
  EXPECT_NEAR(ref::masing_branch(virgin, -0.7, -virgin(0.7), 0.1), -virgin(0.7) + 2.0 * virgin(0.4), 1e-15);
}

TEST(Masing, CycleClosesAndDissipationIsLoopArea) {
  const Contact k;
  const auto virgin = k.virgin();
  const double M_star = 0.4 * k.fPa();
  ref::MasingMemory memory(virgin);
  const double gamma_star = memory.twist(M_star);
  EXPECT_DOUBLE_EQ(gamma_star, virgin(M_star));
  // Unloading then reloading, sampled uniformly in M, with the trapezoidal ∮ M dγ.
  const int n = 4000;
  double area = 0.0, M_prev = M_star, g_prev = gamma_star;
  for (int leg = 0; leg < 2; ++leg) {
    for (int i = 1; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      const double M = leg == 0 ? M_star * (1.0 - 2.0 * s) : M_star * (-1.0 + 2.0 * s);
      const double g = memory.twist(M);
      area += 0.5 * (M + M_prev) * (g - g_prev);
      M_prev = M;
      g_prev = g;
    }
    if (leg == 0) {
      EXPECT_TRUE(rel_near(g_prev, -gamma_star, 1e-13));  // the mirror of the turning point
    }
  }
  EXPECT_TRUE(rel_near(g_prev, gamma_star, 1e-13));  // the loop closes
  const double W = ref::cycle_dissipation(virgin, M_star);
  EXPECT_GT(W, 0.0);
  EXPECT_TRUE(rel_near(area, W, 1e-6));
  // A second cycle retraces the first.
  EXPECT_TRUE(rel_near(memory.twist(0.0), ref::masing_branch(virgin, M_star, gamma_star, 0.0), 1e-15));
  EXPECT_TRUE(rel_near(memory.twist(-M_star), -gamma_star, 1e-13));
  EXPECT_TRUE(rel_near(memory.twist(M_star), gamma_star, 1e-13));
}

// W → 3M*³/(16 G f P a⁴)·[1 + (13/8) M*/(fPa)] for one body as M* → 0.
TEST(Masing, SmallAmplitudeDissipation) {
  const Contact k;
  const auto virgin = k.virgin();
  double previous = INFINITY;
  for (double x : {2e-2, 1e-2, 5e-3, 2.5e-3}) {
    SCOPED_TRACE(x);
    const double M_star = x * k.fPa();
    const double series =
        3.0 * std::pow(M_star, 3) / (16.0 * k.G * k.f * k.P * std::pow(k.a, 4)) * (1.0 + 13.0 / 8.0 * x);
    const double err = std::abs(ref::cycle_dissipation(virgin, M_star) / series - 1.0);
    EXPECT_LT(err, 3.0 * x * x);
    EXPECT_LT(err, 0.3 * previous);  // O(x²)
    previous = err;
  }
}

// Jäger's memory: an inner loop, once closed, is forgotten.
TEST(Masing, MemoryErasesClosedInnerLoop) {
  const Contact k;
  const auto virgin = k.virgin();
  const double u = k.fPa();
  const double M_A = 0.45 * u, M_B = -0.2 * u, M_C = 0.1 * u, M_D = -0.05 * u;

  ref::MasingMemory memory(virgin);
  const double g_A = memory.twist(M_A);
  const double g_B = memory.twist(M_B);
  EXPECT_TRUE(rel_near(g_B, ref::masing_branch(virgin, M_A, g_A, M_B), 1e-15));
  const double g_C = memory.twist(M_C);
  EXPECT_TRUE(rel_near(g_C, ref::masing_branch(virgin, M_B, g_B, M_C), 1e-15));
  const double g_D = memory.twist(M_D);
  EXPECT_TRUE(rel_near(g_D, ref::masing_branch(virgin, M_C, g_C, M_D), 1e-15));
  // Reloading from D reaches C: the loop C-D-C closes ...
  EXPECT_TRUE(rel_near(memory.twist(M_C), g_C, 1e-13));
  // ... and the path continues on the branch from B, as if the loop had never happened.
  const double M_F = 0.3 * u;
  const double g_F = memory.twist(M_F);
  EXPECT_TRUE(rel_near(g_F, ref::masing_branch(virgin, M_B, g_B, M_F), 1e-14));
  ref::MasingMemory without_loop(virgin);
  without_loop.twist(M_A);
  without_loop.twist(M_B);
  EXPECT_TRUE(rel_near(without_loop.twist(M_F), g_F, 1e-15));
  // Beyond A the branch from B has closed the loop A-B-A: the virgin curve again.
  EXPECT_TRUE(rel_near(memory.twist(0.5 * u), virgin(0.5 * u), 1e-13));
  // One step across several turning points erases them all.
  ref::MasingMemory jump(virgin);
  jump.twist(M_A);
  jump.twist(M_B);
  jump.twist(M_C);
  jump.twist(M_D);
  EXPECT_TRUE(rel_near(jump.twist(0.5 * u), virgin(0.5 * u), 1e-13));
  // From the first turning point, unloading to −M_A meets the (odd) virgin curve and follows it.
  ref::MasingMemory mirror(virgin);
  mirror.twist(M_A);
  EXPECT_TRUE(rel_near(mirror.twist(-M_A), -g_A, 1e-13));
  EXPECT_TRUE(rel_near(mirror.twist(-0.5 * u), virgin(-0.5 * u), 1e-13));
  // ... and a reversal there starts a new branch from that virgin point.
  EXPECT_TRUE(rel_near(mirror.twist(0.1 * u), ref::masing_branch(virgin, -0.5 * u, virgin(-0.5 * u), 0.1 * u),
                       1e-14));
}

// The stick ratio of Goodman's approximation (the pressure held Hertzian) from its two Abel
// transforms, integrated numerically (docs/REFERENCE_DERIVATIONS.md, "Goodman's approximation"): inside the
// stick disc the transform of the pressure's tangential displacement, H(t) = t ∫_0^{π/2} F'(t sin θ) dθ with
// F'(r) = r / (1 + sqrt(1 − r²)); on the slip annulus that of the traction f p, K(t) = ∫_0^{sqrt(1−t²)}
// arccos(sqrt(t² + v²)) dv. Their slopes match at t = c/a when |β|/f = −K'(c)/H'(c); central differences of
// step δ are good to O(δ²).
TEST(Goodman, StickRatioEquationFromTheAbelTransforms) {
  const auto H = [](double t) {
    return t * torslip::testing::integrate(
                   [t](double th) {
                     const double r = t * std::sin(th);
                     return r / (1.0 + std::sqrt(1.0 - r * r));
                   },
                   0.0, pi / 2, 1e-14);
  };
  const auto K = [](double t) {
    return torslip::testing::integrate(
        [t](double v) { return std::acos(std::min(1.0, std::sqrt(t * t + v * v))); }, 0.0,
        std::sqrt(1.0 - t * t), 1e-14);
  };
  const double d = 1e-4;
  for (double c : {0.1, 0.3, 0.5, 0.7, 0.9, 0.97}) {
    const double ratio = -(K(c + d) - K(c - d)) / (H(c + d) - H(c - d));
    EXPECT_TRUE(rel_near(ref::goodman_beta_over_friction(c), ratio, 1e-6)) << "c/a = " << c;
    EXPECT_TRUE(rel_near(ref::goodman_stick_ratio(ratio), c, 1e-6)) << "c/a = " << c;
  }
}

// The limits: full stick without mismatch, then 1 − c/a → 2 exp(−π f/|β|) (K' → π/2, artanh c ≈
// ½ log(2/(1 − c))), and c/a → 4 exp(−|β|/f) when friction is small against the mismatch
// (|β|/f = log(4/c) + O(c² log c)); the inverse to rounding over the range c/a can resolve.
// The old names (the form was called Spence's) are aliases. It is not Spence's solution: for his
// case (β = 0.5, f = 0.2986) it gives 0.62, where he gives 0.5 (the pressure the coupling changes).
TEST(Goodman, StickRatioLimitsAndInverse) {
  EXPECT_EQ(ref::spence_stick_ratio(1.3), ref::goodman_stick_ratio(1.3));
  EXPECT_EQ(ref::spence_beta_over_friction(0.4), ref::goodman_beta_over_friction(0.4));
  EXPECT_GT(ref::goodman_stick_ratio(0.5 / 0.2986) - 0.5, 0.1);
  EXPECT_EQ(ref::goodman_stick_ratio(0.0), 1.0);
  EXPECT_EQ(ref::goodman_beta_over_friction(1.0), 0.0);
  for (double q : {0.2, 0.25})
    EXPECT_TRUE(rel_near(1.0 - ref::goodman_stick_ratio(q), 2.0 * std::exp(-pi / q), 1e-3));
  for (double q : {15.0, 20.0, 700.0})
    EXPECT_TRUE(rel_near(ref::goodman_stick_ratio(q), 4.0 * std::exp(-q), 1e-7));
  double previous = 1.0;
  for (double q = 0.3; q < 8.0; q *= 1.3) {
    const double c = ref::goodman_stick_ratio(q);
    EXPECT_LT(c, previous);
    EXPECT_TRUE(rel_near(ref::goodman_beta_over_friction(c), q, 1e-9)) << q;
    previous = c;
  }
  for (double c = 0.01; c < 1.0; c += 0.07)
    EXPECT_TRUE(rel_near(ref::goodman_stick_ratio(ref::goodman_beta_over_friction(c)), c, 1e-13));
  EXPECT_THROW(ref::goodman_stick_ratio(-1.0), std::domain_error);
}
