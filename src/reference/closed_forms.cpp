// Closed-form references: Mindlin, Lubkin, uniform pressure, Masing/Jäger memory.
// docs/REFERENCE_DERIVATIONS.md states each formula and how it is evaluated here.
#include "torslip/reference/closed_forms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "common/quadrature.hpp"

namespace torslip::reference {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();

using quadrature::integrate;  // adaptive Gauss–Kronrod (7/15), common/quadrature.hpp

// ---- Carlson's symmetric integral R_D (duplication algorithm, Carlson 1995) ----
// K(k) − E(k) = (k²/3) R_D(0, 1 − k², 1) has no cancellation as k → 0, where the difference of
// std::comp_ellint_1 and _2 would lose ~|log10 k²| digits: it keeps small-moment twists exact.
double carlson_rd(double x, double y, double z) {
  constexpr double errtol = 0.0015;  // truncation error ~ errtol^6 ≈ 1e-17
  double sum = 0.0, fac = 1.0, ave = 0.0, dx = 0.0, dy = 0.0, dz = 0.0;
  for (int it = 0; it < 100; ++it) {
    const double sx = std::sqrt(x), sy = std::sqrt(y), sz = std::sqrt(z);
    const double lambda = sx * (sy + sz) + sy * sz;
    sum += fac / (sz * (z + lambda));
    fac *= 0.25;
    x = 0.25 * (x + lambda);
    y = 0.25 * (y + lambda);
    z = 0.25 * (z + lambda);
    ave = 0.2 * (x + y + 3.0 * z);
    dx = (ave - x) / ave;
    dy = (ave - y) / ave;
    dz = (ave - z) / ave;
    if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) <= errtol) break;
  }
  constexpr double c1 = 3.0 / 14.0, c2 = 1.0 / 6.0, c3 = 9.0 / 22.0, c4 = 3.0 / 26.0;
  constexpr double c5 = 0.25 * c3, c6 = 1.5 * c4;
  const double ea = dx * dy, eb = dz * dz, ec = ea - eb, ed = ea - 6.0 * eb, ee = ed + ec + ec;
  return 3.0 * sum +
         fac * (1.0 + ed * (-c1 + c5 * ed - c6 * dz * ee) + dz * (c2 * ee + dz * (-c3 * ec + dz * c4 * ea))) /
             (ave * std::sqrt(ave));
}

// K(k) − E(k) from the parameter m = k² and the complementary parameter m1 = 1 − m, both passed so
// that callers can form them without cancellation.
double k_minus_e(double m, double m1) {
  if (m <= 0.0) return 0.0;
  if (m1 <= 0.0) return inf;
  return m / 3.0 * carlson_rd(0.0, m1, 1.0);
}

// E(k_s) for k_s² = 1 − s²/a², written with the distance d = a − s from the contact edge, so that
// k_s² = d(2a − d)/a² keeps full relative accuracy near the edge.
double edge_ellint_2(double d, double a) {
  const double m = std::clamp(d * (2.0 * a - d) / (a * a), 0.0, 1.0);
  return std::comp_ellint_2(std::sqrt(m));
}

double hertz_peak_pressure(double P, double a) { return 3.0 * P / (2.0 * pi * a * a); }

// Lubkin moment for a slip annulus of width t = a − c: (8/3) f p0 ∫_0^t (a − d)² E(k) dd.
// The integrand is analytic except at s = 0 (d = a), where E(k_s) − 1 ~ s² log s: the adaptive
// quadrature refines there when the stick disc is small.
double lubkin_moment_gap(double t, double f, double P, double a) {
  if (t <= 0.0) return 0.0;
  t = std::min(t, a);
  const double J = integrate(
      [a](double d) {
        const double s = a - d;
        return s * s * edge_ellint_2(d, a);
      },
      0.0, t);
  return 8.0 / 3.0 * f * hertz_peak_pressure(P, a) * J;
}

// Stick radius c and annulus width t = a − c, each to full relative accuracy.
struct StickState {
  double c, t;
};

