// The `cone` step solver (private to src/solvers/cone/): the exact incremental problem with the
// full Coulomb disc at every element, solved by a semismooth Newton method on the stick/slip
// active set (docs/THEORY.md, "The `cone` solver").
//
// Unknowns: the element forces F and the rigid motion increment w. Each iteration splits the
// elements by z_k = F_k + ρ s_k (stick where |z_k| <= g_k, slip otherwise, direction t_k = z_k/|z_k|)
// and linearises: stick elements keep two force unknowns and the equations s_k = 0; slip elements
// are put on their friction circle and keep one unknown, the arc ψ_k along n_k ⊥ t_k, with the
// equation n_kᵀ s_k = 0 (slip parallel to the force) and its curvature term λ_k/g_k. With the
// equilibrium equations this is the symmetric saddle-point system
//     [K  Gᵀ] [ y ]   [r1]      K = PᵀAP + C   (P: the unknowns' directions, C: λ_k/g_k)
//     [G  0 ] [−dw] = [r2]      G = WᵀP        (W: rigid displacement field of w)
// solved by Cholesky of K and the 3×3 Schur complement (dense operator, direct_solve.cpp) or by
// projected conjugate gradients (FFT operator, projected_cg.cpp): the multipliers dw are the
// rigid motion. Large FFT grids start each step from the same step on a coarser grid
// (nested_start.cpp).
//
//   cone.cpp           the solver and its Newton iteration (start, iterate, finish)
//   active_set.cpp     one iteration's active set, its linear system and its full step
//   direct_solve.cpp   the system by Cholesky and the Schur complement (dense operator)
//   projected_cg.cpp   the system by projected preconditioned CG (FFT operator)
//   nested_start.cpp   the start from the step on a grid twice as coarse
#pragma once
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "coarse_grid.hpp"
#include "torslip/elastic/lattice_inverse.hpp"
#include "torslip/solvers/factories.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip::cone {

// Above this many unknowns a Cholesky factorisation costs more than the CG products.
inline constexpr int kDirectLimit = 6000;
// The forcing term, the relative accuracy asked of a CG solve: min(cap, factor × residual),
// which keeps Newton's fast convergence near the solution (Eisenstat and Walker). From the nested
// start the stick/slip split is nearly right and a loose solve does; from the previous state the
// split moves by a band an iteration and needs the tighter one (docs/THEORY.md, "The `cone`
// solver", says what the others cost).
inline constexpr double kEtaMaxNested = 1e-2, kEtaFactorNested = 0.1;
inline constexpr double kEtaMaxPlain = 1e-3, kEtaFactorPlain = 1e-2;
// Grids from this many elements start each step from the step solved on a coarser grid; the
// coarsest grid of the recursion has at least a quarter of it (docs/THEORY.md, "Nested start";
// what it saves: docs/PERFORMANCE.md).
inline constexpr int kNestedMin = 2000;
// The coarse step is solved to this residual, within this many iterations: its own
// discretisation error is larger, and a start is not worth a long search.
inline constexpr double kCoarseTolerance = 1e-5;
inline constexpr int kCoarseMaxIterations = 30;
// Slip unknowns with a curvature up to this multiple of their compliance go through the lattice
// inverse, the rest take the diagonal: the value that needed the fewest CG iterations among those
// tried (docs/THEORY.md, "Preconditioner").
inline constexpr double kSlipInLattice = 3.0;

// One Newton iteration's unknowns: element col_el[j] moves along col_v[j] (x and y for a stick
// element, n_k for a slip one); m = size() of them.
struct ActiveSet {
  std::vector<int> col_el;
  std::vector<Eigen::Vector2d> col_v;
  Eigen::VectorXi is_slip;  // per element
  Eigen::VectorXd lambda;   // slip estimate (|z_k| − g_k)/ρ, on the slip elements
  Eigen::VectorXd d0, Ad0;  // 2N: the slip forces' move onto their circles, and A d0
  int size() const { return static_cast<int>(col_el.size()); }
};

// The saddle-point system of one Newton iteration on the active set.
struct NewtonSystem {
  Eigen::MatrixXd Gt;     // m × nw: Gᵀ
  Eigen::VectorXd Cdiag;  // m: the curvature λ_k/g_k of the slip unknowns, 0 on stick
  Eigen::VectorXd r1;     // m: Pᵀ(s − A d0)
  Eigen::VectorXd r2;     // nw: target − Wᵀ(F + d0)
};

// What one step fixes for all of its Newton iterations.
struct Step {
  const ContactState& prev;
  const StepTarget& target;
  bool twist_control;
  // The rigid-motion components in the Newton system (w at the reference point, rotation scaled
  // by L): those whose channel is force-controlled (x, y) or moment-controlled (rotation), in
  // order; the others are prescribed and sit in w_given.
  int nw;
  std::array<int, 3> free;
  Eigen::Vector3d w_given;     // the prescribed components' increments (0 where free)
  Eigen::Vector3d target_res;  // the equilibrium equations' right-hand side (Fx, Fy, M_ref/L)
};

// A candidate (F, w), w at the centroid with its rotation scaled by L; its slips s (one operator
// product, shared by the convergence test and the merit), residual and merit.
struct Iterate {
  Eigen::VectorXd F, s;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  Residual res;
  double phi = 0.0;
};

class ConeSolver final : public StepSolver {
 public:
  ConeSolver(const ContactProblem& p, const SolverConfig& c, const Compliance* compliance);
  std::string name() const override { return "cone"; }
  bool incremental() const override { return true; }

