// The lattice inverse that preconditions the cone solver's CG (include/torslip/elastic/
// lattice_inverse.hpp; docs/THEORY.md, "Preconditioner"): the inverse of the kernel's periodic
// symbol on a lattice a little larger than the contact, applied by FFT (fft_lattice.hpp).
#include "torslip/elastic/lattice_inverse.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

#include "fft_lattice.hpp"

namespace torslip {

LatticeInverse::LatticeInverse(const ContactGrid& grid, const Compliance& c) {
  if (grid.size() == 0) return;
  const fft_lattice::Box b = fft_lattice::bounding_box(grid);
  mx_ = fft_lattice::smooth_size(b.sx + lattice_inverse_margin);
  my_ = fft_lattice::smooth_size(b.sy + lattice_inverse_margin);
  work_ = std::make_unique<FftWorkspace>(mx_, my_, b.sy);
  cell_ = fft_lattice::cell_indices(grid, b, *work_);
  // The kernel at every offset of the periodic lattice, each cell taking its nearest image
  // (−M/2 < d ≤ M/2).
  std::vector<double> yy;
  fft_lattice::place_kernel(*work_, c, grid.h, mx_ / 2 + 1, my_ / 2 + 1, yy);
  std::vector<double> sxx, sxy, syy;
  fft_lattice::real_spectra(*work_, yy, sxx, sxy, syy);
  const std::size_t nspec = sxx.size();
  // Invert the 2×2 symbol at each frequency. The half-space kernel is positive definite, and so
  // is its symbol on the lattice; a frequency where rounding says otherwise would break CG.
  const double scale = 1.0 / (static_cast<double>(mx_) * my_);
  ixx_.resize(nspec);
  ixy_.resize(nspec);
  iyy_.resize(nspec);
  for (std::size_t t = 0; t < nspec; ++t) {
    const double det = sxx[t] * syy[t] - sxy[t] * sxy[t];
    if (!(sxx[t] > 0.0 && det > 0.0))
      throw std::runtime_error("LatticeInverse: the periodic influence symbol is not positive definite");
    ixx_[t] = syy[t] / det * scale;
    iyy_[t] = sxx[t] / det * scale;
    ixy_[t] = -sxy[t] / det * scale;
  }
}

LatticeInverse::~LatticeInverse() = default;

void LatticeInverse::apply(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> q) const {
  if (u.size() != size() || q.size() != size())
    throw std::invalid_argument("LatticeInverse::apply: vector sizes do not match the operator");
  if (cell_.empty()) return;
  fft_lattice::convolve(*work_, cell_, ixx_, ixy_, iyy_, u, q);
}

}  // namespace torslip
