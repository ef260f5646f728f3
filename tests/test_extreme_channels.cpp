// The tangential channels at their extremes (`ctest -L extreme`): a force at 0.999 f P, a force
// jumping by a factor of 100 in one step, an out-of-phase cycle of force and moment close to the
// limit surface, and displacement control far into gross slip. None may give a NaN, a lost step
// or a silent wrong answer.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "torslip/geometry/hertz.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/run/simulation.hpp"

namespace {

using namespace torslip;

struct Row {
  double Fx = 0, dx = 0, M = 0, twist = 0, stick_area = 0, dissipation = 0;
};

struct Outcome {
  RunStatus status = RunStatus::done;
  std::string message;
  std::vector<Row> rows;
  std::size_t targets = 0;
};

// Two steel spheres, ν = 0.3, f = 0.1, P = 9600 N (f P = 960 N), on FFT products.
Outcome run(int n, const std::string& control, const std::string& segments) {
  const std::string text =
      "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
      "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: {n: " +
      std::to_string(n) + "}\nhistory:\n  control: " + control + "\n  segments:\n" + segments;
  Simulation sim(parse_scene(text, "scene.yaml"));
  Outcome o;
  o.targets = sim.targets().size();
  const ContactGrid& g = sim.grid();
  o.status = sim.run(
      [&](const StepData& d) {
        Row r{d.state->Fx, d.state->motion.dx, d.state->M, d.state->motion.twist, 0.0, d.dissipation};
        for (int k = 0; k < g.size(); ++k)
          if (!d.state->slip[k]) r.stick_area += g.area[k];
        o.rows.push_back(r);
      },
      nullptr, o.message);
  for (const Row& r : o.rows) {
    EXPECT_TRUE(std::isfinite(r.Fx + r.dx + r.M + r.twist + r.dissipation));
  }
  return o;
}

double cattaneo(double Q) {
  BodyConfig b;
  b.E = 207.0e9;
  b.nu = 0.3;
  const double a = hertz_spheres(b, b, 0.025, 0.025, 9600.0).a, G = b.shear_modulus();
  return reference::cattaneo_displacement(Q, 0.1, 9600.0, a,
                                          reference::tangential_compliance(G, 0.3, G, 0.3));
}

TEST(ExtremeChannels, ForceAtNearlyTheFrictionLimit) {
  const Outcome o = run(24, "{x: force}", "    - ramp: {to: {Fx: 959.04}, steps: 10}\n");
  ASSERT_EQ(o.status, RunStatus::done) << o.message;
  ASSERT_EQ(o.rows.size(), o.targets);
  EXPECT_NEAR(o.rows.back().Fx, 959.04, 1e-7 * 960.0);
  // Cattaneo–Mindlin at 0.999 f P; the closed form is a close approximation at ν = 0.3 and the
  // grid resolves the thin stick disc (radius 0.1 a) with a few elements: a few per cent.
  EXPECT_NEAR(o.rows.back().dx, cattaneo(959.04), 0.05 * cattaneo(959.04));
}

TEST(ExtremeChannels, ForceJumpingAHundredfoldInOneStepMatchesTheRamp) {
  const Outcome jump = run(
      20, "{x: force}", "    - ramp: {to: {Fx: 4.8}, steps: 1}\n    - ramp: {to: {Fx: 480.0}, steps: 1}\n");
  const Outcome ramp = run(20, "{x: force}", "    - ramp: {to: {Fx: 480.0}, steps: 40}\n");
  ASSERT_EQ(jump.status, RunStatus::done) << jump.message;
  ASSERT_EQ(ramp.status, RunStatus::done) << ramp.message;
  // Monotonic loading along one direction: the slip never reverses, so the end state hardly depends
  // on the steps taken. At ν = 0.3 the slip has a small transverse part that turns as the slip
  // annulus grows, which the one step follows along its chord: 2.5e-5 of dx here, where ν = 0
  // (colinear slip) would leave only the solver's tolerance.
  EXPECT_NEAR(jump.rows.back().dx, ramp.rows.back().dx, 1e-4 * ramp.rows.back().dx);
  EXPECT_NEAR(jump.rows.back().stick_area, ramp.rows.back().stick_area, 1e-9 * ramp.rows.back().stick_area);
}

TEST(ExtremeChannels, OutOfPhaseForceAndMomentNearTheLimitSurface) {
  // Fx to 0.6 f P and M to 0.6 of the largest moment, a quarter period apart.
  const Outcome o =
      run(20, "{torsion: moment, x: force}",
          "    - cycle: {amplitude: {M: 0.31, Fx: 576.0}, phase: {Fx: 1.5707963267948966}, cycles: "
          "2, steps_per_cycle: 32}\n");
  ASSERT_TRUE(o.status == RunStatus::done || o.status == RunStatus::gross_slip) << o.message;
  if (o.status == RunStatus::gross_slip) {
    EXPECT_NE(o.message.find("limit in that direction"), std::string::npos) << o.message;
  } else {
    EXPECT_EQ(o.rows.size(), o.targets);
  }
  for (std::size_t i = 1; i < o.rows.size(); ++i) EXPECT_GE(o.rows[i].dissipation, o.rows[i - 1].dissipation);
}

TEST(ExtremeChannels, DisplacementFarIntoGrossSlip) {
  // 100 times the displacement at which the contact slides as a whole.
  const double full = cattaneo(959.9999);
  const Outcome o =
      run(20, "{x: displacement}",
          "    - ramp: {to: {dx: " + std::to_string(100.0 * full) +
              "}, steps: 5}\n    - ramp: {to: {dx: " + std::to_string(-100.0 * full) + "}, steps: 5}\n");
  ASSERT_EQ(o.status, RunStatus::done) << o.message;
  ASSERT_EQ(o.rows.size(), o.targets);
  // Sliding: every element at its friction bound, the net force is ∓ Σ f P_k = ∓ f P.
  EXPECT_NEAR(o.rows[4].Fx, 960.0, 1e-8 * 960.0);
  EXPECT_NEAR(o.rows.back().Fx, -960.0, 1e-8 * 960.0);
  EXPECT_EQ(o.rows.back().stick_area, 0.0);
  // The work of sliding back and forth: f P times the path slid, less the elastic part.
  EXPECT_GT(o.rows.back().dissipation, 0.9 * 960.0 * 3.0 * 100.0 * full);
}

}  // namespace