// Safeguarded Newton for an increasing function g(u) on [0, u_max] with g(0) = 0:
// solve g(u) = target. Bisection keeps the bracket whenever a Newton step leaves it.
template <class G, class DG>
double increasing_root(G&& g, DG&& dg, double target, double u_max, double u0) {
  double lo = 0.0, hi = u_max;
  double u = std::clamp(u0, lo, hi);
  for (int it = 0; it < 200; ++it) {
    const double r = g(u) - target;
    if (r == 0.0) return u;
    if (r < 0.0)
      lo = u;
    else
      hi = u;
    const double slope = dg(u);
    double next = slope > 0.0 ? u - r / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::abs(next - u);
    u = next;
    if (step <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(u, u_max * 1e-300) ||
        hi - lo <= 2.0 * std::numeric_limits<double>::epsilon() * hi)
      return u;
  }
  return u;
}

StickState lubkin_stick_state(double M, double f, double P, double a) {
  const double m = std::abs(M), m_max = lubkin_max_moment(f, P, a);
  if (m == 0.0) return {a, 0.0};
  if (m >= m_max) return {0.0, a};
  const double p0 = hertz_peak_pressure(P, a);
  // dM/dt = (8/3) f p0 c² E(k_c) with c = a − t.
  auto slope = [&](double t) {
    const double c = a - t;
    return 8.0 / 3.0 * f * p0 * c * c * edge_ellint_2(t, a);
  };
  // M(t) is concave and its tangent at t = 0 is Mindlin's M = 2 f P t, so the Mindlin guess lies
  // below the root and Newton steps approach it from below; near gross slip M_max − M ≈ (8/9) f p0 c³.
  const double t_small = m / (2.0 * f * P);
  const double c_large = std::cbrt((m_max - m) / (8.0 / 9.0 * f * p0));
  const double t0 = std::max(t_small, a - c_large);
  const double t = increasing_root([&](double u) { return lubkin_moment_gap(u, f, P, a); }, slope, m, a, t0);
  return {a - t, t};
}

// Twist of the Lubkin stick disc for an annulus of width t: γ = (f p0/(2G)) [K(k) − E(k)].
double lubkin_twist_gap(double t, double f, double P, double a, double G) {
  if (t <= 0.0) return 0.0;
  if (t >= a) return inf;
  const double c = a - t;
  const double m = t * (2.0 * a - t) / (a * a), m1 = (c * c) / (a * a);
  return f * hertz_peak_pressure(P, a) / (2.0 * G) * k_minus_e(m, m1);
}

// Uniform pressure in terms of φ = arccos(c/a): M = (4 f p a³/3)(φ + sin φ cos φ) has the smooth
// derivative (8 f p a³/3) cos²φ, whereas dM/dc is infinite at c = a.
double uniform_moment_angle(double phi, double f, double P, double a) {
  const double p = P / (pi * a * a);
  return 4.0 * f * p * a * a * a / 3.0 * (phi + 0.5 * std::sin(2.0 * phi));
}

double uniform_stick_angle(double M, double f, double P, double a) {
  const double m = std::abs(M), m_max = uniform_max_moment(f, P, a);
  if (m == 0.0) return 0.0;
  if (m >= m_max) return pi / 2.0;
  const double p = P / (pi * a * a), scale = 8.0 * f * p * a * a * a / 3.0;
  auto slope = [&](double phi) {
    const double c = std::cos(phi);
    return scale * c * c;
  };
  // Concave in φ with slope `scale` at 0: the linear guess lies below the root.
  return increasing_root([&](double phi) { return uniform_moment_angle(phi, f, P, a); }, slope, m, pi / 2.0,
                         m / scale);
}

double signed_value(double magnitude, double M) { return M < 0.0 ? -magnitude : magnitude; }

}  // namespace

double pair_shear_modulus(double G1, double G2) {
  if (std::isinf(G1)) return G2;
  if (std::isinf(G2)) return G1;
  return 1.0 / (1.0 / G1 + 1.0 / G2);
}

double mindlin_twist(double M, double G, double a) { return 3.0 * M / (16.0 * G * a * a * a); }

// ---- Lubkin ----

double lubkin_max_moment(double f, double P, double a) { return 3.0 * pi * f * P * a / 16.0; }

double lubkin_moment(double c, double f, double P, double a) {
  c = std::clamp(c, 0.0, a);
  if (c == 0.0) return lubkin_max_moment(f, P, a);
  return lubkin_moment_gap(a - c, f, P, a);
}

double lubkin_stick_radius(double M, double f, double P, double a) {
  return lubkin_stick_state(M, f, P, a).c;
}

// |M| ≥ M_max is gross slip: no stick disc remains and the rotation is unbounded, so ±inf is
// returned with the sign of M.
double lubkin_twist(double M, double f, double P, double a, double G) {
  const StickState s = lubkin_stick_state(M, f, P, a);
  return signed_value(lubkin_twist_gap(s.t, f, P, a, G), M);
}

