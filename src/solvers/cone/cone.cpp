// The `cone` step solver: the exact incremental problem with the full Coulomb disc at every
// element, solved by a semismooth Newton method on the stick/slip active set.
//
// Unknowns: the element forces F and the rigid motion increment w. Each iteration splits the
// elements by z_k = F_k + ρ s_k (stick where |z_k| <= g_k, slip otherwise, direction t_k = z_k/|z_k|)
// and linearises: stick elements keep two force unknowns and the equations s_k = 0; slip elements
// are put on their friction circle and keep one unknown, the arc ψ_k along n_k ⊥ t_k, with the
// equation n_kᵀ s_k = 0 (slip parallel to the force) and its curvature term λ_k/g_k. With the
// equilibrium equations this is the symmetric saddle-point system
//     [K  Gᵀ] [ y ]   [r1]      K = PᵀAP + C   (P: the unknowns' directions, C: λ_k/g_k)
//     [G  0 ] [−dw] = [r2]      G = WᵀP        (W: rigid displacement field of w)
// solved by Cholesky of K and the 3×3 Schur complement: the multipliers dw are the rigid motion.
#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "torslip/solvers/factories.hpp"
#include "torslip/elastic/lattice_inverse.hpp"
#include "torslip/solvers/problem.hpp"
#include "coarse_grid.hpp"

namespace torslip {

namespace {

class ConeSolver final : public StepSolver {
 public:
  ConeSolver(const ContactProblem& p, const SolverConfig& c, const Compliance* compliance)
      : p_(p), cfg_(c), n_(p.size()) {
    xh_ = p.grid.x.array() - p.centroid.x();
    yh_ = p.grid.y.array() - p.centroid.y();
    L_ = p.radius;
    if (compliance && c.nested_start && !p.A.dense() && n_ >= kNestedMin) build_coarse(*compliance);
    if (compliance && c.lattice_preconditioner && !p.A.dense() && n_ > 1) {
      // A lattice whose periodic symbol rounding left indefinite keeps the diagonal (CG needs a
      // positive definite preconditioner); none of the grids tried has one.
      try {
        inverse_ = std::make_unique<LatticeInverse>(p.grid, *compliance);
      } catch (const std::runtime_error&) {
        inverse_.reset();
      }
    }
  }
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
  double merit(const Eigen::VectorXd& F, const Eigen::VectorXd& s, const Eigen::Vector3d& eq_res,
               bool twist_control) const {
    double m = 0.0;
    for (int k = 0; k < n_; ++k) {
      const Eigen::Vector2d Fk(F[2 * k], F[2 * k + 1]);
      Eigen::Vector2d z = Fk + p_.rho * Eigen::Vector2d(s[2 * k], s[2 * k + 1]);
      const double zn = std::hypot(z.x(), z.y());  // no overflow at 1e200
      if (zn > p_.g[k]) z *= p_.g[k] / zn;
      m += (Fk - z).squaredNorm();
    }
    m += eq_res.head<2>().squaredNorm();
    if (!twist_control) m += eq_res[2] * eq_res[2];
    return m;
  }

  // The same step on a grid twice as coarse, whose solution the Newton iteration starts from.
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
  Eigen::ArrayXd xh_, yh_;
  // Direct solve of the reduced Newton system from the assembled matrix.
  bool solve_direct(const Eigen::MatrixXd& A, int m, const std::vector<int>& col_el,
                    const std::vector<Eigen::Vector2d>& col_v, const Eigen::VectorXd& Cdiag,
                    const Eigen::MatrixXd& Gt, const Eigen::VectorXd& r1, const Eigen::VectorXd& r2,
                    Eigen::VectorXd& y, Eigen::VectorXd& dw);
  // Projected conjugate gradients with operator products only; returns the CG iterations.
  int solve_projected_cg(int m, const std::vector<int>& col_el, const std::vector<Eigen::Vector2d>& col_v,
                         const Eigen::VectorXd& Cdiag, const Eigen::MatrixXd& Gt, const Eigen::VectorXd& r1,
                         const Eigen::VectorXd& r2, double tolerance, Eigen::VectorXd& y, Eigen::VectorXd& dw);

