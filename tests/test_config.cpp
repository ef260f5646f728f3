// The scene parser: a complete scene reads into the right values, and every kind of bad input is
// an InputError naming file:line:column and the dotted key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>

#include "torslip/input/scene.hpp"

using namespace torslip;
namespace fs = std::filesystem;

namespace {

// Every key of the Hertz form. The error tests below change it one line at a time, so the line
// numbers in their expectations refer to this text.
const std::string kHertzScene = R"(title: Lubkin torsion of two steel spheres
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 2.0e11, nu: 0.28}
friction: 0.1
contact:
  hertz: {R1: 0.025, R2: 0.03, P: 9600.0}
grid: {n: 20}
history:
  control: moment
  segments:
    - ramp: {to: 0.3, steps: 30}
    - hold: {steps: 2}
    - cycle: {amplitude: 0.3, mean: 0.05, cycles: 2, steps_per_cycle: 80, shape: sine}
    - table: {values: [0.1, 0.25, -0.1]}
    - file: {path: histories/measured.csv}
solver: {method: auto, tolerance: 1.0e-10}
output:
  file: outputs/lubkin.h5
  csv: outputs/lubkin.csv
  fields: [traction, state]
)";

// Every shape, both pressures, the rigid counter-body and the additional keys.
const std::string kRegionScene = R"(bodies:
  - {E: 70.0e9, nu: 0.33}
  - rigid
friction: 0.2
contact:
  regions:
    - shape: rectangle
      center: [-0.0225, 0.0]
      size: [0.015, 0.01]
      angle: 0.1
      pressure: {uniform: 140.0e6}
      friction: 0.12
    - shape: circle
      center: [0.0225, 0]
      radius: 0.005
      pressure: {hertz: {p0: 5.31e9}}
    - shape: ellipse
      center: [0.0, 0.03]
      semi_axes: [0.004, 0.002]
      angle: -0.5
      pressure: {uniform: 70.0e6}
    - shape: polygon
      vertices: [[0.0, -0.03], [0.01, -0.03], [0.0, -0.02]]
      pressure: {uniform: 1.0e6}
grid: {h: 1.0e-4}
history:
  control: twist
  segments:
    - repeat:
        times: 2
        segments:
          - ramp: {to: 1.0e-4, steps: 2}
          - hold: {steps: 1}
    - cycle: {amplitude: 2.0e-4, cycles: 3, steps_per_cycle: 8, shape: triangle, growth: 0.5}
solver: {method: paper-lp, tolerance: 1.0e-8, max_iterations: 50, max_bisections: 4}
output:
  fields: []
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test text lacks '" + from + "'");
  return text.replace(at, from.size(), to);
}

class Config : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("torslip_test_config_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "histories");
    write("histories/measured.csv", "# measured moment\n\n0.05\n  -0.02\n1.5e-1\n");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  static SceneConfig parse(const std::string& text) {
    return parse_scene(text, "scene.yaml", dir_.string());
  }
  // The InputError that `text` raises (the test fails if it raises none).
  static InputError error_of(const std::string& text) {
    try {
      parse(text);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError(Mark{}, "", "none");
  }
  // `text` fails at `where` ("file:line:column") on the dotted `key`.
  static void expect_error(const std::string& text, const std::string& where,
                           const std::string& key, const std::string& words = "") {
    const InputError e = error_of(text);
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(where + ":", 0), 0u) << msg;
    // A message names its key unless the whole file is at fault.
    if (!key.empty()) {
      EXPECT_NE(msg.find("key '" + key + "'"), std::string::npos) << msg;
    }
    EXPECT_EQ(e.key(), key) << msg;
    if (!words.empty()) {
      EXPECT_NE(msg.find(words), std::string::npos) << msg;
    }
  }

  static inline fs::path dir_;
};

