// Profile contacts at their extremes: a load that one element would carry, a height map with a
// spike, a nearly conformal ball in a cup, a modulus ratio of 10⁶. None gives a NaN or a silent
// wrong answer: each is refused with the reason, or solved to its residual and its closed form.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "torslip/input/scene.hpp"
#include "torslip/normal/profile_contact.hpp"
#include "torslip/reference/normal_contact.hpp"

using namespace torslip;

namespace {

namespace fs = std::filesystem;

std::string scene_text(const std::string& bodies, const std::string& body1, const std::string& body2,
                       double P, const std::string& grid) {
  std::ostringstream t;
  t.precision(17);
  t << "bodies:\n"
    << bodies << "friction: 0.1\ncontact:\n  profile:\n    body1: " << body1 << "\n    body2: " << body2
    << "\n    P: " << P << "\ngrid: " << grid
    << "\nhistory:\n  control: moment\n  segments:\n    - hold: {steps: 1}\n";
  return t.str();
}

const std::string kSteel = "  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\n";
const double kEstar = 207.0e9 / (2.0 * (1.0 - 0.09));

// Every cell's pressure and gap finite (or the gap +inf beyond a sharp edge), the load carried.
void expect_sound(const ProfileContact& pc, double P) {
  EXPECT_TRUE(pc.normal.converged);
  EXPECT_TRUE(pc.normal.pressure.allFinite());
  EXPECT_GE(pc.normal.pressure.minCoeff(), 0.0);
  EXPECT_TRUE(std::isfinite(pc.normal.approach));
  EXPECT_NEAR(pc.grid.P.sum(), P, 1e-9 * P);
  EXPECT_LE(pc.normal.residual.max(), 1e-10);
}

// A temporary folder for the height maps.
struct Folder {
  fs::path dir = fs::temp_directory_path() / ("torslip_extreme_profiles_" + std::to_string(::getpid()));
  Folder() { fs::create_directories(dir); }
  ~Folder() { fs::remove_all(dir); }
};

}  // namespace

TEST(ExtremeProfiles, LoadThatOneElementWouldCarryIsRefused) {
  // a ≈ 0.9 µm under 1 µN, against 50 µm elements: refused with the h that resolves it.
  const SceneConfig s =
      parse_scene(scene_text(kSteel, "{sphere: {R: 0.1}}", "{flat: {}}", 1e-6, "{h: 5.0e-5}"), "tiny.yaml");
  try {
    profile_contact(s);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "grid") << e.what();
    EXPECT_NE(std::string(e.what()).find("h <= "), std::string::npos) << e.what();
  }
}

TEST(ExtremeProfiles, ContactOfTwoByTwoElementsIsRefused) {
  // The same load in a window of 20 × 20 elements: the contact falls on the 4 cells at the origin,
  // which say nothing of its size; refused with the h that resolves it.
  std::string text = scene_text(kSteel, "{sphere: {R: 0.1}}", "{flat: {}}", 1e-6, "{h: 5.0e-5}");
  text.replace(text.find("\ngrid:"), 0, "\n    window: {size: [0.001, 0.001]}");
  try {
    profile_contact(parse_scene(text, "tiny.yaml"));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "grid") << e.what();
    EXPECT_NE(std::string(e.what()).find("(2 x 2 across)"), std::string::npos) << e.what();
  }
}

TEST(ExtremeProfiles, HeightMapWithASpike) {
  // A 1 µm spike, one map point high, in the middle of a sphere's contact: the spike carries a
  // pressure peak, the solve stays sound and the load is carried.
  Folder f;
  std::ofstream(f.dir / "spike.csv") << "0,0,0\n0,1e-6,0\n0,0,0\n";
  const SceneConfig s = parse_scene(
      scene_text(kSteel, "{sphere: {R: 0.1}}", "{flat: {}, height_map: {file: spike.csv, spacing: 1.0e-4}}",
                 1516.4835, "{h: 2.5e-5}"),
      "spike.yaml", f.dir.string());
  const ProfileContact pc = profile_contact(s);
  expect_sound(pc, 1516.4835);
  const reference::HertzEllipse hz = reference::hertz_ellipse(5.0, 5.0, 1516.4835, kEstar);
  EXPECT_GT(pc.normal.pressure.maxCoeff(), 1.5 * hz.p0) << "the spike's peak";
}

TEST(ExtremeProfiles, NearlyConformalBallInACup) {
  // A ball R1 = 25 mm in a cup of radius 1.01 R1 (a height map bulging towards the ball): Hertz's
  // contact of the effective radius 1/(1/R1 − 1/R_cup) = 101 R1.
  Folder f;
  const double R1 = 0.025, Rcup = 1.01 * R1, spacing = 1e-4;
  const int n = 301;
  std::ofstream cup(f.dir / "cup.csv");
  cup.precision(17);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i - 0.5 * (n - 1)) * spacing, y = (j - 0.5 * (n - 1)) * spacing;
      cup << (x * x + y * y) / (2.0 * Rcup) << (i + 1 < n ? "," : "\n");
    }
  cup.close();
  const double P = 9600.0;
  const SceneConfig s =
      parse_scene(scene_text(kSteel, "{sphere: {R: 0.025}}",
                             "{flat: {}, height_map: {file: cup.csv, spacing: 1.0e-4}}", P, "{n: 60}"),
                  "cup.yaml", f.dir.string());
  const ProfileContact pc = profile_contact(s);
  expect_sound(pc, P);
  const double Reff = 1.0 / (1.0 / R1 - 1.0 / Rcup);
  const reference::HertzEllipse hz = reference::hertz_ellipse(0.5 / Reff, 0.5 / Reff, P, kEstar);
  EXPECT_LT(std::abs(std::sqrt(pc.normal.contact_area / M_PI) - hz.a), 0.5 * pc.lattice.h);
  EXPECT_NEAR(pc.normal.approach, hz.approach, 0.02 * hz.approach);
}

TEST(ExtremeProfiles, ModulusRatioOfAMillion) {
  // Steel on a body 10⁶ times softer: E* is the soft body's; Hertz's a and approach on the grid.
  const std::string bodies = "  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e3, nu: 0.3}\n";
  const double P = 1e-3, R = 0.1;
  const SceneConfig s =
      parse_scene(scene_text(bodies, "{sphere: {R: 0.1}}", "{flat: {}}", P, "{n: 48}"), "soft.yaml");
  const ProfileContact pc = profile_contact(s);
  expect_sound(pc, P);
  const double Estar = 1.0 / ((1 - 0.09) / 207.0e9 + (1 - 0.09) / 207.0e3);
  EXPECT_NEAR(pc.E_star, Estar, 1e-12 * Estar);
  const reference::HertzEllipse hz = reference::hertz_ellipse(0.5 / R, 0.5 / R, P, Estar);
  EXPECT_LT(std::abs(std::sqrt(pc.normal.contact_area / M_PI) - hz.a), 0.5 * pc.lattice.h);
  EXPECT_NEAR(pc.normal.approach, hz.approach, pc.lattice.h / hz.a * hz.approach);
}
