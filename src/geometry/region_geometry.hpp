// One region of the contact prepared for the cut-cell integrals (docs/THEORY.md, "Contact grid
// and cut cells"): every cell's part inside the region and the pressure integral over it are
// computed exactly (closed form for polygons, a closed-form split plus an analytic
// one-dimensional integrand for circles and ellipses), so an element's force does not jump as the
// boundary moves across it.
//
// All of it is defined here, in the header, so that build_grid's loop over the cells inlines
// RegionGeometry::cell as it did when both lived in one file: the compiler's fused multiply-adds
// then fall where they did, and the elements' areas and forces stay the same to the bit (the
// disc moments cancel large angles, so a changed rounding would show in the last digits).
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "common/quadrature.hpp"
#include "torslip/input/scene.hpp"

namespace torslip::geometry {

using Eigen::Vector2d;

inline double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Box {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
};

// The key path of region j in messages.
inline std::string region_key(std::size_t j) { return "contact.regions[" + std::to_string(j) + "]"; }

// The rectangle's corners, counter-clockwise.
inline std::vector<Vector2d> rectangle_corners(const RegionConfig& r) {
  const double c = std::cos(r.angle), s = std::sin(r.angle);
  const Vector2d e1(c, s), e2(-s, c);
  const double hx = 0.5 * r.size.x(), hy = 0.5 * r.size.y();
  return {r.center - hx * e1 - hy * e2, r.center + hx * e1 - hy * e2, r.center + hx * e1 + hy * e2,
          r.center - hx * e1 + hy * e2};
}

inline double signed_area(const std::vector<Vector2d>& v) {
  double s = 0.0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) s += cross(v[i], v[(i + 1) % n]);
  return 0.5 * s;
}

// Integrals over (unit disc ∩ polygon) of 1 and of sqrt(1 − ρ²).
struct DiscMoments {
  double area = 0.0;
  double cap = 0.0;
};

// Adds the signed contribution of the triangle (origin, p, q). In polar coordinates the triangle
// gives ∫ G(ρ_edge(φ)) dφ with G = ∫_0^min(ρ,1) {1, sqrt(1−s²)} s ds. Where the edge is outside
// the disc, G = {1/2, 1/3}: the swept angle. Where it is inside, dφ = cross(p,q)/ρ² dt and
// G/ρ² = {1/2, (u + 1/(1+u))/3} with u = sqrt(1 − ρ²); substituting t = m + w sin θ makes
// u = L w cos θ, and the integrand is analytic.
inline void add_edge(const Vector2d& p, const Vector2d& q, DiscMoments& m) {
  const Vector2d d = q - p;
  const double L2 = d.squaredNorm();
  if (L2 == 0.0) return;
  auto sweep = [&m](const Vector2d& a, const Vector2d& b) {
    const double phi = std::atan2(cross(a, b), a.dot(b));
    m.area += phi / 2.0;
    m.cap += phi / 3.0;
  };
  const double pd = p.dot(d);
  const double disc = pd * pd - L2 * (p.squaredNorm() - 1.0);
  if (disc <= 0.0) {
    sweep(p, q);
    return;
  }
  const double sq = std::sqrt(disc);
  const double t1 = (-pd - sq) / L2, t2 = (-pd + sq) / L2;
  const double ta = std::max(0.0, t1), tb = std::min(1.0, t2);
  if (!(ta < tb)) {
    sweep(p, q);
    return;
  }
  if (ta > 0.0) sweep(p, p + ta * d);
  if (tb < 1.0) sweep(p + tb * d, q);
  const double cpq = cross(p, q);
  m.area += 0.5 * (tb - ta) * cpq;
  const double mid = 0.5 * (t1 + t2), w = 0.5 * (t2 - t1), k = std::sqrt(L2) * w;
  const double tha = std::asin(std::clamp((ta - mid) / w, -1.0, 1.0));
  const double thb = std::asin(std::clamp((tb - mid) / w, -1.0, 1.0));
  const double hc = 0.5 * (thb - tha), hm = 0.5 * (thb + tha);
  // Gauss–Legendre: the integrand is analytic in a wide strip, so 16 points reach rounding
  // (docs/THEORY.md).
  const quadrature::GaussLegendre<16>& g = quadrature::gauss_legendre<16>();
  double s = 0.0;
  for (int i = 0; i < 16; ++i) {
    const double c = std::cos(hm + hc * g.x[i]);
    s += g.w[i] * (k * c * c + c / (1.0 + k * c));
  }
  m.cap += cpq * w * hc * s / 3.0;
}

