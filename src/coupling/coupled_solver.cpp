// The coupled step solver and the normal loading stage (torslip/coupling/coupling.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "torslip/coupling/coupling.hpp"
#include "torslip/errors.hpp"

namespace torslip {

namespace {

// Full coupling converges linearly at a rate of order β f (the cross terms against the direct
// ones): a few passes; this many is a pass that does not contract.
constexpr int kMaxPasses = 40;

}  // namespace

CoupledStepSolver::CoupledStepSolver(ContactProblem& problem, std::unique_ptr<StepSolver> inner,
                                     CoupledContact& contact, double load, double tolerance)
    : problem_(problem), inner_(std::move(inner)), contact_(contact), load_(load), tolerance_(tolerance) {}

StepReport CoupledStepSolver::solve(const ContactState& previous, const StepTarget& target,
                                    ContactState& next) {
  const int n = problem_.size();
  const Eigen::VectorXd P_old = previous.P.size() == n ? previous.P : Eigen::VectorXd(problem_.grid.P);
  Eigen::VectorXd F_gap = previous.F;
  StepReport report;
  int iterations = 0, linear = 0;
  for (passes_ = 1; passes_ <= kMaxPasses; ++passes_) {
    const Eigen::VectorXd P_new = contact_.normal_forces(load_, F_gap);
    problem_.set_normal_forces(P_new);
    problem_.imposed_slip = contact_.pressure_slip(P_old, P_new);
    report = inner_->solve(previous, target, next);
    iterations += report.iterations;
    linear += report.linear_iterations;
    next.P = P_new;
    if (!report.converged || contact_.mode() != Coupling::full) break;
    // Both conditions hold: the tangential ones at P_new (the inner solve), the normal ones of
    // P_new against the gap the new tractions open.
    if (contact_.normal_residual_with(next.F) <= tolerance_) break;
    F_gap = next.F;
  }
  if (passes_ > kMaxPasses) {
    report.converged = false;
    report.why =
        "the normal and tangential solves did not agree within " + std::to_string(kMaxPasses) + " passes";
    passes_ = kMaxPasses;
  }
  report.iterations = iterations;
  report.linear_iterations = linear;
  return report;
}

Eigen::VectorXd loaded_area(const ContactGrid& grid, const ContactState& state) {
  Eigen::VectorXd area = grid.area;
  for (int k = 0; k < grid.size(); ++k)
    if (state.P.size() == grid.size() && !(state.P[k] > 0.0)) area[k] = 0.0;
  return area;
}

double stick_ratio(const ContactGrid& grid, const ContactState& state) {
  double stick = 0.0, total = 0.0;
  for (int k = 0; k < grid.size(); ++k) {
    const double P = state.P.size() == grid.size() ? state.P[k] : grid.P[k];
    if (!(P > 0.0)) continue;
    total += grid.area[k];
    if (state.slip.size() == grid.size() && state.slip[k] == 0) stick += grid.area[k];
  }
  return total > 0.0 ? std::sqrt(stick / total) : 0.0;
}

LoadingStage normal_loading(CoupledStepSolver& solver, const ContactGrid& grid, const HistoryConfig& history,
                            double P, int steps) {
  LoadingStage stage;
  stage.state = ContactState::unloaded(grid.size());
  stage.state.P = Eigen::VectorXd::Zero(grid.size());
  const StepTarget target{history.control, 0.0, history.x, history.y, 0.0, 0.0};
  for (int j = 1; j <= steps; ++j) {
    LoadingStep s;
    s.P = P * j / steps;
    solver.set_load(s.P);
    ContactState next;
    const StepReport r = solver.solve(stage.state, target, next);
    if (!r.converged)
      throw SolverError("the normal loading stage failed at step " + std::to_string(j) + " of " +
                        std::to_string(steps) + " (P = " + std::to_string(s.P) + " N): " + r.why);
    stage.state = std::move(next);
    s.iterations = r.iterations;
    s.passes = solver.passes();
    s.residual = r.residual;
    s.stick_ratio = stick_ratio(grid, stage.state);
    s.load_outside = solver.load_outside();
    stage.steps.push_back(s);
  }
  return stage;
}

ContactGrid coupled_grid(const SceneConfig& scene, Coupling coupling, const ContactGrid& grid) {
  if (coupling != Coupling::full || dundurs_difference(scene.body1, scene.body2) == 0.0) return grid;
  const double radius_cells = std::sqrt(grid.size() / std::numbers::pi);
  return widened_grid(grid, std::max(2, static_cast<int>(std::ceil(0.1 * radius_cells))));
}

LoadingStage couple_solver(const SceneConfig& scene, ContactProblem& problem, CoupledContact& contact,
                           std::unique_ptr<StepSolver>& solver) {
  double P = problem.grid.P.sum();
  if (scene.contact.profile) P = scene.contact.profile->P;
  if (scene.contact.hertz) P = scene.contact.hertz->P;
  auto coupled =
      std::make_unique<CoupledStepSolver>(problem, std::move(solver), contact, P, scene.solver.tolerance);
  LoadingStage stage = normal_loading(*coupled, problem.grid, scene.history, P, scene.solver.loading_steps);
  solver = std::move(coupled);
  return stage;
}

}  // namespace torslip
