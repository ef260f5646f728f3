// Contact elements from the regions of the scene (docs/THEORY.md, "Contact grid and cut cells").
// Every cell's part inside a region and the pressure integral over it are computed exactly
// (closed form for polygons, a closed-form split plus an analytic one-dimensional integrand for
// circles and ellipses), so an element's force does not jump as the boundary moves across it.
#include "torslip/geometry/grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "torslip/common/memory.hpp"

namespace torslip {

using Eigen::Vector2d;

HertzSolution hertz_spheres(const BodyConfig& b1, const BodyConfig& b2, double R1, double R2,
                            double P) {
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

std::vector<RegionConfig> contact_regions(const SceneConfig& scene) {
  if (!scene.contact.hertz) return scene.contact.regions;
  const HertzConfig& hz = *scene.contact.hertz;
  if (!(hz.R1 > 0.0) || !(hz.R2 > 0.0))
    throw InputError(hz.mark, "contact.hertz", "the radii R1 and R2 must be positive");
  if (!(hz.P > 0.0)) throw InputError(hz.mark, "contact.hertz", "the load P must be positive");
  if (scene.body1.rigid && scene.body2.rigid)
    throw InputError(scene.body2.mark, "bodies", "both bodies are rigid");
  const HertzSolution s = hertz_spheres(scene.body1, scene.body2, hz.R1, hz.R2, hz.P);
  RegionConfig circle;
  circle.shape = Shape::circle;
  circle.center = Vector2d::Zero();
  circle.radius = s.a;
  circle.pressure.kind = PressureConfig::Kind::hertz;
  circle.pressure.value = s.p0;
  circle.mark = hz.mark;
  return {circle};
}

namespace {

constexpr double kPi = std::numbers::pi;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Box {
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
};

std::string region_key(std::size_t j) { return "contact.regions[" + std::to_string(j) + "]"; }

// The rectangle's corners, counter-clockwise.
std::vector<Vector2d> rectangle_corners(const RegionConfig& r) {
  const double c = std::cos(r.angle), s = std::sin(r.angle);
  const Vector2d e1(c, s), e2(-s, c);
  const double hx = 0.5 * r.size.x(), hy = 0.5 * r.size.y();
  return {r.center - hx * e1 - hy * e2, r.center + hx * e1 - hy * e2,
          r.center + hx * e1 + hy * e2, r.center - hx * e1 + hy * e2};
}

double signed_area(const std::vector<Vector2d>& v) {
  double s = 0.0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) s += cross(v[i], v[(i + 1) % n]);
  return 0.5 * s;
}

// Gauss–Legendre rule on [-1, 1]; the integrand it serves is analytic in a wide strip, so 16
// points reach rounding (docs/THEORY.md).
struct GaussRule {
  std::array<double, 16> x{}, w{};
  GaussRule() {
    const int n = 16;
    for (int i = 0; i < n; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = 0.0;
        for (int k = 1; k <= n; ++k) {
          const double p2 = p1;
          p1 = p0;
          p0 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p2) / k;
        }
        dp = n * (z * p0 - p1) / (z * z - 1.0);
        const double dz = p0 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};
const GaussRule& gauss16() {
  static const GaussRule rule;
  return rule;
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
void add_edge(const Vector2d& p, const Vector2d& q, DiscMoments& m) {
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
  const GaussRule& g = gauss16();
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
        if (r.vertices.size() < 3)
          throw InputError(r.mark, key, "a polygon needs at least three vertices");
        poly_ = r.vertices;
        break;
    }
    if (!poly_.empty()) {
      if (hertz)
        throw InputError(r.mark, key, "Hertz pressure needs a circle or an ellipse");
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
      const std::array<Vector2d, 4> corners = {Vector2d(x1, y1), Vector2d(x2, y1),
                                               Vector2d(x2, y2), Vector2d(x1, y2)};
      std::array<Vector2d, 4> u;
      for (int i = 0; i < 4; ++i) {
        const Vector2d d = corners[i] - r_.center;
        u[i] = Vector2d(d.dot(e1_) / a_, d.dot(e2_) / b_);
      }
      if (outside_unit_disc(u)) return;
      DiscMoments m;
      for (int i = 0; i < 4; ++i) add_edge(u[i], u[(i + 1) % 4], m);
      const double full = (x2 - x1) * (y2 - y1);
      const bool inside = std::all_of(u.begin(), u.end(),
                                      [](const Vector2d& v) { return v.squaredNorm() <= 1.0; });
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
  double a_ = 0, b_ = 0;                    // circle, ellipse: semi-axes
  Vector2d e1_{1.0, 0.0}, e2_{0.0, 1.0};    // ellipse: its axes
  std::vector<Vector2d> poly_;              // rectangle, polygon
  double orientation_ = 1.0;                // sign of the polygon's shoelace area
  Box box_;
  mutable std::vector<Vector2d> scratch_a_, scratch_b_;
};

// A cell's part inside one region.
struct Part {
  long long cell;  // iy * nx + ix
  int region;
  double area, force;
};

// Do regions i and j share area inside the cell? Their parts adding up to more than the cell
// prove it; otherwise look for a point well inside both on a fine sub-lattice of the cell.
bool overlap_in_cell(const RegionGeometry& gi, const RegionGeometry& gj, const Part& pi,
                     const Part& pj, double xc, double yc, double h) {
  const double tol = 1e-9 * h * h;
  if (pi.area + pj.area > h * h + tol) return true;
  const int m = 64;
  const double margin = 1e-9 * h;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      const Vector2d p(xc + h * ((a + 0.5) / m - 0.5), yc + h * ((b + 0.5) / m - 0.5));
      if (gi.depth(p) > margin && gj.depth(p) > margin) return true;
    }
  return false;
}

}  // namespace

ContactGrid build_grid(const std::vector<RegionConfig>& regions, const GridConfig& grid,
                       double default_friction) {
  if (regions.empty()) throw InputError(Mark{}, "contact", "there are no contact regions");
  std::vector<RegionGeometry> geo;
  geo.reserve(regions.size());
  for (std::size_t j = 0; j < regions.size(); ++j) geo.emplace_back(regions[j], j);

  Box all = geo[0].box();
  for (const RegionGeometry& g : geo) {
    all.xmin = std::min(all.xmin, g.box().xmin);
    all.xmax = std::max(all.xmax, g.box().xmax);
    all.ymin = std::min(all.ymin, g.box().ymin);
    all.ymax = std::max(all.ymax, g.box().ymax);
  }
  const double width = all.xmax - all.xmin, height = all.ymax - all.ymin;
  const double extent = std::max(width, height);

  // Cells across an extent; the slack keeps an exact fit from gaining a cell through rounding.
  auto cells_across = [](double length, double h) {
    return std::max(1.0, std::ceil(length / h - 1e-9));
  };
  ContactGrid g;
  double nx, ny;
  if (grid.h > 0.0) {
    g.h = grid.h;
    nx = cells_across(width, g.h);
    ny = cells_across(height, g.h);
  } else if (grid.n > 0) {
    g.h = extent / grid.n;
    nx = width >= height ? grid.n : cells_across(width, g.h);
    ny = width >= height ? cells_across(height, g.h) : grid.n;
  } else {
    throw InputError(grid.mark, "grid", "give the number of elements n or the element side h");
  }
  const double budget = std::ldexp(1.0, 26);
  if (!(nx * ny <= budget)) {
    std::ostringstream msg;
    msg << "the lattice would have " << nx << " x " << ny << " = " << nx * ny
        << " cells, more than the limit of " << budget << "; choose a larger h or a smaller n";
    throw InputError(grid.mark, "grid", msg.str());
  }
  // A run takes about 1 kB per lattice cell (the grid, the FFT operator and the solver's vectors;
  // docs/PERFORMANCE.md, "The cone solver's cost per load step") plus 80 bytes per cell of the
  // padded (2nx × 2ny) transform lattice.
  const std::string shortfall = memory_shortfall(
      {.bytes = nx * ny * 1000.0 + 4.0 * nx * ny * 80.0,
       .what = "the lattice of " + std::to_string(static_cast<long long>(nx)) + " x " +
               std::to_string(static_cast<long long>(ny)) + " cells",
       .detail = "of memory",
       .advice = "choose a larger h or a smaller n"});
  if (!shortfall.empty()) throw InputError(grid.mark, "grid", shortfall);
  g.nx = static_cast<int>(nx);
  g.ny = static_cast<int>(ny);
  const double h = g.h;
  // Centred on the bounding box: a symmetric contact gets a symmetric lattice.
  g.x0 = 0.5 * (all.xmin + all.xmax) - 0.5 * (g.nx - 1) * h;
  g.y0 = 0.5 * (all.ymin + all.ymax) - 0.5 * (g.ny - 1) * h;

  // Parts below this are rounding at an edge that runs along a lattice line.
  const double sliver = 1e-12 * h * h;
  std::vector<Part> parts;
  for (std::size_t j = 0; j < geo.size(); ++j) {
    const Box& b = geo[j].box();
    const int i0 = std::clamp(static_cast<int>(std::floor((b.xmin - g.x0) / h + 0.5)), 0, g.nx - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((b.xmax - g.x0) / h + 0.5)), 0, g.nx - 1);
    const int k0 = std::clamp(static_cast<int>(std::floor((b.ymin - g.y0) / h + 0.5)), 0, g.ny - 1);
    const int k1 = std::clamp(static_cast<int>(std::floor((b.ymax - g.y0) / h + 0.5)), 0, g.ny - 1);
    for (int iy = k0; iy <= k1; ++iy) {
      const double yc = g.y0 + iy * h;
      for (int ix = i0; ix <= i1; ++ix) {
        const double xc = g.x0 + ix * h;
        double area, force;
        geo[j].cell(xc - 0.5 * h, xc + 0.5 * h, yc - 0.5 * h, yc + 0.5 * h, area, force);
        if (area > sliver && force > 0.0)
          parts.push_back({static_cast<long long>(iy) * g.nx + ix, static_cast<int>(j), area, force});
      }
    }
  }
  std::stable_sort(parts.begin(), parts.end(),
                   [](const Part& p, const Part& q) { return p.cell < q.cell; });

  g.region_area.assign(regions.size(), 0.0);
  g.region_load.assign(regions.size(), 0.0);
  struct Element {
    long long cell;
    int region;
    double area, force;
  };
  std::vector<Element> elements;
  for (std::size_t s = 0; s < parts.size();) {
    std::size_t e = s + 1;
    while (e < parts.size() && parts[e].cell == parts[s].cell) ++e;
    const long long cell = parts[s].cell;
    const double xc = g.x0 + static_cast<double>(cell % g.nx) * h;
    const double yc = g.y0 + static_cast<double>(cell / g.nx) * h;
    // A cell shared by regions that only touch becomes one element of the region holding the
    // larger part; regions that share area are an input error.
    Element el{cell, parts[s].region, 0.0, 0.0};
    double largest = 0.0;
    for (std::size_t i = s; i < e; ++i) {
      for (std::size_t k = s; k < i; ++k)
        if (overlap_in_cell(geo[parts[k].region], geo[parts[i].region], parts[k], parts[i], xc,
                            yc, h)) {
          const int jk = parts[k].region, ji = parts[i].region;
          throw InputError(regions[ji].mark, region_key(ji),
                           "the regions contact.regions[" + std::to_string(jk) + "] and " +
                               region_key(ji) + " overlap");
        }
      el.area += parts[i].area;
      el.force += parts[i].force;
      if (parts[i].area > largest) {
        largest = parts[i].area;
        el.region = parts[i].region;
      }
      g.region_area[parts[i].region] += parts[i].area;
      g.region_load[parts[i].region] += parts[i].force;
    }
    elements.push_back(el);
    s = e;
  }
  if (elements.empty())
    throw InputError(regions[0].mark, "contact", "no lattice cell carries a normal force");

  const int N = static_cast<int>(elements.size());
  g.ix.resize(N);
  g.iy.resize(N);
  g.x.resize(N);
  g.y.resize(N);
  g.area.resize(N);
  g.P.resize(N);
  g.pressure.resize(N);
  g.friction.resize(N);
  g.region.resize(N);
  for (int k = 0; k < N; ++k) {
    const Element& el = elements[k];
    g.ix[k] = static_cast<int>(el.cell % g.nx);
    g.iy[k] = static_cast<int>(el.cell / g.nx);
    g.x[k] = g.x0 + g.ix[k] * h;
    g.y[k] = g.y0 + g.iy[k] * h;
    g.area[k] = el.area;
    g.P[k] = el.force;
    g.pressure[k] = el.force / el.area;
    g.friction[k] = regions[el.region].friction.value_or(default_friction);
    g.region[k] = el.region;
  }
  return g;
}

ContactGrid build_grid(const SceneConfig& scene) {
  return build_grid(contact_regions(scene), scene.grid, scene.friction.value_or(0.0));
}

}  // namespace torslip
