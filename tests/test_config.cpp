// The scene parser: the complete scenes read into the right values, defaults and number forms.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "config_fixture.hpp"

using namespace torslip;
using namespace torslip::testing;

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
  std::string text = replaced(kHertzScene, "R2: 0.03, ", "");
  text = replaced(text, "title: Lubkin torsion of two steel spheres\n", "");
  text = replaced(text, "solver: {method: auto, tolerance: 1.0e-10}\n", "");
  text = replaced(text,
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
  SceneConfig s = parse(replaced(kHertzScene, "method: auto", "method: paper-nlp"));
  EXPECT_EQ(s.solver.method, Method::paper_nlp);
  s = parse(replaced(kHertzScene, "method: auto", "method: cone"));
  EXPECT_EQ(s.solver.method, Method::cone);
  // Integers may be written in exponent form; doubles may be written as integers.
  s = parse(replaced(replaced(kHertzScene, "steps: 30", "steps: 3.0e1"), "P: 9600.0", "P: 9600"));
  EXPECT_EQ(s.history.segments[0].steps, 30);
  EXPECT_EQ(s.contact.hertz->P, 9600.0);
  s = parse(replaced(kHertzScene, "nu: 0.3}", "nu: .5}"));
  EXPECT_EQ(s.body1.nu, 0.5);
}

TEST_F(Config, NestedStartIsOnUnlessTurnedOff) {
  EXPECT_TRUE(parse(kHertzScene).solver.nested_start);
  const std::string on = replaced(kHertzScene, "method: auto,", "method: auto, nested_start: auto,");
  EXPECT_TRUE(parse(on).solver.nested_start);
  const std::string off = replaced(kHertzScene, "method: auto,", "method: auto, nested_start: off,");
  EXPECT_FALSE(parse(off).solver.nested_start);
  expect_error(replaced(kHertzScene, "method: auto,", "method: auto, nested_start: no,"), "scene.yaml:17:38",
               "solver.nested_start", "auto");
}

TEST_F(Config, LatticePreconditionerIsOnUnlessTurnedOff) {
  EXPECT_TRUE(parse(kHertzScene).solver.lattice_preconditioner);
  const std::string on = replaced(kHertzScene, "method: auto,", "method: auto, preconditioner: auto,");
  EXPECT_TRUE(parse(on).solver.lattice_preconditioner);
  const std::string off = replaced(kHertzScene, "method: auto,", "method: auto, preconditioner: diagonal,");
  EXPECT_FALSE(parse(off).solver.lattice_preconditioner);
  expect_error(replaced(kHertzScene, "method: auto,", "method: auto, preconditioner: jacobi,"),
               "scene.yaml:17:40", "solver.preconditioner", "diagonal");
}