// Sutherland–Hodgman: the polygon clipped by one side of an axis-parallel line. The clip window
// is convex, so the shoelace area of the result is that of the intersection even for a concave
// polygon (the bridges along the clip line have no area).
template <int axis, bool keep_below>
void clip(const std::vector<Vector2d>& in, double c, std::vector<Vector2d>& out) {
  out.clear();
  const std::size_t n = in.size();
  if (n == 0) return;
  auto inside = [c](const Vector2d& v) { return keep_below ? v[axis] <= c : v[axis] >= c; };
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d& a = in[i];
    const Vector2d& b = in[(i + 1) % n];
    const bool ia = inside(a), ib = inside(b);
    if (ia) out.push_back(a);
    if (ia != ib) {
      const double t = (c - a[axis]) / (b[axis] - a[axis]);
      Vector2d v = a + t * (b - a);
      v[axis] = c;
      out.push_back(v);
    }
  }
}

// One region, prepared for the cell integrals.
class RegionGeometry {
 public:
  RegionGeometry(const RegionConfig& r, std::size_t index) : r_(r) {
    const std::string key = region_key(index);
    const bool hertz = r.pressure.kind == PressureConfig::Kind::hertz;
    if (!(r.pressure.value >= 0.0) || !std::isfinite(r.pressure.value))
      throw InputError(r.mark, key, "the pressure must be finite and not negative");
    switch (r.shape) {
      case Shape::circle:
        if (!(r.radius > 0.0)) throw InputError(r.mark, key, "the radius must be positive");
        a_ = b_ = r.radius;
        break;
      case Shape::ellipse:
        if (!(r.semi_axes.x() > 0.0) || !(r.semi_axes.y() > 0.0))
          throw InputError(r.mark, key, "the semi-axes must be positive");
        a_ = r.semi_axes.x();
        b_ = r.semi_axes.y();
        e1_ = Vector2d(std::cos(r.angle), std::sin(r.angle));
        e2_ = Vector2d(-e1_.y(), e1_.x());
        break;
      case Shape::rectangle:
        if (!(r.size.x() > 0.0) || !(r.size.y() > 0.0))
          throw InputError(r.mark, key, "the sides must be positive");
        poly_ = rectangle_corners(r);
        break;
      case Shape::polygon:
        if (r.vertices.size() < 3) throw InputError(r.mark, key, "a polygon needs at least three vertices");
        poly_ = r.vertices;
        break;
    }
    if (!poly_.empty()) {
      if (hertz) throw InputError(r.mark, key, "Hertz pressure needs a circle or an ellipse");
      const double A = signed_area(poly_);
      if (!(std::abs(A) > 0.0)) throw InputError(r.mark, key, "the polygon has no area");
      orientation_ = A > 0.0 ? 1.0 : -1.0;
      box_ = {poly_[0].x(), poly_[0].x(), poly_[0].y(), poly_[0].y()};
      for (const Vector2d& v : poly_) {
        box_.xmin = std::min(box_.xmin, v.x());
        box_.xmax = std::max(box_.xmax, v.x());
        box_.ymin = std::min(box_.ymin, v.y());
        box_.ymax = std::max(box_.ymax, v.y());
      }
    } else {
      // Half-widths of a rotated ellipse's bounding box.
      const double wx = std::hypot(a_ * e1_.x(), b_ * e2_.x());
      const double wy = std::hypot(a_ * e1_.y(), b_ * e2_.y());
      box_ = {r.center.x() - wx, r.center.x() + wx, r.center.y() - wy, r.center.y() + wy};
    }
  }

  const Box& box() const { return box_; }

