// The driver: sets the scene up (method, grid or rings, operator, problem, solver, history), solves
// every step from the previous state (splitting a step that does not converge) and hands each
// finished step to the caller at once.
#include "torslip/run/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

#include "torslip/common/memory.hpp"
#include "torslip/coupling/coupling.hpp"
#include "torslip/elastic/influence.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/history/history.hpp"
#include "torslip/input/solver_choice.hpp"
#include "torslip/normal/profile_contact.hpp"
#include "torslip/reference/scene_reference.hpp"
#include "torslip/run/scene_checks.hpp"
#include "torslip/solvers/axisym.hpp"
#include "torslip/solvers/factories.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip {

namespace {

bool finite_state(const ContactState& s) {
  return s.F.allFinite() && s.s.allFinite() && std::isfinite(s.motion.twist) && std::isfinite(s.motion.dx) &&
         std::isfinite(s.motion.dy);
}

// The solve of one recorded step, split in halves (recursively, at most max_bisections deep)
// where a solve does not reach the tolerance.
struct StepOutcome {
  bool converged = true;
  std::string why;
  int iterations = 0, substeps = 0, linear_iterations = 0;
  double residual = 0.0, dissipation = 0.0;
  RigidMotion increment;
  Eigen::VectorXd slip, work;  // 2N, N: summed over the substeps
};

// The substep's slip and frictional work, per element, into the step's sums.
void add_slip(const ContactState& s, StepOutcome& out) {
  if (s.s.size() != out.slip.size() || s.F.size() != out.slip.size()) return;
  out.slip += s.s;
  for (Eigen::Index k = 0; k < out.work.size(); ++k)
    out.work[k] += s.F.segment<2>(2 * k).dot(s.s.segment<2>(2 * k));
}

// The target halfway between two (every channel at its mean).
StepTarget halfway(const StepTarget& a, const StepTarget& b) {
  StepTarget m = b;
  m.value = 0.5 * (a.value + b.value);
  m.x = 0.5 * (a.x + b.x);
  m.y = 0.5 * (a.y + b.y);
  return m;
}

void solve_split(StepSolver& solver, const ContactState& from, const StepTarget& from_target,
                 const StepTarget& to_target, int depth, int max_depth, ContactState& to, StepOutcome& out) {
  ContactState trial;
  const StepReport rep = solver.solve(from, to_target, trial);
  out.iterations += rep.iterations;
  out.linear_iterations += rep.linear_iterations;
  if (rep.converged && finite_state(trial)) {
    add_slip(trial, out);
    to = std::move(trial);
    out.substeps += 1;
    out.residual = rep.residual;
    out.dissipation += rep.dissipation;
    out.increment.twist += rep.increment.twist;
    out.increment.dx += rep.increment.dx;
    out.increment.dy += rep.increment.dy;
    return;
  }
  if (depth >= max_depth) {
    out.converged = false;
    out.why = rep.why.empty() ? "non-finite state" : rep.why;
    out.residual = rep.residual;
    return;
  }
  const StepTarget mid = halfway(from_target, to_target);
  ContactState half;
  solve_split(solver, from, from_target, mid, depth + 1, max_depth, half, out);
  if (!out.converged) return;
  solve_split(solver, half, mid, to_target, depth + 1, max_depth, to, out);
}

// The operator `solver.operator` asks for; auto weighs the cost per load step (automatic_operator).
OperatorKind operator_kind(const SolverConfig& solver, int elements) {
  if (solver.operator_kind != OperatorKind::automatic) return solver.operator_kind;
  // The seed paper's methods read the assembled matrix.
  const bool paper = solver.method == Method::paper_lp || solver.method == Method::paper_nlp;
  return paper ? OperatorKind::dense : automatic_operator(elements);
}

// The matrix and the cone solver's two work matrices of its size: 96 N² bytes, refused where they
// would not fit in the memory this process can use.
void check_dense_memory(const SceneConfig& scene, int elements) {
  const double n = elements;
  const std::string shortfall =
      memory_shortfall({.bytes = 96.0 * n * n,
                        .what = "the dense operator for " + std::to_string(elements) + " elements",
                        .detail = "(matrix and solver work space)",
                        .advice = "use solver.operator: fft or auto"});
  if (!shortfall.empty()) throw InputError(scene.grid.mark, "grid", shortfall);
}

// The side channels before the first step: no tangential load, P at the contact's load.
std::array<double, n_sides> initial_channels(const SceneConfig& scene) {
  std::array<double, n_sides> start{};
  if (scene.contact.hertz) start[side_normal] = scene.contact.hertz->P;
  return start;
}

// The step problem's target for a history target.
StepTarget step_target(const HistoryConfig& h, const Target& t) {
  return {h.control, t.value, h.x, h.y, t.side[side_x], t.side[side_y]};
}

}  // namespace

