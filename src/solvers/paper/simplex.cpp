// Dense-tableau simplex with restricted basis entry (include/torslip/solvers/simplex.hpp).
#include "torslip/solvers/simplex.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace torslip {

std::string to_string(SimplexStatus s) {
  switch (s) {
    case SimplexStatus::optimal:
      return "optimal";
    case SimplexStatus::infeasible:
      return "infeasible";
    case SimplexStatus::blocked:
      return "blocked by the restricted basis entry";
    case SimplexStatus::unbounded:
      return "unbounded";
    case SimplexStatus::pivot_limit:
      return "pivot limit reached";
    case SimplexStatus::singular:
      return "singular basis";
  }
  return "?";
}

bool SimplexResult::basic(int j) const { return std::find(basis.begin(), basis.end(), j) != basis.end(); }

namespace {

class Tableau {
 public:
  Tableau(const LinearProgram& lp, const SimplexOptions& o)
      : o_(o), m_(static_cast<int>(lp.A.rows())), n_(static_cast<int>(lp.A.cols())) {
    // Rows 0..m−1: [A | I | b] with signs making b >= 0; row m: reduced costs, rhs = −objective.
    T_ = Eigen::MatrixXd::Zero(m_ + 1, n_ + m_ + 1);
    for (int r = 0; r < m_; ++r) {
      const double sgn = lp.b[r] < 0.0 ? -1.0 : 1.0;
      T_.row(r).head(n_) = sgn * lp.A.row(r);
      T_(r, n_ + r) = 1.0;
      T_(r, rhs()) = sgn * lp.b[r];
    }
    basis_.resize(m_);
    std::iota(basis_.begin(), basis_.end(), n_);
    row_of_.assign(n_ + m_, -1);
    for (int r = 0; r < m_; ++r) row_of_[n_ + r] = r;
    live_.assign(n_ + m_ + 1, 1);
    comp_.assign(n_, -1);
    if (o_.restricted)
      for (auto [i, j] : lp.complements) comp_[i] = j, comp_[j] = i;
    // Phase-1 costs: 1 on each artificial, so d_j = −Σ_r T(r, j) on the structural columns.
    for (int j = 0; j < n_; ++j) T_(m_, j) = -T_.col(j).head(m_).sum();
    T_(m_, rhs()) = -T_.col(rhs()).head(m_).sum();
    max_pivots_ = o_.max_pivots > 0 ? o_.max_pivots : 20 * (m_ + n_);
  }

  int rhs() const { return n_ + m_; }

  // Restarts from a given basis (entries >= n: the artificial of row entry − n) when it is
  // non-singular and its basic solution feasible; returns false otherwise, the tableau unchanged.
  bool start_from(const std::vector<int>& start) {
    if (static_cast<int>(start.size()) != m_) return false;
    std::vector<char> in(n_ + m_, 0);
    for (int j : start) {
      if (j < 0 || j >= n_ + m_ || in[j]) return false;
      in[j] = 1;
    }
    for (int j = 0; j < n_; ++j)
      if (in[j] && comp_[j] >= 0 && in[comp_[j]]) return false;
    Eigen::MatrixXd B(m_, m_);
    for (int r = 0; r < m_; ++r) B.col(r) = T_.col(start[r]).head(m_);
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(B);
    if (!(lu.rcond() > 1e-13)) return false;
    const double scale = std::max(1.0, T_.col(rhs()).head(m_).cwiseAbs().maxCoeff());
    const Eigen::VectorXd x = lu.solve(T_.col(rhs()).head(m_));
    if (!x.allFinite() || x.minCoeff() < -o_.feasibility_tol * scale) return false;
    // Only the structural columns and the basic artificials' columns are ever read again.
    std::vector<int> cols;
    for (int j = 0; j < n_; ++j) cols.push_back(j);
    for (int j = n_; j < n_ + m_; ++j)
      if (in[j]) cols.push_back(j);
    Eigen::MatrixXd Tc(m_, cols.size());
    for (std::size_t i = 0; i < cols.size(); ++i) Tc.col(i) = T_.col(cols[i]).head(m_);
    Tc = lu.solve(Tc);
    for (std::size_t i = 0; i < cols.size(); ++i) T_.col(cols[i]).head(m_) = Tc.col(i);
    T_.col(rhs()).head(m_) = x.cwiseMax(0.0);
    basis_ = start;
    std::fill(row_of_.begin(), row_of_.end(), -1);
    for (int r = 0; r < m_; ++r)
      row_of_[start[r]] = r, T_.col(start[r]).head(m_) = Eigen::VectorXd::Unit(m_, r);
    for (int j = n_; j < n_ + m_; ++j) live_[j] = in[j];
    // Phase-1 costs: 1 on each artificial, reduced over the new basis.
    T_.row(m_).setZero();
    for (int j = n_; j < n_ + m_; ++j) T_(m_, j) = 1.0;
    for (int r = 0; r < m_; ++r)
      if (start[r] >= n_) T_.row(m_) -= T_.row(r);
    return true;
  }

