// Adaptive Gauss–Kronrod (7/15) quadrature for the tests: an independent way to integrate the
// pressures and kernels that the library integrates in closed form.
#pragma once
#include <cmath>
#include <functional>
#include <vector>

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

using Kernel = std::function<double(double, double)>;

// ∫∫ over |ξ| ≤ hx/2, |η| ≤ hy/2 of k(x − ξ, y − η), that is ∫∫ k(X, Y) over
// [x − hx/2, x + hx/2] × [y − hy/2, y + hy/2], by nested adaptive Gauss–Kronrod. The rectangle
// is split at the field point X = Y = 0 so that the singularity sits on a corner of each piece;
// there the Duffy map (each piece cut into two triangles, X = A u, Y = B u v, Jacobian A B u)
// cancels the 1/r of these degree −1 kernels.
inline double rectangle_quadrature(const Kernel& k, double x, double y, double hx, double hy, double tol) {
  std::vector<double> xs = {x - hx / 2}, ys = {y - hy / 2};
  if (std::abs(x) < hx / 2) xs.push_back(0.0);
  if (std::abs(y) < hy / 2) ys.push_back(0.0);
  xs.push_back(x + hx / 2);
  ys.push_back(y + hy / 2);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const double X0 = xs[i], X1 = xs[i + 1], Y0 = ys[j], Y1 = ys[j + 1];
      const bool corner = (X0 == 0.0 || X1 == 0.0) && (Y0 == 0.0 || Y1 == 0.0);
      if (!corner) {
        auto inner = [&](double X) {
          return integrate([&](double Y) { return k(X, Y); }, Y0, Y1, 0.1 * tol / (X1 - X0));
        };
        sum += integrate(inner, X0, X1, 0.1 * tol);
        continue;
      }
      const double A = X0 == 0.0 ? X1 : X0, B = Y0 == 0.0 ? Y1 : Y0;  // signed far sides
      const double area = std::abs(A * B);
      for (int half = 0; half < 2; ++half) {
        auto inner = [&](double u) {
          return integrate(
              [&](double v) {
                const double s = half == 0 ? u : u * v, t = half == 0 ? u * v : u;
                return area * u * k(A * s, B * t);
              },
              0.0, 1.0, 0.1 * tol);
        };
        sum += integrate(inner, 0.0, 1.0, 0.1 * tol);
      }
    }
  return sum;
}

}  // namespace torslip::testing