TEST_F(Config, HertzSceneReadsEveryKey) {
  const SceneConfig s = parse(kHertzScene);
  EXPECT_EQ(s.path, "scene.yaml");
  EXPECT_EQ(s.text, kHertzScene);
  EXPECT_EQ(s.title, "Lubkin torsion of two steel spheres");
  EXPECT_FALSE(s.body1.rigid);
  EXPECT_EQ(s.body1.E, 207.0e9);
  EXPECT_EQ(s.body1.nu, 0.3);
  EXPECT_EQ(s.body2.E, 2.0e11);
  EXPECT_EQ(s.body2.nu, 0.28);
  EXPECT_EQ(s.body1.mark.line, 3);
  EXPECT_EQ(s.body1.mark.column, 5);
  ASSERT_TRUE(s.friction.has_value());
  EXPECT_EQ(*s.friction, 0.1);

  ASSERT_TRUE(s.contact.hertz.has_value());
  EXPECT_TRUE(s.contact.regions.empty());
  EXPECT_EQ(s.contact.hertz->R1, 0.025);
  EXPECT_EQ(s.contact.hertz->R2, 0.03);
  EXPECT_EQ(s.contact.hertz->P, 9600.0);
  EXPECT_EQ(s.contact.hertz->mark.file, "scene.yaml");
  EXPECT_EQ(s.contact.hertz->mark.line, 7);
  EXPECT_EQ(s.contact.hertz->mark.column, 10);

  EXPECT_EQ(s.grid.n, 20);
  EXPECT_EQ(s.grid.h, 0.0);
  EXPECT_EQ(s.grid.mark.line, 8);

  EXPECT_EQ(s.history.control, Control::moment);
  ASSERT_EQ(s.history.segments.size(), 5u);
  const auto& seg = s.history.segments;
  EXPECT_EQ(seg[0].kind, SegmentConfig::Kind::ramp);
  EXPECT_EQ(seg[0].to, 0.3);
  EXPECT_EQ(seg[0].steps, 30);
  EXPECT_EQ(seg[0].mark.line, 12);
  EXPECT_EQ(seg[0].mark.column, 7);
  EXPECT_EQ(seg[1].kind, SegmentConfig::Kind::hold);
  EXPECT_EQ(seg[1].steps, 2);
  EXPECT_EQ(seg[2].kind, SegmentConfig::Kind::cycle);
  EXPECT_EQ(seg[2].amplitude, 0.3);
  EXPECT_EQ(seg[2].mean, 0.05);
  EXPECT_EQ(seg[2].cycles, 2);
  EXPECT_EQ(seg[2].steps_per_cycle, 80);
  EXPECT_EQ(seg[2].shape, SegmentConfig::Wave::sine);
  EXPECT_EQ(seg[2].growth, 1.0);
  EXPECT_EQ(seg[3].kind, SegmentConfig::Kind::table);
  EXPECT_EQ(seg[3].values, (std::vector<double>{0.1, 0.25, -0.1}));
  EXPECT_EQ(seg[4].kind, SegmentConfig::Kind::file);
  EXPECT_EQ(seg[4].path, "histories/measured.csv");
  EXPECT_EQ(seg[4].values, (std::vector<double>{0.05, -0.02, 0.15}));

  EXPECT_EQ(s.solver.method, Method::automatic);
  EXPECT_EQ(s.solver.tolerance, 1.0e-10);
  EXPECT_EQ(s.solver.max_iterations, SolverConfig{}.max_iterations);
  EXPECT_EQ(s.solver.max_bisections, SolverConfig{}.max_bisections);
  EXPECT_EQ(s.output.file, "outputs/lubkin.h5");
  EXPECT_EQ(s.output.csv, "outputs/lubkin.csv");
  EXPECT_TRUE(s.output.traction);
  EXPECT_TRUE(s.output.state);
}

