// `rough:` on a profile body (docs/SCENE.md, "rough"): the reader's checks, the lattice's refusal of
// a cut-off it cannot carry, and /profile/body1/roughness as the generator's surface.
#include <gtest/gtest.h>

#include <cstring>

#include "cli_runner.hpp"
#include "config_fixture.hpp"
#include "hdf5_reading.hpp"
#include "torslip/geometry/rough_surface.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

const std::string kRoughScene = R"(bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  profile:
    body1:
      sphere: {R: 0.025}
      rough: {rms: 1.0e-6, hurst: 0.8, long_wavelength: 5.0e-4, short_wavelength: 1.0e-4, seed: 29}
    body2: {sphere: {R: 0.025}}
    P: 9600.0
grid: {h: 2.5e-05}
history:
  control: moment
  segments:
    - ramp: {to: 0.2, steps: 2}
)";

}  // namespace

using RoughScene = Config;

TEST_F(RoughScene, ReadsTheSpectrumAndRefusesItsBadKeys) {
  const SceneConfig s = parse(kRoughScene);
  ASSERT_TRUE(s.contact.profile && s.contact.profile->body1.rough);
  const RoughSurfaceSpec& r = *s.contact.profile->body1.rough;
  EXPECT_EQ(r.rms, 1.0e-6);
  EXPECT_EQ(r.hurst, 0.8);
  EXPECT_EQ(r.seed, 29u);
  EXPECT_TRUE(r.rolloff);
  EXPECT_FALSE(s.contact.profile->body2.rough);
  EXPECT_FALSE(parse(replaced(kRoughScene, "seed: 29", "seed: 29, rolloff: false"))
                   .contact.profile->body1.rough->rolloff);
  const std::string key = "contact.profile.body1.rough.";
  expect_error(replaced(kRoughScene, "rms: 1.0e-6", "rms: -1.0e-6"), "scene.yaml:9:20", key + "rms");
  expect_error(replaced(kRoughScene, "hurst: 0.8", "hurst: 1.2"), "scene.yaml:9:35", key + "hurst", "Hurst");
  expect_error(replaced(kRoughScene, "short_wavelength: 1.0e-4", "short_wavelength: 6.0e-4"),
               "scene.yaml:9:83", key + "short_wavelength", "below long_wavelength");
  expect_error(replaced(kRoughScene, "seed: 29", "seed: 2.5"), "scene.yaml:9:97", key + "seed");
  expect_error(replaced(kRoughScene, "seed: 29", "seed: 29, rolloff: maybe"), "scene.yaml:9:110",
               key + "rolloff");
  expect_error(replaced(kRoughScene, "seed: 29", "seed: 29, rms_slope: 0.1"), "scene.yaml:9:101",
               key + "rms_slope");
}

TEST(RoughSceneRun, RefusesACutOffBelowTwoCells) {
  const auto dir = temp_dir("rough", "cutoff");
  const std::string cfg =
      write_file(dir / "scene.yaml", replaced(kRoughScene, "grid: {h: 2.5e-05}", "grid: {h: 6.0e-05}"));
  const CommandResult r =
      capture(std::string(TORSLIP_BINARY) + " run " + cfg + " -o " + (dir / "o.h5").string() + " --csv " +
              (dir / "o.csv").string() + " --quiet 2>&1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("scene.yaml:9:83"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("contact.profile.body1.rough.short_wavelength"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("h <= 5e-05"), std::string::npos) << r.output;
}

// The run file's roughness is the generator's surface on the run's lattice, bit for bit.
TEST(RoughSceneRun, StoresTheGeneratorsRoughness) {
  const auto dir = temp_dir("rough", "stored");
  const std::string cfg = write_file(dir / "scene.yaml", kRoughScene);
  const std::string h5 = (dir / "o.h5").string();
  const CommandResult r = capture(std::string(TORSLIP_BINARY) + " run " + cfg + " -o " + h5 + " --csv " +
                                  (dir / "o.csv").string() + " --quiet 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  File f(h5);
  const std::string set = "/profile/body1/roughness";
  ASSERT_TRUE(f.exists(set));
  EXPECT_FALSE(f.exists("/profile/body2"));
  EXPECT_FALSE(f.exists("/reference"));  // a rough sphere is not Hertz's: no Lubkin reference
  const std::vector<hsize_t> d = dims(f.id, set);
  ASSERT_EQ(d.size(), 2u);
  const std::vector<double> stored = read_f64(f.id, set);
  const double h = number_attribute(f.id, set, "h");
  EXPECT_EQ(h, 2.5e-5);
  const RoughSurfaceSpec spec{
      .rms = 1.0e-6, .hurst = 0.8, .long_wavelength = 5.0e-4, .short_wavelength = 1.0e-4, .seed = 29};
  const Eigen::VectorXd z = rough_surface(spec, static_cast<int>(d[1]), static_cast<int>(d[0]), h);
  ASSERT_EQ(stored.size(), static_cast<std::size_t>(z.size()));
  EXPECT_EQ(std::memcmp(stored.data(), z.data(), sizeof(double) * z.size()), 0);
  EXPECT_GT(d[0] * d[1], 1000u);  // a lattice, not a handful of cells
}