  double L_ = 1.0;
  Eigen::MatrixXd AP_, K_;
  // Above this many unknowns a Cholesky factorisation costs more than the CG products.
  static constexpr int kDirectLimit = 6000;
  // The forcing term, the relative accuracy asked of a CG solve: min(cap, factor × residual),
  // which keeps Newton's quadratic convergence near the solution (Eisenstat and Walker). From the
  // nested start the stick/slip split is nearly right and a loose solve does (1e-2, 0.1; a cap
  // of 0.1 made the Newton iteration stall on the disconnected contact of tests/test_nested.cpp).
  // From the previous state the split moves by a band an iteration and needs the tighter one
  // (1e-3, 1e-2): the loose one took 15 and, in another run, 86 Newton iterations on 10⁶ elements.
  static constexpr double kEtaMaxNested = 1e-2, kEtaFactorNested = 0.1;
  static constexpr double kEtaMaxPlain = 1e-3, kEtaFactorPlain = 1e-2;
  // Grids from this many elements start each step from the step solved on a coarser grid; the
  // coarsest grid of the recursion has at least a quarter of it. The nested start halved the
  // time of the bench's hardest step from 2 040 elements on (docs/PERFORMANCE.md).
  static constexpr int kNestedMin = 2000;
  // The coarse step is solved to this residual, within this many iterations: its own
  // discretisation error is larger, and a start is not worth a long search.
  static constexpr double kCoarseTolerance = 1e-5;
  static constexpr int kCoarseMaxIterations = 30;
  // Slip unknowns with a curvature up to this multiple of their compliance go through the lattice
  // inverse, the rest take the diagonal. Of 0, 1, 3, 10, 100 and ∞, 3 needed the fewest CG
  // iterations on a model of the Newton matrix (a stick disc in a slip annulus, curvature 1 to
  // 10⁴ times the compliance, 32 to 512 elements across) and on the spheres' first step at 128
  // across from the plain start (44 iterations, against 48 to 72 for the others and 193 with the
  // diagonal throughout).
  static constexpr double kSlipInLattice = 3.0;
};

void ConeSolver::build_coarse(const Compliance& compliance) {
  auto c = std::make_unique<Coarse>();
  c->grid = coarsen(p_.grid);
  const ContactGrid& g = c->grid.grid;
  c->A = make_influence(g, compliance, OperatorKind::fft);
  c->problem = std::make_unique<ContactProblem>(g, *c->A);
  SolverConfig cc = cfg_;
  cc.tolerance = std::max(cfg_.tolerance, kCoarseTolerance);
  cc.max_iterations = std::min(cfg_.max_iterations, kCoarseMaxIterations);
  c->solver = std::make_unique<ConeSolver>(*c->problem, cc, &compliance);
  coarse_ = std::move(c);
}

bool ConeSolver::nested_start(const ContactState& prev, const StepTarget& target, Eigen::VectorXd& F,
                              Eigen::Vector3d& w) {
  const Coarse& c = *coarse_;
  // A target the coarse contact cannot carry (its largest moment differs from this one's by the
  // discretisation) would only cost the coarse solver its iteration limit.
  if (target.control == Control::moment && std::abs(target.value) >= c.problem->max_moment) return false;
  const int m = c.problem->size();
  ContactState prev_c = ContactState::unloaded(m), next_c;
  for (int k = 0; k < n_; ++k) prev_c.F.segment<2>(2 * c.grid.parent[k]) += prev.F.segment<2>(2 * k);
  prev_c.motion = prev.motion;
  const StepReport rc = c.solver->solve(prev_c, target, next_c);
  if (!rc.converged) return false;
  // The coarse increment of the utilisation F/g, per coarse element.
  Eigen::VectorXd dtau = next_c.F - prev_c.F;
  for (int j = 0; j < m; ++j) {
    const double gj = c.problem->g[j];
    dtau.segment<2>(2 * j) *= gj > 0.0 ? 1.0 / gj : 0.0;
  }
  // Fine cell i lies at coarse lattice coordinate (i − 1/2)/2: bilinear weights over the four
  // nearest coarse centres, renormalised over those that hold an element.
  const ContactGrid& fg = p_.grid;
  F = prev.F;
  for (int k = 0; k < n_; ++k) {
    const double xi = 0.5 * (fg.ix[k] - 0.5), eta = 0.5 * (fg.iy[k] - 0.5);
    const int bx = static_cast<int>(std::floor(xi)), by = static_cast<int>(std::floor(eta));
    const double fx = xi - bx, fy = eta - by;
    Eigen::Vector2d d = Eigen::Vector2d::Zero();
    double wsum = 0.0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const int j = c.grid.element_at(bx + a, by + b);
        if (j < 0) continue;
        const double wt = (a ? fx : 1.0 - fx) * (b ? fy : 1.0 - fy);
        d += wt * dtau.segment<2>(2 * j);
        wsum += wt;
      }
    if (wsum > 0.0) d /= wsum;
    Eigen::Vector2d Fk = F.segment<2>(2 * k) + p_.g[k] * d;
    const double fn = std::hypot(Fk.x(), Fk.y());
    if (fn > p_.g[k]) Fk *= p_.g[k] / fn;
    F.segment<2>(2 * k) = Fk;
  }
  // The coarse rigid motion, from the origin to this grid's centroid.
  const RigidMotion& r = rc.increment;
  w = Eigen::Vector3d(r.dx - r.twist * p_.centroid.y(), r.dy + r.twist * p_.centroid.x(), L_ * r.twist);
  return true;
}

bool ConeSolver::solve_direct(const Eigen::MatrixXd& A, int m, const std::vector<int>& col_el,
                              const std::vector<Eigen::Vector2d>& col_v, const Eigen::VectorXd& Cdiag,
                              const Eigen::MatrixXd& Gt, const Eigen::VectorXd& r1, const Eigen::VectorXd& r2,
                              Eigen::VectorXd& y, Eigen::VectorXd& dw) {
  const int nw = static_cast<int>(Gt.cols());
  // Work buffers are kept at their largest size: reallocating them every iteration costs more in
  // page faults than the arithmetic.
  if (AP_.rows() != 2 * n_) {
    AP_.resize(2 * n_, 2 * n_);
    K_.resize(2 * n_, 2 * n_);
  }
  auto AP = AP_.leftCols(m);
  for (int j = 0; j < m; ++j) {
    const int l = col_el[j];
    AP.col(j) = A.col(2 * l) * col_v[j].x() + A.col(2 * l + 1) * col_v[j].y();
  }
  auto K = K_.topLeftCorner(m, m);
  // K = Pᵀ (AP) + C, column by column (contiguous in memory).
  for (int j = 0; j < m; ++j) {
    const double* apj = AP.col(j).data();
    double* kj = K.col(j).data();
    for (int i = 0; i < m; ++i) {
      const int k = col_el[i];
      kj[i] = col_v[i].x() * apj[2 * k] + col_v[i].y() * apj[2 * k + 1];
    }
    kj[j] += Cdiag[j];
  }
  Eigen::MatrixXd rhs(m, 1 + nw);
  rhs.col(0) = r1;
  rhs.rightCols(nw) = Gt;
  Eigen::MatrixXd X;
  {
    // In place: only the lower triangle of K is read (K is symmetric by construction).
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(K);
    if (llt.info() != Eigen::Success) return false;
    X = llt.solve(rhs);
  }
  // Schur complement for the rigid motion: (G K⁻¹ Gᵀ) dw = r2 − G K⁻¹ r1.
  const Eigen::MatrixXd S = Gt.transpose() * X.rightCols(nw);
  dw = S.completeOrthogonalDecomposition().solve(r2 - Gt.transpose() * X.col(0));
  y = X.col(0) + X.rightCols(nw) * dw;
  return true;
}

int ConeSolver::solve_projected_cg(int m, const std::vector<int>& col_el,
                                   const std::vector<Eigen::Vector2d>& col_v, const Eigen::VectorXd& Cdiag,
                                   const Eigen::MatrixXd& Gt, const Eigen::VectorXd& r1,
                                   const Eigen::VectorXd& r2, double tolerance, Eigen::VectorXd& y,
                                   Eigen::VectorXd& dw) {
  // min ½ yᵀKy − r1ᵀy subject to Gᵀy = r2 (G = Gt here) by projected preconditioned CG (Gould,
  // Hribar and Nocedal): the preconditioned residual is g = Π M⁻¹ r with the M-orthogonal projector
  // onto the null space of Gᵀ, Π M⁻¹ = M⁻¹ − M⁻¹G (GᵀM⁻¹G)⁻¹ GᵀM⁻¹. The multipliers are
  // dw = (GᵀM⁻¹G)⁻¹ GᵀM⁻¹ (K y − r1).
  //
  // M⁻¹ (docs/THEORY.md, "Preconditioner"): with the lattice inverse Ã⁻¹ of A, M⁻¹ = W PᵀÃ⁻¹P W
  // over the stick unknowns and the slip ones whose curvature C_i is at most kSlipInLattice times
  // their own compliance a_i = v_iᵀA_kk v_i, scaled by W_i = sqrt(a_i/(a_i + C_i)) so that the
  // curvature is felt; the other slip unknowns, where C dominates (it grows without bound as
  // g_k → 0 at a contact edge), take the diagonal 1/(a_i + C_i). Without the lattice inverse M is
  // the diagonal of K throughout, whose CG iterations grow like the square root of the elements
  // across (A behaves like 1/|k|).
  Eigen::VectorXd Minv(m), weight = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i) {
    const Eigen::Matrix2d S = p_.A.self_block(col_el[i]);
    const double a = col_v[i].dot(S * col_v[i]);
    Minv[i] = 1.0 / (a + Cdiag[i]);
    if (inverse_ && Cdiag[i] <= kSlipInLattice * a) weight[i] = std::sqrt(a * Minv[i]);
  }
  Eigen::VectorXd lu, lq;
  if (inverse_) lu.resize(2 * n_), lq.resize(2 * n_);
  auto apply_Minv = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
    z.resize(r.size());
    if (!inverse_) {
      z = Minv.cwiseProduct(r);
      return;
    }
    lu.setZero();
    for (int j = 0; j < m; ++j)
      if (weight[j] > 0.0) lu.segment<2>(2 * col_el[j]) += (weight[j] * r[j]) * col_v[j];
    inverse_->apply(lu, lq);
    for (int j = 0; j < m; ++j)
      z[j] = weight[j] > 0.0 ? weight[j] * col_v[j].dot(lq.segment<2>(2 * col_el[j])) : Minv[j] * r[j];
  };
  Eigen::MatrixXd MG(m, Gt.cols());
  {
    Eigen::VectorXd col, z;
    for (int c = 0; c < Gt.cols(); ++c) {
      col = Gt.col(c);
      apply_Minv(col, z);
      MG.col(c) = z;
    }
  }
  const Eigen::LDLT<Eigen::MatrixXd> gram(Gt.transpose() * MG);
  Eigen::VectorXd z_pre;
  auto precondition = [&](const Eigen::VectorXd& r, Eigen::VectorXd& g) {
    apply_Minv(r, z_pre);
    const Eigen::VectorXd c = gram.solve(Gt.transpose() * z_pre);
    g = z_pre;
    g.noalias() -= MG * c;  // no temporary of the size of the system
  };
  Eigen::VectorXd dF(2 * n_), AdF(2 * n_);
  auto applyK = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    dF.setZero();
    for (int j = 0; j < m; ++j) dF.segment<2>(2 * col_el[j]) += v[j] * col_v[j];
    p_.A.apply(dF, AdF);
    out.resize(m);
    for (int i = 0; i < m; ++i) out[i] = col_v[i].dot(AdF.segment<2>(2 * col_el[i])) + Cdiag[i] * v[i];
  };
  y = MG * gram.solve(r2);  // satisfies the constraints
  Eigen::VectorXd Ky(m), r(m), g(m), q(m);
  applyK(y, Ky);
  r = Ky - r1;
  precondition(r, g);
  // Stop on the preconditioned residual norm rᵀg (the energy norm of the error, up to K's scale).
  double rg = r.dot(g);
  const double rg0 = std::max(rg, 1e-300);
  Eigen::VectorXd b_pre;
  precondition(r1, b_pre);
  const double ref = std::max(rg0, r1.dot(b_pre));
  Eigen::VectorXd d = -g;
  int it = 0;
  const int max_it = std::max(200, 4 * m);
  // Rounding puts a floor under the reachable rᵀg (higher on large grids): stop when it has not
  // halved in the last 100 iterations, and let the Newton iteration judge the step.
  double best = rg;
  int best_it = 0;
  for (; it < max_it && rg > tolerance * tolerance * ref && it - best_it < 100; ++it) {
    applyK(d, q);
    const double alpha = rg / d.dot(q);
    y += alpha * d;
    r += alpha * q;
    precondition(r, g);
    const double rg_new = r.dot(g);
    d = -g + (rg_new / rg) * d;
    rg = rg_new;
    if (rg < 0.5 * best) best = rg, best_it = it;
  }
  // Rounding in g leaves y slightly off the constraints; put it back (the equilibrium residual
  // is part of the convergence test, to 1e-10 of Σ g). The multipliers come from the recurred
  // residual r = Ky − r1: the correction to y is at rounding level, and its K product would cost
  // one more operator product per solve.
  y += MG * gram.solve(r2 - Gt.transpose() * y);
  dw = gram.solve(MG.transpose() * r);
  return it;
}

