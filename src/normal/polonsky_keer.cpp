// Load-controlled frictionless normal contact by Polonsky and Keer's constrained conjugate
// gradients (Wear 231, 1999; torslip/normal/normal.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>

#include "torslip/normal/normal.hpp"

namespace torslip {

double NormalResidual::max() const { return std::max({penetration, complementarity, load}); }

namespace {

// g = g0 + u, shifted by its mean over the cells with pressure (the approach, returned), and the
// residual of that gap against the pressure p.
double centred_gap(const Eigen::VectorXd& g0, const Eigen::VectorXd& u, const Eigen::VectorXd& p, double P,
                   double cell_area, Eigen::VectorXd& g, NormalResidual& res) {
  g = g0 + u;
  double sum = 0.0, load = 0.0, u_max = 0.0;
  long long n = 0;
  for (Eigen::Index k = 0; k < g.size(); ++k) {
    u_max = std::max(u_max, std::abs(u[k]));
    if (p[k] > 0.0) sum += g[k], ++n, load += p[k];
  }
  const double approach = n > 0 ? sum / n : 0.0;
  g.array() -= approach;
  res = NormalResidual{};
  const double scale = u_max > 0.0 ? 1.0 / u_max : 1.0;
  for (Eigen::Index k = 0; k < g.size(); ++k) {
    if (p[k] > 0.0)
      res.complementarity = std::max(res.complementarity, std::abs(g[k]) * scale);
    else if (g[k] < 0.0)
      res.penetration = std::max(res.penetration, -g[k] * scale);
  }
  res.load = std::abs(load * cell_area - P) / P;
  return approach;
}

// The first pressure: P spread evenly over the cells where the initial gap is within the
// lowest tenth of its finite range (a cell beyond a sharp edge never carries any).
Eigen::VectorXd initial_pressure(const Eigen::VectorXd& g0, double P, double cell_area) {
  double lo = INFINITY, hi = -INFINITY;
  for (double g : g0)
    if (std::isfinite(g)) lo = std::min(lo, g), hi = std::max(hi, g);
  const double cut = lo + 0.1 * (hi - lo);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(g0.size());
  long long n = 0;
  for (Eigen::Index k = 0; k < g0.size(); ++k)
    if (std::isfinite(g0[k]) && g0[k] <= cut) p[k] = 1.0, ++n;
  if (n > 0) p *= P / (n * cell_area);
  return p;
}

// The deflection of a cell under its own unit pressure (m/Pa): the scale of the step that lets
// overlapping cells in where the cells with pressure give no conjugate direction.
double self_compliance(const NormalOperator& K) {
  const WindowLattice& L = K.lattice();
  const Eigen::Index c = static_cast<Eigen::Index>(L.ny / 2) * L.nx + L.nx / 2;
  Eigen::VectorXd e = Eigen::VectorXd::Zero(L.cells()), u(L.cells());
  e[c] = 1.0;
  K.apply(e, u);
  return u[c];
}

}  // namespace

NormalResidual normal_residual(const NormalOperator& K, const Eigen::VectorXd& g0, double P,
                               const Eigen::VectorXd& pressure, double* approach) {
  Eigen::VectorXd u(g0.size()), g;
  K.apply(pressure, u);
  NormalResidual res;
  const double h = K.lattice().h;
  const double d = centred_gap(g0, u, pressure, P, h * h, g, res);
  if (approach) *approach = d;
  if (pressure.minCoeff() < 0.0) res.penetration = INFINITY;  // p >= 0 is not met at all
  return res;
}

NormalSolution solve_normal(const NormalOperator& K, const Eigen::VectorXd& g0, double P,
                            const NormalOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const double area = K.lattice().h * K.lattice().h;
  const Eigen::Index N = g0.size();
  const int max_it = options.max_iterations > 0 ? options.max_iterations
                                                : 20 + static_cast<int>(10.0 * std::sqrt(double(N)));
  NormalSolution s;
  Eigen::VectorXd& p = s.pressure;
  p = options.start.size() == N ? options.start : initial_pressure(g0, P, area);
  Eigen::VectorXd u(N), g(N), t = Eigen::VectorXd::Zero(N), r(N);
  double G_old = 1.0;
  bool conjugate = false;  // false after cells were let in: restart from the steepest descent
  bool u_updated = false;  // u = K p from the last step's products (no cell clipped or let in)
  for (s.iterations = 0;; ++s.iterations) {
    if (!u_updated) K.apply(p, u);
    s.approach = centred_gap(g0, u, p, P, area, g, s.residual);
    if (s.residual.max() <= options.tolerance && u_updated) {  // confirm on a fresh product
      K.apply(p, u);
      s.approach = centred_gap(g0, u, p, P, area, g, s.residual);
    }
    if (s.residual.max() <= options.tolerance) {
      s.converged = true;
      break;
    }
    if (s.iterations >= max_it) break;
    // Conjugate direction on the cells with pressure.
    double G = 0.0;
    for (Eigen::Index k = 0; k < N; ++k)
      if (p[k] > 0.0) G += g[k] * g[k];
    const double beta = conjugate && G_old > 0.0 ? G / G_old : 0.0;
    for (Eigen::Index k = 0; k < N; ++k) t[k] = p[k] > 0.0 ? g[k] + beta * t[k] : 0.0;
    G_old = G;
    K.apply(t, r);
    double r_mean = 0.0;
    long long n = 0;
    for (Eigen::Index k = 0; k < N; ++k)
      if (p[k] > 0.0) r_mean += r[k], ++n;
    r_mean /= std::max(1LL, n);
    double gt = 0.0, rt = 0.0;
    for (Eigen::Index k = 0; k < N; ++k)
      if (p[k] > 0.0) gt += g[k] * t[k], rt += (r[k] - r_mean) * t[k];
    // A gap uniform on the cells with pressure (a contact of one cell) gives no direction: the
    // overlapping cells then enter with the step that would close a lone cell's overlap.
    const double tau = rt > 0.0 ? gt / rt : (G > 0.0 ? 0.0 : 1.0 / self_compliance(K));
    // The step, p >= 0 kept; cells that overlap without pressure enter with a steepest step.
    bool entered = false, clipped = false;
    for (Eigen::Index k = 0; k < N; ++k) {
      if (p[k] > 0.0) {
        clipped = clipped || p[k] - tau * t[k] < 0.0;
        p[k] = std::max(0.0, p[k] - tau * t[k]);
      }
      if (p[k] == 0.0 && g[k] < 0.0) {
        p[k] = -tau * g[k];
        entered = entered || p[k] > 0.0;
      }
    }
    conjugate = !entered;
    const double load = p.sum() * area;
    if (!(load > 0.0)) break;  // nothing carries the load: cannot happen with g0 finite somewhere
    p *= P / load;
    // Where the step moved the pressure along t alone, K p follows from K t without a product:
    // one FFT product an iteration instead of two once the contact has settled.
    u_updated = !entered && !clipped;
    if (u_updated) u = (P / load) * (u - tau * r);
  }
  s.gap = g;
  s.contact_area = area * static_cast<double>((p.array() > 0.0).count());
  s.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace torslip