  // Runs pivots until no admissible column improves the current objective row.
  // Returns false on the pivot limit; sets unbounded_ when a column has no leaving row.
  bool run() {
    int degenerate = 0;
    while (true) {
      blocked_ = false;
      const bool bland = degenerate >= o_.bland_after;
      int q = -1, p = -1;
      choose(bland, q, p);
      if (q < 0) return true;
      if (p < 0) {
        unbounded_ = true;
        return true;
      }
      if (pivots_ >= max_pivots_) return false;
      const double step = std::max(T_(p, rhs()), 0.0) / T_(p, q);
      degenerate = step <= 1e-14 ? degenerate + 1 : 0;
      if (bland) ++bland_pivots_;
      pivot(p, q);
    }
  }

  // Drives zero-level artificials out of the basis where a structural column allows it.
  void purge_artificials() {
    for (int p = 0; p < m_; ++p) {
      if (basis_[p] < n_) continue;
      int best = -1;
      double big = o_.pivot_tol;
      for (int j = 0; j < n_; ++j) {
        if (row_of_[j] >= 0 || std::abs(T_(p, j)) <= big) continue;
        if (comp_[j] >= 0 && row_of_[comp_[j]] >= 0) continue;
        best = j, big = std::abs(T_(p, j));
      }
      if (best < 0) continue;  // a redundant row: its artificial stays basic at zero
      T_(p, rhs()) = 0.0;
      pivot(p, best);
    }
  }

  double infeasibility() const {
    double w = 0.0;
    for (int r = 0; r < m_; ++r)
      if (basis_[r] >= n_) w += std::max(T_(r, rhs()), 0.0);
    return w;
  }

  // Replaces the objective row by the phase-2 costs; artificials may no longer enter.
  void set_costs(const Eigen::VectorXd& c) {
    for (int j = n_; j < n_ + m_; ++j)
      if (row_of_[j] < 0) live_[j] = 0;
    phase2_ = true;
    T_.row(m_).setZero();
    T_.row(m_).head(n_) = c.transpose();
    for (int r = 0; r < m_; ++r) {
      const double cb = basis_[r] < n_ ? c[basis_[r]] : 0.0;
      if (cb != 0.0) T_.row(m_) -= cb * T_.row(r);
    }
  }

  Eigen::VectorXd solution() const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n_);
    for (int r = 0; r < m_; ++r)
      if (basis_[r] < n_) x[basis_[r]] = std::max(T_(r, rhs()), 0.0);
    return x;
  }

  bool unbounded_ = false;
  bool blocked_ = false;
  int pivots_ = 0;
  int bland_pivots_ = 0;
  std::vector<int> basis_;

 private:
  // Leaving row for entering column q (−1: none); `must` is a row that has to be among the
  // minimum-ratio ties (the complement's row), or −1.
  int ratio_test(int q, bool bland, int must) const {
    double best = INFINITY;
    for (int r = 0; r < m_; ++r)
      if (T_(r, q) > o_.pivot_tol) best = std::min(best, std::max(T_(r, rhs()), 0.0) / T_(r, q));
    if (!std::isfinite(best)) return -1;
    const double tie = best + 1e-12 * (1.0 + best);
    int p = -1;
    for (int r = 0; r < m_; ++r) {
      if (T_(r, q) <= o_.pivot_tol || std::max(T_(r, rhs()), 0.0) / T_(r, q) > tie) continue;
      if (must >= 0) {
        if (r == must) return r;
        continue;
      }
      if (p < 0) {
        p = r;
        continue;
      }
      if (bland) {
        if (basis_[r] < basis_[p]) p = r;
      } else {
        // Prefer an artificial leaving, then the larger pivot.
        const bool ar = basis_[r] >= n_, ap = basis_[p] >= n_;
        if ((ar && !ap) || (ar == ap && T_(r, q) > T_(p, q))) p = r;
      }
    }
    return must >= 0 ? -2 : p;
  }

  void choose(bool bland, int& q, int& p) {
    cand_.clear();
    const double tol = o_.optimality_tol;
    for (int j = 0; j < n_; ++j)
      if (row_of_[j] < 0 && T_(m_, j) < -tol) cand_.push_back(j);
    if (!bland) std::sort(cand_.begin(), cand_.end(), [&](int a, int b) { return T_(m_, a) < T_(m_, b); });
    for (int j : cand_) {
      const int cr = comp_[j] >= 0 ? row_of_[comp_[j]] : -1;
      const int r = ratio_test(j, bland, cr);
      if (r == -2) {
        blocked_ = true;  // the complement is basic and would not leave: entry refused
        continue;
      }
      q = j, p = r;
      return;
    }
  }

  void pivot(int p, int q) {
    const double piv = T_(p, q);
    for (int j = 0; j <= rhs(); ++j)
      if (live_[j]) T_(p, j) /= piv;
    T_(p, q) = 1.0;
    col_ = T_.col(q);
    col_[p] = 0.0;
    for (int j = 0; j <= rhs(); ++j) {
      const double f = T_(p, j);
      if (!live_[j] || f == 0.0) continue;
      T_.col(j) -= f * col_;
    }
    const int out = basis_[p];
    row_of_[out] = -1;
    if (out >= n_) live_[out] = 0;  // an artificial that left never returns
    basis_[p] = q;
    row_of_[q] = p;
    ++pivots_;
  }

  SimplexOptions o_;
  int m_, n_;
  Eigen::MatrixXd T_;
  Eigen::VectorXd col_;
  std::vector<int> row_of_, comp_, cand_;
  std::vector<char> live_;
  bool phase2_ = false;
  int max_pivots_ = 0;
};