Simulation::~Simulation() = default;

Simulation::Simulation(const SceneConfig& scene) : scene_(scene) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  method_ = resolved_method(scene_);
  coupling_ = resolved_coupling(scene_);
  if (coupling_ != Coupling::none) method_ = Method::cone;  // the coupled solve runs on the 2D grid
  const Compliance compliance = pair_compliance(scene_.body1, scene_.body2);
  if (method_ == Method::axisym) {
    targets_ = expand_history(scene_.history, initial_channels(scene_));
    set_up_rings(compliance);
    solver_ = make_axisym_solver(*ring_problem_, scene_.solver);
  } else {
    targets_ = expand_history(scene_.history, initial_channels(scene_));
    set_up_grid(compliance);
    set_up_grid_solver(compliance);
  }
  state_ = start_state();
  warnings_ = scene_warnings(scene_, grid_, targets_);
  if (auto notice = beyond_capacity(scene_, targets_, max_moment_)) warnings_.push_back(*notice);
  setup_time_ = std::chrono::duration<double>(clock::now() - t0).count();
}

// One circle in rings: no 2D grid, operator or ContactProblem (the scene's `grid` is not used).
void Simulation::set_up_rings(const Compliance& compliance) {
  // A normal load that changes: the rings cover the largest contact of the whole history.
  rings_ = std::make_unique<Rings>(
      build_rings(largest_contact(), scene_.solver.rings > 0 ? scene_.solver.rings : default_rings));
  grid_ = ring_grid(*rings_);
  // Torsion depends on G alone: c = Σ 1/G_i = Σ (1 − ν_i)/G_i + Σ ν_i/G_i.
  ring_problem_ = std::make_unique<RingProblem>(*rings_, compliance.a + compliance.b);
  operator_name_ = "none (rings)";
  max_moment_ = ring_problem_->max_moment;
  gross_slip_centre_ = rings_->centre;
  if (scene_.history.varying_load) set_normal_load(scene_.contact.hertz->P);
  if (!ring_problem_->C.allFinite() || !ring_problem_->bound.allFinite() || !std::isfinite(max_moment_) ||
      !std::isfinite(ring_problem_->rho_mean) || !(ring_problem_->rho_mean > 0.0))
    throw SolverError(
        "at set-up, before step 0: the rings' friction bounds, largest moment or influence "
        "coefficients are not finite numbers (non-finite: the load, moduli or sizes overflow double "
        "precision)");
}

// The 2D grid, its influence operator and the contact problem on them.
void Simulation::set_up_grid(const Compliance& compliance) {
  if (scene_.contact.profile) {  // the contact and its pressure from the normal solve (constant P)
    profile_ = std::make_unique<ProfileContact>(profile_contact(scene_));
    grid_ = profile_->grid;
    grid_ = coupled_grid(scene_, coupling_, grid_);
  } else {
    // A normal load that changes: the grid covers the largest contact of the whole history.
    grid_ = build_grid(largest_contact());
  }
  const OperatorKind kind = operator_kind(scene_.solver, grid_.size());
  if (kind == OperatorKind::dense) check_dense_memory(scene_, grid_.size());
  try {
    A_ = make_influence(grid_, compliance, kind);
  } catch (const std::runtime_error& e) {
    throw InputError(scene_.grid.mark, "grid", e.what());
  }
  operator_name_ = A_->dense() ? "dense" : "fft";
  problem_ = std::make_unique<ContactProblem>(grid_, *A_);
  if (scene_.history.varying_load) set_normal_load(scene_.contact.hertz->P);
  max_moment_ = problem_->max_moment;
  gross_slip_centre_ = problem_->gross_slip_centre;
  // A scene whose numbers overflow (a load of 1e300 N, a modulus of 1e-308 Pa) cannot be solved:
  // say so before any step, and never print or store the non-finite values.
  if (!problem_->g.allFinite() || !std::isfinite(problem_->max_moment) || !std::isfinite(problem_->rho) ||
      !std::isfinite(problem_->radius))
    throw SolverError(
        "at set-up, before step 0: the scene's friction bounds, largest moment or element "
        "stiffness are not finite numbers (non-finite: the load, moduli or sizes overflow double precision)");
}

SceneConfig Simulation::largest_contact() const {
  SceneConfig largest = scene_;
  if (scene_.history.varying_load)
    for (const Target& t : targets_)
      largest.contact.hertz->P = std::max(largest.contact.hertz->P, t.side[side_normal]);
  return largest;
}