  // Area of the cell's part inside the region and the pressure integrated over it.
  void cell(double x1, double x2, double y1, double y2, double& area, double& force) const {
    area = force = 0.0;
    if (x2 <= box_.xmin || x1 >= box_.xmax || y2 <= box_.ymin || y1 >= box_.ymax) return;
    if (poly_.empty()) {
      // The map to the ellipse's unit disc is affine (rotation, then scaling by 1/a, 1/b), so
      // the cell becomes a parallelogram and areas scale by a b.
      const std::array<Vector2d, 4> corners = {Vector2d(x1, y1), Vector2d(x2, y1), Vector2d(x2, y2),
                                               Vector2d(x1, y2)};
      std::array<Vector2d, 4> u;
      for (int i = 0; i < 4; ++i) {
        const Vector2d d = corners[i] - r_.center;
        u[i] = Vector2d(d.dot(e1_) / a_, d.dot(e2_) / b_);
      }
      if (outside_unit_disc(u)) return;
      DiscMoments m;
      for (int i = 0; i < 4; ++i) add_edge(u[i], u[(i + 1) % 4], m);
      const double full = (x2 - x1) * (y2 - y1);
      const bool inside =
          std::all_of(u.begin(), u.end(), [](const Vector2d& v) { return v.squaredNorm() <= 1.0; });
      area = inside ? full : std::clamp(a_ * b_ * m.area, 0.0, full);
      force = r_.pressure.kind == PressureConfig::Kind::hertz
                  ? r_.pressure.value * a_ * b_ * std::max(0.0, m.cap)
                  : r_.pressure.value * area;
      return;
    }
    std::vector<Vector2d>& s = scratch_a_;
    std::vector<Vector2d>& t = scratch_b_;
    clip<0, false>(poly_, x1, s);
    clip<0, true>(s, x2, t);
    clip<1, false>(t, y1, s);
    clip<1, true>(s, y2, t);
    if (t.size() < 3) return;
    area = std::max(0.0, orientation_ * signed_area(t));
    force = r_.pressure.value * area;
  }

  // A lower bound of the distance from p to the boundary, positive inside, negative outside.
  double depth(const Vector2d& p) const {
    switch (r_.shape) {
      case Shape::circle:
        return r_.radius - (p - r_.center).norm();
      case Shape::ellipse: {
        // p lies on the boundary of the ellipse scaled by ρ about its centre; the ball of
        // radius (1 − ρ) min(a, b) around it stays inside the ellipse (convexity).
        const Vector2d d = p - r_.center;
        const double rho = std::hypot(d.dot(e1_) / a_, d.dot(e2_) / b_);
        return (1.0 - rho) * std::min(a_, b_);
      }
      case Shape::rectangle:
      case Shape::polygon: {
        double dist = std::numeric_limits<double>::infinity();
        bool in = false;
        for (std::size_t i = 0, n = poly_.size(); i < n; ++i) {
          const Vector2d& a = poly_[i];
          const Vector2d& b = poly_[(i + 1) % n];
          if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double xc = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < xc) in = !in;  // even-odd rule
          }
          const Vector2d ab = b - a;
          const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
          dist = std::min(dist, (p - a - t * ab).norm());
        }
        return in ? dist : -dist;
      }
    }
    return -1.0;
  }

 private:
  // True when the parallelogram u does not reach the open unit disc.
  static bool outside_unit_disc(const std::array<Vector2d, 4>& u) {
    bool origin_inside = true;
    double dmin = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i) {
      const Vector2d& a = u[i];
      const Vector2d& b = u[(i + 1) % 4];
      if (cross(a, b) < 0.0) origin_inside = false;  // the corners run counter-clockwise
      const Vector2d ab = b - a;
      const double t = std::clamp(-a.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      dmin = std::min(dmin, (a + t * ab).norm());
    }
    return !origin_inside && dmin >= 1.0;
  }

  const RegionConfig& r_;
  double a_ = 0, b_ = 0;                  // circle, ellipse: semi-axes
  Vector2d e1_{1.0, 0.0}, e2_{0.0, 1.0};  // ellipse: its axes
  std::vector<Vector2d> poly_;            // rectangle, polygon
  double orientation_ = 1.0;              // sign of the polygon's shoelace area
  Box box_;
  mutable std::vector<Vector2d> scratch_a_, scratch_b_;
};

}  // namespace torslip::geometry
