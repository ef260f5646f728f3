// The cone solver's Newton system with operator products only (cone_solver.hpp): min ½ yᵀKy − r1ᵀy
// subject to Gᵀy = r2 (G = Gt here) by projected preconditioned CG (Gould, Hribar and Nocedal):
// the preconditioned residual is g = Π M⁻¹ r with the M-orthogonal projector onto the null space
// of Gᵀ, Π M⁻¹ = M⁻¹ − M⁻¹G (GᵀM⁻¹G)⁻¹ GᵀM⁻¹. The multipliers are dw = (GᵀM⁻¹G)⁻¹ GᵀM⁻¹ (K y − r1).
#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "cone_solver.hpp"

namespace torslip::cone {

namespace {

// M⁻¹ (docs/THEORY.md, "Preconditioner"): with the lattice inverse Ã⁻¹ of A, M⁻¹ = W PᵀÃ⁻¹P W
// over the stick unknowns and the slip ones whose curvature C_i is at most kSlipInLattice times
// their own compliance a_i = v_iᵀA_kk v_i, scaled by W_i = sqrt(a_i/(a_i + C_i)) so that the
// curvature is felt; the other slip unknowns, where C dominates (it grows without bound as
// g_k → 0 at a contact edge), take the diagonal 1/(a_i + C_i). Without the lattice inverse M is
// the diagonal of K throughout, whose CG iterations grow like the square root of the elements
// across (A behaves like 1/|k|). Holds the projector's columns M⁻¹G and Gram matrix GᵀM⁻¹G.
class ProjectedPreconditioner {
 public:
  ProjectedPreconditioner(const ContactProblem& p, const ActiveSet& set, const NewtonSystem& sys,
                          const LatticeInverse* inverse, int n)
      : set_(set), Gt_(sys.Gt), inverse_(inverse) {
    const int m = set.size();
    Minv_.resize(m);
    weight_ = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < m; ++i) {
      const Eigen::Matrix2d S = p.A.self_block(set.col_el[i]);
      const double a = set.col_v[i].dot(S * set.col_v[i]);
      Minv_[i] = 1.0 / (a + sys.Cdiag[i]);
      if (inverse_ && sys.Cdiag[i] <= kSlipInLattice * a) weight_[i] = std::sqrt(a * Minv_[i]);
    }
    if (inverse_) lu_.resize(2 * n), lq_.resize(2 * n);
    MG_.resize(m, Gt_.cols());
    Eigen::VectorXd col, z;
    for (int c = 0; c < Gt_.cols(); ++c) {
      col = Gt_.col(c);
      apply_Minv(col, z);
      MG_.col(c) = z;
    }
    if (Gt_.cols() > 0) gram_.compute(Gt_.transpose() * MG_);
  }
  const Eigen::MatrixXd& MG() const { return MG_; }
  const Eigen::LDLT<Eigen::MatrixXd>& gram() const { return gram_; }
  // g = Π M⁻¹ r.
  void precondition(const Eigen::VectorXd& r, Eigen::VectorXd& g) {
    apply_Minv(r, z_pre_);
    g = z_pre_;
    if (Gt_.cols() == 0) return;  // no constraint: nothing to project out
    const Eigen::VectorXd c = gram_.solve(Gt_.transpose() * z_pre_);
    g.noalias() -= MG_ * c;  // no temporary of the size of the system
  }

 private:
  void apply_Minv(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
    const int m = set_.size();
    const std::vector<int>& col_el = set_.col_el;
    const std::vector<Eigen::Vector2d>& col_v = set_.col_v;
    z.resize(r.size());
    if (!inverse_) {
      z = Minv_.cwiseProduct(r);
      return;
    }
    lu_.setZero();
    for (int j = 0; j < m; ++j)
      if (weight_[j] > 0.0) lu_.segment<2>(2 * col_el[j]) += (weight_[j] * r[j]) * col_v[j];
    inverse_->apply(lu_, lq_);
    for (int j = 0; j < m; ++j)
      z[j] = weight_[j] > 0.0 ? weight_[j] * col_v[j].dot(lq_.segment<2>(2 * col_el[j])) : Minv_[j] * r[j];
  }

