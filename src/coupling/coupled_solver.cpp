// The coupled step solver and the normal loading stage (torslip/coupling/coupling.hpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <string>

#include "torslip/coupling/coupling.hpp"
#include "torslip/errors.hpp"

namespace torslip {

namespace {

// Full coupling converges linearly at a rate of order β f (the cross terms against the direct
// ones): a few passes; this many is a pass that does not contract.
constexpr int kMaxPasses = 40;
// The twist search of a moment-controlled step: strides doubled this often to bracket the moment,
// and this many regula-falsi solves inside the bracket.
constexpr int kMaxExpansions = 30;
constexpr int kMaxSearchSolves = 60;

// The root of the moment's miss f(θ) (N·m; nullopt where the step at θ does not converge) from
// f(θ_a) = f_a: a bracket towards the root with strides doubled from `stride`, then Illinois'
// regula falsi (f is monotone at a fixed start state, so the bracket shrinks each solve) until
// |f| ≤ goal. The last θ evaluated is the root; an empty text, else why not.
std::string find_twist(const std::function<std::optional<double>(double)>& f, double theta_a, double fa,
                       double stride, double goal) {
  const double direction = fa < 0.0 ? 1.0 : -1.0;
  double theta_b = theta_a + direction * stride, fb = 0.0;
  for (int expand = 0;; ++expand) {
    const std::optional<double> miss = f(theta_b);
    if (!miss) return "failed at the twist " + std::to_string(theta_b) + " rad";
    fb = *miss;
    if ((fb < 0.0) != (fa < 0.0) || std::abs(fb) <= goal) break;
    if (expand == kMaxExpansions) return "did not reach the moment";
    theta_a = theta_b, fa = fb;
    stride *= 2.0;
    theta_b += direction * stride;
  }
  for (int k = 0; std::abs(fb) > goal; ++k) {
    if (k == kMaxSearchSolves) return "did not meet the moment within its tolerance";
    const double theta = theta_b - fb * (theta_b - theta_a) / (fb - fa);
    const std::optional<double> miss = f(theta);
    if (!miss) return "failed at the twist " + std::to_string(theta) + " rad";
    if ((*miss < 0.0) == (fb < 0.0))
      fa *= 0.5;  // the far end kept again: its weight halved, so that it too moves
    else
      theta_a = theta_b, fa = fb;
    theta_b = theta, fb = *miss;
  }
  return "";
}

// A contact of one loaded element (or none) carries no moment whatever the twist: a moment target
// of 0 leaves the twist undetermined (the moment equation 0 = 0, its residual 0/0), so the step is
// solved at the twist held. Any other target is returned unchanged.
StepTarget held_if_no_lever(const Eigen::VectorXd& P, const ContactState& previous,
                            const StepTarget& target) {
  if (target.control != Control::moment || target.value != 0.0 || (P.array() > 0.0).count() > 1)
    return target;
  StepTarget held = target;
  held.control = Control::twist;
  held.value = previous.motion.twist;
  return held;
}

}  // namespace

CoupledStepSolver::CoupledStepSolver(ContactProblem& problem, std::unique_ptr<StepSolver> inner,
                                     CoupledContact& contact, double load, double tolerance)
    : problem_(problem), inner_(std::move(inner)), contact_(contact), load_(load), tolerance_(tolerance) {}

StepReport CoupledStepSolver::solve(const ContactState& previous, const StepTarget& target,
                                    ContactState& next) {
  StepReport report = solve_passes(previous, target, next);
  if (report.converged || target.control != Control::moment) return report;
  return solve_moment_by_twist(previous, target, report, next);
}

StepReport CoupledStepSolver::solve_passes(const ContactState& previous, const StepTarget& target,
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
    report = inner_->solve(previous, held_if_no_lever(P_new, previous, target), next);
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

StepReport CoupledStepSolver::solve_moment_by_twist(const ContactState& previous, const StepTarget& target,
                                                    const StepReport& failed, ContactState& next) {
  StepTarget at_twist = target;
  at_twist.control = Control::twist;
  int iterations = failed.iterations, linear = failed.linear_iterations;
  StepReport report;
  ContactState state;
  // The moment at the end of the twist-controlled step to total twist θ, minus the target; nullopt
  // where that step does not converge either.
  const auto miss_at = [&](double theta) -> std::optional<double> {
    at_twist.value = theta;
    report = solve_passes(previous, at_twist, state);
    iterations += report.iterations;
    linear += report.linear_iterations;
    if (!report.converged) return std::nullopt;
    return state.M - target.value;
  };
  const auto failure = [&](const std::string& why) {
    StepReport r = failed;
    r.iterations = iterations;
    r.linear_iterations = linear;
    r.why = failed.why + "; the search on the twist " + why;
    return r;
  };
  // From the twist held towards the moment, the first stride the failed Newton step's twist
  // increment (or the miss over the history's secant stiffness).
  const double theta_held = previous.motion.twist;
  const std::optional<double> miss_held = miss_at(theta_held);
  if (!miss_held) return failure("failed at the twist held");
  const double goal = 0.5 * tolerance_ * problem_.lever;  // half: room for the other residuals
  if (std::abs(*miss_held) > goal) {
    double stride = std::abs(failed.increment.twist);
    if (!(stride > 0.0) || !std::isfinite(stride) || failed.increment.twist * *miss_held > 0.0) {
      const double secant = theta_held != 0.0 ? previous.M / theta_held : 0.0;
      stride = secant > 0.0 && std::isfinite(secant) ? std::abs(*miss_held) / secant : 0.0;
    }
    if (!(stride > 0.0) || !std::isfinite(stride)) return failure("found no stride to start from");
    const std::string why = find_twist(miss_at, theta_held, *miss_held, stride, goal);
    if (!why.empty()) return failure(why);
  }
  // `state` is that of the last twist solved, the root (or the twist held where it met the moment).
  // The state is judged as the moment-controlled step it stands for.
  const Residual r =
      contact_residual(problem_, previous.F, state.F, report.increment, target, previous.motion);
  report.residual = r.max();
  report.converged = report.residual <= tolerance_;
  if (!report.converged)
    report.why = failed.why + "; the search on the twist ended at residual " +
                 std::to_string(report.residual) + " " + r.parts();
  report.iterations = iterations;
  report.linear_iterations = linear;
  next = std::move(state);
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
