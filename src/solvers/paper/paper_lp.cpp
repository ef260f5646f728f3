// The `paper-lp` solver: the seed paper's procedure (its Sections 3.1–3.3).
//
//   pre-processor   force directions φ̂_k at a fixed centre c, iterated to their fixed point
//                   (include/torslip/paper.hpp, FixedCentreLp)
//   modified LP     S F + Y1 = r γ, F + Y2 = g, Σ (θ̂·φ̂) r F = M, Y1_k Y2_k = 0, by the
//                   restricted-basis simplex of Conry and Seireg (include/torslip/simplex.hpp)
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

// ---------------------------------------------------------------------------------------------
// Fixed-centre program with the direction pre-processor.

FixedCentreLp::FixedCentreLp(const ContactProblem& p, double tol, int max_it)
    : p_(p), A_(p.A.dense()), tol_(tol), max_it_(max_it) {
  const int n2 = p.A.size();
  if (!A_) {
    own_.resize(n2, n2);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n2);
    for (int j = 0; j < n2; ++j) {
      e[j] = 1.0;
      p.A.apply(e, own_.col(j));
      e[j] = 0.0;
    }
    A_ = &own_;
  }
  psi_ = Eigen::VectorXd::Zero(p.size());
}

void FixedCentreLp::forget() {
  psi_.setZero();
  basis_.clear();
}