double lubkin_twist_at_stick_radius(double c, double f, double P, double a, double G) {
  c = std::clamp(c, 0.0, a);
  return lubkin_twist_gap(a - c, f, P, a, G);
}

double lubkin_traction(double r, double c, double f, double P, double a) {
  r = std::abs(r);
  if (r >= a || c >= a) return 0.0;
  const double p0 = hertz_peak_pressure(P, a);
  if (r >= c) return f * p0 * std::sqrt((a - r) * (a + r)) / a;
  if (r == 0.0) return 0.0;
  // s = sqrt(r² + q²) turns ∫_c^a E(k_s) ds/(s sqrt(s² − r²)) into ∫ E(k_s)/s² dq, smooth even
  // when r → c, where the original integrand has a 1/sqrt(s − r) singularity at its lower end.
  const double q_lo = std::sqrt((c - r) * (c + r)), q_hi = std::sqrt((a - r) * (a + r));
  const double J = integrate(
      [&](double q) {
        const double s2 = r * r + q * q;
        const double m = std::clamp((q_hi - q) * (q_hi + q) / (a * a), 0.0, 1.0);  // 1 − s²/a²
        return std::comp_ellint_2(std::sqrt(m)) / s2;
      },
      q_lo, q_hi);
  return 2.0 * f * p0 * r / pi * J;
}

// Solves (f p0/(2G)) [K − E](t) = |γ| for the annulus width t: K − E grows from 0 (t = 0) to
// +inf (t = a) with d(K − E)/dt = E(k_c)/c. Start: K − E ≈ (π/2) t/a for a thin annulus,
// c ≈ 4a e^{−(x+1)} for a small stick disc (x = K − E).
double lubkin_stick_radius_at_twist(double gamma, double f, double P, double a, double G) {
  const double g = std::abs(gamma);
  if (g == 0.0) return a;
  if (std::isinf(g)) return 0.0;
  const double x = 2.0 * G * g / (f * hertz_peak_pressure(P, a));
  auto k_minus_e_gap = [a](double t) {
    if (t <= 0.0) return 0.0;
    const double c = a - t;
    return k_minus_e(t * (2.0 * a - t) / (a * a), (c * c) / (a * a));
  };
  auto slope = [a](double t) { return edge_ellint_2(t, a) / (a - t); };
  const double t0 = x < 2.0 ? 2.0 * a * x / pi : a * (1.0 - 4.0 * std::exp(-(x + 1.0)));
  return a - increasing_root(k_minus_e_gap, slope, x, a, t0);
}

double lubkin_moment_at_twist(double gamma, double f, double P, double a, double G) {
  return signed_value(lubkin_moment(lubkin_stick_radius_at_twist(gamma, f, P, a, G), f, P, a), gamma);
}

// ∫_0^{M(c)} γ_v dM = ∫_c^a γ(s) (8/3) f p0 s² E(k_s) ds, integrated in d = a − s as the moment is.
double lubkin_cycle_dissipation(double c, double f, double P, double a, double G) {
  c = std::clamp(c, 0.0, a);
  if (c == 0.0) return inf;
  const double t = a - c;
  const double M = lubkin_moment_gap(t, f, P, a), gamma = lubkin_twist_gap(t, f, P, a, G);
  const double area = integrate(
      [&](double d) {
        const double s = a - d;
        return lubkin_twist_gap(d, f, P, a, G) *
               (8.0 / 3.0 * f * hertz_peak_pressure(P, a) * s * s * edge_ellint_2(d, a));
      },
      0.0, t, 1e-14);
  return 4.0 * M * gamma - 8.0 * area;
}

// ---- Uniform pressure ----

double uniform_max_moment(double f, double P, double a) { return 2.0 * f * P * a / 3.0; }

double uniform_moment(double c, double f, double P, double a) {
  c = std::clamp(c, 0.0, a);
  // arccos(c/a) = 2 asin(sqrt((a − c)/(2a))) stays accurate as c → a.
  const double phi = 2.0 * std::asin(std::sqrt((a - c) / (2.0 * a)));
  return uniform_moment_angle(phi, f, P, a);
}

double uniform_stick_radius(double M, double f, double P, double a) {
  return a * std::cos(uniform_stick_angle(M, f, P, a));
}