TEST_F(Config, RegionSceneReadsEveryShape) {
  const SceneConfig s = parse(kRegionScene);
  EXPECT_EQ(s.title, "");
  EXPECT_TRUE(s.body2.rigid);
  EXPECT_FALSE(s.contact.hertz.has_value());
  ASSERT_EQ(s.contact.regions.size(), 4u);
  const auto& r = s.contact.regions;

  EXPECT_EQ(r[0].shape, Shape::rectangle);
  EXPECT_EQ(r[0].center, Eigen::Vector2d(-0.0225, 0.0));
  EXPECT_EQ(r[0].size, Eigen::Vector2d(0.015, 0.01));
  EXPECT_EQ(r[0].angle, 0.1);
  EXPECT_EQ(r[0].pressure.kind, PressureConfig::Kind::uniform);
  EXPECT_EQ(r[0].pressure.value, 140.0e6);
  ASSERT_TRUE(r[0].friction.has_value());
  EXPECT_EQ(*r[0].friction, 0.12);
  EXPECT_EQ(r[0].mark.line, 7);
  EXPECT_EQ(r[0].mark.column, 7);

  EXPECT_EQ(r[1].shape, Shape::circle);
  EXPECT_EQ(r[1].center, Eigen::Vector2d(0.0225, 0.0));
  EXPECT_EQ(r[1].radius, 0.005);
  EXPECT_EQ(r[1].pressure.kind, PressureConfig::Kind::hertz);
  EXPECT_EQ(r[1].pressure.value, 5.31e9);
  EXPECT_FALSE(r[1].friction.has_value());

  EXPECT_EQ(r[2].shape, Shape::ellipse);
  EXPECT_EQ(r[2].semi_axes, Eigen::Vector2d(0.004, 0.002));
  EXPECT_EQ(r[2].angle, -0.5);

  EXPECT_EQ(r[3].shape, Shape::polygon);
  ASSERT_EQ(r[3].vertices.size(), 3u);
  EXPECT_EQ(r[3].vertices[2], Eigen::Vector2d(0.0, -0.02));

  EXPECT_EQ(s.grid.n, 0);
  EXPECT_EQ(s.grid.h, 1.0e-4);
  EXPECT_EQ(s.history.control, Control::twist);
  ASSERT_EQ(s.history.segments.size(), 2u);
  const auto& rep = s.history.segments[0];
  EXPECT_EQ(rep.kind, SegmentConfig::Kind::repeat);
  EXPECT_EQ(rep.times, 2);
  ASSERT_EQ(rep.segments.size(), 2u);
  EXPECT_EQ(rep.segments[0].to, 1.0e-4);
  EXPECT_EQ(rep.segments[1].kind, SegmentConfig::Kind::hold);
  const auto& cyc = s.history.segments[1];
  EXPECT_EQ(cyc.shape, SegmentConfig::Wave::triangle);
  EXPECT_EQ(cyc.growth, 0.5);
  EXPECT_EQ(cyc.mean, 0.0);

  EXPECT_EQ(s.solver.method, Method::paper_lp);
  EXPECT_EQ(s.solver.tolerance, 1.0e-8);
  EXPECT_EQ(s.solver.max_iterations, 50);
  EXPECT_EQ(s.solver.max_bisections, 4);
  EXPECT_EQ(s.output.file, "");
  EXPECT_EQ(s.output.csv, "");
  EXPECT_FALSE(s.output.traction);
  EXPECT_FALSE(s.output.state);
}

TEST_F(Config, DefaultsWhereKeysAreLeftOut) {
  std::string text = replace(kHertzScene, "R2: 0.03, ", "");
  text = replace(text, "title: Lubkin torsion of two steel spheres\n", "");
  text = replace(text, "solver: {method: auto, tolerance: 1.0e-10}\n", "");
  text = replace(text,
                 "output:\n  file: outputs/lubkin.h5\n  csv: outputs/lubkin.csv\n  fields: "
                 "[traction, state]\n",
                 "");
  const SceneConfig s = parse(text);
  EXPECT_EQ(s.contact.hertz->R2, std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.title, "");
  EXPECT_EQ(s.solver.method, Method::automatic);
  EXPECT_EQ(s.output.file, "");
  EXPECT_EQ(s.output.csv, "");
  EXPECT_FALSE(s.output.traction || s.output.state);
}

TEST_F(Config, MethodsAndNumberForms) {
  SceneConfig s = parse(replace(kHertzScene, "method: auto", "method: paper-nlp"));
  EXPECT_EQ(s.solver.method, Method::paper_nlp);
  s = parse(replace(kHertzScene, "method: auto", "method: cone"));
  EXPECT_EQ(s.solver.method, Method::cone);
  // Integers may be written in exponent form; doubles may be written as integers.
  s = parse(replace(replace(kHertzScene, "steps: 30", "steps: 3.0e1"), "P: 9600.0", "P: 9600"));
  EXPECT_EQ(s.history.segments[0].steps, 30);
  EXPECT_EQ(s.contact.hertz->P, 9600.0);
  s = parse(replace(kHertzScene, "nu: 0.3}", "nu: .5}"));
  EXPECT_EQ(s.body1.nu, 0.5);
}

