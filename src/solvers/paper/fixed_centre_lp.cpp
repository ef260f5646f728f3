// The seed paper's fixed-centre program with its direction pre-processor (include/torslip/
// solvers/paper.hpp, FixedCentreLp; docs/THEORY.md, "The seed paper's method"): at a centre c,
// the modified linear program for the force magnitudes at fixed directions φ̂_k, by the
// restricted-basis simplex, alternated with a linear solve that turns the directions until they
// stop changing.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "torslip/solvers/paper.hpp"

namespace torslip {

namespace {

// The geometry about the centre c: r_k = |x_k − c| and the circumferential unit vectors θ̂_k.
struct CentreGeometry {
  Eigen::VectorXd r;
  Eigen::MatrixXd th;  // 2 × N
};

CentreGeometry geometry_about(const ContactProblem& p, const Eigen::Vector2d& c, double L) {
  const int N = p.size();
  CentreGeometry geo{Eigen::VectorXd(N), Eigen::MatrixXd(2, N)};
  for (int k = 0; k < N; ++k) {
    const Eigen::Vector2d d(p.grid.x[k] - c.x(), p.grid.y[k] - c.y());
    geo.r[k] = d.norm();
    const bool off_centre = geo.r[k] > 1e-12 * L;
    geo.th(0, k) = off_centre ? -d.y() / geo.r[k] : 1.0;  // by component (see set_directions)
    geo.th(1, k) = off_centre ? d.x() / geo.r[k] : 0.0;
  }
  return geo;
}

// The program in scaled unknowns, all of order one:
//   F̃ = F/ḡ, γ̃ = γ ρ L/ḡ, Ỹ1 = ρ Y1/ḡ, Ỹ2 = Y2/ḡ  (ρ: inverse mean self-compliance).
// Columns: F̃ 0..N−1 | γ̃ N | Ỹ1 N+1..2N | Ỹ2 2N+1..3N; rows: slip N | force N | moment 1.
// Here the entries that do not depend on the directions; set_directions writes the others.
LinearProgram fixed_program(const ContactProblem& p, const CentreGeometry& geo, double M, double gbar,
                            double L) {
  const int N = p.size();
  LinearProgram lp;
  lp.A = Eigen::MatrixXd::Zero(2 * N + 1, 3 * N + 1);
  lp.b = Eigen::VectorXd::Zero(2 * N + 1);
  for (int k = 0; k < N; ++k) {
    lp.A(k, N) = -geo.r[k] / L;
    lp.A(k, N + 1 + k) = 1.0;
    lp.A(N + k, k) = 1.0;
    lp.A(N + k, 2 * N + 1 + k) = 1.0;
    lp.b[N + k] = p.g[k] / gbar;
    lp.complements.emplace_back(N + 1 + k, 2 * N + 1 + k);  // (Y1_k, Y2_k)
  }
  lp.b[2 * N] = M / (gbar * L);
  return lp;
}

// The unloaded all-stick basis: F_k and Y2_k basic, the moment row's artificial.
std::vector<int> stick_basis(int N) {
  std::vector<int> basis(2 * N + 1);
  for (int k = 0; k < N; ++k) basis[k] = k, basis[N + k] = 2 * N + 1 + k;
  basis[2 * N] = (3 * N + 1) + 2 * N;
  return basis;
}

// The force directions φ̂_k (turned by ψ_k from θ̂_k), A φ̂ column by column, and the program's
// entries that depend on them: S_kl = ρ θ̂_kᵀ A_kl φ̂_l and the moment row (θ̂_k·φ̂_k) r_k/L.
struct Directions {
  Eigen::MatrixXd phi, APhi;  // 2 × N, 2N × N
};

void set_directions(const Eigen::MatrixXd& A, const CentreGeometry& geo, const Eigen::VectorXd& psi,
                    double rho, double L, Directions& dir, LinearProgram& lp) {
  const int N = static_cast<int>(psi.size());
  const Eigen::MatrixXd& th = geo.th;
  Eigen::MatrixXd& phi = dir.phi;
  Eigen::MatrixXd& APhi = dir.APhi;
  for (int k = 0; k < N; ++k) {
    const double cs = std::cos(psi[k]), sn = std::sin(psi[k]);
    // Component by component: a Vector2d assigned to a column of a dynamic matrix makes GCC 12
    // warn (-Warray-bounds) about the 8-wide AVX-512 load in Eigen's packet path, never taken here.
    phi(0, k) = cs * th(0, k) - sn * th(1, k);
    phi(1, k) = sn * th(0, k) + cs * th(1, k);
  }
  for (int l = 0; l < N; ++l) APhi.col(l) = A.col(2 * l) * phi(0, l) + A.col(2 * l + 1) * phi(1, l);
  for (int l = 0; l < N; ++l)
    for (int k = 0; k < N; ++k)
      lp.A(k, l) = rho * (th(0, k) * APhi(2 * k, l) + th(1, k) * APhi(2 * k + 1, l));
  for (int k = 0; k < N; ++k) lp.A(2 * N, k) = th.col(k).dot(phi.col(k)) * geo.r[k] / L;
}

std::string program_failure(const SimplexResult& sr, const Eigen::Vector2d& c, double gbar, double M) {
  std::ostringstream why;
  why << "the modified linear program at centre (" << c.x() << ", " << c.y() << ") m is "
      << to_string(sr.status) << " (Σz = " << sr.infeasibility * gbar << " in force units)";
  if (sr.status == SimplexStatus::infeasible || sr.status == SimplexStatus::blocked)
    why << "; the moment " << M << " N·m may exceed what the fixed directions can carry about this centre";
  return why.str();
}

// Direction update, one linear solve over all elements with the LP's circumferential forces
// held: a sticking element k takes a radial force y_k r̂_k so that its radial displacement
// vanishes (its displacement becomes circumferential about c); a slipping one turns along its
// friction circle by y_k n̂_k (n̂_k ⊥ φ̂_k) until its slip is parallel to its force. With V the
// columns v_k (r̂_k or n̂_k) and F⁰ the held forces, the conditions v_kᵀ s_k = c_k y_k (c_k = λ_k/g_k
// on slip, λ_k the slip along φ̂_k, the circle's curvature; 0 on stick) are the symmetric system
// (VᵀAV + C) y = Vᵀ(W γ − A F⁰). Element by element (a Jacobi sweep) the same update diverges on
// fine grids: the 1/r kernel couples too strongly. Returns the largest change of a direction,
// weighted by its force over ḡ; psi_new holds the turned directions.
double turn_directions(const ContactProblem& p, const Eigen::MatrixXd& A, const CentreGeometry& geo,
                       const Directions& dir, const SimplexResult& sr, const Eigen::VectorXd& F, double gamma,
                       double gbar, const Eigen::VectorXd& psi, Eigen::VectorXd& psi_new) {
  const int N = p.size();
  const Eigen::VectorXd& r = geo.r;
  const Eigen::MatrixXd& th = geo.th;
  const Eigen::MatrixXd& phi = dir.phi;
  Eigen::VectorXd u(2 * N);
  u.noalias() = dir.APhi * (gbar * sr.x.head(N));
  Eigen::VectorXd F0(2 * N), Cdiag = Eigen::VectorXd::Zero(N);
  Eigen::MatrixXd V(2, N);
  for (int k = 0; k < N; ++k) {
    const Eigen::Vector2d Fk = F.segment<2>(2 * k);
    if (sr.x[N + 1 + k] > 1e-9) {
      V(0, k) = -phi(1, k);  // n̂_k, by component (see set_directions)
      V(1, k) = phi(0, k);
      F0.segment<2>(2 * k) = Fk;
      const Eigen::Vector2d sk = gamma * r[k] * th.col(k) - u.segment<2>(2 * k);
      Cdiag[k] = std::max(phi.col(k).dot(sk), 0.0) / p.g[k];
    } else {
      V(0, k) = th(1, k);  // r̂_k
      V(1, k) = -th(0, k);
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
  for (int k = 0; k < N; ++k) rhs_y[k] = V.col(k).dot(gamma * r[k] * th.col(k) - AF0.segment<2>(2 * k));
  const Eigen::VectorXd y = K.ldlt().solve(rhs_y);
  Eigen::VectorXd Fn = F0;
  for (int k = 0; k < N; ++k) Fn.segment<2>(2 * k) += y[k] * V.col(k);
  double change = 0.0;
  psi_new = psi;
  for (int k = 0; k < N; ++k) {
    const Eigen::Vector2d z = Fn.segment<2>(2 * k);
    if (z.norm() <= 1e-14 * gbar) continue;
    const double ang = std::atan2(th(0, k) * z.y() - th(1, k) * z.x(), th.col(k).dot(z));
    // A force turned more than ~70° off θ̂ carries almost no moment: keep the LP well posed.
    psi_new[k] = std::clamp(ang, -1.2, 1.2);
    change = std::max(change, std::abs(psi_new[k] - psi[k]) * F.segment<2>(2 * k).norm() / gbar);
  }
  return change;
}

}  // namespace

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
  const CentreGeometry geo = geometry_about(p_, c, L);
  LinearProgram lp = fixed_program(p_, geo, M, gbar, L);
  const std::vector<int> unloaded = stick_basis(N);
  Directions dir{Eigen::MatrixXd(2, N), Eigen::MatrixXd(2 * N, N)};
  Eigen::VectorXd F(2 * N), psi_new;
  SimplexResult sr;
  for (int it = 0; it < max_it_; ++it) {
    set_directions(A, geo, psi_, rho, L, dir, lp);
    // Starts: the last optimal basis; else the unloaded all-stick basis, from which phase 1
    // follows the loading path; else the paper's all-artificial start.
    std::vector<std::vector<int>> starts;
    if (!basis_.empty()) starts.push_back(basis_);
    starts.push_back(unloaded);
    sr = solve_simplex(lp, SimplexOptions{}, starts);
    ++out.direction_iterations;
    out.pivots += sr.pivots;
    if (sr.warm) ++out.warm_solves;
    if (sr.status != SimplexStatus::optimal) {
      out.why = program_failure(sr, c, gbar, M);
      basis_.clear();
      return out;
    }
    basis_ = sr.basis;
    for (int k = 0; k < N; ++k) F.segment<2>(2 * k) = gbar * sr.x[k] * dir.phi.col(k);
    out.gamma = sr.x[N] * gbar / (rho * L);
    out.direction_change = turn_directions(p_, A, geo, dir, sr, F, out.gamma, gbar, psi_, psi_new);
    if (out.direction_change <= tol_) {
      out.directions_converged = true;
      break;  // keep the directions the LP used: F is consistent with them
    }
    psi_ = psi_new;
  }
  if (!out.directions_converged) {
    std::ostringstream why;
    why << "force directions still changing by " << out.direction_change << " (relative) after " << max_it_
        << " pre-processor iterations";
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

}  // namespace torslip
