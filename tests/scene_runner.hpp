// Test helper: runs a scene through the library (no files) and returns the per-step series.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "torslip/input/scene.hpp"
#include "torslip/elastic/influence.hpp"
#include "torslip/history/history.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/solvers/factories.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip::testing {

struct StepRow {
  double target = 0, M = 0, twist = 0, dx = 0, dy = 0, stick_area = 0, dissipation = 0, residual = 0;
  int iterations = 0;
  bool converged = false;
};

struct SceneRun {
  SceneConfig scene;
  std::unique_ptr<ContactGrid> grid;
  std::unique_ptr<DenseInfluence> A;
  std::unique_ptr<ContactProblem> problem;
  std::vector<StepRow> rows;
  ContactState state;
};

inline std::unique_ptr<SceneRun> run_scene_text(const std::string& yaml) {
  auto r = std::make_unique<SceneRun>();
  r->scene = parse_scene(yaml, "test.yaml");
  r->grid = std::make_unique<ContactGrid>(build_grid(r->scene));
  r->A = std::make_unique<DenseInfluence>(*r->grid, pair_compliance(r->scene.body1, r->scene.body2));
  r->problem = std::make_unique<ContactProblem>(*r->grid, *r->A);
  auto solver = make_cone_solver(*r->problem, r->scene.solver);
  r->state = ContactState::unloaded(r->grid->size());
  for (const Target& t : expand_history(r->scene.history)) {
    ContactState next;
    const StepReport rep = solver->solve(r->state, {r->scene.history.control, t.value}, next);
    StepRow row;
    row.target = t.value;
    row.converged = rep.converged;
    row.residual = rep.residual;
    row.iterations = rep.iterations;
    if (!rep.converged) {
      r->rows.push_back(row);
      break;
    }
    r->state = std::move(next);
    row.M = r->state.M;
    row.twist = r->state.motion.twist;
    row.dx = r->state.motion.dx;
    row.dy = r->state.motion.dy;
    for (int k = 0; k < r->grid->size(); ++k)
      if (!r->state.slip[k]) row.stick_area += r->grid->area[k];
    row.dissipation = (r->rows.empty() ? 0.0 : r->rows.back().dissipation) + rep.dissipation;
    r->rows.push_back(row);
  }
  return r;
}

// The seed paper's sphere pair (spheres_scene) and its closed-form solution: G is one body's
// shear modulus, the twists are those of the pair.
struct Spheres {
  double f = 0.1, P = 9600.0, G = 207.0e9 / 2.6, a = 0.0;
  Spheres() {
    BodyConfig b{false, 207.0e9, 0.3, {}};
    a = hertz_spheres(b, b, 0.025, 0.025, P).a;
  }
  double Gpair() const { return G / 2.0; }
  double Mmax() const { return reference::lubkin_max_moment(f, P, a); }
  double twist(double M) const { return reference::lubkin_twist(M, f, P, a, Gpair()); }
};

// The seed paper's sphere pair with a given grid and history block.
inline std::string spheres_scene(int n, const std::string& history, const std::string& body2 = "{E: 207.0e9, nu: 0.3}") {
  return "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - " + body2 +
         "\nfriction: 0.1\ncontact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\n"
         "grid: {n: " + std::to_string(n) + "}\nhistory:\n" + history +
         "solver: {method: cone, tolerance: 1.0e-10}\n";
}

}  // namespace torslip::testing
