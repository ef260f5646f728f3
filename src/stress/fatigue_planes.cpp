// The critical-plane criteria, Findley and Smith-Watson-Topper: the stresses of a history on a
// plane of normal n, and the search over normals for the plane where the criterion is largest.
// docs/THEORY.md, "Fatigue criteria".
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "torslip/stress/fatigue.hpp"

namespace torslip {

namespace {

constexpr int max_pattern_moves = 100000;

struct Circle {
  Eigen::Vector2d centre;
  double radius2 = 0.0;
};

// A unit vector normal to n (the plane's first in-plane axis).
Eigen::Vector3d in_plane_axis(const Eigen::Vector3d& n) {
  Eigen::Index least = 0;
  n.cwiseAbs().minCoeff(&least);
  return n.cross(Eigen::Vector3d::Unit(least)).normalized();
}

Eigen::Matrix3d tensor(const StressHistory& h, Eigen::Index t) {
  Eigen::Matrix3d s;
  s << h(t, 0), h(t, 5), h(t, 4), h(t, 5), h(t, 1), h(t, 3), h(t, 4), h(t, 3), h(t, 2);
  return s;
}

// The circle through three points; through the farthest two of them if they are collinear.
Circle circle_through(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - a;
  const double det = 2.0 * (u.x() * v.y() - u.y() * v.x());
  const double size = std::max({u.squaredNorm(), v.squaredNorm(), (c - b).squaredNorm()});
  if (std::abs(det) <= 1e-12 * size) {
    if (u.squaredNorm() == size) return {0.5 * (a + b), 0.25 * size};
    if (v.squaredNorm() == size) return {0.5 * (a + c), 0.25 * size};
    return {0.5 * (b + c), 0.25 * size};
  }
  const Eigen::Vector2d offset(v.y() * u.squaredNorm() - u.y() * v.squaredNorm(),
                               u.x() * v.squaredNorm() - v.x() * u.squaredNorm());
  return {a + offset / det, (offset / det).squaredNorm()};
}

}  // namespace

double smallest_circle_radius(const Eigen::Matrix2Xd& points) {
  if (points.cols() == 0) throw std::invalid_argument("smallest_circle_radius: no points");
  const double scale2 = (points.rowwise().maxCoeff() - points.rowwise().minCoeff()).squaredNorm();
  Circle circle{points.col(0), 0.0};
  const auto outside = [&](Eigen::Index i) {
    return (points.col(i) - circle.centre).squaredNorm() > circle.radius2 + 1e-12 * (circle.radius2 + scale2);
  };
  // Welzl's incremental form in the plane: each point outside the circle so far is on the boundary
  // of the circle of the points up to it.
  for (Eigen::Index i = 1; i < points.cols(); ++i) {
    if (!outside(i)) continue;
    circle = {points.col(i), 0.0};
    for (Eigen::Index j = 0; j < i; ++j) {
      if (!outside(j)) continue;
      circle = {0.5 * (points.col(i) + points.col(j)), 0.25 * (points.col(i) - points.col(j)).squaredNorm()};
      for (Eigen::Index k = 0; k < j; ++k)
        if (outside(k)) circle = circle_through(points.col(i), points.col(j), points.col(k));
    }
  }
  return std::sqrt((points.colwise() - circle.centre).colwise().squaredNorm().maxCoeff());
}

namespace {

// The stresses of the history on the plane of unit normal n.
CriticalPlane plane_stresses(const std::vector<Eigen::Matrix3d>& tensors, const Eigen::Vector3d& n) {
  const Eigen::Vector3d e1 = in_plane_axis(n);
  const Eigen::Vector3d e2 = n.cross(e1);
  const auto steps = static_cast<Eigen::Index>(tensors.size());
  Eigen::Matrix2Xd shear(2, steps);
  Eigen::VectorXd normal(steps);
  for (Eigen::Index t = 0; t < steps; ++t) {
    const Eigen::Vector3d traction = tensors[static_cast<size_t>(t)] * n;
    normal(t) = n.dot(traction);
    shear(0, t) = e1.dot(traction);
    shear(1, t) = e2.dot(traction);
  }
  CriticalPlane p;
  p.normal = n;
  p.shear_amplitude = smallest_circle_radius(shear);
  p.normal_max = normal.maxCoeff();
  p.normal_amplitude = 0.5 * (normal.maxCoeff() - normal.minCoeff());
  return p;
}

// A near-uniform grid of normals over the hemisphere z ≥ 0, about `step` apart.
std::vector<Eigen::Vector3d> hemisphere_grid(double step) {
  const double pi = std::numbers::pi;
  const int rings = std::max(1, static_cast<int>(std::ceil(0.5 * pi / step)));
  std::vector<Eigen::Vector3d> normals;
  for (int i = 0; i < rings; ++i) {
    const double theta = (i + 0.5) * 0.5 * pi / rings;
    const int count = std::max(1, static_cast<int>(std::ceil(2.0 * pi * std::sin(theta) / step)));
    for (int j = 0; j < count; ++j) {
      const double phi = (j + 0.5) * 2.0 * pi / count;
      normals.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  return normals;
}

// A pattern search on the tangent plane at the current normal: eight directions at angle `step`;
// move to the best if it is better, else halve the step, until it is below `finest`. The stencil
// turns by the golden angle at every round, so its directions become dense (as in mesh-adaptive
// direct search): a fixed stencil stalls on the ridges where the shear path's circle changes its
// support points, the criterion's gradient jumps and no fixed direction goes up.
template <class Value>
CriticalPlane climb(CriticalPlane best, double step, double finest, const Value& value, int& planes) {
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int moves = 0; step >= finest && moves < max_pattern_moves; ++moves) {
    const Eigen::Vector3d u = in_plane_axis(best.normal);
    const Eigen::Vector3d w = best.normal.cross(u);
    CriticalPlane next = best;
    for (int d = 0; d < 8; ++d) {
      const double angle = moves * golden + d * 0.25 * std::numbers::pi;
      const Eigen::Vector3d direction = std::cos(angle) * u + std::sin(angle) * w;
      const CriticalPlane trial = value((best.normal + step * direction).normalized());
      ++planes;
      if (trial.value > next.value) next = trial;
    }
    if (next.value > best.value)
      best = next;
    else
      step *= 0.5;
  }
  return best;
}

// The largest value over normals: the grid, then a climb from each of the grid's best local maxima.
template <class Value>
CriticalPlane search_planes(const PlaneSearch& search, const Value& value) {
  std::vector<CriticalPlane> grid;
  for (const Eigen::Vector3d& n : hemisphere_grid(search.coarse_step)) grid.push_back(value(n));
  int planes = static_cast<int>(grid.size());
  std::sort(grid.begin(), grid.end(), [](const auto& a, const auto& b) { return a.value > b.value; });
  if (!search.refine) {
    grid.front().planes = planes;
    return grid.front();
  }
  // The grid's local maxima: no higher grid normal within 1.05 grid steps (the grid is sorted).
  std::vector<CriticalPlane> starts;
  const double near = std::cos(std::min(1.05 * search.coarse_step, 0.5 * std::numbers::pi));
  for (auto p = grid.begin();
       p != grid.end() && static_cast<int>(starts.size()) < std::max(1, search.candidates); ++p) {
    const bool higher_near =
        std::any_of(grid.begin(), p, [&](const auto& q) { return std::abs(q.normal.dot(p->normal)) > near; });
    if (!higher_near) starts.push_back(*p);
  }
  CriticalPlane best = starts.front();
  for (const CriticalPlane& s : starts) {
    const CriticalPlane top = climb(s, 0.5 * search.coarse_step, search.finest_step, value, planes);
    if (top.value > best.value) best = top;
  }
  best.planes = planes;
  return best;
}

std::vector<Eigen::Matrix3d> tensors_of(const StressHistory& history) {
  if (history.rows() == 0) throw std::invalid_argument("fatigue: a history of no steps");
  std::vector<Eigen::Matrix3d> out;
  for (Eigen::Index t = 0; t < history.rows(); ++t) out.push_back(tensor(history, t));
  return out;
}

}  // namespace

CriticalPlane findley(const StressHistory& history, const FatigueLimits& limits, const PlaneSearch& search) {
  check_fatigue_limits(FatigueCriterion::findley, limits);
  const double s = limits.sigma_w, t = limits.tau_w;
  const double k = (2.0 * t - s) / (2.0 * std::sqrt(t * (s - t)));
  const double limit = t * std::sqrt(1.0 + k * k);
  const std::vector<Eigen::Matrix3d> tensors = tensors_of(history);
  return search_planes(search, [&](const Eigen::Vector3d& n) {
    CriticalPlane p = plane_stresses(tensors, n);
    p.value = (p.shear_amplitude + k * p.normal_max) / limit;
    return p;
  });
}

CriticalPlane smith_watson_topper(const StressHistory& history, const FatigueLimits& limits,
                                  const PlaneSearch& search) {
  check_fatigue_limits(FatigueCriterion::swt, limits);
  const std::vector<Eigen::Matrix3d> tensors = tensors_of(history);
  return search_planes(search, [&](const Eigen::Vector3d& n) {
    CriticalPlane p = plane_stresses(tensors, n);
    p.value = p.normal_max > 0.0 ? std::sqrt(p.normal_max * p.normal_amplitude) / limits.sigma_w : 0.0;
    return p;
  });
}

}  // namespace torslip
