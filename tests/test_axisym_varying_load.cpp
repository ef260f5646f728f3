// Torsion while the normal load changes stays on the axisymmetric ring path: the rings of the
// largest contact, each loaded by the Hertz pressure at the current load (zero beyond the current
// radius, where a ring's traction is held at zero). The 2D grid on the same history converges to
// the rings' moments; the rings' loads are the load to rounding; no ring outside the contact
// carries traction.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "torslip/geometry/hertz.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/input/solver_choice.hpp"
#include "torslip/run/simulation.hpp"

namespace {

using namespace torslip;

// The sphere pair twisted to 1.5 mrad, the load raised to 2 P0, lowered to P0/2, then untwisted.
std::string scene(const std::string& solver, const std::string& fields = "[]") {
  return "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
         "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\n" +
         solver +
         "history:\n  control: {torsion: twist}\n  segments:\n    - ramp: {to: {twist: 1.5e-3}, steps: 15}\n"
         "    - ramp: {to: {P: 19200.0}, steps: 15}\n    - ramp: {to: {P: 4800.0}, steps: 30}\n"
         "    - ramp: {to: {twist: 0.0}, steps: 15}\noutput: {fields: " +
         fields + "}\n";
}

struct Step {
  double M = 0, stick = 0;
};

std::vector<Step> run(const SceneConfig& s, bool check_rings = false) {
  Simulation sim(s);
  std::vector<Step> steps;
  std::string message;
  const RunStatus status = sim.run(
      [&](const StepData& d) {
        const Eigen::VectorXd& area = *d.contact_area;
        double inside = 0.0, stuck = 0.0, load = 0.0;
        for (int k = 0; k < sim.grid().size(); ++k) {
          inside += area[k];
          if (!d.state->slip[k] && area[k] > 0.0) stuck += area[k];
          load += (*d.pressure)[k] * sim.grid().area[k];
          if (check_rings && area[k] == 0.0) {
            EXPECT_EQ(d.state->F[2 * k + 1], 0.0) << "ring " << k;
          }
        }
        if (check_rings) {
          EXPECT_NEAR(load, d.target.side[side_normal], 1e-12 * d.target.side[side_normal]);
        }
        steps.push_back({d.state->M, stuck / inside});
      },
      nullptr, message);
  EXPECT_EQ(status, RunStatus::done) << message;
  return steps;
}

double largest_difference(const std::vector<Step>& a, const std::vector<Step>& b) {
  double diff = 0.0, peak = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, std::abs(a[i].M - b[i].M));
    peak = std::max(peak, std::abs(b[i].M));
  }
  return diff / peak;
}

}  // namespace

TEST(AxisymVaryingLoad, AutoKeepsTheRingsAndTheGridConvergesToThem) {
  const SceneConfig automatic = parse_scene(scene("grid: {n: 24}\n"), "a.yaml");
  EXPECT_TRUE(automatic.history.varying_load);
  EXPECT_EQ(resolved_method(automatic), Method::axisym);
  const std::vector<Step> rings =
      run(parse_scene(scene("grid: {n: 24}\nsolver: {rings: 200}\n"), "r.yaml"), true);
  const std::vector<Step> g24 = run(parse_scene(scene("grid: {n: 24}\nsolver: {method: cone}\n"), "g.yaml"));
  const std::vector<Step> g48 = run(parse_scene(scene("grid: {n: 48}\nsolver: {method: cone}\n"), "g.yaml"));
  ASSERT_EQ(rings.size(), 75u);
  ASSERT_EQ(g48.size(), 75u);
  const double e24 = largest_difference(g24, rings), e48 = largest_difference(g48, rings);
  std::printf("largest moment difference from 200 rings: %.3g %% at 24 across, %.3g %% at 48\n", 100 * e24,
              100 * e48);
  // Second order in h: halving it cuts the difference by about 4 (2.5 leaves room for the rings' own).
  EXPECT_LT(e48, e24 / 2.5);
  EXPECT_LT(e48, 0.01);
  // Raising the load at constant twist changes no traction: the moment holds and nothing slips;
  // lowering it lets the edge slip.
  for (int i = 15; i < 30; ++i) {
    EXPECT_NEAR(rings[i].M, rings[14].M, 1e-9 * rings[14].M) << i;
    EXPECT_EQ(rings[i].stick, 1.0) << i;
  }
  EXPECT_LT(rings[59].stick, 1.0);
  EXPECT_LT(rings[59].M, rings[29].M);
}

TEST(AxisymVaryingLoad, ThePaperSolversStillRefuseAChangingLoad) {
  try {
    resolved_method(parse_scene(scene("grid: {n: 24}\nsolver: {method: paper-lp}\n"), "p.yaml"));
    FAIL() << "paper-lp took a changing load";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("changes the normal load P"), std::string::npos) << e.what();
  }
}
