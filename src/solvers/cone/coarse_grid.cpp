// A grid twice as coarse as a given one, for the cone solver's nested start (docs/THEORY.md,
// "Nested start"): each 2×2 block of lattice cells that holds an element becomes one element of
// side 2h at the block's centre, carrying the block's normal force and friction bound.
#include <algorithm>
#include <cmath>

#include "coarse_grid.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip {

namespace {
int floor_half(int i) { return i >= 0 ? i / 2 : -((1 - i) / 2); }
}  // namespace

CoarseGrid coarsen(const ContactGrid& fine) {
  CoarseGrid out;
  ContactGrid& c = out.grid;
  const int n = fine.size();
  c.h = 2.0 * fine.h;
  c.x0 = fine.x0 + 0.5 * fine.h;  // the centre of cells 0 and 1
  c.y0 = fine.y0 + 0.5 * fine.h;
  const int ix0 = floor_half(fine.ix.minCoeff()), iy0 = floor_half(fine.iy.minCoeff());
  const int sx = floor_half(fine.ix.maxCoeff()) - ix0 + 1, sy = floor_half(fine.iy.maxCoeff()) - iy0 + 1;
  out.ix0 = ix0, out.iy0 = iy0, out.sx = sx, out.sy = sy;
  // Coarse element of each block, −1 where the block holds no fine element.
  std::vector<int>& index = out.lattice;
  index.assign(static_cast<std::size_t>(sx) * sy, -1);
  out.parent.resize(n);
  std::vector<int> cix, ciy;
  for (int k = 0; k < n; ++k) {
    const int bx = floor_half(fine.ix[k]) - ix0, by = floor_half(fine.iy[k]) - iy0;
    int& j = index[static_cast<std::size_t>(by) * sx + bx];
    if (j < 0) {
      j = static_cast<int>(cix.size());
      cix.push_back(bx + ix0);
      ciy.push_back(by + iy0);
    }
    out.parent[k] = j;
  }
  const int m = static_cast<int>(cix.size());
  c.nx = sx;
  c.ny = sy;
  c.ix = Eigen::Map<Eigen::VectorXi>(cix.data(), m);
  c.iy = Eigen::Map<Eigen::VectorXi>(ciy.data(), m);
  c.x = c.x0 + c.ix.cast<double>().array() * c.h;
  c.y = c.y0 + c.iy.cast<double>().array() * c.h;
  c.area = Eigen::VectorXd::Zero(m);
  c.P = Eigen::VectorXd::Zero(m);
  c.friction = Eigen::VectorXd::Zero(m);
  c.region = Eigen::VectorXi::Zero(m);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m), largest = Eigen::VectorXd::Constant(m, -1.0);
  for (int k = 0; k < n; ++k) {
    const int j = out.parent[k];
    c.area[j] += fine.area[k];
    c.P[j] += fine.P[k];
    g[j] += fine.friction[k] * fine.P[k];
    if (fine.P[k] > largest[j]) largest[j] = fine.P[k], c.region[j] = fine.region[k];
  }
  // The friction coefficient that keeps the block's bound Σ f_k P_k.
  for (int j = 0; j < m; ++j) c.friction[j] = c.P[j] > 0.0 ? g[j] / c.P[j] : 0.0;
  c.pressure = c.P.cwiseQuotient(c.area);
  c.region_area = fine.region_area;
  c.region_load = fine.region_load;
  return out;
}

}  // namespace torslip
