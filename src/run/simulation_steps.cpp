// The steps of a Simulation: the step body shared by run() and step() (the normal load set, the
// step solved from the previous state and split where it fails, the wear added), and run()'s
// walk through the history with the cycle segment's cycles jumped over where the scene wears.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "torslip/coupling/coupling.hpp"
#include "torslip/normal/profile_load.hpp"
#include "torslip/run/simulation.hpp"
#include "torslip/wear/wear.hpp"

namespace torslip {

// The solve of one recorded step, summed over its substeps.
struct StepSums {
  bool converged = true;
  std::string why;
  int iterations = 0, substeps = 0, linear_iterations = 0;
  double residual = 0.0, dissipation = 0.0;
  RigidMotion increment;
  Eigen::VectorXd slip, work;  // 2N, N
  explicit StepSums(int n) : slip(Eigen::VectorXd::Zero(2 * n)), work(Eigen::VectorXd::Zero(n)) {}
  void add(const StepSums& o) {
    iterations += o.iterations, linear_iterations += o.linear_iterations, substeps += o.substeps;
    residual = o.residual, dissipation += o.dissipation;
    increment.twist += o.increment.twist, increment.dx += o.increment.dx, increment.dy += o.increment.dy;
    slip += o.slip, work += o.work;
  }
};

namespace {

using Outcome = StepSums;

// run_target's `at` for a step driven by the caller (no place in run()'s walk).
constexpr std::size_t driven_step = std::numeric_limits<std::size_t>::max();

bool finite_state(const ContactState& s) {
  return s.F.allFinite() && s.s.allFinite() && std::isfinite(s.motion.twist) && std::isfinite(s.motion.dx) &&
         std::isfinite(s.motion.dy);
}

// Element k's frictional work in the substep, J: F_k · s_k where the element slipped, never below
// zero. Coulomb's law with its flow rule puts a slipping element's force on its friction circle
// along its slip, so F_k · s_k = g_k |s_k| >= 0; an element that sticks dissipates nothing, and
// its s_k is the iteration's residual (of either sign against F_k, within the tolerance), not slip.
double element_work(const ContactState& s, Eigen::Index k) {
  if (s.slip.size() > k && !s.slip[k]) return 0.0;
  return std::max(0.0, s.F.segment<2>(2 * k).dot(s.s.segment<2>(2 * k)));
}

// The substep's slip and frictional work, per element, into the step's sums; returns the work,
// J (the substep's dissipation: a sum of non-negative terms), or the solver's own sum where the
// state has no element slips.
double add_slip(const ContactState& s, const StepReport& rep, Outcome& out) {
  if (s.s.size() != out.slip.size() || s.F.size() != out.slip.size()) return rep.dissipation;
  out.slip += s.s;
  double total = 0.0;
  for (Eigen::Index k = 0; k < out.work.size(); ++k) {
    const double w = element_work(s, k);
    out.work[k] += w;
    total += w;
  }
  return total;
}

// The target halfway between two (every channel at its mean).
StepTarget halfway(const StepTarget& a, const StepTarget& b) {
  StepTarget m = b;
  m.value = 0.5 * (a.value + b.value);
  m.x = 0.5 * (a.x + b.x);
  m.y = 0.5 * (a.y + b.y);
  return m;
}

// One step, split in halves (recursively, at most max_depth deep) where a solve does not reach
// the tolerance.
void solve_split(StepSolver& solver, const ContactState& from, const StepTarget& from_target,
                 const StepTarget& to_target, int depth, int max_depth, ContactState& to, Outcome& out) {
  ContactState trial;
  const StepReport rep = solver.solve(from, to_target, trial);
  out.iterations += rep.iterations;
  out.linear_iterations += rep.linear_iterations;
  if (rep.converged && finite_state(trial)) {
    out.dissipation += add_slip(trial, rep, out);
    to = std::move(trial);
    out.substeps += 1;
    out.residual = rep.residual;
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

// The step problem's target for a history target.
StepTarget step_target(const HistoryConfig& h, const Target& t) {
  return {h.control, t.value, h.x, h.y, t.side[side_x], t.side[side_y]};
}

}  // namespace

bool Simulation::advance(const StepTarget& from, const StepTarget& to, int depth, StepSums& total,
                         std::string& why) {
  ContactState next;
  Outcome o(grid_.size());
  solve_split(*solver_, state_, from, to, 0, scene_.solver.max_bisections, next, o);
  if (!o.converged) {
    why = o.why;
    return false;
  }
  if (!wear_) {
    state_ = std::move(next);
    total.add(o);
    return true;
  }
  const Eigen::VectorXd dw = wear_->step_depth(o.slip, o.work, normal_->force());
  // A step that alone would wear deeper than the depth step is cut down: its halves wear in turn.
  if (dw.maxCoeff() > wear_->depth_step() && depth < scene_.solver.max_bisections) {
    const StepTarget mid = halfway(from, to);
    return advance(from, mid, depth + 1, total, why) && advance(mid, to, depth + 1, total, why);
  }
  state_ = std::move(next);
  total.add(o);
  // The pending wear into the gap first where this step's would take it beyond the depth step.
  if (wear_->pending_max() > 0.0 && wear_->pending_max() + dw.maxCoeff() > wear_->depth_step()) {
    apply_wear(1, false);
    cycle_cut_ = true;
  }
  wear_->add(dw);
  return true;
}

void Simulation::apply_wear(long long cycles, bool jump) {
  wear_->apply(cycles, jump);
  set_normal_load(load_);
}

bool Simulation::solve_target(const Target& tg, const StepTarget& from, const StepTarget& to, bool in_cycle,
                              StepData& d, std::string& why) {
  stepped_ = true;
  const auto t0 = std::chrono::steady_clock::now();
  // The step is solved with the friction bounds of its end load.
  if (scene_.history.varying_load && tg.side[side_normal] != load_) set_normal_load(tg.side[side_normal]);
  Outcome out(grid_.size());
  if (!advance(from, to, 0, out, why)) return false;
  dissipation_ += out.dissipation;
  if (wear_ && !in_cycle && wear_->pending_max() > 0.0) apply_wear(1, false);
  step_slip_ = std::move(out.slip);
  step_work_ = std::move(out.work);
  d.target = tg;
  d.state = &state_;
  d.increment = out.increment;
  d.iterations = out.iterations;
  d.linear_iterations = out.linear_iterations;
  d.substeps = out.substeps;
  d.residual = out.residual;
  d.dissipation = dissipation_;
  d.slip = &step_slip_;
  d.work = &step_work_;
  if (scene_.history.varying_load) d.contact_area = &load_area_, d.pressure = &pressure_;
  if (normal_) d.normal_force = &normal_->force();
  if (coupled_) {  // the normal forces the tangential solve used (full: the contact moves)
    d.contact_area = &(load_area_ = loaded_area(grid_, state_));
    d.normal_force = &state_.P;
    d.pressure = &(pressure_ = state_.P.cwiseQuotient(grid_.area));
  }
  d.wear = wear_.get();
  d.cycle = cycles_done_;
  d.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

RunStatus Simulation::run_target(const Target& tg, std::size_t at, std::size_t index, bool cycle_end,
                                 StepTarget& reached, const std::function<void(const StepData&)>& on_step,
                                 const std::function<bool()>& interrupted, std::string& message) {
  const Control control = scene_.history.control;
  if (interrupted && interrupted()) {
    message = "interrupted before step " + std::to_string(index);
    return RunStatus::interrupted;
  }
  if (scene_.history.varying_load && tg.side[side_normal] != load_) set_normal_load(tg.side[side_normal]);
  if (control == Control::moment && std::abs(tg.value) >= max_moment_) {
    std::ostringstream m;
    m << std::setprecision(6) << "gross slip at step " << index << ": the target moment " << tg.value
      << " N*m is beyond the largest moment the contact can carry, " << max_moment_
      << " N*m (centre of gross slip (" << gross_slip_centre_.x() << ", " << gross_slip_centre_.y()
      << ") m); the moment reached is " << state_.M << " N*m";
    message = m.str();
    return RunStatus::gross_slip;
  }
  const StepTarget target = step_target(scene_.history, tg);
  if (beyond_limit_surface(index, target, message)) return RunStatus::gross_slip;
  StepData d;
  d.index = index;
  std::string why;
  if (!solve_target(tg, reached, target, wear_ && tg.segment == cycle_segment_, d, why)) {
    std::ostringstream m;
    m << "solver failed at step " << index << " (segment " << tg.segment << ", target " << tg.value
      << (control == Control::moment ? " N*m" : " rad") << "), after splitting it "
      << scene_.solver.max_bisections << " times: " << why;
    message = m.str();
    return RunStatus::solver_failed;
  }
  reached = target;
  if (cycle_end) {  // the cycle's wear applied as that of the cycles it stands for
    const long long n = cycle_cut_ ? 1 : wear_->jump_size(cycles_total_ - cycles_done_);
    dissipation_ += static_cast<double>(n - 1) * (dissipation_ - cycle_start_dissipation_);
    apply_wear(n, !cycle_cut_);
    cycles_done_ += n;
    ++cycles_stepped_;
    d.dissipation = dissipation_;
    d.cycle = cycles_done_;
    d.jump = n;
  }
  d.cycles = cycles_total_;
  d.steps_left = at == driven_step ? 0 : steps_left(at);
  if (at != driven_step) last_target_ = at, last_step_ = index;
  if (on_step) on_step(d);
  return RunStatus::done;
}

std::size_t Simulation::steps_left(std::size_t i) const {
  const std::size_t after = targets_.size() - i - 1;  // in the history as expanded
  if (!wear_ || i >= cycle_end_) return after;
  const std::size_t beyond = targets_.size() - cycle_end_;  // after the cycle segment
  const long long remaining = cycles_total_ - cycles_done_;
  const auto cycles = [&](long long r) { return static_cast<std::size_t>(wear_->cycles_to_step(r)); };
  if (i < cycle_begin_) return cycle_begin_ - i - 1 + cycles(remaining) * steps_per_cycle_ + beyond;
  const std::size_t in_cycle = cycle_begin_ + steps_per_cycle_ - i - 1;  // the stepped cycle's own
  if (in_cycle == 0) return (remaining > 0 ? cycles(remaining) : 0) * steps_per_cycle_ + beyond;
  return in_cycle + (cycles(remaining) - 1) * steps_per_cycle_ + beyond;
}

RunStatus Simulation::run(const std::function<void(const StepData&)>& on_step,
                          const std::function<bool()>& interrupted, std::string& message) {
  restart();
  last_target_ = last_step_ = driven_step;
  return walk(0, 0, Target{}, on_step, interrupted, message);
}

RunStatus Simulation::walk(std::size_t first, std::size_t index, const Target& before,
                           const std::function<void(const StepData&)>& on_step,
                           const std::function<bool()>& interrupted, std::string& message) {
  StepTarget reached = step_target(scene_.history, before);
  for (std::size_t i = first; i < targets_.size(); ++i) {
    if (!wear_ || targets_[i].segment != cycle_segment_) {
      const RunStatus s = run_target(targets_[i], i, index++, false, reached, on_step, interrupted, message);
      if (s != RunStatus::done) return s;
      continue;
    }
    // The cycle segment: its first period (one cycle, stepped_cycle() steps) stepped, then jumped
    // over, until wear.cycles are reached, whatever the segment's own `cycles` (every period of a
    // constant amplitude is the same); the history goes on after the segment's last period.
    // A resumed run may start part-way through a stepped cycle (at i > cycle_begin_).
    const std::size_t end = cycle_begin_ + stepped_cycle();
    for (std::size_t j = i; cycles_done_ < cycles_total_; j = cycle_begin_) {
      if (j == cycle_begin_) cycle_start_dissipation_ = dissipation_, cycle_cut_ = false;
      for (; j < end; ++j) {
        const RunStatus s =
            run_target(targets_[j], j, index++, j + 1 == end, reached, on_step, interrupted, message);
        if (s != RunStatus::done) return s;
      }
    }
    i = cycle_end_ - 1;
  }
  return RunStatus::done;
}

void Simulation::reset() {
  restart();
  driven_reached_ = step_target(scene_.history, Target{});
  driven_steps_ = 0;
  driven_cycle_step_ = 0;
}

// run()'s step, driven by the caller: the same checks, solve and record from the target reached
// last (every channel), and with wear the same cycles: a step of the cycle segment belongs to a
// stepped cycle of stepped_cycle() steps, after whose last one the cycle's wear is jumped.
DrivenStep Simulation::step(const Target& target) {
  DrivenStep out;
  const bool in_cycle = wear_ && target.segment == cycle_segment_;
  if (in_cycle && driven_cycle_step_ == 0) {
    cycle_start_dissipation_ = dissipation_;
    cycle_cut_ = false;
  }
  const bool cycle_end = in_cycle && driven_cycle_step_ + 1 == stepped_cycle();
  out.status = run_target(
      target, driven_step, driven_steps_, cycle_end, driven_reached_,
      [&](const StepData& d) { out.data = d; }, {}, out.message);
  if (out.status != RunStatus::done) return out;
  ++driven_steps_;
  if (in_cycle) driven_cycle_step_ = cycle_end ? 0 : driven_cycle_step_ + 1;
  return out;
}

}  // namespace torslip