void Simulation::set_normal_load(double P) {
  Eigen::VectorXd force;
  if (ring_problem_) {  // the rings of the largest contact, loaded by the Hertz pressure at P
    const HertzConfig& hz = *scene_.contact.hertz;
    const HertzSolution hs = hertz_spheres(scene_.body1, scene_.body2, hz.R1, hz.R2, P);
    hertz_ring_loads(*rings_, hs.a, hs.p0, force, load_area_);
    ring_problem_->set_ring_forces(force);
    max_moment_ = ring_problem_->max_moment;
  } else {
    hertz_element_loads(scene_, grid_, P, load_area_, force);
    problem_->set_normal_forces(force);
    max_moment_ = problem_->max_moment;
    gross_slip_centre_ = problem_->gross_slip_centre;
  }
  pressure_ = force.cwiseQuotient(grid_.area);
  load_ = P;
}

// The step solver on the 2D grid's problem, and the histories a total formulation cannot follow.
void Simulation::set_up_grid_solver(const Compliance& compliance) {
  SolverConfig config = scene_.solver;
  // The coarse grids of the nested start keep the friction bounds they were built with.
  if (scene_.history.varying_load || coupling_ != Coupling::none) config.nested_start = false;
  switch (method_) {
    case Method::automatic:
    case Method::axisym:  // resolved by the constructor
    case Method::cone:
      solver_ = make_cone_solver(*problem_, config, &compliance);
      break;
    case Method::paper_lp:
      solver_ = make_paper_lp_solver(*problem_, scene_.solver);
      break;
    case Method::paper_nlp:
      solver_ = make_paper_nlp_solver(*problem_, scene_.solver);
      break;
  }
  if (coupling_ != Coupling::none) {
    coupled_ = std::make_unique<CoupledContact>(scene_, grid_, profile_.get(), coupling_);
    loading_ = std::make_unique<LoadingStage>(couple_solver(scene_, *problem_, *coupled_, solver_));
    max_moment_ = problem_->max_moment;
    gross_slip_centre_ = problem_->gross_slip_centre;
  }
  if (solver_->incremental()) return;
  // A total formulation has no memory: it is right only where the load never turns back.
  const std::string name = solver_->name();
  if (scene_.history.control != Control::moment)
    throw InputError(scene_.history.mark, "history.control",
                     name + " is moment-controlled: use control: moment, or the cone solver");
  std::vector<double> values;
  for (const Target& t : targets_) values.push_back(t.value);
  if (!monotonic(values))
    throw InputError(scene_.history.mark, "history.segments",
                     name +
                         " solves each step from scratch (a total formulation, without memory), so "
                         "the history must never unload or change sign; the incremental cone solver "
                         "follows unloading and cycles");
}

bool Simulation::beyond_limit_surface(std::size_t step, const StepTarget& t, std::string& message) const {
  if (!problem_ || t.control != Control::moment || t.x_drive != Drive::force || t.y_drive != Drive::force)
    return false;                              // a displacement-controlled channel lets the contact slide on
  if (t.x == 0.0 && t.y == 0.0) return false;  // the largest moment, checked before
  const double lambda = limit_load_factor(*problem_, t.x, t.y, t.value);
  if (lambda > 1.0) return false;
  std::ostringstream m;
  m << std::setprecision(6) << "gross slip at step " << step << ": the target (Fx, Fy, M) = (" << t.x
    << " N, " << t.y << " N, " << t.value
    << " N*m) is beyond the loads the contact can carry; the limit in that "
    << "direction is (" << lambda * t.x << " N, " << lambda * t.y << " N, " << lambda * t.value << " N*m), "
    << lambda << " times the target; the load reached is (" << state_.Fx << " N, " << state_.Fy << " N, "
    << state_.M << " N*m)";
  message = m.str();
  return true;
}

