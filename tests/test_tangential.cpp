// The tangential channels against their closed forms: Cattaneo–Mindlin under a tangential ramp
// (displacement and stick radius, on two grids), the Mindlin–Deresiewicz loop under a ±Q cycle
// (dissipation per cycle), and a combined twist + Fx cycle whose dissipation is the work the
// loads do over a closed cycle.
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

// Two identical spheres with ν = 0, where Mindlin's tangential solution is exact (no coupling
// and no transverse slip), on the assembled operator.
std::string sphere_scene(int n, const std::string& control, const std::string& segments) {
  return "bodies:\n  - {E: 200.0e9, nu: 0.0}\n  - {E: 200.0e9, nu: 0.0}\nfriction: 0.2\n"
         "contact:\n  hertz: {R1: 0.02, R2: 0.02, P: 1000.0}\n"
         "grid: {n: " +
         std::to_string(n) + "}\nhistory:\n  control: " + control + "\n  segments:\n" + segments +
         "solver: {method: cone, operator: dense, tolerance: 1.0e-11}\n";
}

std::vector<Row> run(const std::string& text, RunStatus expect = RunStatus::done) {
  Simulation sim(parse_scene(text, "scene.yaml"));
  std::vector<Row> rows;
  const ContactGrid& g = sim.grid();
  std::string message;
  const RunStatus status = sim.run(
      [&](const StepData& d) {
        Row r{d.state->Fx, d.state->motion.dx, d.state->M, d.state->motion.twist, 0.0, d.dissipation};
        for (int k = 0; k < g.size(); ++k)
          if (!d.state->slip[k]) r.stick_area += g.area[k];
        rows.push_back(r);
      },
      nullptr, message);
  EXPECT_EQ(status, expect) << message;
  return rows;
}

struct Closed {
  double f = 0.2, P = 1000.0, a = 0.0, S = 0.0, G = 100.0e9;
  Closed() {
    BodyConfig b;
    b.E = 200.0e9;
    b.nu = 0.0;
    a = hertz_spheres(b, b, 0.02, 0.02, P).a;
    S = reference::tangential_compliance(G, 0.0, G, 0.0);
  }
  double delta(double Q) const { return reference::cattaneo_displacement(Q, f, P, a, S); }
};

// Largest errors along the ramp to 0.8 f P: displacement against the final one, stick radius in a.
std::pair<double, double> cattaneo_errors(int n) {
  const Closed c;
  const std::vector<Row> rows =
      run(sphere_scene(n, "{x: force}", "    - ramp: {to: {Fx: 160.0}, steps: 8}\n"));
  double e_delta = 0.0, e_c = 0.0;
  for (const Row& r : rows) {
    e_delta = std::max(e_delta, std::abs(r.dx - c.delta(r.Fx)) / c.delta(160.0));
    const double c_num = std::sqrt(r.stick_area / M_PI);
    e_c = std::max(e_c, std::abs(c_num - reference::cattaneo_stick_radius(r.Fx, c.f, c.P, c.a)) / c.a);
  }
  return {e_delta, e_c};
}

TEST(Tangential, CattaneoMindlinRampConvergesToTheClosedForm) {
  const auto [d16, c16] = cattaneo_errors(16);
  const auto [d32, c32] = cattaneo_errors(32);
  std::printf(
      "Cattaneo-Mindlin: displacement error %.4f %% (n 16), %.4f %% (n 32); stick radius %.4f a, %.4f a\n",
      100 * d16, 100 * d32, c16, c32);
  // Discretisation error, which shrinks with the element size h ∝ 1/n.
  EXPECT_LT(d32, d16);
  EXPECT_LT(d32, 0.02);
  // The stick radius is resolved to about one element (a/16 on the finer grid).
  EXPECT_LT(c32, 1.0 / 16.0);
}