TEST_F(Config, NestedStartIsOnUnlessTurnedOff) {
  EXPECT_TRUE(parse(kHertzScene).solver.nested_start);
  const std::string on = replace(kHertzScene, "method: auto,", "method: auto, nested_start: auto,");
  EXPECT_TRUE(parse(on).solver.nested_start);
  const std::string off = replace(kHertzScene, "method: auto,", "method: auto, nested_start: off,");
  EXPECT_FALSE(parse(off).solver.nested_start);
  expect_error(replace(kHertzScene, "method: auto,", "method: auto, nested_start: no,"), "scene.yaml:17:38",
               "solver.nested_start", "auto");
}

TEST_F(Config, LatticePreconditionerIsOnUnlessTurnedOff) {
  EXPECT_TRUE(parse(kHertzScene).solver.lattice_preconditioner);
  const std::string on = replace(kHertzScene, "method: auto,", "method: auto, preconditioner: auto,");
  EXPECT_TRUE(parse(on).solver.lattice_preconditioner);
  const std::string off = replace(kHertzScene, "method: auto,", "method: auto, preconditioner: diagonal,");
  EXPECT_FALSE(parse(off).solver.lattice_preconditioner);
  expect_error(replace(kHertzScene, "method: auto,", "method: auto, preconditioner: jacobi,"), "scene.yaml:17:40",
               "solver.preconditioner", "diagonal");
}

// The cases the brief lists, each with its exact place.

TEST_F(Config, MisspeltKey) {
  expect_error(replace(kHertzScene, "friction: 0.1", "frction: 0.1"), "scene.yaml:5:1", "frction",
               "did you mean 'friction'?");
  expect_error(replace(kHertzScene, "steps_per_cycle: 80", "steps_per_cyle: 80"),
               "scene.yaml:14:54", "history.segments[2].cycle.steps_per_cyle",
               "did you mean 'steps_per_cycle'?");
}

TEST_F(Config, NegativeModulus) {
  expect_error(replace(kHertzScene, "E: 207.0e9", "E: -207.0e9"), "scene.yaml:3:9", "bodies[0].E",
               "must be > 0");
}

TEST_F(Config, MissingSection) {
  expect_error(replace(kHertzScene, "grid: {n: 20}\n", ""), "scene.yaml:1:1", "grid",
               "missing key 'grid'");
  const std::string no_bodies =
      replace(kHertzScene, "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 2.0e11, nu: 0.28}\n", "");
  expect_error(no_bodies, "scene.yaml:1:1", "bodies", "missing key 'bodies'");
}

TEST_F(Config, WrongType) {
  expect_error(replace(kHertzScene, "P: 9600.0", "P: heavy"), "scene.yaml:7:35", "contact.hertz.P",
               "expected a number");
  // A quoted number is text.
  expect_error(replace(kHertzScene, "R1: 0.025", "R1: \"0.025\""), "scene.yaml:7:15",
               "contact.hertz.R1", "expected a number, got the text");
  expect_error(replace(kHertzScene, "grid: {n: 20}", "grid: {n: [20]}"), "scene.yaml:8:11",
               "grid.n", "got a list");
}

TEST_F(Config, PoissonRatioAboveHalf) {
  expect_error(replace(kHertzScene, "nu: 0.28", "nu: 0.6"), "scene.yaml:4:21", "bodies[1].nu",
               "-1 < nu <= 0.5");
  expect_error(replace(kHertzScene, "nu: 0.28", "nu: -1"), "scene.yaml:4:21", "bodies[1].nu");
}

TEST_F(Config, GridWithBothNAndH) {
  expect_error(replace(kHertzScene, "grid: {n: 20}", "grid: {n: 20, h: 1.0e-4}"), "scene.yaml:8:15",
               "grid", "exactly one of 'n' or 'h'");
  expect_error(replace(kHertzScene, "grid: {n: 20}", "grid: {}"), "scene.yaml:8:7", "grid",
               "exactly one");
}

TEST_F(Config, UnknownSegmentKind) {
  expect_error(replace(kHertzScene, "- ramp:", "- rmp:"), "scene.yaml:12:7",
               "history.segments[0].rmp", "unknown segment kind 'rmp' (did you mean 'ramp'?)");
}

