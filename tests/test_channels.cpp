// The load channels in the scene: control, channel maps in every segment kind, a history file's
// columns, their expansion into targets, the errors for channels the scene cannot take, and the
// torsion results unchanged when the new channels are zero.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "config_fixture.hpp"
#include "scene_runner.hpp"
#include "torslip/history/history.hpp"
#include "torslip/input/solver_choice.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

const std::string kSpheres = fixture_text("spheres.yaml");

std::string scene_with(const std::string& history) { return with_history(kSpheres, history); }

}  // namespace

TEST_F(Config, ChannelControlAndMaps) {
  const SceneConfig s =
      parse(scene_with("  control: {torsion: twist, x: displacement}\n  segments:\n"
                       "    - ramp: {to: {dx: 1.0e-6, P: 9600.0}, steps: 2}\n"
                       "    - ramp: {to: 2.0e-4, steps: 1}\n"
                       "    - cycle: {amplitude: {twist: 1.0e-4, dx: 5.0e-7}, mean: {dx: 1.0e-6}, phase: "
                       "{dx: 1.5707963267948966}, "
                       "cycles: 1, steps_per_cycle: 4, shape: triangle}\n"
                       "    - table: {values: [{twist: 0.0}, {dx: 0.0}, 1.0e-4]}\n"));
  EXPECT_EQ(s.history.control, Control::twist);
  EXPECT_EQ(s.history.x, Drive::displacement);
  EXPECT_EQ(s.history.y, Drive::force);
  EXPECT_TRUE(s.history.tangential);
  EXPECT_EQ(resolved_method(s), Method::cone);  // auto takes the 2D grid for an x channel

  const std::vector<Target> t = expand_history(s.history, {0.0, 0.0, 9600.0});
  ASSERT_EQ(t.size(), 2u + 1u + 4u + 3u);
  // The ramp: dx to 1e-6 in two steps, the twist not named holds 0.
  EXPECT_DOUBLE_EQ(t[0].side[side_x], 0.5e-6);
  EXPECT_EQ(t[1].side[side_x], 1.0e-6);
  EXPECT_EQ(t[1].value, 0.0);
  EXPECT_EQ(t[1].side[side_normal], 9600.0);
  // A number is the torsion channel; dx holds.
  EXPECT_EQ(t[2].value, 2.0e-4);
  EXPECT_EQ(t[2].side[side_x], 1.0e-6);
  // The cycle: twist a triangle from 0 (its mean), dx a quarter period ahead (cosine-like).
  const double twist[] = {1.0e-4, 0.0, -1.0e-4, 0.0}, dx[] = {1.0e-6, 0.5e-6, 1.0e-6, 1.5e-6};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(t[3 + k].value, twist[k], 1e-20) << k;
    EXPECT_NEAR(t[3 + k].side[side_x], dx[k], 1e-20) << k;
  }
  // Table rows: each names what changes, the rest holds.
  EXPECT_EQ(t[7].value, 0.0);
  EXPECT_NEAR(t[7].side[side_x], 1.5e-6, 1e-20);
  EXPECT_EQ(t[8].value, 0.0);
  EXPECT_EQ(t[8].side[side_x], 0.0);
  EXPECT_EQ(t[9].value, 1.0e-4);
}

TEST_F(Config, OldControlWordsAndNumbersKeepTheirMeaning) {
  const SceneConfig s =
      parse(scene_with("  control: twist\n  segments:\n    - ramp: {to: 1.0e-4, steps: 2}\n"));
  EXPECT_EQ(s.history.control, Control::twist);
  EXPECT_EQ(s.history.x, Drive::force);
  EXPECT_FALSE(s.history.tangential);
  EXPECT_EQ(expand_history(s.history).back().value, 1.0e-4);
}

TEST_F(Config, HistoryFileColumnsByName) {
  write("histories/rig.csv", "time,torque,shear\n0,0.01,10\n1,0.02,-5.5\n");
  const SceneConfig s =
      parse(scene_with("  control: {x: force}\n  segments:\n"
                       "    - file: {path: histories/rig.csv, columns: {M: torque, Fx: shear}}\n"));
  const std::vector<Target> t = expand_history(s.history);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[1].value, 0.02);
  EXPECT_EQ(t[1].side[side_x], -5.5);
  EXPECT_TRUE(s.history.tangential);
  expect_error(scene_with("  control: moment\n  segments:\n"
                          "    - file: {path: histories/rig.csv, columns: {M: torque, Fx: load}}\n"),
               "scene.yaml:11:64", "history.segments[0].file.columns.Fx", "no column named 'load'");
  write("histories/bad.csv", "torque,shear\n0.01,10\n0.02,x\n");
  const std::string bad = (dir_ / "histories/bad.csv").lexically_normal().string();
  expect_error(scene_with("  control: moment\n  segments:\n"
                          "    - file: {path: histories/bad.csv, columns: {M: torque, Fx: shear}}\n"),
               bad + ":3:6", "shear", "expected a number");
}

