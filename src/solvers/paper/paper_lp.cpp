// The `paper-lp` solver: the seed paper's procedure (its Sections 3.1–3.3).
//
//   pre-processor   force directions φ̂_k at a fixed centre c, iterated to their fixed point
//                   (include/torslip/solvers/paper.hpp, FixedCentreLp: fixed_centre_lp.cpp)
//   modified LP     S F + Y1 = r γ, F + Y2 = g, Σ (θ̂·φ̂) r F = M, Y1_k Y2_k = 0, by the
//                   restricted-basis simplex of Conry and Seireg (include/torslip/solvers/
//                   simplex.hpp, simplex.cpp)
//   centre          c moved until the net tangential force Σ F vanishes: two extra starting
//                   centres give a secant Jacobian of Σ F(c), then KINSOL's Picard iteration with
//                   Anderson acceleration (a multisecant, Broyden-type update) on the 2-vector.
//
// Each step is solved from the unloaded state (a total, not incremental, formulation).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "paper_common.hpp"

namespace torslip {

namespace {

class PaperLpSolver final : public paper::PaperSolver {
 public:
  PaperLpSolver(const ContactProblem& p, const SolverConfig& c)
      : p_(p), cfg_(c), tol_(std::max(c.tolerance, 1e-8)), lp_(p, 0.1 * tol_, 200) {}
  std::string name() const override { return "paper-lp"; }
  StepReport solve(const ContactState& prev, const StepTarget& target, ContactState& next) override;

 private:
  // The centre iterations from the load centroid u0 = 0, where the net force is R0; each returns
  // how it went, for the diagnostics.
  std::string secant_along_mirror_line(const Eigen::Vector2d& u0, const Eigen::Vector2d& R0);
  std::string secant_then_picard(const Eigen::Vector2d& u0, const Eigen::Vector2d& R0);
  // The report and end state of the best centre visited.
  void finish(const StepTarget& target, const ContactState& prev, ContactState& next, const std::string& how,
              StepReport& rep);

  // Net force of the fixed-centre solution at c = centroid + L u, relative to Σ g.
  bool residual(const Eigen::Vector2d& u, Eigen::Vector2d& R) {
    const Eigen::Vector2d c = p_.centroid + p_.radius * u;
    for (const auto& [cu, cR] : seen_)  // KINSOL re-evaluates its initial guess
      if (cu == u) {
        R = cR;
        return true;
      }
    FixedCentreResult res = lp_.solve(c, M_);
    ++diag_.centre_iterations;
    diag_.direction_iterations += res.direction_iterations;
    diag_.pivots += res.pivots;
    diag_.warm_solves += res.warm_solves;
    if (!res.ok || !res.directions_converged) {
      fail_ = res.why;
      return false;
    }
    R = res.force / p_.g.sum();
    seen_.emplace_back(u, R);
    const double nr = R.norm();
    if (!have_best_ || nr < best_norm_) best_ = res, best_norm_ = nr, have_best_ = true;
    return true;
  }

  static int kin_residual(N_Vector uv, N_Vector fv, void* data) {
    auto* self = static_cast<PaperLpSolver*>(data);
    const double* u = N_VGetArrayPointer(uv);
    Eigen::Vector2d R;
    if (!self->residual(Eigen::Vector2d(u[0], u[1]), R)) return -1;
    double* f = N_VGetArrayPointer(fv);
    f[0] = R.x(), f[1] = R.y();
    return 0;
  }
  static int kin_jacobian(N_Vector, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector) {
    auto* self = static_cast<PaperLpSolver*>(data);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) SM_ELEMENT_D(J, i, j) = self->J_(i, j);
    return 0;
  }

