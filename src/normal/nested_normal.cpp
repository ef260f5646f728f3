// The nested start of the normal solve (torslip/normal/normal.hpp, solve_normal_nested): CG
// iterations grow with the lattice, and the coarse lattice's solution is within its
// discretisation error of the fine one, so the fine CG starts near the answer.
#include <chrono>
#include <cmath>

#include "torslip/normal/normal.hpp"

namespace torslip {
namespace {

// The lattice of twice the cell side over the same window: coarse cell (I, J) covers the fine
// cells 2I, 2I + 1 along x and 2J, 2J + 1 along y (one only at an odd end).
WindowLattice coarse_lattice(const WindowLattice& L) {
  WindowLattice c;
  c.nx = (L.nx + 1) / 2, c.ny = (L.ny + 1) / 2;
  c.h = 2.0 * L.h;
  c.x0 = L.x0 + 0.5 * L.h, c.y0 = L.y0 + 0.5 * L.h;
  return c;
}

// The coarse cell's initial gap: the mean over its fine cells where it is finite (+infinity
// where no fine cell can touch).
Eigen::VectorXd coarse_gap(const WindowLattice& L, const WindowLattice& c, const Eigen::VectorXd& g0) {
  Eigen::VectorXd gc(c.cells());
  for (int J = 0; J < c.ny; ++J)
    for (int I = 0; I < c.nx; ++I) {
      double sum = 0.0;
      int n = 0;
      for (int iy = 2 * J; iy < std::min(2 * J + 2, L.ny); ++iy)
        for (int ix = 2 * I; ix < std::min(2 * I + 2, L.nx); ++ix) {
          const double g = g0[ix + static_cast<long long>(L.nx) * iy];
          if (std::isfinite(g)) sum += g, ++n;
        }
      gc[I + static_cast<long long>(c.nx) * J] = n > 0 ? sum / n : INFINITY;
    }
  return gc;
}

// Each fine cell takes its coarse cell's pressure (none where its own gap is infinite); the load
// is restored by scaling.
Eigen::VectorXd prolonged_pressure(const WindowLattice& L, const WindowLattice& c, const Eigen::VectorXd& pc,
                                   const Eigen::VectorXd& g0, double P) {
  Eigen::VectorXd p(L.cells());
  for (int iy = 0; iy < L.ny; ++iy)
    for (int ix = 0; ix < L.nx; ++ix) {
      const long long k = ix + static_cast<long long>(L.nx) * iy;
      p[k] = std::isfinite(g0[k]) ? pc[ix / 2 + static_cast<long long>(c.nx) * (iy / 2)] : 0.0;
    }
  const double load = p.sum() * L.h * L.h;
  if (load > 0.0) p *= P / load;
  return p;
}

}  // namespace

NormalSolution solve_normal_nested(const NormalOperator& K, double E_star, const Eigen::VectorXd& g0,
                                   double P, const NormalOptions& options, long long nested_cells) {
  const WindowLattice& L = K.lattice();
  if (K.kind() == NormalOperator::Kind::periodic || nested_cells <= 0 || L.cells() < nested_cells ||
      L.nx < 8 || L.ny < 8)
    return solve_normal(K, g0, P, options);
  const auto t0 = std::chrono::steady_clock::now();
  const WindowLattice c = coarse_lattice(L);
  NormalOptions fine = options;
  {
    const NormalOperator Kc(c, E_star);
    // The coarse solution only starts the fine one: its own discretisation error is far above 1e-6.
    NormalOptions coarse = options;
    coarse.tolerance = std::max(options.tolerance, 1e-6);
    coarse.start.resize(0);
    const NormalSolution sc = solve_normal_nested(Kc, E_star, coarse_gap(L, c, g0), P, coarse, nested_cells);
    if (sc.converged) fine.start = prolonged_pressure(L, c, sc.pressure, g0, P);
  }
  NormalSolution s = solve_normal(K, g0, P, fine);
  s.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace torslip
