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
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include "torslip/solvers/axisym.hpp"
#include "torslip/solvers/factories.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip {

RingProblem::RingProblem(const Rings& r, double c) : rings(r), compliance(c), C(ring_influence(r, c)) {
  const int n = r.size();
  g = r.friction.cwiseProduct(r.P);
  bound = g.cwiseQuotient(r.area);
  rho.resize(n);
  double self = 0.0;
  for (int i = 0; i < n; ++i) {
    rho[i] = r.area[i] / C(i, i);
    self += C(i, i) / r.area[i];
  }
  rho_mean = n / self;
  radius = std::sqrt(g.dot(r.r.cwiseProduct(r.r)) / g.sum());
  lever = g.dot(r.r);
  max_moment = bound.dot(r.moment);  // = Σ g_i r_i: r_i is the moment radius m_i / area_i
}

Residual ring_residual(const RingProblem& p, const Eigen::VectorXd& tau_old, const Eigen::VectorXd& tau,
                       double dtheta, Control control, double target, double twist_old,
                       Eigen::VectorXd* slip_out) {
  const int n = p.size();
  Eigen::VectorXd s = dtheta * p.rings.r - p.C * (tau - tau_old);
  Residual res;
  const double g_mean = p.g.mean();
  for (int i = 0; i < n; ++i) {
    const double t = p.bound[i];
    res.cone = std::max(res.cone, std::max(std::abs(tau[i]) - t, 0.0) / t);
    const double z = std::clamp(tau[i] + s[i] / p.C(i, i), -t, t);
    res.complementarity = std::max(res.complementarity, p.rings.area[i] * std::abs(tau[i] - z) / g_mean);
  }
  res.force = 0.0;  // a circumferential traction on rings has no resultant force
  if (control == Control::moment)
    res.moment = std::abs(tau.dot(p.rings.moment) - target) / p.lever;
  else
    res.moment = std::abs(twist_old + dtheta - target) * p.radius * p.rho_mean / g_mean;
  if (!std::isfinite(res.cone + res.complementarity + res.moment)) res.cone = std::numeric_limits<double>::infinity();
  if (slip_out) *slip_out = std::move(s);
  return res;
}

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
  bool solve_set(const Eigen::VectorXi& state, const Eigen::VectorXd& tau_old, Control control,
                 double target, double dtheta_fixed, Eigen::VectorXd& tau, double& dtheta) const;

  const RingProblem& p_;
  SolverConfig cfg_;
  int n_;
};

bool AxisymSolver::solve_set(const Eigen::VectorXi& state, const Eigen::VectorXd& tau_old, Control control,
                             double target, double dtheta_fixed, Eigen::VectorXd& tau, double& dtheta) const {
  const Rings& R = p_.rings;
  std::vector<int> stick;
  for (int i = 0; i < n_; ++i) {
    if (state[i] == 0) stick.push_back(i);
    else tau[i] = state[i] * p_.bound[i];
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
    if (prev.slip.size() == n_ && prev.slip[i] != 0 && tau_old[i] * direction > 0.0) state[i] = tau_old[i] > 0.0 ? 1 : -1;

  Eigen::VectorXd tau = tau_old, s(n_);
  double dtheta = dtheta_fixed;
  StepReport rep;
  Residual res = ring_residual(p_, tau_old, tau, dtheta, control, target.value, twist_old, &s);
  std::set<std::vector<int>> seen;
  int it = 0;
  bool singular = false, stalled = false;
  for (; res.max() > cfg_.tolerance && it < cfg_.max_iterations; ++it) {
    if (it > 0) {
      // The next active set from z = τ + s/C_ii (a slip s turned into the traction that causes it).
      Eigen::VectorXi fresh(n_);
      int worst = -1;
      double worst_violation = -1.0;
      for (int i = 0; i < n_; ++i) {
        const double z = tau[i] + s[i] / p_.C(i, i);
        fresh[i] = std::abs(z) > p_.bound[i] ? (z > 0.0 ? 1 : -1) : 0;
        const double violation = R.area[i] * std::abs(tau[i] - std::clamp(z, -p_.bound[i], p_.bound[i]));
        if (fresh[i] != state[i] && violation > worst_violation) worst = i, worst_violation = violation;
      }
      if (fresh == state) {
        stalled = true;  // the same set again gives the same solve: rounding keeps it above the tolerance
        break;
      }
      // A set seen before means the iteration cycles: change only the ring that violates most.
      if (seen.count(std::vector<int>(fresh.data(), fresh.data() + n_)) && worst >= 0) {
        fresh = state;
        fresh[worst] = std::abs(tau[worst] + s[worst] / p_.C(worst, worst)) > p_.bound[worst]
                           ? (tau[worst] + s[worst] / p_.C(worst, worst) > 0.0 ? 1 : -1)
                           : 0;
      }
      state = fresh;
    }
    if (control == Control::moment && (state.array() == 0).count() == 0) {
      // Every ring slipping cannot meet a moment below M_max: keep the ring nearest to sticking.
      int best = 0;
      for (int i = 1; i < n_; ++i)
        if (std::abs(tau[i] + s[i] / p_.C(i, i)) / p_.bound[i] <
            std::abs(tau[best] + s[best] / p_.C(best, best)) / p_.bound[best])
          best = i;
      state[best] = 0;
    }
    seen.insert(std::vector<int>(state.data(), state.data() + n_));
    if (!solve_set(state, tau_old, control, target.value, dtheta_fixed, tau, dtheta)) {
      singular = true;
      break;
    }
    res = ring_residual(p_, tau_old, tau, dtheta, control, target.value, twist_old, &s);
    if (!std::isfinite(res.max())) break;
  }

  rep.iterations = it;
  rep.residual = res.max();
  rep.converged = res.max() <= cfg_.tolerance;
  if (!rep.converged) {
    std::ostringstream why;
    if (singular)
      why << "the stick rings' system is singular";
    else if (stalled)
      why << "the active set repeats with the residual " << res.max() << " above the tolerance " << cfg_.tolerance
          << " (cone " << res.cone << ", complementarity " << res.complementarity << ", moment " << res.moment << ")";
    else if (!std::isfinite(res.max()))
      why << "the iteration produced a non-finite value";
    else
      why << "residual " << res.max() << " above the tolerance " << cfg_.tolerance << " after " << it
          << " iterations " << res.parts();
    rep.why = why.str();
  }
  // The rigid motion: a rotation dθ about the circle's centre.
  rep.increment.twist = dtheta;
  rep.increment.dx = dtheta * R.centre.y();
  rep.increment.dy = -dtheta * R.centre.x();

  next.F = Eigen::VectorXd::Zero(2 * n_);
  next.s = Eigen::VectorXd::Zero(2 * n_);
  next.slip.resize(n_);
  rep.dissipation = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double F = tau[i] * R.area[i];
    next.F[2 * i + 1] = F;  // (radial, circumferential) = (x, y) at the ring's element
    next.s[2 * i + 1] = s[i];
    next.slip[i] = std::abs(tau[i] + s[i] / p_.C(i, i)) > p_.bound[i] ? 1 : 0;
    rep.dissipation += F * s[i];
  }
  next.M = tau.dot(R.moment);
  next.motion.twist = twist_old + rep.increment.twist;
  next.motion.dx = prev.motion.dx + rep.increment.dx;
  next.motion.dy = prev.motion.dy + rep.increment.dy;
  return rep;
}

}  // namespace

std::unique_ptr<StepSolver> make_axisym_solver(const RingProblem& problem, const SolverConfig& config) {
  return std::make_unique<AxisymSolver>(problem, config);
}

}  // namespace torslip
