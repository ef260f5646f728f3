// Adaptive Gauss–Kronrod (7/15) quadrature for the tests: an independent way to integrate the
// pressures and kernels that the library integrates in closed form.
#pragma once
#include <cmath>
#include <functional>

namespace torslip::testing {

namespace detail {
inline double gauss_kronrod(const std::function<double(double)>& f, double a, double b, double& error,
                            double& magnitude) {
  static const double xk[8] = {0.991455371120812639, 0.949107912342758525, 0.864864423359769073,
                               0.741531185599394440, 0.586087235467691130, 0.405845151377397167,
                               0.207784955007898468, 0.000000000000000000};
  static const double wk[8] = {0.022935322010529225, 0.063092092629978553, 0.104790010322250184,
                               0.140653259715525919, 0.169004726639267903, 0.190350578064785410,
                               0.204432940075298892, 0.209482141084727828};
  static const double wg[4] = {0.129484966168869693, 0.279705391489276668, 0.381830050505118945,
                               0.417959183673469388};  // at xk[1], xk[3], xk[5], xk[7]
  const double c = 0.5 * (a + b), hl = 0.5 * (b - a);
  const double fc = f(c);
  double k = wk[7] * fc, g = wg[3] * fc, m = wk[7] * std::abs(fc);
  for (int i = 0; i < 7; ++i) {
    const double f1 = f(c - hl * xk[i]), f2 = f(c + hl * xk[i]);
    k += wk[i] * (f1 + f2);
    m += wk[i] * (std::abs(f1) + std::abs(f2));
    if (i % 2 == 1) g += wg[i / 2] * (f1 + f2);
  }
  error = std::abs(k - g) * std::abs(hl);
  magnitude = m * std::abs(hl);
  return k * hl;
}

inline double adapt(const std::function<double(double)>& f, double a, double b, double whole, double tol,
                    int depth) {
  double error, magnitude;
  const double k = gauss_kronrod(f, a, b, error, magnitude);
  // Tolerance shared out by length; below rounding of the sum nothing more can be had.
  const double local = tol * std::abs(b - a) / whole;
  if (depth >= 3 && (error <= local || error <= 1e-14 * magnitude || depth >= 50)) return k;
  const double c = 0.5 * (a + b);
  return adapt(f, a, c, whole, tol, depth + 1) + adapt(f, c, b, whole, tol, depth + 1);
}
}  // namespace detail

// ∫_a^b f with an absolute error near `tol`: bisection wherever the Gauss (7) and Kronrod (15)
// sums differ by more than the interval's share of the tolerance (at least three levels, so that
// a lucky agreement on the whole interval does not end the search).
inline double integrate(const std::function<double(double)>& f, double a, double b, double tol) {
  if (a == b) return 0.0;
  return detail::adapt(f, a, b, std::abs(b - a), tol, 0);
}

}  // namespace torslip::testing