// arccosh(a/c) = artanh(sin φ) with c = a cos φ; ±inf at |M| ≥ M_max (gross slip).
double uniform_twist(double M, double f, double P, double a, double G) {
  const double phi = uniform_stick_angle(M, f, P, a);
  const double p = P / (pi * a * a);
  const double g = phi >= pi / 2.0 ? inf : f * p / (2.0 * G) * std::atanh(std::sin(phi));
  return signed_value(g, M);
}

double uniform_twist_at_stick_radius(double c, double f, double P, double a, double G) {
  c = std::clamp(c, 0.0, a);
  if (c == 0.0) return inf;
  const double p = P / (pi * a * a);
  // arccosh(a/c) = log1p((a − c + sqrt(a² − c²))/c), exact as c → a.
  return f * p / (2.0 * G) * std::log1p((a - c + std::sqrt((a - c) * (a + c))) / c);
}

// Jäger's sum of rigid-disc rotations, τ = (2 f p a r/π) ∫_c^a ds/(s sqrt(a² − s²) sqrt(s² − r²)),
// in closed form; it reaches f p at r = c and vanishes at the centre.
double uniform_traction(double r, double c, double f, double P, double a) {
  r = std::abs(r);
  if (r > a) return 0.0;  // the uniform pressure holds up to the rim itself
  const double p = P / (pi * a * a);
  if (r >= c) return f * p;
  return 2.0 * f * p / pi *
         std::atan(r * std::sqrt(std::max((a - c) * (a + c), 0.0)) / (a * std::sqrt((c - r) * (c + r))));
}

// arccosh(a/c) = x = 2Gγ/(f p): sin φ = tanh x, so φ = atan(sinh x) and c = a cos φ = a/cosh x.
double uniform_stick_radius_at_twist(double gamma, double f, double P, double a, double G) {
  const double p = P / (pi * a * a), x = 2.0 * G * std::abs(gamma) / (f * p);
  return a / std::cosh(x);
}

double uniform_moment_at_twist(double gamma, double f, double P, double a, double G) {
  const double p = P / (pi * a * a), x = 2.0 * G * std::abs(gamma) / (f * p);
  return signed_value(uniform_moment_angle(std::atan(std::sinh(x)), f, P, a), gamma);
}

// In φ = arccos(c/a): ∫_0^{M} γ_v dM = ∫_0^φ (f p/(2G)) artanh(sin ψ) (8 f p a³/3) cos²ψ dψ.
double uniform_cycle_dissipation(double c, double f, double P, double a, double G) {
  c = std::clamp(c, 0.0, a);
  if (c == 0.0) return inf;
  const double phi = 2.0 * std::asin(std::sqrt((a - c) / (2.0 * a)));
  const double p = P / (pi * a * a), scale = 8.0 * f * p * a * a * a / 3.0;
  const double M = uniform_moment_angle(phi, f, P, a), gamma = f * p / (2.0 * G) * std::atanh(std::sin(phi));
  const double area = integrate(
      [&](double psi) {
        const double k = std::cos(psi);
        return f * p / (2.0 * G) * std::atanh(std::sin(psi)) * scale * k * k;
      },
      0.0, phi, 1e-14);
  return 4.0 * M * gamma - 8.0 * area;
}

// ---- Masing / Jäger ----

double masing_branch(const std::function<double(double)>& virgin, double M_r, double gamma_r, double M) {
  // γ_v is odd, so γ_r + 2 γ_v((M − M_r)/2) covers both directions of travel.
  return gamma_r + 2.0 * virgin(0.5 * (M - M_r));
}

double cycle_dissipation(const std::function<double(double)>& virgin, double M_star) {
  const double m = std::abs(M_star);
  if (m == 0.0) return 0.0;
  const double g = virgin(m);
  if (std::isinf(g)) return inf;
  // γ_v is smooth on [0, M*] for M* below gross slip; the adaptive rule also copes with the
  // logarithmic growth of γ_v as M* approaches M_max.
  const double area = integrate([&](double x) { return virgin(x); }, 0.0, m, 1e-14);
  return 4.0 * m * g - 8.0 * area;
}

MasingMemory::MasingMemory(std::function<double(double)> virgin) : virgin_(std::move(virgin)) {}

