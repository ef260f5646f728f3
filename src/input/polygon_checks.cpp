// A polygon region's vertices checked for a simple polygon of non-zero area (polygon_checks.hpp).
#include "polygon_checks.hpp"

#include <algorithm>
#include <cmath>

namespace torslip::input {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// c lies on the closed segment ab, given that the three are collinear.
bool within(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
}

// Closed segments pq and uv share at least one point.
bool segments_meet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& u,
                   const Eigen::Vector2d& v) {
  const double d1 = cross(u, v, p), d2 = cross(u, v, q);
  const double d3 = cross(p, q, u), d4 = cross(p, q, v);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && within(u, v, p)) || (d2 == 0 && within(u, v, q)) || (d3 == 0 && within(p, q, u)) ||
         (d4 == 0 && within(p, q, v));
}

}  // namespace

void check_polygon(const Reader& r, const Node& list, const std::string& key,
                   const std::vector<Eigen::Vector2d>& v) {
  const std::size_t n = v.size();
  const auto edge = [&](std::size_t i) {
    return "edge " + std::to_string(i) + "-" + std::to_string((i + 1) % n);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i] == v[(i + 1) % n]) {
      r.fail(list[(i + 1) % n], item(key, (i + 1) % n),
             "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
                 " coincide (the polygon closes by itself: do not repeat the first vertex)");
    }
  }
  // All vertices on one line (the fan from vertex 0 spans no area): say so before the edges
  // are found to overlap.
  double fan = 0.0, extent = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    extent = std::max(extent, (v[i] - v[0]).cwiseAbs().maxCoeff());
    if (i + 1 < n) fan += std::abs(cross(v[0], v[i], v[i + 1]));
  }
  if (fan <= 1e-12 * extent * extent) r.fail(list, key, "the polygon has zero area");
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Eigen::Vector2d &p = v[i], &q = v[(i + 1) % n], &u = v[j], &w = v[(j + 1) % n];
      if (j == i + 1 || (i == 0 && j == n - 1)) {
        // Neighbouring edges share one vertex; they may only meet there, so they must not fold
        // back onto each other.
        const Eigen::Vector2d& s = (j == i + 1) ? q : p;
        const Eigen::Vector2d& a = (j == i + 1) ? p : q;
        const Eigen::Vector2d& b = (j == i + 1) ? w : u;
        if (cross(s, a, b) == 0.0 && (a - s).dot(b - s) > 0.0) {
          r.fail(list, key, edge(i) + " and " + edge(j) + " overlap: the polygon must not intersect itself");
        }
      } else if (segments_meet(p, q, u, w)) {
        r.fail(list, key, edge(i) + " and " + edge(j) + " meet: the polygon must not intersect itself");
      }
    }
  }
}

}  // namespace torslip::input
