// What is said of a scene before its first step: a grid that cannot represent the contact is
// refused with the h that would (include/torslip/geometry/grid.hpp), and a legal but doubtful
// scene is warned about on stderr and in the HDF5 `warnings` attribute
// (include/torslip/run/scene_checks.hpp), including the first step beyond the largest moment.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "hdf5_reading.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/history/history.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/reference/scene_reference.hpp"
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

// The sphere pair on n elements across, ramped to `moment` (M_max = 0.524 N*m; at 0.5 N*m its
// slip annulus, 0.6 a wide, is resolved on 8 elements across).
SceneConfig spheres_on_cone(int n, double moment = 0.5) {
  SceneConfig s = fixture_scene("spheres.yaml");
  s.grid.n = n;
  s.solver.method = Method::cone;
  s.history = moments({ramp(moment, 2)});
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
// elements across with a small a/R, loaded to 0.8 M_max (its slip annulus 0.38 a wide, 2.3
// elements), draws no warning at all.
TEST(SceneChecks, PlausibleSceneDrawsNoWarning) {
  SceneConfig s = spheres_on_cone(12);
  SegmentConfig c = cycle(0.02, 1, 40);
  c.mean = 0.4;
  s.history = moments({ramp(0.4, 4), c});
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

namespace {

// The whole number after `after` in `text`, or -1.
int number_after(const std::string& text, const std::string& after) {
  const std::size_t at = text.find(after);
  return at == std::string::npos ? -1 : std::stoi(text.substr(at + after.size()));
}

// The slip-zone warning among a simulation's warnings ("" when there is none).
std::string slip_warning(const Simulation& sim) {
  for (const std::string& w : sim.warnings())
    if (contains(w, "slip annulus")) return w;
  return "";
}

}  // namespace

// At half the largest moment Lubkin's slip annulus is 0.186 a wide, 1.5 elements of 2a/16: warned
// about at `grid`, with the grid.n that puts 2 elements across it (4a/(a - c)), which draws none.
TEST(SceneChecks, NarrowSlipAnnulusIsWarnedAboutWithTheGridThatResolvesIt) {
  const SceneConfig probe = spheres_on_cone(16);
  const SceneReference ref = *contact_reference(probe);
  const double M = 0.5 * ref.max_moment, c = ref.stick_radius(M);
  const int resolving = static_cast<int>(std::ceil(4.0 * ref.a / (ref.a - c)));
  EXPECT_EQ(resolving, 22);  // (a - c)/a = 0.1864 (closed_forms: Lubkin)
  const Simulation coarse(spheres_on_cone(16, M));
  const std::string w = warning_at(coarse.warnings(), "grid");
  EXPECT_TRUE(contains(w, "spheres.yaml:7:7: key 'grid': Lubkin's")) << w;
  EXPECT_TRUE(contains(w, "0.5 M_max")) << w;
  EXPECT_EQ(number_after(w, "(grid.n >= "), resolving) << w;
  EXPECT_EQ(slip_warning(Simulation(spheres_on_cone(resolving, M))), "");
  EXPECT_NE(slip_warning(Simulation(spheres_on_cone(resolving - 1, M))), "");
}

// The ring path counts rings across the annulus (they narrow towards the rim): 10 rings leave the
// annulus of 0.067 M_max (0.02 a) under two, the suggested count does not.
TEST(SceneChecks, NarrowSlipAnnulusInRingsNamesTheRings) {
  const auto rings_scene = [](int rings) {
    return parse_scene(spheres_text(12, "  control: moment\n  segments:\n    - ramp: {to: 0.035, steps: 2}\n",
                                    "solver: {method: axisym, rings: " + std::to_string(rings) + "}\n"),
                       "rings.yaml");
  };
  const Simulation few(rings_scene(10));
  const std::string w = warning_at(few.warnings(), "solver.rings");
  EXPECT_TRUE(contains(w, "rings.yaml:12:")) << w;
  EXPECT_TRUE(contains(w, "key 'solver.rings': Lubkin's")) << w;
  const int rings = number_after(w, "solver.rings >= ");
  EXPECT_GT(rings, 10) << w;
  EXPECT_EQ(slip_warning(Simulation(rings_scene(rings))), "");
}

// A tangential force of 0.3 f P leaves Cattaneo's annulus 0.112 a wide (a (1 - 0.7^(1/3))): on 12
// across it is 0.67 elements, warned about with grid.n >= 4a/(a - c) = 36, which draws none.
TEST(SceneChecks, NarrowCattaneoAnnulusIsWarnedAbout) {
  const auto fx_scene = [](int n) {
    return parse_scene(
        spheres_text(n, "  control: {x: force}\n  segments:\n    - ramp: {to: {Fx: 288.0}, steps: 2}\n",
                     "solver: {method: cone}\n"),
        "fx.yaml");
  };
  const Simulation coarse(fx_scene(12));
  const std::string w = warning_at(coarse.warnings(), "grid");
  EXPECT_TRUE(
      contains(w, "Cattaneo's stick radius at the history's largest tangential force, 288 N = 0.3 f P"))
      << w;
  EXPECT_EQ(number_after(w, "(grid.n >= "), 36) << w;
  EXPECT_EQ(slip_warning(Simulation(fx_scene(36))), "");
}

// A profile contact has no closed form: the coarse estimate (a circle of its area under Hertz
// pressure at the same M/M_max) warns at 0.02 M_max on 40 across, and says it is an estimate.
TEST(SceneChecks, ProfileContactGetsTheCoarseEstimate) {
  SceneConfig s = fixture_scene("profile_every_shape.yaml");
  const double max_moment = Simulation(s).max_moment();
  s.history = moments({ramp(0.02 * max_moment, 2)});
  const std::string w = warning_at(Simulation(s).warnings(), "grid");
  EXPECT_TRUE(contains(w,
                       "a coarse estimate (the stick radius of a circle of the contact's area under Hertz "
                       "pressure at the same M/M_max)"))
      << w;
  EXPECT_TRUE(contains(w, "0.02 M_max")) << w;
}

// docs/SCENE.md's grid advice ("## grid"): Lubkin's annulus width and the n = ceil(4a/(a - c)) that
// puts 2 elements across it at 0.5, 0.2, 0.1 and 0.067 M_max; Cattaneo's at 0.3 and 0.1 f P; and
// the default 100 rings keep 2 rings across Lubkin's annulus at 0.01 M_max.
TEST(SceneChecks, GridAdviceOfTheDocs) {
  const double f = 0.1, P = 1.0, a = 1.0;
  const auto lubkin_width = [&](double share) {
    return a - reference::lubkin_stick_radius(share * reference::lubkin_max_moment(f, P, a), f, P, a);
  };
  const auto across = [](double width) { return static_cast<int>(std::ceil(4.0 / width)); };
  // M/M_max, the width the docs quote (in a) to half a unit of its last digit, n.
  struct Row {
    double share, width, half_unit;
    int n;
  };
  for (const Row& r : {Row{0.5, 0.19, 0.005, 22}, Row{0.2, 0.064, 0.0005, 63}, Row{0.1, 0.031, 0.0005, 131},
                       Row{0.067, 0.020, 0.0005, 198}}) {
    EXPECT_NEAR(lubkin_width(r.share), r.width, r.half_unit) << r.share;
    EXPECT_EQ(across(lubkin_width(r.share)), r.n) << r.share;
  }
  const auto cattaneo_width = [&](double share) {
    return a - reference::cattaneo_stick_radius(share * f * P, f, P, a);
  };
  EXPECT_NEAR(cattaneo_width(0.3), 0.11, 0.005);
  EXPECT_EQ(across(cattaneo_width(0.3)), 36);
  EXPECT_NEAR(cattaneo_width(0.1), 0.035, 0.0005);
  EXPECT_EQ(across(cattaneo_width(0.1)), 116);
  const auto rings_scene = [](double M) {
    return parse_scene(
        spheres_text(
            12, "  control: moment\n  segments:\n    - ramp: {to: " + std::to_string(M) + ", steps: 2}\n",
            "solver: {method: axisym}\n"),
        "rings.yaml");
  };
  const double max_moment = contact_reference(rings_scene(0.1))->max_moment;
  EXPECT_EQ(slip_warning(Simulation(rings_scene(0.0105 * max_moment))), "");
  EXPECT_NE(slip_warning(Simulation(rings_scene(0.0085 * max_moment))), "");
}

// The program says it on stderr and in the file's `warnings` attribute: configs/small_amplitude.yaml
// (0.067 M_max on 16 across) names grid.n >= 198.
TEST(SceneChecks, SlipZoneWarningInTheLogAndTheFile) {
  const fs::path d = temp_dir("scene_checks", "small_amplitude");
  const CommandResult r = capture(std::string(TORSLIP_BINARY) + " run " + TORSLIP_SOURCE_DIR +
                                  "/configs/small_amplitude.yaml -o " + (d / "r.h5").string() + " --csv " +
                                  (d / "r.csv").string() + " --quiet 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "torslip: warning: ")) << r.output;
  EXPECT_TRUE(contains(r.output, "(grid.n >= 198) resolves it")) << r.output;
  File f((d / "r.h5").string());
  const std::string attr = string_attribute(f.id, "/", "warnings");
  EXPECT_TRUE(contains(attr, "small_amplitude.yaml:8:7: key 'grid': Lubkin's")) << attr;
  EXPECT_TRUE(contains(attr, "(grid.n >= 198) resolves it")) << attr;
}

// Under displacement control the same annulus comes from Cattaneo's displacement: dx at 0.3 f P
// (3 f P S/(16 a) (1 - 0.7^(2/3)), 0.212 of the sliding displacement) leaves 0.112 a, warned about
// on 12 across with grid.n >= 36.
TEST(SceneChecks, NarrowCattaneoAnnulusUnderDisplacementControl) {
  const SceneReference ref = *contact_reference(spheres_on_cone(12));
  const BodyConfig steel = fixture_scene("spheres.yaml").body1;
  const double S =
      reference::tangential_compliance(steel.shear_modulus(), steel.nu, steel.shear_modulus(), steel.nu);
  const double dx = reference::cattaneo_displacement(0.3 * ref.f * ref.P, ref.f, ref.P, ref.a, S);
  const auto dx_scene = [&](int n) {
    std::ostringstream h;
    h.precision(17);
    h << "  control: {x: displacement}\n  segments:\n    - ramp: {to: {dx: " << dx << "}, steps: 2}\n";
    return parse_scene(spheres_text(n, h.str(), "solver: {method: cone}\n"), "dx.yaml");
  };
  const std::string w = warning_at(Simulation(dx_scene(12)).warnings(), "grid");
  EXPECT_TRUE(contains(w, "Cattaneo's stick radius at the history's largest tangential displacement")) << w;
  EXPECT_TRUE(contains(w, " = 0.212 of the sliding displacement")) << w;  // 1 - 0.7^(2/3)
  EXPECT_EQ(number_after(w, "(grid.n >= "), 36) << w;
  EXPECT_EQ(slip_warning(Simulation(dx_scene(36))), "");
}
