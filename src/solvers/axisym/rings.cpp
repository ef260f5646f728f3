// The rings of an axisymmetric contact, the ring kernel and the ring influence matrix
// (docs/THEORY.md, "The axisymmetric ring path").
#include "torslip/solvers/axisym.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "common/quadrature.hpp"
#include "torslip/elastic/influence.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/input/solver_choice.hpp"

namespace torslip {

namespace {

constexpr double pi = std::numbers::pi;

// 10-point Gauss–Legendre on [−1, 1]: nodes ±x_k, weights w_k.
constexpr const auto& gl_x = quadrature::gauss_legendre10_x;
constexpr const auto& gl_w = quadrature::gauss_legendre10_w;

// ∫ over the offsets d ∈ [d0, d1] of W(r, r + d) (r + d) dd.
double gauss_piece(double r, double d0, double d1) {
  const double c = 0.5 * (d0 + d1), h = 0.5 * (d1 - d0);
  double sum = 0.0;
  for (std::size_t k = 0; k < gl_x.size(); ++k) {
    const double dm = c - h * gl_x[k], dp = c + h * gl_x[k];
    sum += gl_w[k] * (ring_kernel_offset(r, dm) * (r + dm) + ring_kernel_offset(r, dp) * (r + dp));
  }
  return sum * h;
}

// ∫_near^far over the offsets, oriented (same sign, |near| < |far|; the singularity at offset 0).
// Pieces no longer than their distance from the singularity: the Gauss rule then sees a function
// analytic in an ellipse of parameter ρ >= 3 + √8 around each piece, error about ρ^−20 ≈ 5e-16.
double graded(double r, double near, double far) {
  const double sign = far > 0.0 ? 1.0 : -1.0;
  double u = std::abs(near);
  const double U = std::abs(far);
  double sum = 0.0;
  if (u == 0.0) {
    // From the singular endpoint: halve towards it until the rest is below 1e-16 of the interval,
    // whose share of the integral (|x ln x| there) is below rounding.
    double x = U;
    while (x > 1e-16 * U) {
      sum += gauss_piece(r, sign * 0.5 * x, sign * x);
      x *= 0.5;
    }
    sum += gauss_piece(r, 0.0, sign * x);
    return sum;
  }
  while (u < U) {
    const double next = std::min(U, 2.0 * u);
    sum += gauss_piece(r, sign * u, sign * next);
    u = next;
  }
  return sum;
}

// The normal force of a Hertz pressure p0 (1 − r²/a²)^{1/2} on the ring lo <= r <= hi (zero
// beyond a): (2π/3) p0 a² (A^{3/2} − B^{3/2}), A = 1 − (lo/a)², B = 1 − (hi/a)², written without the
// difference of nearly equal powers: A^{3/2} − B^{3/2} = (A − B)(A + √(AB) + B)/(√A + √B).
double hertz_ring_force(double lo, double hi, double a, double p0) {
  if (lo >= a) return 0.0;
  hi = std::min(hi, a);
  const double A = (a - lo) * (a + lo) / (a * a), B = (a - hi) * (a + hi) / (a * a);
  const double sA = std::sqrt(A), sB = std::sqrt(B);
  return 2.0 * pi / 3.0 * p0 * a * a * ((hi - lo) * (hi + lo) / (a * a)) * (A + sA * sB + B) / (sA + sB);
}

}  // namespace

void hertz_ring_loads(const Rings& rings, double a, double p0, Eigen::VectorXd& force,
                      Eigen::VectorXd& area) {
  const int n = rings.size();
  force.resize(n);
  area.resize(n);
  for (int i = 0; i < n; ++i) {
    force[i] = hertz_ring_force(rings.lo[i], rings.hi[i], a, p0);
    const double lo = std::min(rings.lo[i], a), hi = std::min(rings.hi[i], a);
    area[i] = pi * (hi - lo) * (hi + lo);
  }
}

double ring_kernel_offset(double r, double d) {
  const double s = r + d;
  const double big = d > 0.0 ? s : r, small = d > 0.0 ? r : s;
  const double alpha = small / big;
  if (alpha <= 0.5) {
    // W = (π α / r_>) Σ (1/2)_n (3/2)_n / ((2)_n n!) α^{2n}: no cancellation, terms fall by α² <= 1/4.
    const double x = alpha * alpha;
    double term = 1.0, sum = 1.0;
    for (int n = 0; n < 60 && term > 1e-17 * sum; ++n) {
      term *= (n + 0.5) * (n + 1.5) / ((n + 2.0) * (n + 1.0)) * x;
      sum += term;
    }
    return pi * alpha * sum / big;
  }
  // K(m), E(m) by the AGM of (1, k'): K = π/(2 M(1, k')), E = K (1 − Σ 2^{j−1} c_j²), c_0² = m.
  const double kp = std::abs(d) / (r + s);
  const double m = (1.0 - kp) * (1.0 + kp);
  double a = 1.0, b = kp, sum = 0.5 * m, p = 0.5;
  for (int j = 0; j < 40; ++j) {
    const double c = 0.5 * (a - b);
    p *= 2.0;
    sum += p * c * c;
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
    if (c <= 1e-17 * a) break;
  }
  const double K = 0.5 * pi / a, E = K * (1.0 - sum);
  return 4.0 * ((1.0 + kp * kp) * K - 2.0 * E) / ((r + s) * m);
}

double ring_integral(double r, double lo, double hi) {
  if (lo < r && r < hi) return graded(r, 0.0, hi - r) - graded(r, 0.0, lo - r);
  const double width = hi - lo;
  if (hi <= r) {
    const double d_near = r - hi;  // offsets from −(r − lo) to −(r − hi)
    if (d_near >= width) return gauss_piece(r, lo - r, hi - r);
    return -graded(r, -d_near, lo - r);
  }
  const double d_near = lo - r;
  if (d_near >= width) return gauss_piece(r, lo - r, hi - r);
  return graded(r, d_near, hi - r);
}

Eigen::MatrixXd ring_influence(const Rings& rings, double compliance) {
  const int n = rings.size();
  Eigen::MatrixXd C(n, n);
  const double k = compliance / (2.0 * pi);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) C(i, j) = k * ring_integral(rings.r[i], rings.lo[j], rings.hi[j]);
  return C;
}