FixedCentreResult FixedCentreLp::solve(const Eigen::Vector2d& c, double M_signed) {
  const int N = p_.size();
  const double sgn = M_signed < 0.0 ? -1.0 : 1.0;
  const double M = std::abs(M_signed);
  const double gbar = p_.g.mean();
  const double rho = p_.rho;
  const double L = p_.radius;
  const Eigen::MatrixXd& A = *A_;

  FixedCentreResult out;
  out.centre = c;
  // Geometry about c.
  Eigen::VectorXd r(N);
  Eigen::MatrixXd th(2, N);
  for (int k = 0; k < N; ++k) {
    const Eigen::Vector2d d(p_.grid.x[k] - c.x(), p_.grid.y[k] - c.y());
    r[k] = d.norm();
    th.col(k) = r[k] > 1e-12 * L ? Eigen::Vector2d(-d.y(), d.x()) / r[k] : Eigen::Vector2d(1.0, 0.0);
  }

  // The program in scaled unknowns, all of order one:
  //   F̃ = F/ḡ, γ̃ = γ ρ L/ḡ, Ỹ1 = ρ Y1/ḡ, Ỹ2 = Y2/ḡ  (ρ: inverse mean self-compliance).
  // Columns: F̃ 0..N−1 | γ̃ N | Ỹ1 N+1..2N | Ỹ2 2N+1..3N; rows: slip N | force N | moment 1.
  LinearProgram lp;
  lp.A = Eigen::MatrixXd::Zero(2 * N + 1, 3 * N + 1);
  lp.b = Eigen::VectorXd::Zero(2 * N + 1);
  for (int k = 0; k < N; ++k) {
    lp.A(k, N) = -r[k] / L;
    lp.A(k, N + 1 + k) = 1.0;
    lp.A(N + k, k) = 1.0;
    lp.A(N + k, 2 * N + 1 + k) = 1.0;
    lp.b[N + k] = p_.g[k] / gbar;
    lp.complements.emplace_back(N + 1 + k, 2 * N + 1 + k);  // (Y1_k, Y2_k)
  }
  lp.b[2 * N] = M / (gbar * L);
  std::vector<int> stick_basis(2 * N + 1);
  for (int k = 0; k < N; ++k) stick_basis[k] = k, stick_basis[N + k] = 2 * N + 1 + k;
  stick_basis[2 * N] = (3 * N + 1) + 2 * N;

  Eigen::MatrixXd phi(2, N), APhi(2 * N, N);
  Eigen::VectorXd F(2 * N), u(2 * N);
  SimplexResult sr;
  for (int it = 0; it < max_it_; ++it) {
    for (int k = 0; k < N; ++k) {
      const double cs = std::cos(psi_[k]), sn = std::sin(psi_[k]);
      phi.col(k) = Eigen::Vector2d(cs * th(0, k) - sn * th(1, k), sn * th(0, k) + cs * th(1, k));
    }
    for (int l = 0; l < N; ++l) APhi.col(l) = A.col(2 * l) * phi(0, l) + A.col(2 * l + 1) * phi(1, l);
    for (int l = 0; l < N; ++l)
      for (int k = 0; k < N; ++k) lp.A(k, l) = rho * (th(0, k) * APhi(2 * k, l) + th(1, k) * APhi(2 * k + 1, l));
    for (int k = 0; k < N; ++k) lp.A(2 * N, k) = th.col(k).dot(phi.col(k)) * r[k] / L;

    // Starts: the last optimal basis; else the unloaded all-stick basis (F_k and Y2_k basic,
    // the moment row's artificial), from which phase 1 follows the loading path; else the
    // paper's all-artificial start.
    std::vector<std::vector<int>> starts;
    if (!basis_.empty()) starts.push_back(basis_);
    starts.push_back(stick_basis);
    sr = solve_simplex(lp, SimplexOptions{}, starts);
    ++out.direction_iterations;
    out.pivots += sr.pivots;
    if (sr.warm) ++out.warm_solves;
    if (sr.status != SimplexStatus::optimal) {
      std::ostringstream why;
      why << "the modified linear program at centre (" << c.x() << ", " << c.y() << ") m is "
          << to_string(sr.status) << " (Σz = " << sr.infeasibility * gbar << " in force units)";
      if (sr.status == SimplexStatus::infeasible || sr.status == SimplexStatus::blocked)
        why << "; the moment " << M << " N·m may exceed what the fixed directions can carry about this centre";
      out.why = why.str();
      basis_.clear();
      return out;
    }
    basis_ = sr.basis;
    for (int k = 0; k < N; ++k) F.segment<2>(2 * k) = gbar * sr.x[k] * phi.col(k);
    out.gamma = sr.x[N] * gbar / (rho * L);

    // Direction update, one linear solve over all elements with the LP's circumferential
    // forces held: a sticking element k takes a radial force y_k r̂_k so that its radial
    // displacement vanishes (its displacement becomes circumferential about c); a slipping one
    // turns along its friction circle by y_k n̂_k (n̂_k ⊥ φ̂_k) until its slip is parallel to
    // its force. With V the columns v_k (r̂_k or n̂_k) and F⁰ the held forces, the conditions
    // v_kᵀ s_k = c_k y_k (c_k = λ_k/g_k on slip, λ_k the slip along φ̂_k, the circle's curvature;
    // 0 on stick) are the symmetric system (VᵀAV + C) y = Vᵀ(W γ − A F⁰). Element by element
    // (a Jacobi sweep) the same update diverges on fine grids: the 1/r kernel couples too strongly.
    u.noalias() = APhi * (gbar * sr.x.head(N));
    Eigen::VectorXd F0(2 * N), Cdiag = Eigen::VectorXd::Zero(N);
    Eigen::MatrixXd V(2, N);
    for (int k = 0; k < N; ++k) {
      const Eigen::Vector2d Fk = F.segment<2>(2 * k);
      if (sr.x[N + 1 + k] > 1e-9) {
        V.col(k) = Eigen::Vector2d(-phi(1, k), phi(0, k));
        F0.segment<2>(2 * k) = Fk;
        const Eigen::Vector2d sk = out.gamma * r[k] * th.col(k) - u.segment<2>(2 * k);
        Cdiag[k] = std::max(phi.col(k).dot(sk), 0.0) / p_.g[k];
      } else {
        V.col(k) = Eigen::Vector2d(th(1, k), -th(0, k));  // r̂_k
        F0.segment<2>(2 * k) = th.col(k).dot(Fk) * th.col(k);
      }
    }
    Eigen::MatrixXd AV(2 * N, N);
    for (int l = 0; l < N; ++l) AV.col(l) = A.col(2 * l) * V(0, l) + A.col(2 * l + 1) * V(1, l);
    Eigen::MatrixXd K(N, N);
    for (int l = 0; l < N; ++l)
      for (int k = 0; k < N; ++k) K(k, l) = V(0, k) * AV(2 * k, l) + V(1, k) * AV(2 * k + 1, l);
    K.diagonal() += Cdiag;
    const Eigen::VectorXd AF0 = A * F0;
    Eigen::VectorXd rhs_y(N);
    for (int k = 0; k < N; ++k)
      rhs_y[k] = V.col(k).dot(out.gamma * r[k] * th.col(k) - AF0.segment<2>(2 * k));
    const Eigen::VectorXd y = K.ldlt().solve(rhs_y);
    Eigen::VectorXd Fn = F0;
    for (int k = 0; k < N; ++k) Fn.segment<2>(2 * k) += y[k] * V.col(k);
    double change = 0.0;
    Eigen::VectorXd psi_new = psi_;
    for (int k = 0; k < N; ++k) {
      const Eigen::Vector2d z = Fn.segment<2>(2 * k);
      if (z.norm() <= 1e-14 * gbar) continue;
      const double ang = std::atan2(th(0, k) * z.y() - th(1, k) * z.x(), th.col(k).dot(z));
      // A force turned more than ~70° off θ̂ carries almost no moment: keep the LP well posed.
      psi_new[k] = std::clamp(ang, -1.2, 1.2);
      change = std::max(change, std::abs(psi_new[k] - psi_[k]) * F.segment<2>(2 * k).norm() / gbar);
    }
    out.direction_change = change;
    if (change <= tol_) {
      out.directions_converged = true;
      break;  // keep the directions the LP used: F is consistent with them
    }
    psi_ = psi_new;
  }
  if (!out.directions_converged) {
    std::ostringstream why;
    why << "force directions still changing by " << out.direction_change << " (relative) after "
        << max_it_ << " pre-processor iterations";
    out.why = why.str();
  }
  out.ok = true;
  out.F = sgn * F;
  out.gamma *= sgn;
  out.Y1 = sr.x.segment(N + 1, N) * gbar / rho;
  out.slip.resize(N);
  for (int k = 0; k < N; ++k) out.slip[k] = sr.x[N + 1 + k] > 1e-9 ? 1 : 0;
  out.force = Eigen::Vector2d::Zero();
  for (int k = 0; k < N; ++k) out.force += out.F.segment<2>(2 * k);
  return out;
}