TEST_F(Config, BadHistoryFileLine) {
  write("histories/bad.txt", "0.1\n# a comment\n0.2\n0.3 N*m\n");
  const InputError e = error_of(replace(kHertzScene, "measured.csv", "bad.txt"));
  const std::string file = (dir_ / "histories" / "bad.txt").string();
  EXPECT_EQ(std::string(e.what()).rfind(file + ":4:1: key 'value': ", 0), 0u) << e.what();
  EXPECT_EQ(e.mark().file, file);
  EXPECT_EQ(e.mark().line, 4);
  EXPECT_EQ(e.key(), "value");
}

// Further checks.

TEST_F(Config, HistoryFileAsCsv) {
  write("histories/table.csv", "time,value,note\n0.0, 0.1 ,a\n1.0,-0.2,b\n\n2.0,\"3e-1\",c\n");
  SceneConfig s = parse(replace(kHertzScene, "measured.csv", "table.csv"));
  EXPECT_EQ(s.history.segments[4].values, (std::vector<double>{0.1, -0.2, 0.3}));

  write("histories/short.csv", "time,value\n0.0,0.1\n1.0\n");
  InputError e = error_of(replace(kHertzScene, "measured.csv", "short.csv"));
  EXPECT_EQ(e.mark().line, 3);
  EXPECT_EQ(e.key(), "value");

  write("histories/badcell.csv", "time,value\n0.0,0.1\n1.0, x\n");
  e = error_of(replace(kHertzScene, "measured.csv", "badcell.csv"));
  EXPECT_EQ(e.mark().line, 3);
  EXPECT_EQ(e.mark().column, 6);

  write("histories/noheader.csv", "time,moment\n0.0,0.1\n");
  e = error_of(replace(kHertzScene, "measured.csv", "noheader.csv"));
  EXPECT_EQ(e.mark().line, 1);
  EXPECT_NE(std::string(e.what()).find("column named 'value'"), std::string::npos);

  write("histories/empty.txt", "# nothing\n\n");
  expect_error(replace(kHertzScene, "measured.csv", "empty.txt"), "scene.yaml:16:20",
               "history.segments[4].file.path", "holds no values");
}

TEST_F(Config, MissingHistoryFile) {
  expect_error(replace(kHertzScene, "measured.csv", "absent.csv"), "scene.yaml:16:20",
               "history.segments[4].file.path", "does not exist");
}

TEST_F(Config, IntegerKeys) {
  expect_error(replace(kHertzScene, "steps: 30", "steps: 2.5"), "scene.yaml:12:30",
               "history.segments[0].ramp.steps", "whole number");
  expect_error(replace(kHertzScene, "steps: 30", "steps: 0"), "scene.yaml:12:30",
               "history.segments[0].ramp.steps", ">= 1");
  expect_error(replace(kHertzScene, "{n: 20}", "{n: 1}"), "scene.yaml:8:11", "grid.n");
  expect_error(replace(kHertzScene, "{n: 20}", "{n: 4097}"), "scene.yaml:8:11", "grid.n",
               "between 2 and 4096");
  EXPECT_EQ(parse(replace(kHertzScene, "{n: 20}", "{n: 4096}")).grid.n, 4096);
}

TEST_F(Config, MissingKeyPointsAtItsMap) {
  expect_error(replace(kHertzScene, "{to: 0.3, steps: 30}", "{to: 0.3}"), "scene.yaml:12:13",
               "history.segments[0].ramp.steps", "missing key 'steps'");
  expect_error(replace(kHertzScene, "  control: moment\n", ""), "scene.yaml:10:3",
               "history.control", "missing key 'control'");
}

TEST_F(Config, Bodies) {
  expect_error(replace(kHertzScene, "  - {E: 207.0e9, nu: 0.3}\n", "  - rigid\n"), "scene.yaml:3:5",
               "bodies[0]", "first body must be elastic");
  expect_error(replace(kHertzScene, "  - {E: 2.0e11, nu: 0.28}\n", ""), "scene.yaml:3:3", "bodies",
               "exactly two");
  expect_error(replace(kHertzScene, "  - {E: 2.0e11, nu: 0.28}\n", "  - rigd\n"), "scene.yaml:4:5",
               "bodies[1]", "did you mean 'rigid'?");
  expect_error(replace(kHertzScene, "nu: 0.28}", "nu: 0.28, G: 1}"), "scene.yaml:4:27",
               "bodies[1].G", "unknown key");
}

