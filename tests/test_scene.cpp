// Hertz theory and the contact grid: element forces, areas, symmetry, cut cells, region errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "adaptive_quadrature.hpp"
#include "fixtures.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/geometry/hertz.hpp"

namespace torslip {
namespace {

constexpr double kPi = std::numbers::pi;

using testing::steel;

RegionConfig circle(double cx, double cy, double r, PressureConfig::Kind kind, double value) {
  RegionConfig g;
  g.shape = Shape::circle;
  g.center = {cx, cy};
  g.radius = r;
  g.pressure = {kind, value};
  return g;
}

RegionConfig ellipse(double cx, double cy, double a, double b, double angle, PressureConfig::Kind kind,
                     double value) {
  RegionConfig g;
  g.shape = Shape::ellipse;
  g.center = {cx, cy};
  g.semi_axes = {a, b};
  g.angle = angle;
  g.pressure = {kind, value};
  return g;
}

RegionConfig rectangle(double cx, double cy, double sx, double sy, double angle, double p) {
  RegionConfig g;
  g.shape = Shape::rectangle;
  g.center = {cx, cy};
  g.size = {sx, sy};
  g.angle = angle;
  g.pressure = {PressureConfig::Kind::uniform, p};
  return g;
}

GridConfig across(int n) {
  GridConfig g;
  g.n = n;
  return g;
}

constexpr auto kHertz = PressureConfig::Kind::hertz;
constexpr auto kUniform = PressureConfig::Kind::uniform;

// ---- Hertz theory ----

TEST(Hertz, SeedPaperFirstExample) {
  const HertzSolution s = hertz_spheres(steel(), steel(), 0.025, 0.025, 9600.0);
  EXPECT_DOUBLE_EQ(s.R, 0.0125);
  EXPECT_NEAR(s.Estar / (207.0e9 / (2.0 * (1.0 - 0.09))), 1.0, 1e-15);
  EXPECT_NEAR(s.a, 0.92494e-3, 0.000005e-3);  // the seed paper's a, 5 digits
  EXPECT_NEAR(s.p0, 5357.8e6, 0.05e6);
  EXPECT_NEAR(s.p0, 3.0 * 9600.0 / (2.0 * kPi * s.a * s.a), 1e-6);
  EXPECT_EQ(s.P, 9600.0);
}

TEST(Hertz, SphereOnFlat) {
  const double inf = std::numeric_limits<double>::infinity();
  // TARGETS.md: R = 100 mm on a steel flat, this load gives a = 1.000 mm.
  const HertzSolution s = hertz_spheres(steel(), steel(), 0.1, inf, 1516.4835);
  EXPECT_DOUBLE_EQ(s.R, 0.1);
  EXPECT_NEAR(s.a, 1.0e-3, 1e-9);
  // A rigid flat contributes nothing to 1/E*.
  BodyConfig rigid;
  rigid.rigid = true;
  const HertzSolution r = hertz_spheres(steel(), rigid, 0.1, inf, 1516.4835);
  EXPECT_NEAR(r.Estar, 207.0e9 / 0.91, 1e-3);
  EXPECT_NEAR(r.a, std::cbrt(3.0 * 1516.4835 * 0.1 * 0.91 / (4.0 * 207.0e9)), 1e-18);
  EXPECT_NEAR(r.a / s.a, std::cbrt(0.5), 1e-15);
}

TEST(Hertz, ContactRegionsMakesOneHertzCircle) {
  SceneConfig scene;
  scene.body1 = scene.body2 = steel();
  HertzConfig hz;
  hz.R1 = hz.R2 = 0.025;
  hz.P = 9600.0;
  hz.mark = {"scene.yaml", 7, 3};
  scene.contact.hertz = hz;
  const auto regions = contact_regions(scene);
  ASSERT_EQ(regions.size(), 1u);
  const HertzSolution s = hertz_spheres(steel(), steel(), 0.025, 0.025, 9600.0);
  EXPECT_EQ(regions[0].shape, Shape::circle);
  EXPECT_EQ(regions[0].center, Eigen::Vector2d::Zero());
  EXPECT_EQ(regions[0].radius, s.a);
  EXPECT_EQ(regions[0].pressure.kind, kHertz);
  EXPECT_EQ(regions[0].pressure.value, s.p0);
  EXPECT_FALSE(regions[0].friction.has_value());
  EXPECT_EQ(regions[0].mark.line, 7);

  SceneConfig plain;
  plain.contact.regions = {circle(0, 0, 1e-3, kUniform, 1e8)};
  plain.contact.regions[0].friction = 0.2;
  const auto same = contact_regions(plain);
  ASSERT_EQ(same.size(), 1u);
  EXPECT_EQ(same[0].radius, 1e-3);
  EXPECT_EQ(*same[0].friction, 0.2);
}

TEST(Hertz, SceneGridUsesGlobalFriction) {
  SceneConfig scene;
  scene.body1 = scene.body2 = steel();
  HertzConfig hz;
  hz.R1 = hz.R2 = 0.025;
  hz.P = 9600.0;
  scene.contact.hertz = hz;
  scene.friction = 0.1;
  scene.grid.n = 20;
  const ContactGrid g = build_grid(scene);
  EXPECT_EQ(g.nx, 20);
  EXPECT_EQ(g.ny, 20);
  EXPECT_NEAR(g.P.sum() / 9600.0, 1.0, 1e-13);
  EXPECT_TRUE((g.friction.array() == 0.1).all());
  EXPECT_TRUE((g.region.array() == 0).all());
}

// ---- Hertz circle on the grid ----

TEST(Grid, HertzCircleTotalsAndSymmetry) {
  const HertzSolution s = hertz_spheres(steel(), steel(), 0.025, 0.025, 9600.0);
  for (int n : {5, 10, 20, 37, 80}) {
    const ContactGrid g = build_grid({circle(0, 0, s.a, kHertz, s.p0)}, across(n), 0.1);
    SCOPED_TRACE(n);
    EXPECT_EQ(g.nx, n);
    EXPECT_EQ(g.ny, n);
    EXPECT_DOUBLE_EQ(g.h, 2.0 * s.a / n);
    EXPECT_NEAR(g.x0, -s.a + 0.5 * g.h, 1e-15 * s.a);
    EXPECT_NEAR(g.y0, -s.a + 0.5 * g.h, 1e-15 * s.a);
    EXPECT_NEAR(g.P.sum() / s.P, 1.0, 1e-12);
    EXPECT_NEAR(g.area.sum() / (kPi * s.a * s.a), 1.0, 1e-12);
    ASSERT_EQ(g.region_load.size(), 1u);
    EXPECT_NEAR(g.region_load[0] / s.P, 1.0, 1e-12);
    EXPECT_NEAR(g.region_area[0] / (kPi * s.a * s.a), 1.0, 1e-12);
    // Centred lattice: the first moments of the load vanish to rounding, and mirrored elements
    // carry the same force.
    EXPECT_LT(std::abs(g.x.dot(g.P)), 1e-14 * s.P * s.a);
    EXPECT_LT(std::abs(g.y.dot(g.P)), 1e-14 * s.P * s.a);
    std::map<std::pair<int, int>, double> force;
    for (int k = 0; k < g.size(); ++k) force[{g.ix[k], g.iy[k]}] = g.P[k];
    for (int k = 0; k < g.size(); ++k) {
      const auto mirror = force.find({n - 1 - g.ix[k], g.iy[k]});
      ASSERT_NE(mirror, force.end());
      EXPECT_NEAR(mirror->second, g.P[k], 1e-12 * s.p0 * g.h * g.h);
      const auto transposed = force.find({g.iy[k], g.ix[k]});
      ASSERT_NE(transposed, force.end());
      EXPECT_NEAR(transposed->second, g.P[k], 1e-12 * s.p0 * g.h * g.h);
    }
    for (int k = 0; k < g.size(); ++k) {
      EXPECT_GT(g.P[k], 0.0);
      EXPECT_GT(g.area[k], 0.0);
      EXPECT_LE(g.area[k], g.h * g.h * (1.0 + 1e-14));
      EXPECT_DOUBLE_EQ(g.pressure[k], g.P[k] / g.area[k]);
      EXPECT_DOUBLE_EQ(g.x[k], g.x0 + g.ix[k] * g.h);
      EXPECT_DOUBLE_EQ(g.y[k], g.y0 + g.iy[k] * g.h);
    }
  }
}

// Independent reference: the pressure of an axis-parallel ellipse (semi-axes a, b) integrated
// over a cell by slices x = const: the inner integral in closed form, the outer one adaptive,
// split where the slice's ends meet the cell's sides (kinks), with x = ∓a ± u² at the ellipse's
// ends (where the slice length is a square root).
double slice_force(double a, double b, bool hertz, double p, double x1, double x2, double y1, double y2) {
  auto slice = [=](double x) {
    if (std::abs(x) >= a) return 0.0;
    const double s = b * std::sqrt(1.0 - (x / a) * (x / a));
    const double lo = std::max(y1, -s), hi = std::min(y2, s);
    if (hi <= lo) return 0.0;
    if (!hertz) return p * (hi - lo);
    auto F = [s](double y) {
      const double t = std::clamp(y / s, -1.0, 1.0);
      return 0.5 * (y * s * std::sqrt(1.0 - t * t) + s * s * std::asin(t));
    };
    return p / b * (F(hi) - F(lo));  // p0 sqrt(1 − x²/a² − y²/b²) = (p0/b) sqrt(s² − y²)
  };
  const double lo = std::max(x1, -a), hi = std::min(x2, a);
  if (hi <= lo) return 0.0;
  std::vector<double> cuts = {lo, hi};
  for (double y : {y1, y2})
    if (std::abs(y) < b)
      for (double sign : {-1.0, 1.0}) {
        const double x = sign * a * std::sqrt(1.0 - (y / b) * (y / b));
        if (x > lo && x < hi) cuts.push_back(x);
      }
  std::sort(cuts.begin(), cuts.end());
  const double tol = 1e-14 * p * (x2 - x1) * (y2 - y1);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double u = cuts[i], v = cuts[i + 1];
    if (u == -a)
      sum +=
          testing::integrate([&](double t) { return 2 * t * slice(-a + t * t); }, 0, std::sqrt(v + a), tol);
    else if (v == a)
      sum += testing::integrate([&](double t) { return 2 * t * slice(a - t * t); }, 0, std::sqrt(a - u), tol);
    else
      sum += testing::integrate(slice, u, v, tol);
  }
  return sum;
}

TEST(Grid, CutCellsMatchIndependentQuadrature) {
  struct Case {
    double a, b;
    bool hertz;
    int n;
  };
  for (const Case& c : {Case{1e-3, 1e-3, true, 12}, Case{1e-3, 1e-3, false, 9}, Case{2e-3, 0.7e-3, true, 15},
                        Case{0.6e-3, 1.3e-3, false, 11}}) {
    const double p = 1e9;
    const RegionConfig r = c.a == c.b ? circle(0, 0, c.a, c.hertz ? kHertz : kUniform, p)
                                      : ellipse(0, 0, c.a, c.b, 0.0, c.hertz ? kHertz : kUniform, p);
    const ContactGrid g = build_grid({r}, across(c.n), 0.1);
    const double h = g.h, full = p * h * h;
    int cut = 0;
    for (int k = 0; k < g.size(); ++k) {
      const double ref =
          slice_force(c.a, c.b, c.hertz, p, g.x[k] - h / 2, g.x[k] + h / 2, g.y[k] - h / 2, g.y[k] + h / 2);
      EXPECT_NEAR(g.P[k], ref, 1e-11 * full) << "element " << k;
      if (g.area[k] < h * h * (1 - 1e-9)) {
        ++cut;
        if (!c.hertz) {
          EXPECT_NEAR(g.area[k], ref / p, 1e-11 * h * h);
        }
      }
    }
    EXPECT_GT(cut, 4);
  }
}

TEST(Grid, RotatedEllipseMatchesSwappedAxes) {
  // An ellipse turned by 90° is the one with its semi-axes swapped: the same cells, same forces.
  const ContactGrid g1 = build_grid({ellipse(0, 0, 1.4e-3, 0.8e-3, kPi / 2, kHertz, 1e9)}, across(17), 0.1);
  const ContactGrid g2 = build_grid({ellipse(0, 0, 0.8e-3, 1.4e-3, 0.0, kHertz, 1e9)}, across(17), 0.1);
  ASSERT_EQ(g1.size(), g2.size());
  for (int k = 0; k < g1.size(); ++k) {
    EXPECT_EQ(g1.ix[k], g2.ix[k]);
    EXPECT_EQ(g1.iy[k], g2.iy[k]);
    EXPECT_NEAR(g1.P[k], g2.P[k], 1e-12 * 1e9 * g1.h * g1.h);
  }
}

TEST(Grid, RegionTotalsForEveryShape) {
  const double p = 7.0e7;
  RegionConfig poly;  // an L, clockwise, off-centre
  poly.shape = Shape::polygon;
  poly.vertices = {{0.0, 0.0},       {0.0, 2e-3},      {0.7e-3, 2e-3},
                   {0.7e-3, 0.6e-3}, {1.5e-3, 0.6e-3}, {1.5e-3, 0.0}};
  for (auto& v : poly.vertices) v += Eigen::Vector2d(0.31e-3, -0.17e-3);
  poly.pressure = {kUniform, p};
  const double poly_area = 2e-3 * 0.7e-3 + 0.8e-3 * 0.6e-3;

  struct Case {
    RegionConfig r;
    double area, load;
  };
  const double a = 1.1e-3, b = 0.45e-3, p0 = 2e9;
  const std::vector<Case> cases = {
      {circle(0.2e-3, -0.3e-3, 0.9e-3, kUniform, p), kPi * 0.81e-6, p * kPi * 0.81e-6},
      {ellipse(-0.1e-3, 0.4e-3, a, b, 0.61, kUniform, p), kPi * a * b, p * kPi * a * b},
      {ellipse(-0.1e-3, 0.4e-3, a, b, 0.61, kHertz, p0), kPi * a * b, 2.0 / 3.0 * kPi * a * b * p0},
      {circle(0.0, 0.0, a, kHertz, p0), kPi * a * a, 2.0 / 3.0 * kPi * a * a * p0},
      {rectangle(0.5e-3, 0.2e-3, 1.5e-3, 0.6e-3, 0.37, p), 0.9e-6, p * 0.9e-6},
      {rectangle(0.0, 0.0, 1.0e-3, 1.0e-3, 0.0, p), 1e-6, p * 1e-6},
      {poly, poly_area, p * poly_area},
  };
  for (std::size_t i = 0; i < cases.size(); ++i)
    for (int n : {7, 20, 53}) {
      SCOPED_TRACE("case " + std::to_string(i) + ", n = " + std::to_string(n));
      const ContactGrid g = build_grid({cases[i].r}, across(n), 0.3);
      EXPECT_NEAR(g.area.sum() / cases[i].area, 1.0, 1e-12);
      EXPECT_NEAR(g.P.sum() / cases[i].load, 1.0, 1e-12);
      EXPECT_NEAR(g.region_load[0] / cases[i].load, 1.0, 1e-12);
      EXPECT_TRUE((g.P.array() > 0.0).all());
    }
}

TEST(Grid, ElementSideFromGridH) {
  GridConfig gc;
  gc.h = 0.3e-3;
  const ContactGrid g = build_grid({rectangle(0.1e-3, 0.0, 2.0e-3, 0.95e-3, 0.0, 1e8)}, gc, 0.1);
  EXPECT_EQ(g.h, 0.3e-3);
  EXPECT_EQ(g.nx, 7);  // ceil(2.0/0.3)
  EXPECT_EQ(g.ny, 4);  // ceil(0.95/0.3)
  EXPECT_NEAR(g.x0 + 0.5 * (g.nx - 1) * g.h, 0.1e-3, 1e-18);
  EXPECT_NEAR(g.y0 + 0.5 * (g.ny - 1) * g.h, 0.0, 1e-18);
  EXPECT_NEAR(g.P.sum() / (1e8 * 2.0e-3 * 0.95e-3), 1.0, 1e-13);
}

TEST(Grid, WideContactTilesItsLargerExtent) {
  // 3 mm × 1 mm: n cells across x exactly, the fewest covering y, centred.
  const ContactGrid g = build_grid({ellipse(0, 0, 1.5e-3, 0.5e-3, 0.0, kHertz, 1e9)}, across(20), 0.1);
  EXPECT_EQ(g.nx, 20);
  EXPECT_EQ(g.ny, 7);  // ceil(1/0.15)
  EXPECT_NEAR(g.x0, -1.5e-3 + 0.5 * g.h, 1e-18);
  EXPECT_NEAR(g.y0, -3.0 * g.h, 1e-18);
  EXPECT_LT(std::abs(g.y.dot(g.P)), 1e-14 * g.P.sum() * 1e-3);
}

// The error of a smooth functional of the grid falls as h² without jumps: the polar moment of
// the load Σ r_k² P_k against ∫ r² p dA. A staircase in the cut cells' forces would show as jumps
// of the scaled error e n² from one n to the next; here its second differences stay tiny.
TEST(Grid, ConvergesSmoothlyWithoutStaircase) {
  const double a = 1e-3, P = 1000.0, p0 = 3 * P / (2 * kPi * a * a), pu = P / (kPi * a * a);
  for (bool hertz : {true, false}) {
    SCOPED_TRACE(hertz ? "hertz" : "uniform");
    std::vector<double> scaled;
    for (int n = 20; n <= 60; ++n) {
      const ContactGrid g =
          build_grid({circle(0, 0, a, hertz ? kHertz : kUniform, hertz ? p0 : pu)}, across(n), 0.1);
      double m = 0.0;
      for (int k = 0; k < g.size(); ++k) m += (g.x[k] * g.x[k] + g.y[k] * g.y[k]) * g.P[k];
      const double exact = hertz ? 4.0 / 15.0 * kPi * p0 * a * a * a * a : 0.5 * P * a * a;
      scaled.push_back((m / exact - 1.0) * n * n);
    }
    for (std::size_t i = 1; i + 1 < scaled.size(); ++i) {
      EXPECT_GT(scaled[i], 0.5);
      EXPECT_LT(scaled[i], 2.0);
      EXPECT_LT(std::abs(scaled[i + 1] - 2 * scaled[i] + scaled[i - 1]), 2e-3) << i;
    }
  }
}

// ---- several regions ----

TEST(Grid, DisconnectedRegionsKeepTheirLoadsAndFriction) {
  // The seed paper's two squares.
  RegionConfig left = rectangle(-0.0225, 0.0, 0.015, 0.015, 0.0, 140.0e6);
  RegionConfig right = rectangle(0.0225, 0.0, 0.015, 0.015, 0.0, 70.0e6);
  left.friction = 0.12;
  const ContactGrid g = build_grid({left, right}, across(20), 0.1);
  EXPECT_EQ(g.nx, 20);
  EXPECT_EQ(g.ny, 5);  // 20 cells across 0.06 m: h = 3 mm, five of them cover 15 mm
  ASSERT_EQ(g.region_load.size(), 2u);
  EXPECT_NEAR(g.region_load[0] / (140.0e6 * 0.015 * 0.015), 1.0, 1e-12);
  EXPECT_NEAR(g.region_load[1] / (70.0e6 * 0.015 * 0.015), 1.0, 1e-12);
  double load[2] = {0, 0};
  for (int k = 0; k < g.size(); ++k) {
    load[g.region[k]] += g.P[k];
    EXPECT_EQ(g.friction[k], g.region[k] == 0 ? 0.12 : 0.1);
    EXPECT_EQ(g.region[k] == 0, g.x[k] < 0.0);
  }
  EXPECT_NEAR(load[0] / g.region_load[0], 1.0, 1e-13);
  EXPECT_NEAR(load[1] / g.region_load[1], 1.0, 1e-13);
}

TEST(Grid, TouchingRegionsAreFine) {
  // Along a lattice line: every cell is in one region.
  {
    const ContactGrid g =
        build_grid({rectangle(-0.5e-3, 0, 1e-3, 1e-3, 0, 1e8), rectangle(0.5e-3, 0, 1e-3, 1e-3, 0, 2e8)},
                   across(10), 0.1);
    EXPECT_EQ(g.size(), 50);
    EXPECT_NEAR(g.P.sum() / (3e8 * 1e-6), 1.0, 1e-13);
    for (int k = 0; k < g.size(); ++k) EXPECT_NEAR(g.pressure[k], g.region[k] == 0 ? 1e8 : 2e8, 1.0);
  }
  // Across cells: the shared cells become one element carrying both parts.
  {
    const double h = 0.2e-3;
    const ContactGrid g = build_grid(
        {rectangle(-0.37e-3, 0, 1.26e-3, 1e-3, 0, 1e8), rectangle(0.63e-3, 0, 0.74e-3, 1e-3, 0, 2e8)},
        across(10), 0.1);
    EXPECT_DOUBLE_EQ(g.h, h);
    EXPECT_NEAR(g.P.sum() / (1e8 * 1.26e-6 + 2e8 * 0.74e-6), 1.0, 1e-13);
    EXPECT_NEAR(g.area.sum() / 2e-6, 1.0, 1e-13);
    EXPECT_NEAR(g.region_area[0] / 1.26e-6, 1.0, 1e-13);
    EXPECT_NEAR(g.region_area[1] / 0.74e-6, 1.0, 1e-13);
    EXPECT_EQ(g.size(), 50);  // no cell twice
  }
  // Two circles touching at one point, a circle in a rectangle's notch... both fine.
  EXPECT_NO_THROW(
      build_grid({circle(-1e-3, 0, 1e-3, kHertz, 1e9), circle(1e-3, 0, 1e-3, kHertz, 1e9)}, across(31), 0.1));
}

TEST(Grid, OverlappingRegionsAreAnInputError) {
  RegionConfig a = circle(-0.4e-3, 0, 0.5e-3, kUniform, 1e8);
  RegionConfig b = circle(0.4e-3, 0, 0.5e-3, kUniform, 1e8);
  b.mark = {"scene.yaml", 12, 7};
  try {
    build_grid({a, b}, across(20), 0.1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "contact.regions[1]");
    EXPECT_EQ(e.mark().line, 12);
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos);
  }
  // A small circle inside a rectangle.
  EXPECT_THROW(build_grid({rectangle(0, 0, 2e-3, 2e-3, 0.2, 1e8), circle(0.1e-3, 0, 0.3e-3, kUniform, 1e8)},
                          across(16), 0.1),
               InputError);
  // An overlap smaller than a cell.
  EXPECT_THROW(
      build_grid({rectangle(-0.5e-3, 0, 1.01e-3, 1e-3, 0, 1e8), rectangle(0.5e-3, 0, 1e-3, 1e-3, 0, 1e8)},
                 across(7), 0.1),
      InputError);
}

TEST(Grid, BadInputIsAnInputError) {
  GridConfig none;
  EXPECT_THROW(build_grid({circle(0, 0, 1e-3, kHertz, 1e9)}, none, 0.1), InputError);
  try {
    build_grid({}, across(10), 0.1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "contact");
  }
  GridConfig tiny;
  tiny.h = 1e-8;
  tiny.mark = {"scene.yaml", 20, 1};
  try {
    build_grid({circle(0, 0, 1e-3, kHertz, 1e9)}, tiny, 0.1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "grid");
    EXPECT_NE(std::string(e.what()).find("lattice"), std::string::npos) << e.what();
  }
  RegionConfig hertz_square = rectangle(0, 0, 1e-3, 1e-3, 0, 1e8);
  hertz_square.pressure.kind = kHertz;
  EXPECT_THROW(build_grid({hertz_square}, across(10), 0.1), InputError);
  EXPECT_THROW(build_grid({circle(0, 0, -1e-3, kHertz, 1e9)}, across(10), 0.1), InputError);
}

}  // namespace
}  // namespace torslip