TEST_F(Config, ChannelErrorsNameTheirPlace) {
  const std::string head = "  control: {x: displacement}\n  segments:\n";
  expect_error(scene_with(head + "    - ramp: {to: {Fx: 1.0}, steps: 1}\n"), "scene.yaml:11:19",
               "history.segments[0].ramp.to.Fx", "history.control.x is displacement, whose channel is dx");
  expect_error(scene_with(head + "    - ramp: {to: {Q: 1.0}, steps: 1}\n"), "scene.yaml:11:19",
               "history.segments[0].ramp.to.Q", "unknown channel 'Q'");
  expect_error(scene_with("  control: moment\n  segments:\n    - ramp: {to: {twist: 1.0}, steps: 1}\n"),
               "scene.yaml:11:19", "history.segments[0].ramp.to.twist", "makes it M");
  expect_error(scene_with("  control: {x: sideways}\n  segments:\n    - ramp: {to: 0.1, steps: 1}\n"),
               "scene.yaml:9:16", "history.control.x", "unknown control 'sideways'");
  expect_error(scene_with(head + "    - ramp: {to: {P: -5.0}, steps: 1}\n"), "scene.yaml:11:22",
               "history.segments[0].ramp.to.P", "must be positive");
  // A load that changes is taken on the 2D grid.
  const SceneConfig varying =
      parse(scene_with(head + "    - cycle: {amplitude: {P: 10.0}, cycles: 1, steps_per_cycle: 4}\n"));
  EXPECT_TRUE(varying.history.varying_load);
  EXPECT_EQ(resolved_method(varying), Method::cone);
  // Prescribed pressures: no normal load to change.
  const std::string regions = replaced(
      kSpheres, "  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}",
      "  regions:\n    - {shape: circle, center: [0, 0], radius: 0.001, pressure: {uniform: 1.0e8}}");
  expect_error(
      with_history(regions,
                   "  control: moment\n  segments:\n    - ramp: {to: {P: 314.0, M: 0.01}, steps: 1}\n"),
      "scene.yaml:12:22", "history.segments[0].ramp.to.P", "prescribe their pressures");
}

TEST_F(Config, RingsAndPaperSolversRefuseTangentialChannels) {
  const std::string h =
      "  control: {x: force}\n  segments:\n    - ramp: {to: {Fx: 10.0, M: 0.1}, steps: 1}\n";
  expect_error(scene_with(h) + "solver: {method: axisym}\n", "scene.yaml:12:18", "solver.method",
               "no net tangential force");
  expect_error(scene_with(h) + "solver: {method: paper-lp}\n", "scene.yaml:12:18", "solver.method",
               "carries the twisting moment alone");
}

// The torsion history with the new channels named at zero gives the same series as without.
TEST(Channels, ZeroChannelsLeaveTorsionUnchanged) {
  const std::string plain = with_history(
      kSpheres,
      "  control: moment\n  segments:\n    - ramp: {to: 0.3, steps: 4}\n    - ramp: {to: -0.1, steps: 3}\n");
  const std::string zeros = with_history(kSpheres,
                                         "  control: {torsion: moment, x: force, y: force}\n  segments:\n"
                                         "    - ramp: {to: {M: 0.3, Fx: 0.0}, steps: 4}\n"
                                         "    - ramp: {to: {M: -0.1, Fy: 0.0}, steps: 3}\n");
  // Both on the 2D grid (auto would solve the plain one in rings).
  SceneConfig sa = parse_scene(plain, "plain.yaml"), sb = parse_scene(zeros, "zeros.yaml");
  EXPECT_FALSE(sb.history.tangential);
  sa.solver.method = sb.solver.method = Method::cone;
  const auto a = simulate(sa);
  const auto b = simulate(sb);
  ASSERT_EQ(a->status, RunStatus::done);
  ASSERT_EQ(a->rows.size(), b->rows.size());
  for (std::size_t i = 0; i < a->rows.size(); ++i) {
    EXPECT_EQ(a->rows[i].twist, b->rows[i].twist) << i;
    EXPECT_EQ(a->rows[i].M, b->rows[i].M) << i;
    EXPECT_EQ(a->rows[i].stick_area, b->rows[i].stick_area) << i;
    EXPECT_EQ(a->rows[i].dissipation, b->rows[i].dissipation) << i;
  }
  // And against Lubkin: the first ramp's end on this 12-element grid (the tolerance of the
  // existing torsion tests at this grid).
  const Spheres sp;
  EXPECT_NEAR(b->rows[3].twist, sp.twist(0.3), 0.06 * sp.twist(0.3));
}