TEST_F(Config, ContactForms) {
  const std::string both = replace(kHertzScene, "  hertz: {R1: 0.025, R2: 0.03, P: 9600.0}\n",
                                   "  hertz: {R1: 0.025, R2: 0.03, P: 9600.0}\n  regions: []\n");
  expect_error(both, "scene.yaml:8:3", "contact", "exactly one of 'hertz' or 'regions'");
  expect_error(replace(kHertzScene, "friction: 0.1\n", ""), "scene.yaml:1:1", "friction",
               "missing key 'friction'");
  expect_error(replace(kHertzScene, "P: 9600.0", "P: 0"), "scene.yaml:7:35", "contact.hertz.P",
               "> 0");
}

TEST_F(Config, Regions) {
  // Region 1 has no friction of its own.
  expect_error(replace(kRegionScene, "friction: 0.2\n", ""), "scene.yaml:12:7", "friction",
               "contact.regions[1] has no friction");
  expect_error(
      replace(kRegionScene, "pressure: {uniform: 140.0e6}", "pressure: {hertz: {p0: 1.0e9}}"),
      "scene.yaml:11:18", "contact.regions[0].pressure.hertz", "circle or an ellipse");
  expect_error(replace(kRegionScene, "radius: 0.005", "radius: -0.005"), "scene.yaml:15:15",
               "contact.regions[1].radius", "> 0");
  expect_error(replace(kRegionScene, "radius: 0.005", "size: [1, 1]"), "scene.yaml:15:7",
               "contact.regions[1].size", "does not apply to a circle");
  expect_error(replace(kRegionScene, "semi_axes: [0.004, 0.002]", "semi_axes: [0.004, 0]"),
               "scene.yaml:19:26", "contact.regions[2].semi_axes[1]", "> 0");
  expect_error(replace(kRegionScene, "size: [0.015, 0.01]", "size: [0.015]"), "scene.yaml:9:13",
               "contact.regions[0].size", "pair");
  expect_error(replace(kRegionScene, "shape: circle", "shape: disc"), "scene.yaml:13:14",
               "contact.regions[1].shape", "unknown shape 'disc'");
  expect_error(replace(kRegionScene, "      pressure: {uniform: 70.0e6}\n", ""), "scene.yaml:17:7",
               "contact.regions[2].pressure", "missing key 'pressure'");
}

TEST_F(Config, Polygons) {
  const std::string tri = "vertices: [[0.0, -0.03], [0.01, -0.03], [0.0, -0.02]]";
  expect_error(replace(kRegionScene, tri, "vertices: [[0.0, -0.03], [0.01, -0.03]]"),
               "scene.yaml:23:17", "contact.regions[3].vertices", "at least 3");
  expect_error(replace(kRegionScene, tri, "vertices: [[0, 0], [1, 0], [2, 0]]"), "scene.yaml:23:17",
               "contact.regions[3].vertices", "zero area");
  // A bow tie crosses itself.
  expect_error(replace(kRegionScene, tri, "vertices: [[0, 0], [1, 1], [1, 0], [0, 1]]"),
               "scene.yaml:23:17", "contact.regions[3].vertices", "must not intersect itself");
  expect_error(replace(kRegionScene, tri, "vertices: [[0, 0], [1, 0], [1, 1], [0, 0]]"),
               "scene.yaml:23:18", "contact.regions[3].vertices[0]", "coincide");
  // A polygon touching itself at a vertex is refused too; a concave one is fine.
  expect_error(
      replace(kRegionScene, tri, "vertices: [[0, 0], [2, 0], [1, 1], [2, 2], [0, 2], [1, 1]]"),
      "scene.yaml:23:17", "contact.regions[3].vertices");
  const SceneConfig s =
      parse(replace(kRegionScene, tri, "vertices: [[0, 0], [2, 0], [1, 1], [2, 2], [0, 2]]"));
  EXPECT_EQ(s.contact.regions[3].vertices.size(), 5u);
}