// Accepts a warm basis as it stands, or returns false.
bool try_warm(const LinearProgram& lp, const SimplexOptions& o, const std::vector<int>& basis,
              SimplexResult& res) {
  const int m = static_cast<int>(lp.A.rows()), n = static_cast<int>(lp.A.cols());
  if (static_cast<int>(basis.size()) != m) return false;
  std::vector<char> in(n, 0);
  for (int j : basis) {
    if (j < 0 || j >= n || in[j]) return false;
    in[j] = 1;
  }
  if (o.restricted)
    for (auto [i, j] : lp.complements)
      if (in[i] && in[j]) return false;
  Eigen::MatrixXd B(m, m);
  for (int r = 0; r < m; ++r) B.col(r) = lp.A.col(basis[r]);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(B);
  if (!(lu.rcond() > 1e-13)) return false;
  const Eigen::VectorXd xB = lu.solve(lp.b);
  const double scale = std::max(1.0, lp.b.cwiseAbs().maxCoeff());
  if (!xB.allFinite() || (B * xB - lp.b).cwiseAbs().maxCoeff() > 1e-9 * scale) return false;
  if (xB.minCoeff() < -o.feasibility_tol * scale) return false;
  if (lp.c.size() == n) {
    const Eigen::VectorXd cB = [&] {
      Eigen::VectorXd v(m);
      for (int r = 0; r < m; ++r) v[r] = lp.c[basis[r]];
      return v;
    }();
    const Eigen::VectorXd y = lu.transpose().solve(cB);
    const Eigen::VectorXd d = lp.c - lp.A.transpose() * y;
    std::vector<int> comp(n, -1);
    for (auto [i, j] : lp.complements) comp[i] = j, comp[j] = i;
    for (int j = 0; j < n; ++j) {
      if (in[j] || d[j] >= -o.optimality_tol) continue;
      if (o.restricted && comp[j] >= 0 && in[comp[j]]) continue;
      return false;
    }
  }
  res.x = Eigen::VectorXd::Zero(n);
  for (int r = 0; r < m; ++r) res.x[basis[r]] = std::max(xB[r], 0.0);
  res.basis = basis;
  res.status = SimplexStatus::optimal;
  res.objective = lp.c.size() == n ? lp.c.dot(res.x) : 0.0;
  res.infeasibility = 0.0;
  res.warm = true;
  return true;
}

}  // namespace

SimplexResult solve_simplex(const LinearProgram& lp, const SimplexOptions& o,
                            const std::vector<std::vector<int>>& starts) {
  SimplexResult res;
  const int n = static_cast<int>(lp.A.cols());
  for (const auto& start : starts)
    if (std::all_of(start.begin(), start.end(), [&](int j) { return j < n; }) && try_warm(lp, o, start, res))
      return res;
  Tableau t(lp, o);
  for (const auto& start : starts)
    if (t.start_from(start)) break;
  const double scale = std::max(1.0, lp.b.cwiseAbs().sum());
  const bool done1 = t.run();
  res.infeasibility = t.infeasibility();
  auto finish = [&](SimplexStatus s) {
    res.status = s;
    res.x = t.solution();
    res.basis = t.basis_;
    res.pivots = t.pivots_;
    res.bland_pivots = t.bland_pivots_;
    res.objective = lp.c.size() == n ? lp.c.dot(res.x) : 0.0;
    return res;
  };
  if (!done1) return finish(SimplexStatus::pivot_limit);
  if (res.infeasibility > o.feasibility_tol * scale)
    return finish(t.blocked_ ? SimplexStatus::blocked : SimplexStatus::infeasible);
  t.purge_artificials();
  if (lp.c.size() == n) {
    t.set_costs(lp.c);
    t.unbounded_ = false;
    if (!t.run()) return finish(SimplexStatus::pivot_limit);
    if (t.unbounded_) return finish(SimplexStatus::unbounded);
  }
  return finish(SimplexStatus::optimal);
}

}  // namespace torslip
