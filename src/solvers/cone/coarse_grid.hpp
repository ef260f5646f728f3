// The grid twice as coarse of the cone solver's nested start (docs/THEORY.md, "Nested start").
#pragma once
#include <vector>

#include "torslip/geometry/grid.hpp"

namespace torslip {

// A grid twice as coarse: each 2×2 block of lattice cells holding elements becomes one element of
// side 2h at the block's centre, with the block's summed normal force and friction bound.
struct CoarseGrid {
  ContactGrid grid;
  std::vector<int> parent;  // fine element k lies in coarse element parent[k]
  // The coarse element at coarse lattice cell (ix, iy), −1 where there is none or off the lattice.
  int element_at(int ix, int iy) const {
    const int X = ix - ix0, Y = iy - iy0;
    if (X < 0 || Y < 0 || X >= sx || Y >= sy) return -1;
    return lattice[static_cast<std::size_t>(Y) * sx + X];
  }
  int ix0 = 0, iy0 = 0, sx = 0, sy = 0;  // the coarse elements' bounding box on the lattice
  std::vector<int> lattice;              // row by row over that box
};
CoarseGrid coarsen(const ContactGrid& fine);

}  // namespace torslip
