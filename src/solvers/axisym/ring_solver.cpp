// The `axisym` step solver: the incremental problem of an axisymmetric contact in rings, solved by
// a primal–dual active set method (semismooth Newton on z_i = τ_i + s_i/C_ii).
//
// Unknowns: the ring tractions τ_i (circumferential, Pa) and the step's twist dθ. The slip of
// body 1 relative to body 2 at ring i is s_i = dθ r_i − Σ_j C_ij (τ_j − τ_old,j); stick: s_i = 0,
// |τ_i| <= t_i; slip: τ_i = t_i sign(s_i); moment control adds Σ τ_i m_i = M. Each iteration
// splits the rings by z (slip where |z_i| > t_i, with τ_i = t_i sign z_i) and solves the stick
// rings' equations s_i = 0 with the moment equation directly: one LU of C on the stick rings and
// the stick disc's stiffness for dθ (docs/THEORY.md, "The axisymmetric ring path").
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <vector>

#include "torslip/solvers/axisym.hpp"
#include "torslip/solvers/factories.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip {

namespace {

class AxisymSolver final : public StepSolver {
 public:
  AxisymSolver(const RingProblem& p, const SolverConfig& c) : p_(p), cfg_(c), n_(p.size()) {}
  std::string name() const override { return "axisym"; }
  bool incremental() const override { return true; }
  StepReport solve(const ContactState& prev, const StepTarget& target, ContactState& next) override;

 private:
  // τ and dθ for the active set `state` (0 stick, ±1 slip with that sign); false when the stick
  // rings' system is singular.
  bool solve_set(const Eigen::VectorXi& state, const Eigen::VectorXd& tau_old, Control control, double target,
                 double dtheta_fixed, Eigen::VectorXd& tau, double& dtheta) const;
  // The stages of solve: the next active set, the fix of a set with no stick ring under moment
  // control, and the step's report and end state.
  enum class Stop { none, stalled, singular };
  bool next_active_set(const Eigen::VectorXd& tau, const Eigen::VectorXd& s,
                       const std::set<std::vector<int>>& seen, Eigen::VectorXi& state) const;
  void keep_one_sticking(const Eigen::VectorXd& tau, const Eigen::VectorXd& s, Eigen::VectorXi& state) const;
  void report(const Residual& res, int iterations, Stop stop, double dtheta, StepReport& rep) const;
  void end_state(const ContactState& prev, const Eigen::VectorXd& tau, const Eigen::VectorXd& s,
                 StepReport& rep, ContactState& next) const;

