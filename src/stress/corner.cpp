// The corner functions of the uniformly loaded rectangle (src/stress/corner.hpp). With
// φ = 1/ρ, ψ = ln(ρ + z), χ = z ψ − ρ (ρ² = X² + Y² + z²), the half-space's point-force stresses are
//
//   pressure:  σij = (1/2π) [−z ∂ij Φ − (1−2ν) ∂ij Ψ + (1−2ν)(δiz ∂jΦ + δjz ∂iΦ) + 2ν δij ∂zΦ]
//   qx:        σij = (1/2π) [−X ∂ij φ − (1−2ν) ∂ij ∂xχ + (1−2ν)(δiz ∂j∂xψ + δjz ∂i∂xψ) + 2ν δij ∂xφ]
//
// (Boussinesq's and Cerruti's solutions in Love's potentials), and each term's double
// antiderivative in X and Y is elementary; docs/THEORY.md lists them.
#include "stress/corner.hpp"

#include <cmath>
#include <numbers>

namespace torslip::stress_corner {

namespace {

// a + ρ without cancellation for a < 0, where ρ² − a² = s2 > 0.
double plus_rho(double a, double rho, double s2) { return a >= 0.0 ? a + rho : s2 / (rho - a); }

// The shared pieces of one corner.
struct Pieces {
  double X, Y, z, rho, xr, yr, rz, Lx, Ly, Lz, T;
};

Pieces pieces(double X, double Y, double z) {
  Pieces q{X, Y, z, 0, 0, 0, 0, 0, 0, 0, 0};
  const double x2 = X * X, y2 = Y * Y, z2 = z * z;
  q.rho = std::sqrt(x2 + y2 + z2);
  q.xr = plus_rho(X, q.rho, y2 + z2);  // X + ρ
  q.yr = plus_rho(Y, q.rho, x2 + z2);  // Y + ρ
  q.rz = q.rho + z;
  q.Lx = std::log(q.xr);
  q.Ly = std::log(q.yr);
  q.Lz = std::log(q.rz);
  q.T = std::atan2(X * Y, z * q.rho);  // the solid-angle term, ±π/2 at z = 0
  return q;
}

// ∂³/∂X³ of the double antiderivative of ψ: Y (ρ z − X²) / ((ρ + z) ρ (X² + z²)).
double d3(double X, double Y, double z, double rho) {
  return Y * (rho * z - X * X) / ((rho + z) * rho * (X * X + z * z));
}

// Columns qx, qy of the tangential loads.
void tangential(const Pieces& q, double nu, Eigen::Matrix<double, 6, 3>& f) {
  const double X = q.X, Y = q.Y, z = q.z, r = q.rho, m = 1.0 - 2.0 * nu;
  f(0, 0) = 2.0 * q.Ly - 2.0 * nu * X * X / (r * q.yr) - m * z * d3(X, Y, z, r);
  f(1, 0) = -Y / r + m * Y / q.rz + 2.0 * nu * q.Ly;
  f(2, 0) = -z * z / (r * q.yr);
  f(3, 0) = -z / r;
  f(4, 0) = -X * z / (r * q.yr) - q.T;
  f(5, 0) = -X / r + q.Lx + m * X / q.rz;
  // qy: the same with x and y exchanged.
  f(0, 1) = -X / r + m * X / q.rz + 2.0 * nu * q.Lx;
  f(1, 1) = 2.0 * q.Lx - 2.0 * nu * Y * Y / (r * q.xr) - m * z * d3(Y, X, z, r);
  f(2, 1) = -z * z / (r * q.xr);
  f(3, 1) = -Y * z / (r * q.xr) - q.T;
  f(4, 1) = -z / r;
  f(5, 1) = -Y / r + q.Ly + m * Y / q.rz;
}

// Column p of the pressure.
void normal(const Pieces& q, double nu, Eigen::Matrix<double, 6, 3>& f) {
  const double X = q.X, Y = q.Y, z = q.z, r = q.rho, m = 1.0 - 2.0 * nu;
  const double x2 = X * X, y2 = Y * Y, z2 = z * z;
  // ∂xxΨ, ∂yyΨ: atan(Y/X) − atan(zY/(Xρ)) as one arctangent, continuous through X = 0.
  const double num = X * Y * (x2 + y2) / q.rz;
  const double psi_xx = std::atan2(num, x2 * r + z * y2), psi_yy = std::atan2(num, y2 * r + z * x2);
  const double phi_zz = X * Y * (r * r + z2) / (r * (x2 + z2) * (y2 + z2));
  f(0, 2) = -z * X / (r * q.yr) - m * psi_xx - 2.0 * nu * q.T;
  f(1, 2) = -z * Y / (r * q.xr) - m * psi_yy - 2.0 * nu * q.T;
  f(2, 2) = -z * phi_zz - q.T;
  f(3, 2) = -z2 / (r * q.xr);
  f(4, 2) = -z2 / (r * q.yr);
  f(5, 2) = -z / r - m * q.Lz;
}

}  // namespace

Eigen::Matrix<double, 6, 3> corner(double X, double Y, double z, double nu) {
  Eigen::Matrix<double, 6, 3> f;
  const Pieces q = pieces(X, Y, z);
  tangential(q, nu, f);
  normal(q, nu, f);
  return f / (2.0 * std::numbers::pi);
}

}  // namespace torslip::stress_corner
