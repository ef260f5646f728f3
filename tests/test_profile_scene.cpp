// contact.profile: the scene keys and their errors, the bodies' heights, the window's lattice,
// the default window and the refusal of a window that cuts the contact.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "config_fixture.hpp"
#include "torslip/geometry/profile.hpp"
#include "torslip/normal/profile_contact.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

const std::string kProfileScene = fixture_text("profile_every_shape.yaml");

std::string with_body1(const std::string& body) {
  return replaced(kProfileScene, "{ellipsoid: {Rx: 0.02, Ry: 0.05, angle: 0.3}}", body);
}

}  // namespace

TEST_F(Config, ProfileScene) {
  const SceneConfig s = parse(kProfileScene);
  ASSERT_TRUE(s.contact.profile);
  const ProfileConfig& p = *s.contact.profile;
  EXPECT_EQ(p.body1.kind, BodyShapeConfig::Kind::ellipsoid);
  EXPECT_EQ(p.body1.Rx, 0.02);
  EXPECT_EQ(p.body1.Ry, 0.05);
  EXPECT_EQ(p.body1.angle, 0.3);
  EXPECT_EQ(p.body2.kind, BodyShapeConfig::Kind::flat);
  EXPECT_EQ(p.P, 2000.0);
  ASSERT_TRUE(p.window);
  EXPECT_EQ(p.window->x(), 0.004);
  EXPECT_TRUE(s.output.pressure);
  const SceneConfig punch = parse(with_body1("{punch: {radius: 0.001, edge_radius: 0.01}}"));
  EXPECT_EQ(punch.contact.profile->body1.edge_radius, 0.01);
  const SceneConfig roller = parse(with_body1("{cylinder: {R: 0.01, length: 0.002, crown_radius: 0.5}}"));
  EXPECT_EQ(roller.contact.profile->body1.crown_radius, 0.5);
  EXPECT_FALSE(parse(with_body1("{cone: {angle: 0.1}}")).contact.profile->window->isZero());
}

TEST_F(Config, ProfileErrors) {
  expect_error(with_body1("{sphere: {R: -1}}"), "scene.yaml:7:25", "contact.profile.body1.sphere.R",
               "must be > 0");
  expect_error(with_body1("{spere: {R: 1}}"), "scene.yaml:7:13", "contact.profile.body1.spere",
               "did you mean 'sphere'?");
  expect_error(with_body1("{sphere: {R: 1}, flat: {}}"), "scene.yaml:7:29", "contact.profile.body1",
               "give exactly one of");
  expect_error(with_body1("{cone: {angle: 2.0}}"), "scene.yaml:7:27", "contact.profile.body1.cone.angle",
               "below pi/2");
  expect_error(with_body1("{punch: {radius: 0.001, edge_radius: -0.1}}"), "scene.yaml:7:49",
               "contact.profile.body1.punch.edge_radius", "must be >= 0");
  expect_error(with_body1("{flat: {}}"), "scene.yaml:7:5", "contact.profile", "two flat bodies");
  expect_error(replaced(kProfileScene, "[0.004, 0.003]", "[0.004, 0]"), "scene.yaml:10:20",
               "contact.profile.window.size", "must be positive");
  expect_error(replaced(kProfileScene, "  profile:", "  hertz: {R1: 0.01, P: 1}\n  profile:"),
               "scene.yaml:7:3", "contact", "not 'hertz' and 'profile'");
  expect_error(replaced(kProfileScene, "friction: 0.1\n", ""), "scene.yaml:1:1", "friction", "missing key");
  // A profile contact takes the P channel (its normal problem is solved again), a positive load.
  EXPECT_TRUE(parse(replaced(kProfileScene, "{to: 0.05, steps: 2}", "{to: {M: 0.05, P: 3000.0}, steps: 2}"))
                  .history.varying_load);
  expect_error(replaced(kProfileScene, "{to: 0.05, steps: 2}", "{to: {M: 0.05, P: -1.0}, steps: 2}"),
               "scene.yaml:15:31", "history.segments[0].ramp.to.P", "must be positive");
}

