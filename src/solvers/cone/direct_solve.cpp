// The cone solver's Newton system with the dense operator (cone_solver.hpp): K = PᵀAP + C
// assembled from the matrix's columns and factorised by Cholesky, and the rigid motion from the
// Schur complement G K⁻¹ Gᵀ.
#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "cone_solver.hpp"

namespace torslip::cone {

bool ConeSolver::solve_direct(const Eigen::MatrixXd& A, Eigen::VectorXd& y, Eigen::VectorXd& dw) {
  const std::vector<int>& col_el = set_.col_el;
  const std::vector<Eigen::Vector2d>& col_v = set_.col_v;
  const Eigen::MatrixXd& Gt = sys_.Gt;
  const int m = set_.size();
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
    kj[j] += sys_.Cdiag[j];
  }
  Eigen::MatrixXd rhs(m, 1 + nw);
  rhs.col(0) = sys_.r1;
  rhs.rightCols(nw) = Gt;
  Eigen::MatrixXd X;
  {
    // In place: only the lower triangle of K is read (K is symmetric by construction).
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(K);
    if (llt.info() != Eigen::Success) return false;
    X = llt.solve(rhs);
  }
  // Schur complement for the rigid motion: (G K⁻¹ Gᵀ) dw = r2 − G K⁻¹ r1.
  if (nw == 0) {  // every rigid-motion component prescribed: no equilibrium equation left
    dw.resize(0);
    y = X.col(0);
    return true;
  }
  const Eigen::MatrixXd S = Gt.transpose() * X.rightCols(nw);
  dw = S.completeOrthogonalDecomposition().solve(sys_.r2 - Gt.transpose() * X.col(0));
  y = X.col(0) + X.rightCols(nw) * dw;
  return true;
}

}  // namespace torslip::cone