// ---------------------------------------------------------------------------------------------

namespace {

class PaperLpSolver final : public paper::PaperSolver {
 public:
  PaperLpSolver(const ContactProblem& p, const SolverConfig& c)
      : p_(p), cfg_(c), tol_(std::max(c.tolerance, 1e-8)), lp_(p, 0.1 * tol_, 200) {}
  std::string name() const override { return "paper-lp"; }
  StepReport solve(const ContactState& prev, const StepTarget& target, ContactState& next) override;

 private:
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
  bool ok = residual(u0, R0);
  std::string how;
  const ContactSymmetry& sym = p_.symmetry;
  if (ok && R0.norm() > tol_ && !sym.half_turn && (sym.mirror_y_line != sym.mirror_x_line)) {
    // A mirror line through the centroid holds the centre: the paper's linear interpolation is
    // a secant iteration in one coordinate, along that line, on the component of Σ F across it
    // (a turn about a centre moved along the line pushes across it; the component along the
    // line vanishes by symmetry).
    const int axis = sym.mirror_y_line ? 0 : 1, across = 1 - axis;
    Eigen::Vector2d ua = u0, ub = u0, Ra = R0, Rb;
    ub[axis] += 0.1;
    ok = residual(ub, Rb);
    int it = 0;
    for (; ok && best_norm_ > tol_ && it < cfg_.max_iterations; ++it) {
      const double slope = (Rb[across] - Ra[across]) / (ub[axis] - ua[axis]);
      if (!(std::abs(slope) > 0.0)) {
        fail_ = "the net force does not change along the symmetry line";
        ok = false;
        break;
      }
      Eigen::Vector2d uc = ub;
      uc[axis] -= Rb[across] / slope;
      ua = ub, Ra = Rb, ub = uc;
      ok = residual(ub, Rb);
    }
    how = "secant along the symmetry line, " + std::to_string(it) + " iterations";
  } else if (ok && R0.norm() > tol_) {
    // Two more starting centres, a tenth of the contact's radius away along x and y: their
    // secant is the linear interpolation of the paper, and the Picard iteration's matrix.
    const double delta = 0.1;
    Eigen::Vector2d R1, R2;
    ok = residual(u0 + Eigen::Vector2d(delta, 0.0), R1) && residual(u0 + Eigen::Vector2d(0.0, delta), R2);
    if (ok) {
      J_.col(0) = (R1 - R0) / delta;
      J_.col(1) = (R2 - R0) / delta;
      if (!(std::abs(J_.determinant()) > 1e-14 * J_.squaredNorm())) {
        ok = false;
        fail_ = "the secant matrix of the net force against the centre is singular";
      }
    }
    if (ok && best_norm_ > tol_) {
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
      how = "KINSOL Picard+Anderson " + std::to_string(nni) + " iterations, " + paper::kinsol_flag(flag);
      if (flag < 0 && fail_.empty()) fail_ = "KINSOL's centre iteration failed: " + paper::kinsol_flag(flag);
    }
  }

  if (!have_best_) {
    rep.why = fail_.empty() ? "no fixed-centre solution" : fail_;
    rep.iterations = diag_.centre_iterations;
    return rep;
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
  d << "centre (" << s.centre.x() << ", " << s.centre.y() << ") m, gamma " << s.gamma << " rad, |sum F|/sum g "
    << best_norm_ << " (tol " << tol_ << "), " << diag_.centre_iterations << " centres, "
    << diag_.direction_iterations << " LP solves (" << diag_.warm_solves << " warm), " << diag_.pivots
    << " pivots" << (how.empty() ? "" : "; " + how) << "; exact-problem residual " << res.max();
  diag_.details = d.str();
  if (!rep.converged) {
    std::ostringstream why;
    why << "centre iteration stopped with |sum F|/sum g = " << best_norm_ << " above " << tol_;
    if (!fail_.empty()) why << ": " << fail_;
    rep.why = why.str();
  }
  return rep;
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