RunStatus Simulation::run(const std::function<void(const StepData&)>& on_step,
                          const std::function<bool()>& interrupted, std::string& message) {
  using clock = std::chrono::steady_clock;
  const Control control = scene_.history.control;
  state_ = start_state();
  if (scene_.history.varying_load) set_normal_load(scene_.contact.hertz->P);
  double dissipation = 0.0;
  StepTarget reached = step_target(scene_.history, Target{});
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    if (interrupted && interrupted()) {
      message = "interrupted before step " + std::to_string(i);
      return RunStatus::interrupted;
    }
    const Target& tg = targets_[i];
    // The step is solved with the friction bounds of its end load.
    if (scene_.history.varying_load && tg.side[side_normal] != load_) set_normal_load(tg.side[side_normal]);
    if (control == Control::moment && std::abs(tg.value) >= max_moment_) {
      std::ostringstream m;
      m << std::setprecision(6) << "gross slip at step " << i << ": the target moment " << tg.value
        << " N*m is beyond the largest moment the contact can carry, " << max_moment_
        << " N*m (centre of gross slip (" << gross_slip_centre_.x() << ", " << gross_slip_centre_.y()
        << ") m); the moment reached is " << state_.M << " N*m";
      message = m.str();
      return RunStatus::gross_slip;
    }
    const StepTarget target = step_target(scene_.history, tg);
    if (beyond_limit_surface(i, target, message)) return RunStatus::gross_slip;
    const auto t0 = clock::now();
    ContactState next;
    StepOutcome out;
    out.slip = Eigen::VectorXd::Zero(2 * grid_.size());
    out.work = Eigen::VectorXd::Zero(grid_.size());
    solve_split(*solver_, state_, reached, target, 0, scene_.solver.max_bisections, next, out);
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    if (!out.converged) {
      std::ostringstream m;
      m << "solver failed at step " << i << " (segment " << tg.segment << ", target " << tg.value
        << (control == Control::moment ? " N*m" : " rad") << "), after splitting it "
        << scene_.solver.max_bisections << " times: " << out.why;
      message = m.str();
      return RunStatus::solver_failed;
    }
    state_ = std::move(next);
    reached = target;
    dissipation += out.dissipation;
    StepData d;
    d.index = i;
    d.target = tg;
    d.state = &state_;
    d.increment = out.increment;
    d.iterations = out.iterations;
    d.linear_iterations = out.linear_iterations;
    d.substeps = out.substeps;
    d.residual = out.residual;
    d.dissipation = dissipation;
    d.wall_time = wall;
    d.slip = &out.slip;
    d.work = &out.work;
    if (scene_.history.varying_load) {
      d.contact_area = &load_area_;
      d.pressure = &pressure_;
    }
    if (coupled_) d.contact_area = &(load_area_ = loaded_area(grid_, state_));  // full: the contact moves
    if (on_step) on_step(d);
  }
  return RunStatus::done;
}

}  // namespace torslip

namespace torslip {

ContactState Simulation::start_state() const {
  return loading_ ? loading_->state : ContactState::unloaded(grid_.size());
}

void Simulation::reset() {
  state_ = start_state();
  driven_value_ = driven_dissipation_ = 0.0;
  driven_steps_ = 0;
}

DrivenStep Simulation::step(const Target& target) {
  using clock = std::chrono::steady_clock;
  const Control control = scene_.history.control;
  DrivenStep out;
  // As in run(): a moment the contact cannot carry has no equilibrium to solve for.
  if (control == Control::moment && std::abs(target.value) >= max_moment_) {
    std::ostringstream m;
    m << std::setprecision(6) << "gross slip at step " << driven_steps_ << ": the target moment "
      << target.value << " N*m is beyond the largest moment the contact can carry, " << max_moment_ << " N*m";
    out.status = RunStatus::gross_slip;
    out.message = m.str();
    return out;
  }
  const auto t0 = clock::now();
  ContactState next;
  StepOutcome o;
  // The other channels' split halves run from their end values (a caller's step is one target).
  Target from = target;
  from.value = driven_value_;
  if (scene_.history.varying_load && target.side[side_normal] != load_)
    set_normal_load(target.side[side_normal]);
  solve_split(*solver_, state_, step_target(scene_.history, from), step_target(scene_.history, target), 0,
              scene_.solver.max_bisections, next, o);
  if (!o.converged) {
    out.status = RunStatus::solver_failed;
    out.message = "solver failed at step " + std::to_string(driven_steps_) + ", after splitting it " +
                  std::to_string(scene_.solver.max_bisections) + " times: " + o.why;
    return out;
  }
  state_ = std::move(next);
  driven_value_ = target.value;
  driven_dissipation_ += o.dissipation;
  StepData& d = out.data;
  d.index = driven_steps_++;
  d.target = target;
  d.state = &state_;
  d.increment = o.increment;
  d.iterations = o.iterations;
  d.linear_iterations = o.linear_iterations;
  d.substeps = o.substeps;
  d.residual = o.residual;
  d.dissipation = driven_dissipation_;
  d.wall_time = std::chrono::duration<double>(clock::now() - t0).count();
  if (scene_.history.varying_load) {
    d.contact_area = &load_area_;
    d.pressure = &pressure_;
  }
  return out;
}

}  // namespace torslip
