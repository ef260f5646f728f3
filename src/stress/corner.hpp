// The corner functions of a uniformly loaded rectangle (private to src/stress/): F(X, Y, z) with
// ∂²F/∂X∂Y the point-force stress at the offset (X, Y, z) from the force, so that the rectangle's
// stress is the signed sum of F over its four corners (docs/THEORY.md, "Subsurface stresses").
#pragma once
#include <Eigen/Core>

namespace torslip::stress_corner {

// Columns: qx, qy, p (unit loads); rows xx, yy, zz, yz, xz, xy. X and Y must not be zero (the
// lattice's corners never sit on a field point's lines).
Eigen::Matrix<double, 6, 3> corner(double X, double Y, double z, double nu);

// The signed sum over the corners of [x1, x2] × [y1, y2] offset from the field point: the
// rectangle's stress from the corner values F(x − x1, y − y1), F(x − x2, y − y1), F(x − x1, y − y2),
// F(x − x2, y − y2).
template <class M>
M corner_sum(const M& f11, const M& f21, const M& f12, const M& f22) {
  return f11 - f21 - f12 + f22;
}

}  // namespace torslip::stress_corner