  const ContactProblem& p_;
  SolverConfig cfg_;
  double tol_;
  FixedCentreLp lp_;
  double M_ = 0.0;
  Eigen::Matrix2d J_;
  FixedCentreResult best_;
  double best_norm_ = 0.0;
  bool have_best_ = false;
  std::string fail_;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> seen_;
};

StepReport PaperLpSolver::solve(const ContactState& prev, const StepTarget& target, ContactState& next) {
  StepReport rep;
  diag_ = PaperDiagnostics{};
  diag_.force_tolerance = tol_;
  if (paper::settle_without_solving(p_, target, prev, next, rep, diag_, last_F_, last_s_)) return rep;
  M_ = target.value;
  have_best_ = false;
  fail_.clear();
  seen_.clear();
  lp_.forget();  // total formulation: nothing from an earlier step may change the answer

  // Centre iteration. The starting centre is the load centroid; by symmetry it is already the
  // answer for an axisymmetric contact.
  Eigen::Vector2d u0 = Eigen::Vector2d::Zero(), R0;
  const bool ok = residual(u0, R0);
  std::string how;
  const ContactSymmetry& sym = p_.symmetry;
  if (ok && R0.norm() > tol_ && !sym.half_turn && (sym.mirror_y_line != sym.mirror_x_line))
    how = secant_along_mirror_line(u0, R0);
  else if (ok && R0.norm() > tol_)
    how = secant_then_picard(u0, R0);
  finish(target, prev, next, how, rep);
  return rep;
}

// A mirror line through the centroid holds the centre: the paper's linear interpolation is a
// secant iteration in one coordinate, along that line, on the component of Σ F across it (a turn
// about a centre moved along the line pushes across it; the component along the line vanishes by
// symmetry).
std::string PaperLpSolver::secant_along_mirror_line(const Eigen::Vector2d& u0, const Eigen::Vector2d& R0) {
  const ContactSymmetry& sym = p_.symmetry;
  const int axis = sym.mirror_y_line ? 0 : 1, across = 1 - axis;
  Eigen::Vector2d ua = u0, ub = u0, Ra = R0, Rb;
  ub[axis] += 0.1;
  bool ok = residual(ub, Rb);
  int it = 0;
  for (; ok && best_norm_ > tol_ && it < cfg_.max_iterations; ++it) {
    const double slope = (Rb[across] - Ra[across]) / (ub[axis] - ua[axis]);
    if (!(std::abs(slope) > 0.0)) {
      fail_ = "the net force does not change along the symmetry line";
      break;
    }
    Eigen::Vector2d uc = ub;
    uc[axis] -= Rb[across] / slope;
    ua = ub, Ra = Rb, ub = uc;
    ok = residual(ub, Rb);
  }
  return "secant along the symmetry line, " + std::to_string(it) + " iterations";
}

// Two more starting centres, a tenth of the contact's radius away along x and y: their secant is
// the linear interpolation of the paper, and the Picard iteration's matrix.
std::string PaperLpSolver::secant_then_picard(const Eigen::Vector2d& u0, const Eigen::Vector2d& R0) {
  const double delta = 0.1;
  Eigen::Vector2d R1, R2;
  bool ok = residual(u0 + Eigen::Vector2d(delta, 0.0), R1) && residual(u0 + Eigen::Vector2d(0.0, delta), R2);
  if (ok) {
    J_.col(0) = (R1 - R0) / delta;
    J_.col(1) = (R2 - R0) / delta;
    if (!(std::abs(J_.determinant()) > 1e-14 * J_.squaredNorm())) {
      ok = false;
      fail_ = "the secant matrix of the net force against the centre is singular";
    }
  }
  if (!ok || best_norm_ <= tol_) return "";
  paper::Kinsol kin(2, 2);
  const Eigen::Vector2d ub = (best_.centre - p_.centroid) / p_.radius;
  N_VGetArrayPointer(kin.u)[0] = ub.x();
  N_VGetArrayPointer(kin.u)[1] = ub.y();
  KINSetErrHandlerFn(kin.mem, paper::Kinsol::quiet, nullptr);
  KINInit(kin.mem, kin_residual, kin.u);
  KINSetUserData(kin.mem, this);
  KINSetLinearSolver(kin.mem, kin.LS, kin.J);
  KINSetJacFn(kin.mem, kin_jacobian);
  KINSetFuncNormTol(kin.mem, tol_);
  KINSetScaledStepTol(kin.mem, 1e-14);
  KINSetNumMaxIters(kin.mem, cfg_.max_iterations);
  const int flag = KINSol(kin.mem, kin.u, KIN_PICARD, kin.uscale, kin.fscale);
  long nni = 0;
  KINGetNumNonlinSolvIters(kin.mem, &nni);
  if (flag < 0 && fail_.empty()) fail_ = "KINSOL's centre iteration failed: " + paper::kinsol_flag(flag);
  return "KINSOL Picard+Anderson " + std::to_string(nni) + " iterations, " + paper::kinsol_flag(flag);
}

void PaperLpSolver::finish(const StepTarget& target, const ContactState& prev, ContactState& next,
                           const std::string& how, StepReport& rep) {
  if (!have_best_) {
    rep.why = fail_.empty() ? "no fixed-centre solution" : fail_;
    rep.iterations = diag_.centre_iterations;
    return;
  }
  // The best centre visited (KINSOL's last iterate is one of them).
  const FixedCentreResult& s = best_;
  diag_.centre = s.centre;
  diag_.gamma = s.gamma;
  diag_.force_residual = best_norm_;
  const Residual res =
      paper::finish_state(p_, s.F, s.gamma, s.centre, s.slip, target, prev, next, rep, last_F_, last_s_);
  rep.iterations = diag_.centre_iterations;
  rep.converged = best_norm_ <= tol_;
  std::ostringstream d;
  d << "centre (" << s.centre.x() << ", " << s.centre.y() << ") m, gamma " << s.gamma
    << " rad, |sum F|/sum g " << best_norm_ << " (tol " << tol_ << "), " << diag_.centre_iterations
    << " centres, " << diag_.direction_iterations << " LP solves (" << diag_.warm_solves << " warm), "
    << diag_.pivots << " pivots" << (how.empty() ? "" : "; " + how) << "; exact-problem residual "
    << res.max();
  diag_.details = d.str();
  if (!rep.converged) {
    std::ostringstream why;
    why << "centre iteration stopped with |sum F|/sum g = " << best_norm_ << " above " << tol_;
    if (!fail_.empty()) why << ": " << fail_;
    rep.why = why.str();
  }
}

}  // namespace

const PaperDiagnostics* paper_diagnostics(const StepSolver& solver) {
  const auto* p = dynamic_cast<const paper::PaperSolver*>(&solver);
  return p ? &p->diagnostics() : nullptr;
}

std::unique_ptr<StepSolver> make_paper_lp_solver(const ContactProblem& problem, const SolverConfig& config) {
  return std::make_unique<PaperLpSolver>(problem, config);
}

}  // namespace torslip
