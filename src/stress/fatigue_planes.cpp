// The critical-plane criteria, Findley and Smith-Watson-Topper: the stresses of a history on a
// plane of normal n, and the search over normals for the plane where the criterion is largest.
// docs/THEORY.md, "Fatigue criteria".
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "torslip/stress/fatigue.hpp"

namespace torslip {

namespace {

constexpr int max_pattern_moves = 100000;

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

// The stresses of the history on the plane of unit normal n.
CriticalPlane plane_stresses(const std::vector<Eigen::Matrix3d>& tensors, const Eigen::Vector3d& n) {
  const Eigen::Vector3d e1 = in_plane_axis(n);
  const Eigen::Vector3d e2 = n.cross(e1);
  const auto steps = static_cast<Eigen::Index>(tensors.size());
  Eigen::MatrixXd shear(2, steps);
  Eigen::VectorXd normal(steps);
  for (Eigen::Index t = 0; t < steps; ++t) {
    const Eigen::Vector3d traction = tensors[static_cast<size_t>(t)] * n;
    normal(t) = n.dot(traction);
    shear(0, t) = e1.dot(traction);
    shear(1, t) = e2.dot(traction);
  }
  CriticalPlane p;
  p.normal = n;
  p.shear_amplitude = minimum_enclosing_ball(shear).radius;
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

// A pattern search on the tangent plane at the current normal: the eight neighbours at angle
// `step`; move to the best if it is better, else halve the step, until it is below `finest`.
template <class Value>
CriticalPlane climb(CriticalPlane best, double step, double finest, const Value& value, int& planes) {
  for (int moves = 0; step >= finest && moves < max_pattern_moves; ++moves) {
    const Eigen::Vector3d e1 = in_plane_axis(best.normal);
    const Eigen::Vector3d e2 = best.normal.cross(e1);
    CriticalPlane next = best;
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b) {
        if (a == 0 && b == 0) continue;
        const CriticalPlane trial = value((best.normal + step * (a * e1 + b * e2)).normalized());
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

// The largest value over normals: the grid, then a climb from each of the best grid normals
// that are more than two grid steps apart.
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
  std::vector<CriticalPlane> starts;
  const double apart = std::cos(std::min(2.0 * search.coarse_step, 0.5 * std::numbers::pi));
  for (const CriticalPlane& p : grid) {
    if (static_cast<int>(starts.size()) >= std::max(1, search.candidates)) break;
    const bool near = std::any_of(starts.begin(), starts.end(),
                                  [&](const auto& s) { return std::abs(s.normal.dot(p.normal)) > apart; });
    if (!near) starts.push_back(p);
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