Rings build_rings(const SceneConfig& scene, int n, double grading) {
  const std::string why = axisymmetric_contact_obstacle(scene);
  if (!why.empty())
    throw InputError(scene.solver.method_mark, "solver.method",
                     "the ring path needs an axisymmetric contact: " + why);
  Rings R;
  bool hertz = true;
  double p = 0.0, f = 0.0;  // Hertz: p0; uniform: the pressure
  if (scene.contact.hertz) {
    const HertzConfig& hz = *scene.contact.hertz;
    const HertzSolution hs = hertz_spheres(scene.body1, scene.body2, hz.R1, hz.R2, hz.P);
    R.a = hs.a;
    p = hs.p0;
    f = *scene.friction;
  } else {
    const RegionConfig& c = scene.contact.regions[0];
    R.centre = c.center;
    R.a = c.radius;
    hertz = c.pressure.kind == PressureConfig::Kind::hertz;
    p = c.pressure.value;
    f = c.friction ? *c.friction : *scene.friction;
  }
  const double a = R.a;
  R.lo.resize(n), R.hi.resize(n), R.r.resize(n), R.area.resize(n), R.moment.resize(n), R.P.resize(n);
  R.friction = Eigen::VectorXd::Constant(n, f);
  // Graded towards the edge: with g = 3/2 the widths are (3/2)(1 − k/n)^{1/2} a/n, from 1.5 a/n at
  // the centre to about a/n^{3/2} at the rim.
  auto edge = [&](int k) { return k == n ? a : a * (1.0 - std::pow(1.0 - double(k) / n, grading)); };
  for (int i = 0; i < n; ++i) {
    const double lo = edge(i), hi = edge(i + 1), w = hi - lo;
    R.lo[i] = lo, R.hi[i] = hi;
    R.area[i] = pi * w * (hi + lo);
    R.moment[i] = 2.0 * pi / 3.0 * w * (hi * hi + hi * lo + lo * lo);
    R.r[i] = R.moment[i] / R.area[i];
    R.P[i] = hertz ? hertz_ring_force(lo, hi, a, p) : p * R.area[i];
  }
  R.load = hertz ? 2.0 * pi / 3.0 * p * a * a : p * pi * a * a;
  return R;
}

ContactGrid ring_grid(const Rings& R) {
  const int n = R.size();
  ContactGrid g;
  g.h = R.a / n;
  g.nx = n, g.ny = 1;
  g.x0 = R.centre.x(), g.y0 = R.centre.y();
  g.x = R.r.array() + R.centre.x();
  g.y = Eigen::VectorXd::Constant(n, R.centre.y());
  g.area = R.area;
  g.P = R.P;
  g.pressure = R.P.cwiseQuotient(R.area);
  g.friction = R.friction;
  g.region = Eigen::VectorXi::Zero(n);
  g.r_inner = R.lo;
  g.r_outer = R.hi;
  g.region_area = {pi * R.a * R.a};
  g.region_load = {R.load};
  return g;
}

}  // namespace torslip
