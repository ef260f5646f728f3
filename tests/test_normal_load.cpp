// A normal load that changes during the history (contact.hertz): the grid covers the largest
// contact, elements entering the contact start in stick with zero traction, the friction bounds
// follow the current load. Oblique loading with |dQ| <= f dP slips nowhere (in the limit of small
// steps) and follows the compliance S/(8a) of the current contact; lowering the load at constant Q
// makes the edge slip.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "torslip/geometry/grid.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/run/simulation.hpp"

namespace {

using namespace torslip;

struct Row {
  double Fx = 0, dx = 0, stick_fraction = 0, contact_area = 0;
};

// Two identical spheres with ν = 0 (no transverse slip), f = 0.2, starting at P0.
std::vector<Row> run(int n, double P0, const std::string& segments, std::size_t* elements = nullptr) {
  const std::string text =
      "bodies:\n  - {E: 200.0e9, nu: 0.0}\n  - {E: 200.0e9, nu: 0.0}\nfriction: 0.2\n"
      "contact:\n  hertz: {R1: 0.02, R2: 0.02, P: " +
      std::to_string(P0) + "}\ngrid: {n: " + std::to_string(n) +
      "}\nhistory:\n  control: {x: force}\n  segments:\n" + segments +
      "solver: {method: cone, operator: dense, tolerance: 1.0e-11}\n";
  const SceneConfig scene = parse_scene(text, "scene.yaml");
  EXPECT_TRUE(scene.history.varying_load);
  Simulation sim(scene);
  if (elements) *elements = static_cast<std::size_t>(sim.grid().size());
  std::vector<Row> rows;
  std::string message;
  const RunStatus status = sim.run(
      [&](const StepData& d) {
        Row r{d.state->Fx, d.state->motion.dx, 0.0, 0.0};
        EXPECT_NE(d.contact_area, nullptr);
        for (int k = 0; k < sim.grid().size(); ++k) {
          r.contact_area += (*d.contact_area)[k];
          if (!d.state->slip[k]) r.stick_fraction += (*d.contact_area)[k];
        }
        r.stick_fraction /= r.contact_area;
        rows.push_back(r);
      },
      nullptr, message);
  EXPECT_EQ(status, RunStatus::done) << message;
  return rows;
}

double radius(double P) {
  BodyConfig b;
  b.E = 200.0e9;
  b.nu = 0.0;
  return hertz_spheres(b, b, 0.02, 0.02, P).a;
}

// δ = ∫ S/(8 a(P)) dQ along Q = κ (P − P0), a ∝ P^(1/3): (3/2) κ S P1^(1/3) (P^(2/3) − P0^(2/3)) / (8 a1).
double oblique_displacement(double kappa, double P0, double P) {
  const double S = reference::tangential_compliance(100.0e9, 0.0, 100.0e9, 0.0);
  return 1.5 * kappa * S * std::cbrt(P) * (std::cbrt(P * P) - std::cbrt(P0 * P0)) / (8.0 * radius(P));
}

double oblique_error(int n, int steps, double* least_stick) {
  // From 2 % of the load to all of it, Q = 0.1 (P − P0): κ = 0.1 below f = 0.2.
  const std::vector<Row> rows =
      run(n, 20.0, "    - ramp: {to: {P: 1000.0, Fx: 98.0}, steps: " + std::to_string(steps) + "}\n");
  *least_stick = 1.0;
  for (const Row& r : rows) *least_stick = std::min(*least_stick, r.stick_fraction);
  const double exact = oblique_displacement(0.1, 20.0, 1000.0);
  return std::abs(rows.back().dx - exact) / exact;
}

// In the limit of small steps nothing slips. A finite step takes the friction bounds of its end
// load, and the ring that enters the contact during it, whose bounds are small there, must carry
// the traction increment of the whole step: it slips, and its area shrinks with the step.
TEST(NormalLoad, ObliqueLoadingSlipsNowhereInTheLimitOfSmallSteps) {
  double stick_coarse = 0.0, stick_fine = 0.0, stick_grid = 0.0;
  const double e_coarse = oblique_error(16, 10, &stick_coarse), e_fine = oblique_error(16, 80, &stick_fine);
  const double e_grid = oblique_error(32, 80, &stick_grid);
  std::printf(
      "oblique loading, n 16: displacement error %.3f %% (10 steps), %.3f %% (80); slipping area at "
      "most %.4f, %.4f; n 32, 80 steps: %.3f %%, %.4f\n",
      100 * e_coarse, 100 * e_fine, 1 - stick_coarse, 1 - stick_fine, 100 * e_grid, 1 - stick_grid);
  EXPECT_LT(1 - stick_fine, 0.5 * (1 - stick_coarse));
  EXPECT_LT(e_fine, e_coarse);
  EXPECT_LT(e_grid, e_fine);
}

TEST(NormalLoad, GridCoversTheLargestContactAndTheAreaFollowsTheLoad) {
  std::size_t elements = 0;
  const std::vector<Row> rows =
      run(16, 500.0, "    - ramp: {to: {P: 1000.0}, steps: 2}\n    - ramp: {to: {P: 250.0}, steps: 2}\n",
          &elements);
  // The grid of the largest contact: the one a constant load of 1000 N has.
  SceneConfig largest = parse_scene(
      "bodies:\n  - {E: 200.0e9, nu: 0.0}\n  - {E: 200.0e9, nu: 0.0}\nfriction: 0.2\n"
      "contact:\n  hertz: {R1: 0.02, R2: 0.02, P: 1000.0}\ngrid: {n: 16}\nhistory:\n  control: moment\n"
      "  segments:\n    - ramp: {to: 0.001, steps: 1}\n",
      "largest.yaml");
  EXPECT_EQ(elements, static_cast<std::size_t>(build_grid(largest).size()));
  // The area inside the contact at each load is the circle's, π a², to the grid's cut cells.
  const double P[] = {750.0, 1000.0, 625.0, 250.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(rows[i].contact_area, M_PI * std::pow(radius(P[i]), 2), 1e-9) << i;
}

TEST(NormalLoad, LoweringTheLoadAtConstantForceMakesTheEdgeSlip) {
  const std::vector<Row> rows = run(24, 1000.0,
                                    "    - ramp: {to: {Fx: 60.0}, steps: 4}\n"
                                    "    - ramp: {to: {P: 1400.0}, steps: 4}\n"
                                    "    - ramp: {to: {P: 600.0}, steps: 4}\n");
  // Raised at constant Q: no slip (the stick region only grows).
  for (int i = 4; i < 8; ++i) EXPECT_EQ(rows[i].stick_fraction, 1.0) << i;
  // Lowered: the friction bound at the edge falls below the traction there, which slips.
  EXPECT_LT(rows.back().stick_fraction, 1.0);
  EXPECT_GT(rows.back().stick_fraction, 0.2);
  EXPECT_NEAR(rows.back().Fx, 60.0, 1e-8 * 60.0);
}

}  // namespace
