// Hertz theory for two elastic spheres pressed together (R2 = infinity: a sphere on a flat).
#pragma once
#include "torslip/input/scene.hpp"

namespace torslip {

struct HertzSolution {
  double R = 0.0;      // effective radius 1/R = 1/R1 + 1/R2, m
  double Estar = 0.0;  // contact modulus 1/E* = (1-ν1²)/E1 + (1-ν2²)/E2, Pa
  double a = 0.0;      // contact radius, m
  double p0 = 0.0;     // peak pressure 3P/(2πa²), Pa
  double P = 0.0;      // normal load, N
};

// The contact circle of the two bodies under load P. Throws std::invalid_argument for a radius
// or load that is not positive, a modulus that is not positive, or two rigid bodies.
HertzSolution hertz_spheres(const BodyConfig& b1, const BodyConfig& b2, double R1, double R2, double P);

}  // namespace torslip
