// Closed forms of frictionless normal contact (torslip/reference/normal_contact.hpp).
#include "torslip/reference/normal_contact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace torslip::reference {

HertzEllipse hertz_ellipse(double A, double B, double P, double E_star) {
  if (!(A > 0.0) || !(B >= A)) throw std::invalid_argument("hertz_ellipse: needs 0 < A <= B");
  HertzEllipse h;
  const double pi = std::numbers::pi;
  if (B == A) {
    const double R = 1.0 / (2.0 * A);
    h.a = h.b = std::cbrt(3.0 * P * R / (4.0 * E_star));
    h.p0 = 3.0 * P / (2.0 * pi * h.a * h.a);
    h.approach = h.a * h.a / R;
    return h;
  }
  // B/A as a function of e rises from 1 at e = 0 to infinity at e = 1: bisection on e.
  auto ratio = [](double e) {
    const double K = std::comp_ellint_1(e), E = std::comp_ellint_2(e);
    return (E / (1.0 - e * e) - K) / (K - E);
  };
  double lo = 1e-8, hi = 1.0 - 1e-15;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (ratio(mid) < B / A ? lo : hi) = mid;
  }
  const double e = 0.5 * (lo + hi);
  const double K = std::comp_ellint_1(e), E = std::comp_ellint_2(e);
  h.a = std::cbrt(3.0 * P * (K - E) / (2.0 * pi * E_star * A * e * e));
  h.b = h.a * std::sqrt(1.0 - e * e);
  h.p0 = 3.0 * P / (2.0 * pi * h.a * h.b);
  h.approach = h.p0 * h.b * K / E_star;
  return h;
}

RoundedPunch rounded_punch_at_radius(double c, double b, double rho, double E_star) {
  if (!(c >= b) || !(rho > 0.0)) throw std::invalid_argument("rounded_punch: needs c >= b and rho > 0");
  const double s = std::sqrt(c * c - b * b), ac = std::acos(b / c);
  RoundedPunch r;
  r.contact_radius = c;
  r.approach = c / rho * (s - b * ac);
  r.P = 2.0 * E_star / rho * (c * c * s - s * s * s / 3.0 - b * (0.5 * c * c * ac + 0.5 * b * s));
  return r;
}

double rounded_punch_pressure(double r, double c, double b, double rho, double E_star) {
  if (!(r >= 0.0) || !(r < c)) return 0.0;
  // t² = r² + u² takes the integrable 1/√(t − r) away: dt/√(t² − r²) = du/t, a smooth integrand;
  // composite Simpson's rule on 2000 panels.
  const double u0 = std::sqrt(std::max(0.0, std::max(r, b) * std::max(r, b) - r * r));
  const double u1 = std::sqrt(c * c - r * r);
  const int n = 2000;
  const double du = (u1 - u0) / n;
  auto f = [&](double u) {
    const double t = std::sqrt(r * r + u * u);
    const double bt = std::min(1.0, b / t);
    return (2.0 * std::sqrt(std::max(0.0, t * t - b * b)) - b * std::acos(bt)) / t;
  };
  double sum = f(u0) + f(u1);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(u0 + i * du);
  return E_star / (std::numbers::pi * rho) * sum * du / 3.0;
}

RoundedPunch rounded_punch(double P, double b, double rho, double E_star) {
  // P rises from 0 at c = b: grow the bracket, then bisect.
  double lo = b, hi = b + rho * 1e-6 + b;
  while (rounded_punch_at_radius(hi, b, rho, E_star).P < P) hi = b + 2.0 * (hi - b);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (rounded_punch_at_radius(mid, b, rho, E_star).P < P ? lo : hi) = mid;
  }
  return rounded_punch_at_radius(0.5 * (lo + hi), b, rho, E_star);
}

double westergaard_full_contact_pressure(double Delta, double lambda, double E_star) {
  return std::numbers::pi * E_star * Delta / lambda;
}

double westergaard_contact_half_width(double mean_pressure, double Delta, double lambda, double E_star) {
  const double ratio = mean_pressure / westergaard_full_contact_pressure(Delta, lambda, E_star);
  if (ratio >= 1.0) return 0.5 * lambda;
  return lambda / std::numbers::pi * std::asin(std::sqrt(ratio));
}

}  // namespace torslip::reference
