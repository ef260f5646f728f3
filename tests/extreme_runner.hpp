// The extreme and stiff scenes of configs/extreme/ (tests/test_extreme*.cpp): each is run through
// Simulation::run as `torslip run` runs it, on the assembled operator and with every step solved
// as it stands, and each test prints one line "[extreme] case | outcome | residual | what was
// checked", so that `ctest -L extreme -V` regenerates the table of docs/STABILITY.md.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "invariants.hpp"
#include "scene_runner.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/history/history.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/run/simulation.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip::testing {

inline std::string extreme_scene(const std::string& name) {
  return std::string(TORSLIP_SOURCE_DIR) + "/configs/extreme/" + name + ".yaml";
}

// The cone solver on the assembled operator, no step splitting: each step has to converge as it
// stands (solver.max_bisections 0).
inline SceneConfig as_tested(SceneConfig s) {
  s.solver.method = Method::cone;
  s.solver.operator_kind = OperatorKind::dense;
  s.solver.max_bisections = 0;
  return s;
}

// A scene made ready to run; not movable (the problem refers to the simulation's grid).
struct Prepared {
  explicit Prepared(SceneConfig s)
      : scene(as_tested(std::move(s))), sim(scene), grid(sim.grid()), problem(*sim.problem()) {}
  Prepared(const Prepared&) = delete;
  SceneConfig scene;
  Simulation sim;
  const ContactGrid& grid;
  const ContactProblem& problem;
};

inline std::unique_ptr<Prepared> load(const std::string& name) {
  return std::make_unique<Prepared>(load_scene(extreme_scene(name)));
}

// A step's row (scene_runner.hpp; dissipation cumulative, J), with its stick elements and, for a
// step that failed, why.
struct Row : StepRow {
  int stick_elements = 0;
  std::string why;
};

struct Outcome {
  std::vector<Row> rows;
  ContactState state;
  double max_residual = 0.0;
  int max_iterations = 0;
  RunSeries series;  // the run's series, checked against the invariants (tests/invariants.hpp)
  bool all_converged() const { return !rows.empty() && rows.back().converged; }
};

inline Row row_of(const StepData& d, const ContactGrid& grid) {
  Row row;
  static_cast<StepRow&>(row) = step_row(d, grid);
  for (int k = 0; k < grid.size(); ++k) row.stick_elements += d.state->slip[k] ? 0 : 1;
  return row;
}

// Runs the scene's history from the unloaded state; `each` (if given) sees every finished step.
// Stops at the first step that does not converge, which ends the rows with converged = false.
inline Outcome run(Prepared& s, const std::function<void(const StepData&)>& each = nullptr) {
  Outcome r;
  std::string message;
  const RunStatus status = s.sim.run(
      [&](const StepData& d) {
        r.rows.push_back(row_of(d, s.grid));
        r.max_residual = std::max(r.max_residual, d.residual);
        r.max_iterations = std::max(r.max_iterations, d.iterations);
        add_step(r.series, d, s.sim);
        if (each) each(d);
      },
      nullptr, message);
  r.series.status = status, r.series.message = message;
  expect_invariants(s.scene.path.empty() ? "extreme run()" : s.scene.path, s.scene, r.series,
                    s.sim.targets().size());
  r.state = s.sim.state();
  if (status != RunStatus::done) {
    Row failed;
    if (r.rows.size() < s.sim.targets().size()) failed.target = s.sim.targets()[r.rows.size()].value;
    failed.why = message;
    r.rows.push_back(failed);
  }
  return r;
}

inline std::vector<double> scene_targets(const SceneConfig& scene) {
  std::vector<double> v;
  for (const Target& t : expand_history(scene.history)) v.push_back(t.value);
  return v;
}

// The scene files hold moments as numbers; they were written as fractions of the grid's largest
// moment. A change of the grid that moves M_max shows here, not as a puzzling physics failure.
inline void expect_fractions(const Prepared& s, const std::vector<double>& targets,
                             const std::vector<double>& fractions) {
  ASSERT_EQ(targets.size(), fractions.size());
  for (std::size_t i = 0; i < targets.size(); ++i)
    EXPECT_NEAR(targets[i] / s.problem.max_moment, fractions[i], 1e-9 * std::abs(fractions[i]))
        << "step " << i << ": regenerate the scene, M_max is now " << s.problem.max_moment;
}

inline double pair_G(const SceneConfig& s) {
  const double G2 = s.body2.rigid ? INFINITY : s.body2.shear_modulus();
  return reference::pair_shear_modulus(s.body1.shear_modulus(), G2);
}

// One summary line per case; the outcome is read from the test's own assertions.
inline void summary(const std::string& name, const Outcome& r, const std::string& what,
                    const char* outcome = nullptr) {
  const bool failed = ::testing::Test::HasFailure();
  std::printf("[extreme] %-24s | %-4s | %zu steps, max residual %.1e, <= %d iterations | %s\n", name.c_str(),
              outcome  ? outcome
              : failed ? "FAIL"
                       : "pass",
              r.rows.size(), r.max_residual, r.max_iterations, what.c_str());
  std::fflush(stdout);
}

template <typename... T>
std::string fmt(const char* f, T... v) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, static_cast<double>(v)...);
  return buf;
}

inline double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Sphere pair: the Hertz contact radius and load of a scene.
inline HertzSolution hertz_of(const SceneConfig& s) {
  const HertzConfig& hz = *s.contact.hertz;
  return hertz_spheres(s.body1, s.body2, hz.R1, hz.R2, hz.P);
}

}  // namespace torslip::testing
