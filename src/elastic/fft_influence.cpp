// The influence operator as an FFT convolution over the contact lattice (the lattice itself:
// fft_lattice.hpp), and the choice between it and the dense matrix.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "fft_lattice.hpp"
#include "torslip/common/memory.hpp"
#include "torslip/elastic/influence.hpp"

namespace torslip {

FftInfluence::FftInfluence(const ContactGrid& grid, const Compliance& c) {
  if (grid.size() == 0) return;
  // Offsets within the bounding box are -(s-1)..(s-1), so a period of 2s - 1 or more keeps
  // every pair's offset from wrapping onto another.
  const fft_lattice::Box b = fft_lattice::bounding_box(grid);
  mx_ = fft_lattice::smooth_size(2 * b.sx - 1);
  my_ = fft_lattice::smooth_size(2 * b.sy - 1);
  work_ = std::make_unique<FftWorkspace>(mx_, my_, b.sy);
  cell_ = fft_lattice::cell_indices(grid, b, *work_);
  std::vector<double> yy;
  self_ = fft_lattice::place_kernel(*work_, c, grid.h, b.sx, b.sy, yy);
  // With the inverse transform's 1/(mx my) folded in.
  fft_lattice::real_spectra(*work_, yy, kxx_, kxy_, kyy_);
  const double scale = 1.0 / (static_cast<double>(mx_) * my_);
  for (std::size_t t = 0; t < kxx_.size(); ++t) kxx_[t] *= scale, kxy_[t] *= scale, kyy_[t] *= scale;
}

FftInfluence::~FftInfluence() = default;

Eigen::Matrix2d FftInfluence::self_block(int k) const {
  if (k < 0 || k >= static_cast<int>(cell_.size()))
    throw std::out_of_range("FftInfluence::self_block: no such element");
  return self_;
}

int FftInfluence::threads() const { return work_ ? work_->threads : 1; }

std::size_t FftInfluence::buffer_bytes() const {
  const std::size_t spectra = (kxx_.size() + kxy_.size() + kyy_.size()) * sizeof(double);
  const std::size_t buffers = work_ ? 2 * work_->dist * sizeof(double) : 0;
  return spectra + buffers + cell_.size() * sizeof(long long);
}

void FftInfluence::apply(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> u) const {
  if (q.size() != size() || u.size() != size())
    throw std::invalid_argument("FftInfluence::apply: vector sizes do not match the operator");
  if (cell_.empty()) return;
  fft_lattice::convolve(*work_, cell_, kxx_, kxy_, kyy_, q, u);
}

std::unique_ptr<InfluenceOperator> make_influence(const ContactGrid& grid, const Compliance& c,
                                                  OperatorKind kind) {
  const double N = grid.size();
  if (kind == OperatorKind::automatic) kind = automatic_operator(grid.size());
  if (kind == OperatorKind::fft) return std::make_unique<FftInfluence>(grid, c);
  const std::string shortfall =
      memory_shortfall({.bytes = 32.0 * N * N,  // (2N)² doubles
                        .what = "a dense influence matrix for " + std::to_string(grid.size()) + " elements",
                        .detail = "(32 N^2 bytes)",
                        .advice = "use the FFT operator",
                        .cap = max_dense_bytes});
  if (!shortfall.empty()) throw std::runtime_error(shortfall);
  return std::make_unique<DenseInfluence>(grid, c);
}

}  // namespace torslip