  const ActiveSet& set_;
  const Eigen::MatrixXd& Gt_;
  const LatticeInverse* inverse_;
  Eigen::VectorXd Minv_, weight_;
  Eigen::VectorXd lu_, lq_, z_pre_;  // work buffers
  Eigen::MatrixXd MG_;
  Eigen::LDLT<Eigen::MatrixXd> gram_;
};

// K v = Pᵀ A P v + C v, by one operator product.
class ReducedStiffness {
 public:
  ReducedStiffness(const InfluenceOperator& A, const ActiveSet& set, const Eigen::VectorXd& Cdiag, int n)
      : A_(A), set_(set), Cdiag_(Cdiag), dF_(2 * n), AdF_(2 * n) {}
  void apply(const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    const int m = set_.size();
    const std::vector<int>& col_el = set_.col_el;
    const std::vector<Eigen::Vector2d>& col_v = set_.col_v;
    dF_.setZero();
    for (int j = 0; j < m; ++j) dF_.segment<2>(2 * col_el[j]) += v[j] * col_v[j];
    A_.apply(dF_, AdF_);
    out.resize(m);
    for (int i = 0; i < m; ++i) out[i] = col_v[i].dot(AdF_.segment<2>(2 * col_el[i])) + Cdiag_[i] * v[i];
  }

 private:
  const InfluenceOperator& A_;
  const ActiveSet& set_;
  const Eigen::VectorXd& Cdiag_;
  Eigen::VectorXd dF_, AdF_;
};

}  // namespace

int ConeSolver::solve_projected_cg(double tolerance, Eigen::VectorXd& y, Eigen::VectorXd& dw) const {
  const int m = set_.size();
  const Eigen::MatrixXd& Gt = sys_.Gt;
  const Eigen::VectorXd &r1 = sys_.r1, &r2 = sys_.r2;
  ProjectedPreconditioner pre(p_, set_, sys_, inverse_.get(), n_);
  ReducedStiffness K(p_.A, set_, sys_.Cdiag, n_);
  const Eigen::MatrixXd& MG = pre.MG();
  const Eigen::LDLT<Eigen::MatrixXd>& gram = pre.gram();
  const bool constrained = Gt.cols() > 0;
  y = constrained ? Eigen::VectorXd(MG * gram.solve(r2))
                  : Eigen::VectorXd::Zero(m);  // satisfies the constraints
  Eigen::VectorXd Ky(m), r(m), g(m), q(m);
  K.apply(y, Ky);
  r = Ky - r1;
  pre.precondition(r, g);
  // Stop on the preconditioned residual norm rᵀg (the energy norm of the error, up to K's scale).
  double rg = r.dot(g);
  const double rg0 = std::max(rg, 1e-300);
  Eigen::VectorXd b_pre;
  pre.precondition(r1, b_pre);
  const double ref = std::max(rg0, r1.dot(b_pre));
  Eigen::VectorXd d = -g;
  int it = 0;
  const int max_it = std::max(200, 4 * m);
  // Rounding puts a floor under the reachable rᵀg (higher on large grids): stop when it has not
  // halved in the last 100 iterations, and let the Newton iteration judge the step.
  double best = rg;
  int best_it = 0;
  for (; it < max_it && rg > tolerance * tolerance * ref && it - best_it < 100; ++it) {
    K.apply(d, q);
    const double alpha = rg / d.dot(q);
    y += alpha * d;
    r += alpha * q;
    pre.precondition(r, g);
    const double rg_new = r.dot(g);
    d = -g + (rg_new / rg) * d;
    rg = rg_new;
    if (rg < 0.5 * best) best = rg, best_it = it;
  }
  // Rounding in g leaves y slightly off the constraints; put it back (the equilibrium residual
  // is part of the convergence test, to 1e-10 of Σ g). The multipliers come from the recurred
  // residual r = Ky − r1: the correction to y is at rounding level, and its K product would cost
  // one more operator product per solve.
  if (!constrained) {
    dw.resize(0);
    return it;
  }
  y += MG * gram.solve(r2 - Gt.transpose() * y);
  dw = gram.solve(MG.transpose() * r);
  return it;
}

}  // namespace torslip::cone
