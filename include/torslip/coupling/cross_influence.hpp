// The cross influence of dissimilar bodies (docs/THEORY.md, "Coupling of the normal and tangential
// problems"): a normal force moves the two surfaces tangentially by different amounts, a
// tangential force moves them normally by different amounts. Both are proportional to
//
//   D = (1 − 2ν1)/G1 − (1 − 2ν2)/G2      (1/Pa; a rigid body adds nothing),
//
// and Dundurs' second constant is β = D / (2 Σ (1 − ν_i)/G_i). Per unit point force at offset
// d = (x, y) from it, r = |d| (Boussinesq and Cerruti):
//
//   tangential displacement of body 1 against body 2 from the normal force that presses them:
//       u_t = −D/(4π) d/r²
//   increase of the gap from the tangential force F that body 1 exerts on body 2:
//       Δg = −D/(4π) F·d/r²
//
// so for a square element of side h carrying 1 N uniformly, both are −D/(4π h²) (I_x, I_y) with
// I_x = ∫∫ X/r² and I_y = ∫∫ Y/r² over the square (X = x − ξ, Y = y − η).
#pragma once
#include <Eigen/Core>
#include <memory>

#include "torslip/geometry/profile.hpp"
#include "torslip/input/scene.hpp"

namespace torslip {

// D = (1 − 2ν1)/G1 − (1 − 2ν2)/G2, 1/Pa (a rigid body's term is 0).
double dundurs_difference(const BodyConfig& body1, const BodyConfig& body2);
// Dundurs' second constant β = D / (2 Σ (1 − ν_i)/G_i): 0 for identical bodies, in [−1/2, 1/2].
double dundurs_beta(const BodyConfig& body1, const BodyConfig& body2);

// Exact integrals of X/r² and Y/r² over the rectangle |ξ| ≤ hx/2, |η| ≤ hy/2 at the field point
// (x, y), m: I_x odd in x and even in y, I_y the other way round, both 0 at the centre.
struct CrossIntegrals {
  double x = 0.0, y = 0.0;
};
CrossIntegrals cross_integrals(double x, double y, double hx, double hy);

// −D/(4π h²) (I_x, I_y) at offset (dx, dy) from the centre of a square of side h carrying 1 N:
// the tangential displacement per newton of normal force, and the gap per newton of each
// tangential component (m/N).
Eigen::Vector2d cross_block(double D, double dx, double dy, double h);

struct CrossWorkspace;  // FFT transforms (src/coupling/cross_influence.cpp)

// The two cross products over every cell of a lattice, by a dense matrix or by FFT (the lattice
// zero-padded to at least 2n − 1 cells each way, so that no offset wraps). Forces are per cell,
// entry ix + nx iy (tangential ones interleaved x, y).
class CrossInfluence {
 public:
  enum class Kind { dense, fft };
  CrossInfluence(const WindowLattice& lattice, double D, Kind kind);
  ~CrossInfluence();
  CrossInfluence(const CrossInfluence&) = delete;
  CrossInfluence& operator=(const CrossInfluence&) = delete;
  // u_t (2 per cell, m) of normal forces P (N per cell).
  void tangential_of_normal(const Eigen::VectorXd& P, Eigen::VectorXd& u) const;
  // Δg (m per cell) of tangential forces F (2 per cell, N).
  void gap_of_tangential(const Eigen::VectorXd& F, Eigen::VectorXd& g) const;
  const WindowLattice& lattice() const { return lattice_; }
  Kind kind() const { return kind_; }
  bool zero() const { return D_ == 0.0; }  // β = 0: both products vanish

 private:
  double D_ = 0.0;
  WindowLattice lattice_;
  Kind kind_;
  Eigen::MatrixXd B_;  // dense: 2 cells × cells, B(2k + c, l) = component c at x_k from 1 N at x_l
  std::unique_ptr<CrossWorkspace> work_;
};

// Dense up to this many cells (the matrix is 16 cells² bytes), FFT above.
inline constexpr long long cross_dense_max_cells = 4000;

}  // namespace torslip
