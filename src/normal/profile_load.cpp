// The normal problem solved again as the load or the worn gap changes (torslip/normal/profile_load.hpp).
#include "torslip/normal/profile_load.hpp"

#include <cmath>
#include <sstream>

#include "torslip/errors.hpp"

namespace torslip {

ContactGrid window_grid(const WindowLattice& lattice, const Eigen::VectorXd& g0, const NormalSolution& normal,
                        double friction) {
  NormalSolution reach = normal;  // contact_grid takes the cells with pressure: mark every reachable one
  for (Eigen::Index c = 0; c < g0.size(); ++c) reach.pressure[c] = std::isfinite(g0[c]) ? 1.0 : 0.0;
  ContactGrid g = contact_grid(lattice, reach, friction);
  const double area = lattice.h * lattice.h;
  for (int k = 0; k < g.size(); ++k) {
    g.pressure[k] = normal.pressure[g.ix[k] + static_cast<long long>(lattice.nx) * g.iy[k]];
    g.P[k] = g.pressure[k] * area;
  }
  g.region_load = {g.P.sum()};
  return g;
}

ProfileNormal::ProfileNormal(const ProfileContact& contact, const ProfileConfig& profile,
                             const ContactGrid& grid)
    : K_(contact.lattice, contact.E_star),
      g0_(initial_gap(profile, contact.lattice)),
      on_grid_(contact.lattice.cells(), 0),
      solution_(contact.normal),
      force_(grid.P),
      area_(grid.size()) {
  cell_.resize(grid.size());
  for (int k = 0; k < grid.size(); ++k) {
    cell_[k] = grid.ix[k] + static_cast<long long>(contact.lattice.nx) * grid.iy[k];
    on_grid_[cell_[k]] = 1;
    area_[k] = grid.P[k] > 0.0 ? grid.area[k] : 0.0;
  }
}

void ProfileNormal::solve(double P, const Eigen::VectorXd& worn) {
  Eigen::VectorXd g = g0_;
  for (std::size_t k = 0; k < cell_.size(); ++k) g[cell_[k]] += worn[k];
  // From the last pressure, scaled to the new load.
  const double h2 = K_.lattice().h * K_.lattice().h, last = solution_.pressure.sum() * h2;
  NormalOptions options;
  if (last > 0.0 && solution_.pressure.size() == g.size()) options.start = solution_.pressure * (P / last);
  NormalSolution s = solve_normal(K_, g, P, options);
  ++solves_;
  if (!s.converged) {
    std::ostringstream m;
    m << "the normal solve at P = " << P << " N did not converge in " << s.iterations
      << " iterations (residual " << s.residual.max() << ")";
    throw SolverError(m.str());
  }
  const WindowLattice& L = K_.lattice();
  for (Eigen::Index c = 0; c < s.pressure.size(); ++c) {
    if (!(s.pressure[c] > 0.0)) continue;
    const long long ix = c % L.nx, iy = c / L.nx;
    if (!on_grid_[c] || ix == 0 || iy == 0 || ix == L.nx - 1 || iy == L.ny - 1) {
      std::ostringstream m;
      m << "at P = " << P << " N the contact grew to the edge of the window (or beyond the elements "
        << "the tangential grid covers): give contact.profile a larger window";
      throw SolverError(m.str());
    }
  }
  take(std::move(s));
}

void ProfileNormal::take(NormalSolution s) {
  const double h2 = K_.lattice().h * K_.lattice().h;
  for (std::size_t k = 0; k < cell_.size(); ++k) {
    force_[k] = s.pressure[cell_[k]] * h2;
    area_[k] = force_[k] > 0.0 ? h2 : 0.0;
  }
  solution_ = std::move(s);
}

void ProfileNormal::restore(NormalSolution s, int solves) {
  take(std::move(s));
  solves_ = solves;
}

}  // namespace torslip