TEST(Profile, BodyHeights) {
  const double inf = std::numeric_limits<double>::infinity();
  BodyShapeConfig e;
  e.kind = BodyShapeConfig::Kind::ellipsoid;
  e.Rx = 0.02, e.Ry = 0.05, e.angle = 0.3;
  // Along the axis at `angle`, the curvature 1/Rx.
  EXPECT_NEAR(body_height(e, 1e-3 * std::cos(0.3), 1e-3 * std::sin(0.3)), 1e-6 / 0.04, 1e-18);
  BodyShapeConfig p;
  p.kind = BodyShapeConfig::Kind::punch;
  p.radius = 1e-3, p.edge_radius = 0.01;
  EXPECT_EQ(body_height(p, 0.5e-3, 0.5e-3), 0.0);
  EXPECT_NEAR(body_height(p, 0.0, 1.1e-3), 1e-8 / 0.02, 1e-20);
  p.edge_radius = 0.0;
  EXPECT_EQ(body_height(p, 0.0, 1.1e-3), inf);
  BodyShapeConfig c;
  c.kind = BodyShapeConfig::Kind::cylinder;
  c.R = 0.01, c.length = 2e-3, c.crown_radius = 0.5;
  EXPECT_NEAR(body_height(c, 0.9e-3, 1e-4), 1e-8 / 0.02, 1e-20);
  EXPECT_NEAR(body_height(c, 1.1e-3, 0.0), 1e-8 / 1.0, 1e-20);
  c.crown_radius = 0.0;
  EXPECT_EQ(body_height(c, 1.1e-3, 0.0), inf);
}

TEST(Profile, LatticeCentredOnTheWindow) {
  GridConfig g;
  g.n = 40;
  const WindowLattice L = window_lattice(Eigen::Vector2d(0.004, 0.003), g);
  EXPECT_EQ(L.nx, 40);
  EXPECT_EQ(L.ny, 30);
  EXPECT_NEAR(L.x(0) + L.x(L.nx - 1), 0.0, 1e-18);
  EXPECT_NEAR(L.y(0) + L.y(L.ny - 1), 0.0, 1e-18);
}

TEST_F(Config, DefaultWindowHoldsTheContact) {
  // A Hertz ellipse: the default window holds it with the margin, and not far beyond it.
  SceneConfig s = parse(replaced(kProfileScene, "    window: {size: [0.004, 0.003]}\n", ""));
  const ProfileContact pc = profile_contact(s);
  EXPECT_FALSE(pc.window_given);
  double ex = 0, ey = 0;
  for (int k = 0; k < pc.grid.size(); ++k)
    ex = std::max(ex, std::abs(pc.grid.x[k])), ey = std::max(ey, std::abs(pc.grid.y[k]));
  for (double ratio : {pc.window.x() / (2 * ex), pc.window.y() / (2 * ey)}) {
    EXPECT_GT(ratio, 1.2);
    EXPECT_LT(ratio, 2.5);
  }
}

TEST_F(Config, WindowThatCutsTheContactIsRefused) {
  SceneConfig s = parse(replaced(kProfileScene, "[0.004, 0.003]", "[0.001, 0.001]"));
  try {
    profile_contact(s);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("scene.yaml:10:20:", 0), 0u) << msg;
    EXPECT_NE(msg.find("it must be at least ["), std::string::npos) << msg;
    EXPECT_EQ(e.key(), "contact.profile.window.size");
  }
}

namespace {

// The sphere R = 0.1 m as a measured surface: heights −r²/(2R) on a grid of `spacing`, as CSV
// text, or as a .npy file's bytes.
std::vector<double> sphere_heights(int n, double spacing) {
  std::vector<double> z;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i - 0.5 * (n - 1)) * spacing, y = (j - 0.5 * (n - 1)) * spacing;
      z.push_back(-(x * x + y * y) / 0.2);
    }
  return z;
}

// NumPy's format 1.0 of `z` (stored as given) with the header's shape (rows, columns) and order.
std::string npy_bytes(const std::vector<double>& z, int rows, int columns, bool fortran = false) {
  std::string header = "{'descr': '<f8', 'fortran_order': " + std::string(fortran ? "True" : "False") +
                       ", 'shape': (" + std::to_string(rows) + ", " + std::to_string(columns) + "), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(header.size() % 256);
  out += static_cast<char>(header.size() / 256);
  out += header;
  out.append(reinterpret_cast<const char*>(z.data()), z.size() * sizeof(double));
  return out;
}

}  // namespace