TEST_F(Config, Segments) {
  expect_error(replace(kHertzScene, "    - hold: {steps: 2}\n", "      hold: {steps: 2}\n"),
               "scene.yaml:13:7", "history.segments[0].hold", "one kind");
  expect_error(replace(kHertzScene, "steps_per_cycle: 80, shape: sine",
                       "steps_per_cycle: 3, shape: triangle"),
               "scene.yaml:14:71", "history.segments[2].cycle.steps_per_cycle", ">= 4");
  expect_error(replace(kHertzScene, "shape: sine", "shape: square"), "scene.yaml:14:82",
               "history.segments[2].cycle.shape", "unknown wave shape");
  expect_error(replace(kHertzScene, "values: [0.1, 0.25, -0.1]", "values: [0.1, x]"),
               "scene.yaml:15:29", "history.segments[3].table.values[1]", "expected a number");
  expect_error(replace(kHertzScene, "values: [0.1, 0.25, -0.1]", "values: []"), "scene.yaml:15:23",
               "history.segments[3].table.values", "empty");
  expect_error(
      replace(kHertzScene, "    - hold: {steps: 2}\n",
              "    - repeat: {times: 2, segments: [{hold: {steps: 2}}, {hodl: {steps: 1}}]}\n"),
      "scene.yaml:13:58", "history.segments[1].repeat.segments[1].hodl", "did you mean 'hold'?");
  expect_error(replace(kHertzScene, "    - hold: {steps: 2}\n",
                       "    - repeat: {times: 1.0e9, segments: [{hold: {steps: 100}}]}\n"),
               "scene.yaml:12:5", "history.segments", "at most");
  expect_error(replace(kHertzScene, "shape: sine", "shape: sine, growth: 0"), "scene.yaml:14:96",
               "history.segments[2].cycle.growth", "> 0");
  expect_error(replace(kHertzScene, "control: moment", "control: torque"), "scene.yaml:10:12",
               "history.control", "unknown control 'torque'");
}

TEST_F(Config, SolverAndOutput) {
  expect_error(replace(kHertzScene, "tolerance: 1.0e-10", "tolerance: 1"), "scene.yaml:17:35",
               "solver.tolerance", "0 < tolerance < 1");
  expect_error(replace(kHertzScene, "tolerance: 1.0e-10", "tolerance: 1.0e-10, max_bisections: 31"),
               "scene.yaml:17:60", "solver.max_bisections", "between 0 and 30");
  expect_error(replace(kHertzScene, "method: auto", "method: paper_lp"), "scene.yaml:17:18",
               "solver.method", "did you mean 'paper-lp'?");
  expect_error(replace(kHertzScene, "fields: [traction, state]", "fields: [traction, stress]"),
               "scene.yaml:21:22", "output.fields[1]", "unknown field 'stress'");
  expect_error(replace(kHertzScene, "csv: outputs/lubkin.csv", "cvs: outputs/lubkin.csv"),
               "scene.yaml:20:3", "output.cvs", "did you mean 'csv'?");
}

TEST_F(Config, MalformedYaml) {
  const InputError e = error_of(replace(kHertzScene, "{n: 20}", "{n: 20"));
  EXPECT_EQ(e.mark().file, "scene.yaml");
  EXPECT_GT(e.mark().line, 0);
  EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos);
  expect_error(replace(kHertzScene, "friction: 0.1\n", "friction: 0.1\nfriction: 0.2\n"),
               "scene.yaml:6:1", "friction", "given twice");
  // Marked where the second document starts, at its "---".
  expect_error(kHertzScene + "---\ntitle: again\n", "scene.yaml:22:1", "", "more than one");
  expect_error("", "scene.yaml:1:1", "", "empty");
  expect_error("- just\n- a list\n", "scene.yaml:1:1", "", "expected a map");
}

TEST_F(Config, LoadSceneResolvesHistoryFilesBesideTheScene) {
  write("scene.yaml", kHertzScene);
  const std::string path = (dir_ / "scene.yaml").string();
  const SceneConfig s = load_scene(path);
  EXPECT_EQ(s.path, path);
  EXPECT_EQ(s.text, kHertzScene);
  EXPECT_EQ(s.history.segments[4].values.size(), 3u);
  try {
    load_scene((dir_ / "nope.yaml").string());
    FAIL() << "no error for a missing scene file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.mark().file, (dir_ / "nope.yaml").string());
  }
}

}  // namespace
