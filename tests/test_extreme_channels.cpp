// The tangential and normal channels at their extremes (`ctest -L extreme`): a force at 0.999 f P,
// a force jumping by a factor of 100 in one step, an out-of-phase cycle of force and moment close
// to the limit surface, displacement control far into gross slip, a normal load falling to 1 % of
// its start, and the load and the force both growing a hundredfold in one step. None may give a
// NaN, a lost step or a silent wrong answer.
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
  double contact_area = 0, P = 0;  // the area inside the contact at the step's load
  double traction_outside = 0;     // Σ |traction| of the elements outside the contact then
};

struct Outcome {
  RunStatus status = RunStatus::done;
  std::string message;
  std::vector<Row> rows;
  std::size_t targets = 0;
};

// Two steel spheres, ν = 0.3, f = 0.1, P = 9600 N (f P = 960 N) unless said, on FFT products.
Outcome run(int n, const std::string& control, const std::string& segments, double P = 9600.0) {
  const std::string text =
      "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
      "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: " +
      std::to_string(P) + "}\ngrid: {n: " + std::to_string(n) + "}\nhistory:\n  control: " + control +
      "\n  segments:\n" + segments;
  Simulation sim(parse_scene(text, "scene.yaml"));
  Outcome o;
  o.targets = sim.targets().size();
  const ContactGrid& g = sim.grid();
  o.status = sim.run(
      [&](const StepData& d) {
        Row r{d.state->Fx, d.state->motion.dx, d.state->M, d.state->motion.twist, 0.0, d.dissipation};
        r.P = d.target.side[side_normal];
        const Eigen::VectorXd& area = d.contact_area ? *d.contact_area : g.area;
        for (int k = 0; k < g.size(); ++k) {
          r.contact_area += area[k];
          if (area[k] == 0.0) r.traction_outside += d.state->F.segment<2>(2 * k).norm();
          if (!d.state->slip[k] && area[k] > 0.0) r.stick_area += area[k];
        }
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

TEST(ExtremeChannels, NormalLoadFallingToOnePercent) {
  // A tangential force of 0.1 f P0 first, then the load falls to 1 % of P0 while the force falls to
  // 0.5 N (0.05 f P): the contact shrinks to 0.22 of its radius, onto a few elements across.
  const Outcome o =
      run(30, "{x: force}",
          "    - ramp: {to: {Fx: 96.0}, steps: 4}\n    - ramp: {to: {P: 96.0, Fx: 0.5}, steps: 20}\n");
  ASSERT_EQ(o.status, RunStatus::done) << o.message;
  ASSERT_EQ(o.rows.size(), o.targets);
  BodyConfig b;
  b.E = 207.0e9;
  b.nu = 0.3;
  for (const Row& r : o.rows) {
    const double a = hertz_spheres(b, b, 0.025, 0.025, r.P).a;
    // The cells' areas inside the circle are exact: the contact area is π a² to rounding.
    EXPECT_NEAR(r.contact_area, M_PI * a * a, 1e-9 * M_PI * a * a) << "P = " << r.P;
    EXPECT_EQ(r.traction_outside, 0.0) << "an element that leaves the contact gives its traction up";
    EXPECT_LE(r.stick_area, r.contact_area * (1.0 + 1e-12));
  }
  EXPECT_NEAR(o.rows.back().Fx, 0.5, 1e-8 * 96.0);
  EXPECT_NEAR(o.rows.back().P, 96.0, 1e-12 * 96.0);
}

// Oblique loading at Q = 0.3 f P from P = 96 N to 9600 N on n across, in one step and in 40: the
// displacements at the end. The one step takes the end load's friction bounds at once, and the
// elements entering the contact start from zero traction, stuck where they are: it is the load
// raised first, then the force, on top of the shift the first step left (Cattaneo and Mindlin's
// displacement of 2.88 N at 96 N, 4.6 % of the end's). The ramp follows the oblique path, which
// slips nowhere and has the compliance S/(8a) of the current contact.
std::pair<double, double> hundredfold(int n, double* stick_jump, double* stick_ramp) {
  const std::string first = "    - ramp: {to: {Fx: 2.88}, steps: 1}\n";
  const Outcome jump =
      run(n, "{x: force}", first + "    - ramp: {to: {P: 9600.0, Fx: 288.0}, steps: 1}\n", 96.0);
  const Outcome ramp =
      run(n, "{x: force}", first + "    - ramp: {to: {P: 9600.0, Fx: 288.0}, steps: 40}\n", 96.0);
  EXPECT_EQ(jump.status, RunStatus::done) << jump.message;
  EXPECT_EQ(ramp.status, RunStatus::done) << ramp.message;
  EXPECT_EQ(jump.rows.size(), jump.targets);
  EXPECT_NEAR(jump.rows.back().Fx, 288.0, 1e-8 * 288.0);
  *stick_jump = jump.rows.back().stick_area / jump.rows.back().contact_area;
  *stick_ramp = ramp.rows.back().stick_area / ramp.rows.back().contact_area;
  return {jump.rows.back().dx, ramp.rows.back().dx};
}

TEST(ExtremeChannels, LoadAndForceGrowingAHundredfoldInOneStep) {
  // δ = (3/2) κ S P^(1/3) (P^(2/3) − P0^(2/3)) / (8 a(P)), κ = 0.03 (the step at 96 N adds a tiny δ).
  BodyConfig b;
  b.E = 207.0e9;
  b.nu = 0.3;
  const double a = hertz_spheres(b, b, 0.025, 0.025, 9600.0).a, G = b.shear_modulus();
  const double S = reference::tangential_compliance(G, 0.3, G, 0.3);
  const double oblique =
      1.5 * 0.03 * S * std::cbrt(9600.0) * (std::cbrt(9600.0 * 9600.0) - std::cbrt(96.0 * 96.0)) / (8.0 * a);
  const double a0 = hertz_spheres(b, b, 0.025, 0.025, 96.0).a;
  const double cm = reference::cattaneo_displacement(2.88, 0.1, 96.0, a0, S) + cattaneo(288.0 - 2.88);
  double sj24 = 0, sr24 = 0, sj48 = 0, sr48 = 0;
  const auto [j24, r24] = hundredfold(24, &sj24, &sr24);
  const auto [j48, r48] = hundredfold(48, &sj48, &sr48);
  std::printf(
      "one step: dx %.5g, %.5g m (n 24, 48), load first, then the force %.5g; 40 steps: %.5g, %.5g, oblique "
      "%.5g\n",
      j24, j48, cm, r24, r48, oblique);
  EXPECT_LT(std::abs(j48 - cm), std::abs(j24 - cm));
  EXPECT_NEAR(j48, cm, 0.01 * cm);
  EXPECT_LT(std::abs(r48 - oblique), std::abs(r24 - oblique));
  EXPECT_NEAR(r48, oblique, 0.01 * oblique);
  EXPECT_LT(sj48, sr48) << "the one step slips where the ramp does not";
}
}  // namespace