  StepReport solve(const ContactState& prev, const StepTarget& target, ContactState& next) override;

 private:
  // (Σ F_x, Σ F_y, Σ (x̂ F_y − ŷ F_x)/L): the transpose of the rigid field.
  Eigen::Vector3d resultant(const Eigen::VectorXd& F) const {
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for (int k = 0; k < n_; ++k) {
      r[0] += F[2 * k];
      r[1] += F[2 * k + 1];
      r[2] += (xh_[k] * F[2 * k + 1] - yh_[k] * F[2 * k]) / L_;
    }
    return r;
  }
  // Natural-map residual vector (N) and the equilibrium residual, as one merit value.
  double merit(const Eigen::VectorXd& F, const Eigen::VectorXd& s, const Eigen::Vector3d& eq_res, int nw,
               const std::array<int, 3>& free) const {
    double m = 0.0;
    for (int k = 0; k < n_; ++k) {
      const Eigen::Vector2d Fk(F[2 * k], F[2 * k + 1]);
      Eigen::Vector2d z = Fk + p_.rho * Eigen::Vector2d(s[2 * k], s[2 * k + 1]);
      const double zn = std::hypot(z.x(), z.y());  // no overflow at 1e200
      if (zn > p_.g[k]) z *= p_.g[k] / zn;
      m += (Fk - z).squaredNorm();
    }
    // The force equations as one sum, then the moment (the same expressions as before the
    // displacement channels, so that torsion-only runs round the same way).
    bool eq[3] = {false, false, false};
    for (int j = 0; j < nw; ++j) eq[free[j]] = true;
    if (eq[0] && eq[1])
      m += eq_res.head<2>().squaredNorm();
    else if (eq[0] || eq[1])
      m += eq[0] ? eq_res[0] * eq_res[0] : eq_res[1] * eq_res[1];
    if (eq[2]) m += eq_res[2] * eq_res[2];
    return m;
  }
  // The rigid motion of w (at the reference point, rotation scaled by L) from the origin.
  RigidMotion to_origin(const Eigen::Vector3d& w) const;
  // The step's unknowns and equations, with the reference point its controls need.
  Step make_step(const ContactState& prev, const StepTarget& target);
  // x.res, x.s and x.phi of the candidate (x.F, x.w).
  void evaluate(const Step& step, Iterate& x) const;

  // cone.cpp: the Newton iteration's stages.
  Iterate plain_start(const Step& step) const;
  bool start_from_coarse(const Step& step, Iterate& x);
  bool solve_newton_system(bool nested, double residual, Eigen::VectorXd& y, Eigen::VectorXd& dw,
                           StepReport& rep);
  void line_search(const Step& step, const Eigen::VectorXd& F_full, const Eigen::VectorXd& dw,
                   Iterate& x) const;
  void finish(const Step& step, const Iterate& x, int iterations, StepReport& rep, ContactState& next) const;

  // active_set.cpp: set_ from z = F + ρ s (every element in stick for the elastic predictor),
  // sys_ on it, and the full Newton step from F.
  void classify(const Iterate& x, bool elastic_predictor);
  void assemble(const Step& step, const Iterate& x);
  Eigen::VectorXd full_step(const Eigen::VectorXd& F, const Eigen::VectorXd& y) const;

  // direct_solve.cpp: the reduced Newton system from the assembled matrix; false when K is not
  // positive definite.
  bool solve_direct(const Eigen::MatrixXd& A, Eigen::VectorXd& y, Eigen::VectorXd& dw);
  // projected_cg.cpp: projected conjugate gradients with operator products only, to the relative
  // accuracy `tolerance`; returns the CG iterations.
  int solve_projected_cg(double tolerance, Eigen::VectorXd& y, Eigen::VectorXd& dw) const;

  // nested_start.cpp: the same step on a grid twice as coarse, whose solution the Newton
  // iteration starts from.
  struct Coarse {
    CoarseGrid grid;
    std::unique_ptr<InfluenceOperator> A;
    std::unique_ptr<ContactProblem> problem;
    std::unique_ptr<StepSolver> solver;
  };
  void build_coarse(const Compliance& compliance);
  // The start interpolated from the coarse step: F_old plus the coarse increment of F/g, bilinear
  // on the coarse lattice, kept inside each friction circle; w the coarse rigid motion. Returns
  // false when the coarse step did not converge.
  bool nested_start(const ContactState& prev, const StepTarget& target, Eigen::VectorXd& F,
                    Eigen::Vector3d& w);

  const ContactProblem& p_;
  SolverConfig cfg_;
  std::unique_ptr<Coarse> coarse_;
  // The approximate inverse that preconditions CG (FFT products only), else the diagonal of K.
  std::unique_ptr<LatticeInverse> inverse_;
  int n_;
  // The point whose translation w holds: the centroid, except that a prescribed x (y) translation
  // is body 1's at the origin, so the reference's y (x) coordinate is 0 there.
  Eigen::Vector2d ref_;
  Eigen::ArrayXd xh_, yh_;  // element centres relative to the reference point, m
  double L_ = 1.0;          // the contact's RMS radius: scales the rotation unknown
  ActiveSet set_;
  NewtonSystem sys_;
  Eigen::MatrixXd AP_, K_;  // the direct solve's work buffers, kept at their largest size
};

}  // namespace torslip::cone