  const RingProblem& p_;
  SolverConfig cfg_;
  int n_;
};

bool AxisymSolver::solve_set(const Eigen::VectorXi& state, const Eigen::VectorXd& tau_old, Control control,
                             double target, double dtheta_fixed, Eigen::VectorXd& tau, double& dtheta) const {
  const Rings& R = p_.rings;
  std::vector<int> stick;
  for (int i = 0; i < n_; ++i) {
    if (state[i] == 0)
      stick.push_back(i);
    else
      tau[i] = state[i] * p_.bound[i];
  }
  const int m = static_cast<int>(stick.size());
  // The stick rings' equations s_i = 0: C_SS τ_S = C τ_old − C_SL τ_L + r_S dθ.
  const Eigen::VectorXd Ct_old = p_.C * tau_old;
  Eigen::MatrixXd CSS(m, m);
  Eigen::MatrixXd rhs(m, 2);
  for (int a = 0; a < m; ++a) {
    const int i = stick[a];
    double b = Ct_old[i];
    for (int j = 0; j < n_; ++j)
      if (state[j] != 0) b -= p_.C(i, j) * tau[j];
    rhs(a, 0) = b;
    rhs(a, 1) = R.r[i];
    for (int c = 0; c < m; ++c) CSS(a, c) = p_.C(i, stick[c]);
  }
  if (control == Control::twist) {
    dtheta = dtheta_fixed;
    if (m == 0) return true;
  } else if (m == 0) {
    return false;  // every ring slipping carries M_max only: no twist meets another moment
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(CSS);
  const Eigen::MatrixXd X = lu.solve(rhs);  // columns: response to the loads, to a unit twist
  if (control == Control::moment) {
    // Σ m_i τ_i = M fixes dθ through the stick disc's stiffness m_Sᵀ C_SS⁻¹ r_S.
    double M_rest = target, k = 0.0;
    for (int i = 0; i < n_; ++i)
      if (state[i] != 0) M_rest -= R.moment[i] * tau[i];
    for (int a = 0; a < m; ++a) {
      M_rest -= R.moment[stick[a]] * X(a, 0);
      k += R.moment[stick[a]] * X(a, 1);
    }
    if (!(k > 0.0)) return false;
    dtheta = M_rest / k;
  }
  for (int a = 0; a < m; ++a) tau[stick[a]] = X(a, 0) + dtheta * X(a, 1);
  return true;
}

StepReport AxisymSolver::solve(const ContactState& prev, const StepTarget& target, ContactState& next) {
  const Rings& R = p_.rings;
  const Control control = target.control;
  Eigen::VectorXd tau_old(n_);
  for (int i = 0; i < n_; ++i) tau_old[i] = prev.F[2 * i + 1] / R.area[i];
  const double twist_old = prev.motion.twist;
  const double dtheta_fixed = control == Control::twist ? target.value - twist_old : 0.0;

  // First active set: the rings that slipped in the last step go on slipping if the load goes on
  // the same way; at a reversal every ring sticks first.
  const double direction = control == Control::twist ? dtheta_fixed : target.value - prev.M;
  Eigen::VectorXi state = Eigen::VectorXi::Zero(n_);
  for (int i = 0; i < n_; ++i)
    if (p_.bound[i] == 0.0)
      state[i] = 1;  // outside the contact: its traction is its bound, zero
    else if (prev.slip.size() == n_ && prev.slip[i] != 0 && tau_old[i] * direction > 0.0)
      state[i] = tau_old[i] > 0.0 ? 1 : -1;

  Eigen::VectorXd tau = tau_old, s(n_);
  double dtheta = dtheta_fixed;
  Residual res = ring_residual(p_, tau_old, tau, dtheta, control, target.value, twist_old, &s);
  std::set<std::vector<int>> seen;
  int it = 0;
  Stop stop = Stop::none;
  for (; res.max() > cfg_.tolerance && it < cfg_.max_iterations; ++it) {
    if (it > 0 && !next_active_set(tau, s, seen, state)) {
      stop = Stop::stalled;
      break;
    }
    if (control == Control::moment && (state.array() == 0).count() == 0) keep_one_sticking(tau, s, state);
    seen.insert(std::vector<int>(state.data(), state.data() + n_));
    if (!solve_set(state, tau_old, control, target.value, dtheta_fixed, tau, dtheta)) {
      stop = Stop::singular;
      break;
    }
    res = ring_residual(p_, tau_old, tau, dtheta, control, target.value, twist_old, &s);
    if (!std::isfinite(res.max())) break;
  }
  StepReport rep;
  report(res, it, stop, dtheta, rep);
  end_state(prev, tau, s, rep, next);
  return rep;
}

// The next active set from z = τ + s/C_ii (a slip s turned into the traction that causes it);
// false when it is the same set again, whose solve would be the same (rounding keeps its residual
// above the tolerance).
bool AxisymSolver::next_active_set(const Eigen::VectorXd& tau, const Eigen::VectorXd& s,
                                   const std::set<std::vector<int>>& seen, Eigen::VectorXi& state) const {
  const Rings& R = p_.rings;
  Eigen::VectorXi fresh(n_);
  int worst = -1;
  double worst_violation = -1.0;
  for (int i = 0; i < n_; ++i) {
    const double z = tau[i] + s[i] / p_.C(i, i);
    fresh[i] = p_.bound[i] == 0.0 ? 1 : std::abs(z) > p_.bound[i] ? (z > 0.0 ? 1 : -1) : 0;
    const double violation = R.area[i] * std::abs(tau[i] - std::clamp(z, -p_.bound[i], p_.bound[i]));
    if (fresh[i] != state[i] && violation > worst_violation) worst = i, worst_violation = violation;
  }
  if (fresh == state) return false;
  // A set seen before means the iteration cycles: change only the ring that violates most.
  if (seen.count(std::vector<int>(fresh.data(), fresh.data() + n_)) && worst >= 0) {
    fresh = state;
    fresh[worst] = std::abs(tau[worst] + s[worst] / p_.C(worst, worst)) > p_.bound[worst]
                       ? (tau[worst] + s[worst] / p_.C(worst, worst) > 0.0 ? 1 : -1)
                       : 0;
  }
  state = fresh;
  return true;
}

// Every ring slipping cannot meet a moment below M_max: keep the ring nearest to sticking.
void AxisymSolver::keep_one_sticking(const Eigen::VectorXd& tau, const Eigen::VectorXd& s,
                                     Eigen::VectorXi& state) const {
  int best = -1;
  double nearest = 0.0;
  for (int i = 0; i < n_; ++i) {
    if (p_.bound[i] == 0.0) continue;  // outside the contact: never sticks
    const double ratio = std::abs(tau[i] + s[i] / p_.C(i, i)) / p_.bound[i];
    if (best < 0 || ratio < nearest) best = i, nearest = ratio;
  }
  if (best >= 0) state[best] = 0;
}

// The report, with why the iteration stopped short, and the rigid motion: a rotation dθ about
// the circle's centre.
void AxisymSolver::report(const Residual& res, int iterations, Stop stop, double dtheta,
                          StepReport& rep) const {
  rep.iterations = iterations;
  rep.residual = res.max();
  rep.converged = res.max() <= cfg_.tolerance;
  if (!rep.converged) {
    std::ostringstream why;
    if (stop == Stop::singular)
      why << "the stick rings' system is singular";
    else if (stop == Stop::stalled)
      why << "the active set repeats with the residual " << res.max() << " above the tolerance "
          << cfg_.tolerance << " (cone " << res.cone << ", complementarity " << res.complementarity
          << ", moment " << res.moment << ")";
    else if (!std::isfinite(res.max()))
      why << "the iteration produced a non-finite value";
    else
      why << "residual " << res.max() << " above the tolerance " << cfg_.tolerance << " after " << iterations
          << " iterations " << res.parts();
    rep.why = why.str();
  }
  const Rings& R = p_.rings;
  rep.increment.twist = dtheta;
  rep.increment.dx = dtheta * R.centre.y();
  rep.increment.dy = -dtheta * R.centre.x();
}

// The rings as the driver's elements (ring_grid): (radial, circumferential) = (x, y).
void AxisymSolver::end_state(const ContactState& prev, const Eigen::VectorXd& tau, const Eigen::VectorXd& s,
                             StepReport& rep, ContactState& next) const {
  const Rings& R = p_.rings;
  next.F = Eigen::VectorXd::Zero(2 * n_);
  next.s = Eigen::VectorXd::Zero(2 * n_);
  next.slip.resize(n_);
  rep.dissipation = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double F = tau[i] * R.area[i];
    next.F[2 * i + 1] = F;  // (radial, circumferential) = (x, y) at the ring's element
    next.s[2 * i + 1] = s[i];
    next.slip[i] = p_.bound[i] > 0.0 && std::abs(tau[i] + s[i] / p_.C(i, i)) > p_.bound[i] ? 1 : 0;
    rep.dissipation += F * s[i];
  }
  next.M = tau.dot(R.moment);
  next.motion.twist = prev.motion.twist + rep.increment.twist;
  next.motion.dx = prev.motion.dx + rep.increment.dx;
  next.motion.dy = prev.motion.dy + rep.increment.dy;
}

}  // namespace

std::unique_ptr<StepSolver> make_axisym_solver(const RingProblem& problem, const SolverConfig& config) {
  return std::make_unique<AxisymSolver>(problem, config);
}

}  // namespace torslip
