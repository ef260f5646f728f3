// The contact's limit surface under force and moment (problem.hpp, limit_load_factor).
#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "torslip/solvers/problem.hpp"

namespace torslip {

double limit_load_factor(const ContactProblem& p, double Fx, double Fy, double M) {
  const int n = p.size();
  const double L = p.radius, G = p.g.sum();
  const Eigen::Vector2d c = p.centroid;
  // About the centroid, with the moment scaled by L so that the three components are alike.
  const Eigen::Vector3d T(Fx, Fy, (M - c.x() * Fy + c.y() * Fx) / L);
  if (T.norm() == 0.0) return std::numeric_limits<double>::infinity();
  // Inside the convex hull of the pure translations (|F| = Σ g_k, no moment about the centroid)
  // and the pure spins (|M| = largest moment): certainly carried, no search needed.
  const double inner = std::hypot(Fx, Fy) / G + std::abs(T[2]) * L / p.max_moment;
  if (inner < 1.0) return 1.0 / inner;
  // λ = min h(u) over u·T = 1, h the support function (a sum of norms): iteratively reweighted
  // least squares, each step the minimiser of the quadratic that majorises h at the last u.
  Eigen::Vector3d u = T / T.squaredNorm();
  double lambda = std::numeric_limits<double>::infinity();
  const auto arm = [&](int k, const Eigen::Vector3d& v) {
    const double xh = (p.grid.x[k] - c.x()) / L, yh = (p.grid.y[k] - c.y()) / L;
    return Eigen::Vector2d(v[0] - v[2] * yh, v[1] + v[2] * xh);
  };
  for (int it = 0; it < 500; ++it) {
    double h = 0.0, largest = 0.0;
    for (int k = 0; k < n; ++k) largest = std::max(largest, arm(k, u).norm());
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (int k = 0; k < n; ++k) {
      const double xh = (p.grid.x[k] - c.x()) / L, yh = (p.grid.y[k] - c.y()) / L;
      const double r = arm(k, u).norm();
      h += p.g[k] * r;
      const double w = p.g[k] / std::max(r, 1e-12 * largest);
      Eigen::Matrix<double, 2, 3> R;
      R << 1.0, 0.0, -yh, 0.0, 1.0, xh;
      H += w * R.transpose() * R;
    }
    const bool settled = h >= lambda * (1.0 - 1e-12);
    lambda = std::min(lambda, h);
    if (settled) break;
    const Eigen::Vector3d Hinv_T = H.ldlt().solve(T);
    u = Hinv_T / T.dot(Hinv_T);
  }
  return lambda;
}

}  // namespace torslip
