// What is said of a scene before its first step: a grid that cannot represent the contact is
// refused with the h that would (include/torslip/geometry/grid.hpp), and a legal but doubtful
// scene is warned about on stderr and in the HDF5 `warnings` attribute
// (include/torslip/run/scene_checks.hpp), including the first step beyond the largest moment.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "hdf5_reading.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/history/history.hpp"
#include "torslip/run/run_scene.hpp"
#include "torslip/run/simulation.hpp"

using namespace torslip;
using namespace torslip::testing;
namespace fs = std::filesystem;

namespace {

// The InputError the grid of `scene` raises; fails the test when there is none.
std::string grid_error(const SceneConfig& scene) {
  try {
    build_grid(scene);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the grid was accepted";
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The warning that names `key` (at most one expected), else "".
std::string warning_at(const std::vector<std::string>& warnings, const std::string& key) {
  std::string found;
  for (const std::string& w : warnings)
    if (contains(w, "key '" + key + "'")) {
      EXPECT_TRUE(found.empty()) << "two warnings at " << key;
      found = w;
    }
  return found;
}

SceneConfig spheres_on_cone(int n) {
  SceneConfig s = fixture_scene("spheres.yaml");
  s.grid.n = n;
  s.solver.method = Method::cone;
  return s;
}

}  // namespace

// Point 1: the small circle would own no element on 6 elements across; the error names it and
// an h at which it keeps elements of its own, with its own friction.
TEST(SceneChecks, SmallRegionWithoutAnElementIsRefusedWithTheResolvingH) {
  SceneConfig s = fixture_scene("two_circles.yaml");
  const std::string e = grid_error(s);
  EXPECT_TRUE(contains(e, "two_circles.yaml:10:7: key 'grid'")) << e;
  EXPECT_TRUE(contains(e, "contact.regions[1] no element of its own")) << e;
  // The smaller side of region 1 is 2e-5 m: 10 elements across it.
  EXPECT_TRUE(contains(e, "h <= 2e-06 m")) << e;

  s.grid.n = 0;
  s.grid.h = 2.0e-6;
  const ContactGrid g = build_grid(s);
  int own = 0;
  for (int k = 0; k < g.size(); ++k)
    if (g.region[k] == 1) {
      ++own;
      EXPECT_EQ(g.friction[k], 0.9);
    }
  // Region 1's area over h², less the cells it shares with its neighbour or its rim.
  EXPECT_GE(own, 50);
  EXPECT_GT(g.region_load[1], 0.0);
}

// The program refuses it with exit 1, before any output is written.
TEST(SceneChecks, SmallRegionSceneExitsWithInputError) {
  const fs::path d = temp_dir("scene_checks", "exit");
  const CommandResult r =
      capture(std::string(TORSLIP_BINARY) + " run " + fixture_path("two_circles.yaml") + " -o " +
              (d / "r.h5").string() + " --csv " + (d / "r.csv").string() + " 2>&1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "h <= 2e-06 m")) << r.output;
  EXPECT_FALSE(fs::exists(d / "r.h5"));
}

// Point 2: the whole contact in one element carries no moment: an input error, not gross slip.
TEST(SceneChecks, ContactOfOneElementIsRefused) {
  SceneConfig s = fixture_scene("two_circles.yaml");
  s.grid.n = 0;
  s.grid.h = 1.0e-3;
  const std::string e = grid_error(s);
  EXPECT_TRUE(contains(e, "key 'grid': grid.h = 0.001 m puts the whole contact")) << e;
  EXPECT_TRUE(contains(e, "into 1 element")) << e;
  // The bounding box is 0.425 mm by 0.4 mm: 10 elements across its smaller side.
  EXPECT_TRUE(contains(e, "h <= 4e-05 m")) << e;
}

// Point 3: moduli in GPa give a/R far above 0.1; the cycle of mean 0 after the ramp to its peak
// drops the moment in one step.
TEST(SceneChecks, ImplausibleSceneIsWarnedAbout) {
  const Simulation sim(fixture_scene("ball_in_gpa.yaml"));
  const std::string size = warning_at(sim.warnings(), "contact.hertz");
  EXPECT_TRUE(contains(size, "ball_in_gpa.yaml:7:10:")) << size;
  EXPECT_TRUE(contains(size, "are the moduli in Pa?")) << size;
  const std::string jump = warning_at(sim.warnings(), "history.segments[1]");
  EXPECT_TRUE(contains(jump, "ball_in_gpa.yaml:13:7:")) << jump;
  EXPECT_TRUE(contains(jump, "jumps from 0.1 to")) << jump;
  EXPECT_EQ(warning_at(sim.warnings(), "history.segments[0]"), "");
}

// A cycle about the value the ramp reached starts smoothly: no jump warning; a sphere on 12
// elements across with a small a/R draws no warning at all.
TEST(SceneChecks, PlausibleSceneDrawsNoWarning) {
  SceneConfig s = spheres_on_cone(12);
  SegmentConfig c = cycle(0.02, 1, 40);
  c.mean = 0.1;
  s.history = moments({ramp(0.1, 4), c});
  const Simulation sim(s);
  EXPECT_TRUE(sim.warnings().empty()) << sim.warnings().front();
}

// Fewer than 10 elements across a region is warned about at `grid`; 10 is not.
TEST(SceneChecks, RegionUnderTenElementsAcrossIsWarnedAbout) {
  const Simulation coarse(spheres_on_cone(8));
  const std::string w = warning_at(coarse.warnings(), "grid");
  EXPECT_TRUE(contains(w, "region 0 is 8 elements across")) << w;
  const Simulation fine(spheres_on_cone(10));
  EXPECT_EQ(warning_at(fine.warnings(), "grid"), "");
}

// Point 4: the first step beyond the largest moment is named before any step is solved; the run
// then stops there with gross slip, its files holding every step before it and the warnings.
TEST(SceneChecks, StepBeyondTheLargestMomentIsNamedAtTheStart) {
  const SceneConfig scene = fixture_scene("ball_in_gpa.yaml");
  std::size_t first = 0;
  double max_moment = 0.0;
  {
    const Simulation sim(scene);
    max_moment = sim.max_moment();
    while (first < sim.targets().size() && std::abs(sim.targets()[first].value) < max_moment) ++first;
    ASSERT_LT(first, sim.targets().size());
    const std::string w = warning_at(sim.warnings(), "history.segments[2]");
    EXPECT_TRUE(contains(w, "ball_in_gpa.yaml:14:7:")) << w;
    EXPECT_TRUE(contains(w, "step " + std::to_string(first) + " (segment 2)")) << w;
    EXPECT_TRUE(contains(w, "history.control: twist")) << w;
  }
  const fs::path d = temp_dir("scene_checks", "capacity");
  RunOptions opt;
  opt.hdf5_path = (d / "r.h5").string();
  opt.csv_path = (d / "r.csv").string();
  opt.quiet = true;
  std::ostringstream log, err;
  EXPECT_EQ(run_scene(scene, opt, log, err), RunStatus::gross_slip);
  // The warning comes first, the stop message after it.
  const std::string e = err.str();
  EXPECT_LT(e.find("warning: " + scene.path + ":14:7"), e.find("gross slip at step " + std::to_string(first)))
      << e;
  File f(opt.hdf5_path);
  EXPECT_EQ(read_f64(f.id, "/series/M").size(), first);
  const std::string attr = string_attribute(f.id, "/", "warnings");
  EXPECT_TRUE(contains(attr, "key 'contact.hertz'")) << attr;
  EXPECT_TRUE(contains(attr, "key 'history.segments[2]'")) << attr;
  EXPECT_EQ(string_attribute(f.id, "/", "status"), "gross_slip");
}