TEST_F(Config, HeightMapOfASphereGivesTheSphere) {
  // The map's spacing is a quarter of the lattice's: bilinear interpolation moves the gap by at
  // most spacing²/(8R), far below the approach a²/R (a/h = 10 here).
  const int n = 161;
  const double spacing = 0.25 * 1e-4;  // the lattice's h = 1.0e-4 below
  const std::vector<double> z = sphere_heights(n, spacing);
  std::ostringstream csv;
  csv.precision(17);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) csv << z[j * n + i] << (i + 1 < n ? "," : "\n");
  write("sphere.csv", "# heights, m\n" + csv.str());
  std::ofstream(dir_ / "sphere.npy", std::ios::binary) << npy_bytes(z, n, n);
  const std::string base = replaced(replaced(kProfileScene, "[0.004, 0.003]", "[0.003, 0.003]"),
                                    "grid: {n: 40}", "grid: {h: 1.0e-4}");
  const ProfileContact shape = profile_contact(
      parse(replaced(base, "{ellipsoid: {Rx: 0.02, Ry: 0.05, angle: 0.3}}", "{sphere: {R: 0.1}}")));
  for (const char* file : {"sphere.csv", "sphere.npy"}) {
    const std::string body = std::string("{flat: {}, height_map: {file: ") + file + ", spacing: 2.5e-5}}";
    const ProfileContact map =
        profile_contact(parse(replaced(base, "{ellipsoid: {Rx: 0.02, Ry: 0.05, angle: 0.3}}", body)));
    EXPECT_EQ(map.grid.size(), shape.grid.size()) << file;
    EXPECT_NEAR(map.normal.approach, shape.normal.approach, 1e-3 * shape.normal.approach) << file;
    EXPECT_NEAR(map.normal.pressure.maxCoeff(), shape.normal.pressure.maxCoeff(),
                1e-3 * shape.normal.pressure.maxCoeff())
        << file;
  }
  write("bad.csv", "0 1\n2\n");
  expect_error(replaced(base, "{ellipsoid: {Rx: 0.02, Ry: 0.05, angle: 0.3}}",
                        "{flat: {}, height_map: {file: bad.csv, spacing: 1e-5}}"),
               (dir_ / "bad.csv").string() + ":2:1", "contact.profile.body1.height_map.file",
               "this row has 1");
}

// A CSV height map's errors name the 1-based column of the bad word, like the scene file's.
TEST_F(Config, HeightMapCsvErrorsNameTheOneBasedColumn) {
  const std::string scene = with_body1("{flat: {}, height_map: {file: bad.csv, spacing: 1e-5}}");
  const std::string where = (dir_ / "bad.csv").string();
  write("bad.csv", "0, 1, 2\n3, x, 5\n");
  expect_error(scene, where + ":2:4", "contact.profile.body1.height_map.file", "holds 'x', not a number");
  write("bad.csv", "0 1 2\n  3 4\n");
  expect_error(scene, where + ":2:3", "contact.profile.body1.height_map.file", "this row has 2 heights");
}

// numpy.save writes a transposed view in Fortran order: the same array z[iy, ix] must come out,
// whichever order the file stores it in.
TEST_F(Config, NpyHeightMapInFortranOrder) {
  const int rows = 3, columns = 4;  // not square, not symmetric: a swapped index shows
  std::vector<double> c_order, f_order(rows * columns);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) c_order.push_back(-1e-6 * (1 + i + 10 * j));
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) f_order[i * rows + j] = c_order[j * columns + i];
  std::ofstream(dir_ / "c.npy", std::ios::binary) << npy_bytes(c_order, rows, columns);
  std::ofstream(dir_ / "f.npy", std::ios::binary) << npy_bytes(f_order, rows, columns, true);
  for (const char* file : {"c.npy", "f.npy"}) {
    const SceneConfig s =
        parse(with_body1(std::string("{flat: {}, height_map: {file: ") + file + ", spacing: 1e-4}}"));
    const HeightMapConfig& hm = *s.contact.profile->body1.height_map;
    EXPECT_EQ(hm.nx, columns) << file;
    EXPECT_EQ(hm.ny, rows) << file;
    EXPECT_EQ(hm.heights, c_order) << file;
  }
}
