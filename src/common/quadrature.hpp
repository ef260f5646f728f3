// The quadrature rules of the library, in one place: Gauss–Legendre rules of fixed order (the cut
// cells' disc integrals, the rings' kernel integrals) and adaptive Gauss–Kronrod (7/15) for the
// closed-form references. Each caller applies its rule in its own loop, so the order of the sums
// is the caller's.
#pragma once
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

namespace torslip::quadrature {

// ---- Gauss–Legendre ----

// An n-point Gauss–Legendre rule on [−1, 1]: nodes x (from near +1 down to near −1), weights w,
// by Newton's method on the Legendre polynomial P_n (three-term recurrence) from the asymptotic
// guess cos(π (i + 3/4) / (n + 1/2)).
template <int n>
struct GaussLegendre {
  std::array<double, n> x{}, w{};
  GaussLegendre() {
    for (int i = 0; i < n; ++i) {
      double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = 0.0;
        for (int k = 1; k <= n; ++k) {
          const double p2 = p1;
          p1 = p0;
          p0 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p2) / k;
        }
        dp = n * (z * p0 - p1) / (z * z - 1.0);
        const double dz = p0 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};

// The n-point rule, computed once.
template <int n>
const GaussLegendre<n>& gauss_legendre() {
  static const GaussLegendre<n> rule;
  return rule;
}

// The 10-point rule as tabulated to 25 digits, which the rings' influence matrix is built from:
// the positive nodes ±x_k from the centre out and their weights w_k (the Newton rule above agrees
// with it only to a few units in the last place).
inline constexpr std::array<double, 5> gauss_legendre10_x = {
    0.1488743389816312108848260, 0.4333953941292471907992659, 0.6794095682990244062343274,
    0.8650633666889845107320967, 0.9739065285171717200779640};
inline constexpr std::array<double, 5> gauss_legendre10_w = {
    0.2955242247147528701738930, 0.2692667193099963550912269, 0.2190863625159820439955349,
    0.1494513491505805931457763, 0.0666713443086881375935688};

// ---- Adaptive Gauss–Kronrod (7/15) ----
// Global adaptivity: the interval with the largest |K15 − G7| is bisected until the summed estimate
// is below rel_tol·|I|. |K15 − G7| overestimates the true error of K15 by orders of magnitude for
// smooth integrands, so rel_tol = 1e-13 gives results at round-off level.

inline constexpr std::array<double, 8> kronrod_x = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
inline constexpr std::array<double, 8> kronrod_w = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
// Gauss weights for the odd-indexed Kronrod nodes (±0.949…, ±0.741…, ±0.405…, 0).
inline constexpr std::array<double, 4> kronrod_gauss_w = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// One interval's Kronrod value and its error estimate |K15 − G7|.
struct Panel {
  double lo, hi, value, error;
  bool operator<(const Panel& o) const { return error < o.error; }
};

template <class F>
Panel gauss_kronrod(F& f, double lo, double hi) {
  const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const double fc = f(mid);
  double k = kronrod_w[7] * fc, g = kronrod_gauss_w[3] * fc;
  for (int i = 0; i < 7; ++i) {
    const double dx = half * kronrod_x[i];
    const double s = f(mid - dx) + f(mid + dx);
    k += kronrod_w[i] * s;
    if (i % 2 == 1) g += kronrod_gauss_w[i / 2] * s;
  }
  return {lo, hi, k * half, std::abs((k - g) * half)};
}

// ∫_lo^hi f to the relative tolerance rel_tol, in at most max_panels intervals.
template <class F>
double integrate(F&& f, double lo, double hi, double rel_tol = 1e-13, int max_panels = 2000) {
  if (hi == lo) return 0.0;
  std::priority_queue<Panel> panels;
  Panel whole = gauss_kronrod(f, lo, hi);
  double value = whole.value, error = whole.error;
  panels.push(whole);
  for (int n = 1; n < max_panels; ++n) {
    if (error <= rel_tol * std::abs(value) || error <= std::numeric_limits<double>::min()) break;
    const Panel worst = panels.top();
    panels.pop();
    const double mid = 0.5 * (worst.lo + worst.hi);
    if (mid <= worst.lo || mid >= worst.hi) break;  // no further resolution in double
    const Panel left = gauss_kronrod(f, worst.lo, mid), right = gauss_kronrod(f, mid, worst.hi);
    value += left.value + right.value - worst.value;
    error += left.error + right.error - worst.error;
    panels.push(left);
    panels.push(right);
  }
  return value;
}

}  // namespace torslip::quadrature