StepReport ConeSolver::solve(const ContactState& prev, const StepTarget& target, ContactState& next) {
  const bool twist_control = target.control == Control::twist;
  const Eigen::MatrixXd* Ad = p_.A.dense();
  const Eigen::VectorXd& F_old = prev.F;
  Eigen::VectorXd F = F_old;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  if (twist_control) w[2] = L_ * (target.value - prev.motion.twist);
  const Eigen::Vector3d target_res(0.0, 0.0, twist_control ? 0.0 : target.value / L_);
  // The rigid-motion components in the Newton system: the translation at the centroid, and the
  // rotation under moment control. They are the multipliers of the equilibrium equations, found
  // in the same linear solve as the forces, so a symmetry of the contact has nothing to spare
  // here (docs/THEORY.md, "Symmetry"): the equations also keep the operator's smoothest modes out
  // of the CG, and the multipliers come out zero where the symmetry says so.
  const int nw = twist_control ? 2 : 3;

  auto to_origin = [&](const Eigen::Vector3d& wc) {
    RigidMotion m;
    m.twist = wc[2] / L_;
    m.dx = wc[0] + m.twist * p_.centroid.y();
    m.dy = wc[1] - m.twist * p_.centroid.x();
    return m;
  };
  // The residual of a candidate (F, w), and its slips s (one operator product, shared by the
  // convergence test and the merit).
  auto evaluate = [&](const Eigen::VectorXd& Fc, const Eigen::Vector3d& wc, Eigen::VectorXd& sc) {
    return contact_residual(p_, F_old, Fc, to_origin(wc), target, prev.motion, &sc);
  };

  StepReport rep;
  Eigen::VectorXd s(2 * n_), d0(2 * n_), Ad0(2 * n_);
  Residual res = evaluate(F, w, s);
  double phi = merit(F, s, resultant(F) - target_res, twist_control);
  std::vector<int> col_el;
  std::vector<Eigen::Vector2d> col_v;
  Eigen::VectorXi is_slip(n_);
  Eigen::VectorXd lambda(n_);
  bool nested = false;
  if (coarse_ && res.max() > cfg_.tolerance) {
    Eigen::VectorXd F_n;
    Eigen::Vector3d w_n;
    // Taken whenever the coarse step converged: its residual is no guide, since F_old with no
    // motion violates only the target, while the interpolated start carries the coarse grid's
    // discretisation error into every slip, but it has the stick/slip split nearly right.
    if (nested_start(prev, target, F_n, w_n)) {
      nested = true;
      if (twist_control) w_n[2] = w[2];
      F = F_n, w = w_n;
      res = evaluate(F, w, s);
      phi = merit(F, s, resultant(F) - target_res, twist_control);
    }
  }
  int it = 0;
  for (; res.max() > cfg_.tolerance && it < cfg_.max_iterations; ++it) {
    // Under twist control the plain start's slip is the whole rigid increment, which puts every
    // element outside its circle on reversal; with the slip curvature λ/g then dominating the
    // Newton matrix the iteration stalls. The first iteration is instead the elastic predictor,
    // every element in stick (what moment control's first iteration is anyway).
    const bool elastic_predictor = twist_control && !nested && it == 0;
    // Active set from z = F + ρ s.
    col_el.clear();
    col_v.clear();
    d0.setZero();
    for (int k = 0; k < n_; ++k) {
      const Eigen::Vector2d Fk(F[2 * k], F[2 * k + 1]);
      const Eigen::Vector2d z = Fk + p_.rho * Eigen::Vector2d(s[2 * k], s[2 * k + 1]);
      const double zn = std::hypot(z.x(), z.y());  // no overflow at 1e200
      if (zn <= p_.g[k] || elastic_predictor) {
        is_slip[k] = 0;
        col_el.push_back(k), col_v.emplace_back(1.0, 0.0);
        col_el.push_back(k), col_v.emplace_back(0.0, 1.0);
      } else {
        is_slip[k] = 1;
        const Eigen::Vector2d t = z / zn;
        lambda[k] = (zn - p_.g[k]) / p_.rho;
        d0.segment<2>(2 * k) = p_.g[k] * t - Fk;
        col_el.push_back(k), col_v.emplace_back(-t.y(), t.x());
      }
    }
    const int m = static_cast<int>(col_el.size());
    p_.A.apply(d0, Ad0);

    // K = PᵀAP + C, G = WᵀP, r1 = Pᵀ(s − A d0), r2 = target − Wᵀ(F + d0).
    Eigen::MatrixXd Gt(m, nw);
    Eigen::VectorXd r1(m), Cdiag = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < m; ++i) {
      const int k = col_el[i];
      const Eigen::Vector2d v = col_v[i];
      if (is_slip[k]) Cdiag[i] = lambda[k] / p_.g[k];
      const Eigen::Vector3d Wv(v.x(), v.y(), (xh_[k] * v.y() - yh_[k] * v.x()) / L_);
      Gt.row(i) = Wv.head(nw).transpose();
      r1[i] = v.x() * (s[2 * k] - Ad0[2 * k]) + v.y() * (s[2 * k + 1] - Ad0[2 * k + 1]);
    }
    const Eigen::Vector3d r2full = target_res - resultant(F + d0);
    const Eigen::VectorXd r2 = r2full.head(nw);

    Eigen::VectorXd y, dw;
    if (Ad && m <= kDirectLimit) {
      if (!solve_direct(*Ad, m, col_el, col_v, Cdiag, Gt, r1, r2, y, dw)) {
        rep.why = "the reduced stiffness lost positive definiteness";
        break;
      }
    } else {
      // Inexact Newton: the linear solve need only be a little more accurate than the step, and
      // near the end no more accurate than the tolerance needs: the step's residual is about
      // res² + eta·res, so eta = 0.1 tol/res leaves it ten times below the tolerance.
      const double factor = nested ? kEtaFactorNested : kEtaFactorPlain;
      const double eta = std::clamp(std::max(factor * res.max(), 0.1 * cfg_.tolerance / res.max()), 1e-14,
                                    nested ? kEtaMaxNested : kEtaMaxPlain);
      rep.linear_iterations += solve_projected_cg(m, col_el, col_v, Cdiag, Gt, r1, r2, eta, y, dw);
    }

    // Full step: stick forces move by y, slip forces turn along their circle by ψ/g.
    Eigen::VectorXd F_full = F;
    for (int j = 0; j < m; ++j) {
      const int k = col_el[j];
      if (!is_slip[k]) {
        F_full[2 * k] += y[j] * col_v[j].x();
        F_full[2 * k + 1] += y[j] * col_v[j].y();
      } else {
        const Eigen::Vector2d nvec = col_v[j];
        const Eigen::Vector2d t(nvec.y(), -nvec.x());
        const double angle = y[j] / p_.g[k];
        F_full.segment<2>(2 * k) = p_.g[k] * (std::cos(angle) * t + std::sin(angle) * nvec);
      }
    }
    Eigen::Vector3d dw3 = Eigen::Vector3d::Zero();
    dw3.head(nw) = dw;

    // Backtracking on the natural-map merit; a semismooth Newton step is accepted when it
    // decreases it (or after the last halving, since the merit is not smooth).
    double alpha = 1.0;
    Eigen::VectorXd F_try(2 * n_), s_try(2 * n_);
    Eigen::Vector3d w_try;
    double phi_try = 0.0;
    Residual res_try;
    for (int ls = 0; ls < 12; ++ls) {
      F_try = F + alpha * (F_full - F);
      w_try = w + alpha * dw3;
      res_try = evaluate(F_try, w_try, s_try);
      phi_try = merit(F_try, s_try, resultant(F_try) - target_res, twist_control);
      if (phi_try <= (1.0 - 1e-4 * alpha) * phi || !std::isfinite(phi)) break;
      alpha *= 0.5;
    }
    F = F_try;
    w = w_try;
    s = s_try;
    phi = phi_try;
    res = res_try;
    if (!std::isfinite(res.max())) break;
  }

  rep.iterations = it;
  rep.residual = res.max();
  rep.converged = res.max() <= cfg_.tolerance;
  if (!rep.converged) {
    std::ostringstream why;
    if (!std::isfinite(res.max()))
      why << "the iteration produced a non-finite value";
    else
      why << "residual " << res.max() << " above the tolerance " << cfg_.tolerance << " after " << it
          << " iterations " << res.parts();
    rep.why = why.str();
  }
  rep.increment = to_origin(w);

  next.F = F;
  next.s = s;  // the slips of the final (F, w)
  next.slip.resize(n_);
  rep.dissipation = 0.0;
  for (int k = 0; k < n_; ++k) {
    const Eigen::Vector2d Fk(F[2 * k], F[2 * k + 1]);
    const Eigen::Vector2d sk(next.s[2 * k], next.s[2 * k + 1]);
    const Eigen::Vector2d z = Fk + p_.rho * sk;
    next.slip[k] = std::hypot(z.x(), z.y()) > p_.g[k] ? 1 : 0;
    rep.dissipation += Fk.dot(sk);
  }
  next.motion.twist = prev.motion.twist + rep.increment.twist;
  next.motion.dx = prev.motion.dx + rep.increment.dx;
  next.motion.dy = prev.motion.dy + rep.increment.dy;
  next.M = 0.0;
  for (int k = 0; k < n_; ++k) next.M += p_.grid.x[k] * F[2 * k + 1] - p_.grid.y[k] * F[2 * k];
  return rep;
}

}  // namespace

std::unique_ptr<StepSolver> make_cone_solver(const ContactProblem& problem, const SolverConfig& config,
                                             const Compliance* compliance) {
  return std::make_unique<ConeSolver>(problem, config, compliance);
}

}  // namespace torslip
