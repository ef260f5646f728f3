// The cone solver's preconditioner for FFT products: an operator of the opposite order to A.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "torslip/elastic/influence.hpp"

namespace torslip {

// An approximate inverse of A for preconditioning: the inverse of the influence operator's
// periodic extension on a lattice a few cells larger than the elements' bounding box, applied by
// FFT (q = Ã⁻¹ u on the lattice, read back at the elements). Ã⁻¹ behaves like |k|, the opposite
// order of A, so Ã⁻¹A restricted to a contact area has a condition number that hardly grows
// with the grid, where the diagonal of A leaves one growing like the elements across
// (docs/THEORY.md, "Preconditioner"). Same layout as InfluenceOperator::apply; not thread-safe.
class LatticeInverse {
 public:
  LatticeInverse(const ContactGrid& grid, const Compliance& c);
  ~LatticeInverse();
  LatticeInverse(const LatticeInverse&) = delete;
  LatticeInverse& operator=(const LatticeInverse&) = delete;
  int size() const { return 2 * static_cast<int>(cell_.size()); }
  // q = Ã⁻¹ u restricted to the elements (u zero outside them), N/m.
  void apply(const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> q) const;
  int fft_nx() const { return mx_; }
  int fft_ny() const { return my_; }

 private:
  int mx_ = 0, my_ = 0;
  std::vector<long long> cell_;
  std::vector<double> ixx_, ixy_, iyy_;  // inverse symbol, scaled 1/(Mx My)
  mutable std::unique_ptr<FftWorkspace> work_;
};

// Cells of periodic margin LatticeInverse leaves around the bounding box: the wrapped images of
// a contact then lie this far apart, where the inverse kernel (like 1/r³) has decayed.
inline constexpr int lattice_inverse_margin = 8;

}  // namespace torslip