// The state is the active branch, defined by the newest remembered turning point (or the virgin
// curve when none is remembered), and the direction of travel. Rules:
//  1. A change of direction pushes the current point as a turning point; the new branch is
//     γ = γ_r + 2 γ_v((M − M_r)/2) from it (Masing).
//  2. The branch from the newest turn T_n ends where it meets T_{n−1}, the earlier turn it is heading
//     to (|M − M_n| equals the span |M_{n−1} − M_n| of the reversal at T_n): the inner loop
//     T_{n−1} → T_n → T_{n−1} is closed and erased, T_n and T_{n−1} are forgotten, and the path
//     continues on the branch that was interrupted at T_{n−1}, the one from T_{n−2} (Jäger's memory).
//  3. The first turn T_1 lies on the virgin curve; its branch meets the virgin curve again at
//     −M_1 (the virgin curve is odd), where T_1 is forgotten and the path continues on the virgin curve.
// A step that passes several such points applies rule 2/3 repeatedly before evaluating the branch.
double MasingMemory::twist(double M) {
  if (M == M_) return gamma_;
  const int dir = M > M_ ? 1 : -1;
  if (direction_ != 0 && dir != direction_) turns_.push_back({M_, gamma_});
  direction_ = dir;
  auto passed = [dir, M](double M_turn) { return dir > 0 ? M >= M_turn : M <= M_turn; };
  for (;;) {
    const std::size_t n = turns_.size();
    if (n >= 2 && passed(turns_[n - 2].M)) {
      turns_.resize(n - 2);
    } else if (n == 1 && dir * turns_[0].M < 0.0 && passed(-turns_[0].M)) {
      turns_.clear();
    } else {
      break;
    }
  }
  M_ = M;
  gamma_ = turns_.empty() ? virgin_(M) : masing_branch(virgin_, turns_.back().M, turns_.back().gamma, M);
  return gamma_;
}

std::vector<double> MasingMemory::turning_points() const {
  std::vector<double> out;
  out.reserve(turns_.size());
  for (const Turn& t : turns_) out.push_back(t.M);
  return out;
}

// ---- Cattaneo–Mindlin ----

double tangential_compliance(double G1, double nu1, double G2, double nu2) {
  const auto term = [](double G, double nu) { return std::isinf(G) ? 0.0 : (2.0 - nu) / G; };
  return term(G1, nu1) + term(G2, nu2);
}

double cattaneo_displacement(double Q, double f, double P, double a, double S) {
  const double x = std::abs(Q) / (f * P);
  if (x > 1.0) return std::copysign(std::numeric_limits<double>::infinity(), Q);
  return std::copysign(3.0 * f * P * S / (16.0 * a) * (1.0 - std::cbrt((1.0 - x) * (1.0 - x))), Q);
}

double cattaneo_stick_radius(double Q, double f, double P, double a) {
  const double x = std::abs(Q) / (f * P);
  return x >= 1.0 ? 0.0 : a * std::cbrt(1.0 - x);
}

// ---- Goodman's approximation ----

double goodman_beta_over_friction(double c_over_a) {
  if (!(c_over_a > 0.0 && c_over_a <= 1.0))
    throw std::domain_error("goodman_beta_over_friction: c/a in (0, 1]");
  if (c_over_a == 1.0) return 0.0;
  // K(k') with k' = sqrt(1 − c²) is π / (2 AGM(1, c)): no cancellation near c = 0 or c = 1.
  double x = 1.0, y = c_over_a;
  for (int i = 0; i < 64 && x - y > 4e-16 * x; ++i) {  // quadratic: ~log2(log(1/c)) + 5 passes
    const double m = 0.5 * (x + y);
    y = std::sqrt(x * y);
    x = m;
  }
  return c_over_a * (pi / (2.0 * x)) / std::atanh(c_over_a);
}

double goodman_stick_ratio(double beta_over_friction) {
  if (!(beta_over_friction >= 0.0)) throw std::domain_error("goodman_stick_ratio: |beta|/f >= 0");
  if (beta_over_friction == 0.0) return 1.0;
  // |β|/f = log(4 / c) + O(c² log c): exact in double precision here, and exp(mid) below would underflow.
  if (beta_over_friction > 600.0) return 4.0 * std::exp(-beta_over_friction);
  // |β|/f falls monotonically from +inf at c = 0 to 0 at c = 1: bisection on log c, where the
  // root lies near log 4 − |β|/f for large ratios.
  double lo = std::min(-1.0, std::log(4.0) - beta_over_friction - 40.0), hi = 0.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(lo)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (goodman_beta_over_friction(std::exp(mid)) > beta_over_friction ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

}  // namespace torslip::reference