// Masing's loop of the Cattaneo–Mindlin curve: dissipation per cycle ±Q*.
double loop_error(int n) {
  const Closed c;
  const double Q = 120.0;
  // Up to Q*, then a triangle cycle starting at the peak (phase a quarter period).
  const std::string seg =
      "    - ramp: {to: {Fx: 120.0}, steps: 6}\n"
      "    - cycle: {amplitude: {Fx: 120.0}, phase: {Fx: 1.5707963267948966}, "
      "shape: triangle, cycles: 2, steps_per_cycle: 24}\n";
  const std::vector<Row> rows = run(sphere_scene(n, "{x: force}", seg));
  EXPECT_EQ(rows.size(), 6u + 48u);
  EXPECT_NEAR(rows.back().Fx, Q, 1e-8 * Q);
  const double W = rows.back().dissipation - rows[6 + 24 - 1].dissipation;  // the second cycle
  const double W_exact = reference::cycle_dissipation([&](double q) { return c.delta(q); }, Q);
  return std::abs(W - W_exact) / W_exact;
}

TEST(Tangential, MindlinDeresiewiczLoopDissipation) {
  const double e16 = loop_error(16), e32 = loop_error(32);
  std::printf("Mindlin-Deresiewicz loop: dissipation per cycle error %.3f %% (n 16), %.3f %% (n 32)\n",
              100 * e16, 100 * e32);
  EXPECT_LT(e32, e16);
  EXPECT_LT(e32, 0.05);
}

// Twist and Fx cycled a quarter period apart: over a closed cycle the elastic energy returns, so
// the dissipation is the work of the loads, ∮ (Fx d dx + M dθ), here by the trapezoidal rule
// over the steps. What separates the two is ½ Σ ΔF_k · s_k, second order in the step.
double combined_cycle_gap(int steps_per_cycle) {
  const std::string seg =
      "    - ramp: {to: {Fx: 60.0}, steps: 4}\n"
      "    - cycle: {amplitude: {twist: 4.0e-4, Fx: 60.0}, mean: {Fx: 0.0}, "
      "phase: {Fx: 1.5707963267948966}, cycles: 3, steps_per_cycle: " +
      std::to_string(steps_per_cycle) + "}\n";
  const std::vector<Row> rows = run(sphere_scene(16, "{torsion: twist, x: force}", seg));
  const std::size_t start = 4 + 2 * steps_per_cycle - 1, end = rows.size() - 1;  // the third cycle
  double work = 0.0;
  for (std::size_t i = start + 1; i <= end; ++i) {
    const Row &a = rows[i - 1], &b = rows[i];
    work += 0.5 * (a.Fx + b.Fx) * (b.dx - a.dx) + 0.5 * (a.M + b.M) * (b.twist - a.twist);
  }
  const double W = rows[end].dissipation - rows[start].dissipation;
  EXPECT_GT(W, 0.0);
  return std::abs(W - work) / W;
}

TEST(Tangential, CombinedCycleDissipatesTheWorkOfTheLoads) {
  const double g32 = combined_cycle_gap(32), g128 = combined_cycle_gap(128);
  std::printf(
      "twist + Fx cycle: |dissipation - closed-cycle work| / dissipation %.2e (32 steps), %.2e (128)\n", g32,
      g128);
  EXPECT_LT(g128, g32);
  EXPECT_LT(g128, 1e-2);
}

// Force control beyond the limit surface stops the run; displacement control slides on.
TEST(Tangential, GrossSlipUnderForceAndSlidingUnderDisplacement) {
  const std::vector<Row> stopped =
      run(sphere_scene(12, "{x: force}",
                       "    - ramp: {to: {Fx: 150.0}, steps: 3}\n    - ramp: {to: {M: 0.04}, steps: 20}\n"),
          RunStatus::gross_slip);
  EXPECT_GT(stopped.size(), 3u);
  EXPECT_LT(stopped.size(), 23u);
  const std::vector<Row> slid =
      run(sphere_scene(12, "{x: displacement}", "    - ramp: {to: {dx: 2.0e-5}, steps: 10}\n"));
  const Closed c;
  // Far beyond the displacement at full slip: every element slides, Fx = f P on the grid.
  EXPECT_NEAR(slid.back().Fx, c.f * c.P, 1e-8 * c.f * c.P);
  EXPECT_EQ(slid.back().stick_area, 0.0);
}

}  // namespace
