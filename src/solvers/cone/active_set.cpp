// One Newton iteration of the cone solver on its active set (cone_solver.hpp): the stick/slip
// split from z = F + ρ s, the saddle-point system on it, and the full step its solution gives.
#include <cmath>

#include "cone_solver.hpp"

namespace torslip::cone {

void ConeSolver::classify(const Iterate& x, bool elastic_predictor) {
  const Eigen::VectorXd& F = x.F;
  const Eigen::VectorXd& s = x.s;
  ActiveSet& a = set_;
  a.col_el.clear();
  a.col_v.clear();
  a.d0.setZero();
  for (int k = 0; k < n_; ++k) {
    const Eigen::Vector2d Fk(F[2 * k], F[2 * k + 1]);
    const Eigen::Vector2d z = Fk + p_.rho * Eigen::Vector2d(s[2 * k], s[2 * k + 1]);
    const double zn = std::hypot(z.x(), z.y());  // no overflow at 1e200
    if (p_.g[k] == 0.0) {
      // Outside the current contact: no unknown, the force goes to 0 (an element that leaves the
      // contact gives its traction up).
      a.is_slip[k] = 1;
      a.lambda[k] = 0.0;
      a.d0.segment<2>(2 * k) = -Fk;
      continue;
    }
    if (zn <= p_.g[k] || elastic_predictor) {
      a.is_slip[k] = 0;
      a.col_el.push_back(k), a.col_v.emplace_back(1.0, 0.0);
      a.col_el.push_back(k), a.col_v.emplace_back(0.0, 1.0);
    } else {
      a.is_slip[k] = 1;
      const Eigen::Vector2d t = z / zn;
      a.lambda[k] = (zn - p_.g[k]) / p_.rho;
      a.d0.segment<2>(2 * k) = p_.g[k] * t - Fk;
      a.col_el.push_back(k), a.col_v.emplace_back(-t.y(), t.x());
    }
  }
}

// K = PᵀAP + C (not formed here), G = WᵀP, r1 = Pᵀ(s − A d0), r2 = target − Wᵀ(F + d0).
void ConeSolver::assemble(const Step& step, const Iterate& x) {
  const Eigen::VectorXd& s = x.s;
  ActiveSet& a = set_;
  const int m = a.size(), nw = step.nw;
  p_.A.apply(a.d0, a.Ad0);
  const Eigen::VectorXd& Ad0 = a.Ad0;
  sys_.Gt.resize(m, nw);
  sys_.r1.resize(m);
  sys_.Cdiag = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i) {
    const int k = a.col_el[i];
    const Eigen::Vector2d v = a.col_v[i];
    if (a.is_slip[k]) sys_.Cdiag[i] = a.lambda[k] / p_.g[k];
    const Eigen::Vector3d Wv(v.x(), v.y(), (xh_[k] * v.y() - yh_[k] * v.x()) / L_);
    for (int j = 0; j < nw; ++j) sys_.Gt(i, j) = Wv[step.free[j]];
    sys_.r1[i] = v.x() * (s[2 * k] - Ad0[2 * k]) + v.y() * (s[2 * k + 1] - Ad0[2 * k + 1]);
  }
  const Eigen::Vector3d r2full = step.target_res - resultant(x.F + a.d0);
  sys_.r2.resize(nw);
  for (int j = 0; j < nw; ++j) sys_.r2[j] = r2full[step.free[j]];
}

// Stick forces move by y, slip forces turn along their circle by ψ/g.
Eigen::VectorXd ConeSolver::full_step(const Eigen::VectorXd& F, const Eigen::VectorXd& y) const {
  const ActiveSet& a = set_;
  Eigen::VectorXd F_full = F;
  for (int k = 0; k < n_; ++k)
    if (p_.g[k] == 0.0) F_full.segment<2>(2 * k).setZero();
  for (int j = 0; j < a.size(); ++j) {
    const int k = a.col_el[j];
    if (!a.is_slip[k]) {
      F_full[2 * k] += y[j] * a.col_v[j].x();
      F_full[2 * k + 1] += y[j] * a.col_v[j].y();
    } else {
      const Eigen::Vector2d nvec = a.col_v[j];
      const Eigen::Vector2d t(nvec.y(), -nvec.x());
      const double angle = y[j] / p_.g[k];
      F_full.segment<2>(2 * k) = p_.g[k] * (std::cos(angle) * t + std::sin(angle) * nvec);
    }
  }
  return F_full;
}

}  // namespace torslip::cone
