// Hertz theory for two spheres (torslip/geometry/hertz.hpp).
#include "torslip/geometry/hertz.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace torslip {

HertzSolution hertz_spheres(const BodyConfig& b1, const BodyConfig& b2, double R1, double R2, double P) {
  if (!(R1 > 0.0) || !(R2 > 0.0) || !(P > 0.0))
    throw std::invalid_argument("hertz_spheres: radii and load must be positive");
  auto compliance = [](const BodyConfig& b) {
    if (b.rigid) return 0.0;
    if (!(b.E > 0.0)) throw std::invalid_argument("hertz_spheres: E must be positive");
    return (1.0 - b.nu * b.nu) / b.E;
  };
  const double c = compliance(b1) + compliance(b2);
  if (!(c > 0.0)) throw std::invalid_argument("hertz_spheres: both bodies are rigid");
  HertzSolution s;
  s.R = 1.0 / (1.0 / R1 + 1.0 / R2);  // 1/inf = 0: a sphere on a flat
  s.Estar = 1.0 / c;
  s.P = P;
  s.a = std::cbrt(3.0 * P * s.R / (4.0 * s.Estar));
  s.p0 = 3.0 * P / (2.0 * std::numbers::pi * s.a * s.a);
  return s;
}

}  // namespace torslip
