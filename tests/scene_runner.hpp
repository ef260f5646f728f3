// Test helper: runs a scene through Simulation::run, as `torslip run` does (no files), and keeps
// the per-step series; the seed paper's sphere pair from tests/fixtures/spheres.yaml and its
// closed-form solution.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "invariants.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/run/simulation.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip::testing {

struct StepRow {
  double target = 0, M = 0, twist = 0, dx = 0, dy = 0, stick_area = 0, dissipation = 0, residual = 0;
  int iterations = 0;
  bool converged = false;
};

// The row of one finished step: its target, the state's moment and motion, the stick area.
inline StepRow step_row(const StepData& d, const ContactGrid& g) {
  StepRow row;
  row.target = d.target.value;
  row.converged = true;
  row.residual = d.residual;
  row.iterations = d.iterations;
  row.M = d.state->M;
  row.twist = d.state->motion.twist;
  row.dx = d.state->motion.dx;
  row.dy = d.state->motion.dy;
  for (int k = 0; k < g.size(); ++k)
    if (!d.state->slip[k]) row.stick_area += g.area[k];
  row.dissipation = d.dissipation;
  return row;
}

struct SceneRun {
  std::unique_ptr<Simulation> sim;
  const ContactGrid* grid = nullptr;
  const ContactProblem* problem = nullptr;  // nullptr on the ring path
  std::vector<StepRow> rows;  // one per finished step, then one with converged = false if a step failed
  ContactState state;         // after the last finished step
  RunStatus status = RunStatus::done;  // how Simulation::run ended
  std::string message;
  RunSeries series;  // the run's series, checked against the invariants (tests/invariants.hpp)
};

inline std::unique_ptr<SceneRun> simulate(const SceneConfig& scene) {
  auto r = std::make_unique<SceneRun>();
  r->sim = std::make_unique<Simulation>(scene);
  r->grid = &r->sim->grid();
  r->problem = r->sim->problem();
  const ContactGrid& g = *r->grid;
  r->status = r->sim->run(
      [&](const StepData& d) {
        r->rows.push_back(step_row(d, g));
        add_step(r->series, d, *r->sim);
      },
      nullptr, r->message);
  r->series.status = r->status, r->series.message = r->message;
  expect_invariants(scene.path.empty() ? "simulate()" : scene.path, r->sim->scene(), r->series,
                    r->sim->targets().size());
  if (r->status != RunStatus::done) {
    StepRow failed;
    if (r->rows.size() < r->sim->targets().size()) failed.target = r->sim->targets()[r->rows.size()].value;
    r->rows.push_back(failed);
  }
  r->state = r->sim->state();
  return r;
}

// The seed paper's sphere pair with n elements across and `history`, solved by the cone solver on
// the assembled operator (as the tests were calibrated; `auto` would take FFT products above 200
// elements).
inline SceneConfig spheres(int n, HistoryConfig history) {
  SceneConfig s = fixture_scene("spheres.yaml");
  s.grid.n = n;
  s.history = std::move(history);
  s.solver.method = Method::cone;
  s.solver.operator_kind = OperatorKind::dense;
  s.solver.tolerance = 1.0e-10;
  return s;
}

// The sphere pair's closed-form solution: G is one body's shear modulus, the twists are those of
// the pair.
struct Spheres {
  double f = 0.1, P = 9600.0, G = 207.0e9 / 2.6, a = 0.0;
  Spheres() {
    const SceneConfig s = fixture_scene("spheres.yaml");
    f = *s.friction;
    P = s.contact.hertz->P;
    G = s.body1.shear_modulus();
    a = hertz_spheres(s.body1, s.body2, s.contact.hertz->R1, s.contact.hertz->R2, P).a;
  }
  double Gpair() const { return G / 2.0; }
  double Mmax() const { return reference::lubkin_max_moment(f, P, a); }
  double twist(double M) const { return reference::lubkin_twist(M, f, P, a, Gpair()); }
};

}  // namespace torslip::testing
