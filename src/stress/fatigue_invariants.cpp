// The minimum circumscribed hypersphere of a deviatoric path and the invariant criteria built on
// it: Crossland (its radius, the amplitude of √J2) and Dang Van (the mesoscopic shear about its
// centre). docs/THEORY.md, "Fatigue criteria".
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <stdexcept>
#include <string>
#include <vector>

#include "torslip/stress/fatigue.hpp"

namespace torslip {

namespace {

// Welzl's smallest enclosing ball with Gärtner's move-to-front heuristic: `support` holds the
// points kept on the boundary, `centre` and `radius2` the smallest ball with them all on its
// boundary; a point outside it (beyond the relative slack) is pushed onto the support and the
// points before it are enclosed again. The support never exceeds dimension + 1 points, and a push
// of a point affinely dependent on the support (possible only by rounding) is refused.
struct BallSearch {
  const Eigen::MatrixXd& points;
  double slack;
  std::list<Eigen::Index> order;
  std::vector<Eigen::Index> support;
  Eigen::VectorXd centre;
  double radius2 = -1.0;
  double scale2 = 0.0;  // the squared diagonal of the points' bounding box
  int pushes = 0;

  BallSearch(const Eigen::MatrixXd& p, double tolerance) : points(p), slack(tolerance), centre(p.rows()) {
    for (Eigen::Index i = 0; i < p.cols(); ++i) order.push_back(i);
    scale2 = (p.rowwise().maxCoeff() - p.rowwise().minCoeff()).squaredNorm();
  }

  bool outside(Eigen::Index i) const {
    if (radius2 < 0.0) return true;  // no ball yet
    return (points.col(i) - centre).squaredNorm() > radius2 + slack * (radius2 + scale2);
  }

  // The circumcentre of the support and the point i in their affine hull: c = p0 + Q λ with
  // 2 QᵀQ λ = diag(QᵀQ), Q's columns the other points less p0. False if they are degenerate.
  bool push(Eigen::Index i) {
    std::vector<Eigen::Index> trial = support;
    trial.push_back(i);
    const Eigen::VectorXd p0 = points.col(trial.front());
    const auto k = static_cast<Eigen::Index>(trial.size()) - 1;
    if (k > points.rows()) return false;
    Eigen::MatrixXd q(points.rows(), k);
    for (Eigen::Index j = 0; j < k; ++j) q.col(j) = points.col(trial[static_cast<size_t>(j + 1)]) - p0;
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(k);
    if (k > 0) {
      const Eigen::MatrixXd gram = q.transpose() * q;
      Eigen::FullPivLU<Eigen::MatrixXd> lu(2.0 * gram);
      lu.setThreshold(1e-12);
      if (lu.rank() < k) return false;
      lambda = lu.solve(gram.diagonal());
    }
    centre = p0 + q * lambda;
    radius2 = (q * lambda).squaredNorm();
    support = std::move(trial);
    ++pushes;
    return true;
  }

  // Encloses the points of `order` before `end` with the current support on the boundary.
  void move_to_front(std::list<Eigen::Index>::iterator end) {
    if (static_cast<Eigen::Index>(support.size()) == points.rows() + 1) return;
    for (auto it = order.begin(); it != end;) {
      const auto here = it++;
      if (!outside(*here) || !push(*here)) continue;
      move_to_front(here);
      support.pop_back();  // the ball stays: it encloses the points up to here, *here on it
      order.splice(order.begin(), order, here);
    }
  }
};

// The deviator of the five-dimensional point v as a 3 × 3 tensor (the inverse of the map of
// deviatoric_path restricted to traceless tensors).
Eigen::Matrix3d deviator_tensor(const Eigen::VectorXd& v) {
  const double sxx = 2.0 * v(0) / std::sqrt(3.0);
  const double syy = -0.5 * sxx + v(1);
  const double szz = -0.5 * sxx - v(1);
  Eigen::Matrix3d s;
  s << sxx, v(4), v(3), v(4), syy, v(2), v(3), v(2), szz;
  return s;
}

// Tresca's shear of a symmetric tensor: half the difference of its extreme principal values.
double tresca_shear(const Eigen::Matrix3d& s) {
  const Eigen::Vector3d values =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s, Eigen::EigenvaluesOnly).eigenvalues();
  return 0.5 * (values.maxCoeff() - values.minCoeff());
}

}  // namespace

EnclosingBall minimum_enclosing_ball(const Eigen::MatrixXd& points, double tolerance) {
  if (points.cols() == 0) throw std::invalid_argument("minimum_enclosing_ball: no points");
  BallSearch search(points, tolerance);
  search.move_to_front(search.order.end());
  EnclosingBall ball;
  ball.centre = search.centre;
  // The ball as found holds every point to the outside test's slack; grown to hold them exactly.
  ball.radius =
      std::sqrt(std::max((points.colwise() - search.centre).colwise().squaredNorm().maxCoeff(), 0.0));
  ball.iterations = search.pushes;
  return ball;
}

Eigen::MatrixXd deviatoric_path(const StressHistory& h) {
  Eigen::MatrixXd path(5, h.rows());
  path.row(0) = ((2.0 * h.col(0) - h.col(1) - h.col(2)) / (2.0 * std::sqrt(3.0))).transpose();
  path.row(1) = (0.5 * (h.col(1) - h.col(2))).transpose();
  path.row(2) = h.col(3).transpose();
  path.row(3) = h.col(4).transpose();
  path.row(4) = h.col(5).transpose();
  return path;
}

InvariantIndices invariant_indices(const StressHistory& history, const FatigueLimits& limits) {
  check_fatigue_limits(FatigueCriterion::crossland, limits);
  if (history.rows() == 0) throw std::invalid_argument("fatigue: a history of no steps");
  const Eigen::MatrixXd path = deviatoric_path(history);
  const EnclosingBall ball = minimum_enclosing_ball(path);
  const Eigen::VectorXd hydrostatic = (history.col(0) + history.col(1) + history.col(2)) / 3.0;
  InvariantIndices out;
  out.sqrt_j2_amplitude = ball.radius;
  out.hydrostatic_max = hydrostatic.maxCoeff();
  const double ratio = limits.tau_w / limits.sigma_w;
  const double alpha = 3.0 * ratio - std::sqrt(3.0);  // Crossland: τw = σw/√3 + α σw/3
  out.crossland = (out.sqrt_j2_amplitude + alpha * out.hydrostatic_max) / limits.tau_w;
  const double a = 3.0 * ratio - 1.5;  // Dang Van: τw = σw/2 + a σw/3
  out.dang_van = -std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < history.rows(); ++t) {
    const double meso = tresca_shear(deviator_tensor(path.col(t) - ball.centre));
    const double value = (meso + a * hydrostatic(t)) / limits.tau_w;
    if (value > out.dang_van) {
      out.dang_van = value;
      out.dang_van_step = static_cast<int>(t);
    }
  }
  return out;
}

}  // namespace torslip
