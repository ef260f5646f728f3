// Pieces shared by the paper-lp and paper-nlp solvers (private to src/solvers/paper/).
#pragma once
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "torslip/solvers/paper.hpp"

namespace torslip::paper {

// Base of both solvers: the diagnostics of the last solve and the memory for the dissipation.
class PaperSolver : public StepSolver {
 public:
  const PaperDiagnostics& diagnostics() const { return diag_; }
  bool incremental() const override { return false; }

 protected:
  PaperDiagnostics diag_;
  Eigen::VectorXd last_F_, last_s_;  // the last state this solver produced (total slip)
};

// Owns one KINSOL instance with a dense linear solver on n unknowns.
struct Kinsol {
  explicit Kinsol(int n, long anderson = 0) {
    if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
    u = N_VNew_Serial(n, ctx);
    uscale = N_VNew_Serial(n, ctx);
    fscale = N_VNew_Serial(n, ctx);
    N_VConst(1.0, uscale);
    N_VConst(1.0, fscale);
    mem = KINCreate(ctx);
    if (anderson > 0) KINSetMAA(mem, anderson);  // must precede KINInit
    J = SUNDenseMatrix(n, n, ctx);
    LS = SUNLinSol_Dense(u, J, ctx);
  }
  ~Kinsol() {
    KINFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(J);
    N_VDestroy(u);
    N_VDestroy(uscale);
    N_VDestroy(fscale);
    SUNContext_Free(&ctx);
  }
  Kinsol(const Kinsol&) = delete;
  Kinsol& operator=(const Kinsol&) = delete;
  // KINSOL reports its failures through the return flag, which the solvers turn into `why`.
  static void quiet(int, const char*, const char*, char*, void*) {}

  SUNContext ctx = nullptr;
  N_Vector u = nullptr, uscale = nullptr, fscale = nullptr;
  void* mem = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
};

inline std::string kinsol_flag(int flag) {
  char* name = KINGetReturnFlagName(flag);
  std::string s = name ? name : "?";
  free(name);
  return s;
}

// The rigid motion "rotation γ about c": its displacement (dx − γ y, dy + γ x) vanishes at c.
inline RigidMotion rotation_about(double gamma, const Eigen::Vector2d& c) {
  RigidMotion w;
  w.twist = gamma;
  w.dx = gamma * c.y();
  w.dy = -gamma * c.x();
  return w;
}

// Fills the end-of-step state of a total (from the unloaded state) solution and the report's
// residual and dissipation. The dissipation of the step is Σ_k max(0, F_k·(s_k − s_prev,k)), with
// s_prev the slip of the previous state when this solver produced it (zero from the unloaded state).
inline Residual finish_state(const ContactProblem& p, const Eigen::VectorXd& F, double gamma,
                             const Eigen::Vector2d& c, const Eigen::VectorXi& slip, const StepTarget& target,
                             const ContactState& prev, ContactState& next, StepReport& rep,
                             Eigen::VectorXd& last_F, Eigen::VectorXd& last_s) {
  const int n = p.size();
  rep.increment = rotation_about(gamma, c);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2 * n);
  Eigen::VectorXd s;
  const Residual res = contact_residual(p, zero, F, rep.increment, target, RigidMotion{}, &s);
  rep.residual = res.max();
  Eigen::VectorXd s_prev = zero;
  if (last_F.size() == 2 * n && prev.F.size() == 2 * n &&
      (prev.F - last_F).norm() <= 1e-12 * (1.0 + F.norm()))
    s_prev = last_s;
  rep.dissipation = 0.0;
  for (int k = 0; k < n; ++k)
    rep.dissipation += std::max(0.0, F.segment<2>(2 * k).dot(s.segment<2>(2 * k) - s_prev.segment<2>(2 * k)));
  next.F = F;
  next.s = s;
  next.slip = slip;
  next.motion = rep.increment;
  next.M = 0.0;
  for (int k = 0; k < n; ++k) next.M += p.grid.x[k] * F[2 * k + 1] - p.grid.y[k] * F[2 * k];
  last_F = F;
  last_s = s;
  return res;
}

// The steps both solvers settle before solving anything: twist control (not defined for them),
// zero moment (the unloaded state) and a moment at or beyond gross slip. Returns true, with `rep`
// and (for zero moment) `next` filled, when the step is settled.
inline bool settle_without_solving(const ContactProblem& p, const StepTarget& target,
                                   const ContactState& prev, ContactState& next, StepReport& rep,
                                   PaperDiagnostics& diag, Eigen::VectorXd& last_F, Eigen::VectorXd& last_s) {
  const int n = p.size();
  if (target.control != Control::moment) {
    rep.why = "paper-lp/paper-nlp are moment-controlled";
    return true;
  }
  if (target.value == 0.0) {
    finish_state(p, Eigen::VectorXd::Zero(2 * n), 0.0, p.centroid, Eigen::VectorXi::Zero(n), target, prev,
                 next, rep, last_F, last_s);
    rep.converged = true;
    diag.centre = p.centroid;
    return true;
  }
  if (std::abs(target.value) >= p.max_moment) {
    std::ostringstream why;
    why << "moment " << target.value << " N·m at or beyond the largest the contact can carry, "
        << p.max_moment << " N·m (gross slip)";
    rep.why = why.str();
    return true;
  }
  return false;
}

}  // namespace torslip::paper
