// Tangential surface compliance of the two half-spaces over the contact elements: u = A q.
// q: element tangential forces (N), interleaved [qx_0, qy_0, qx_1, qy_1, ...], each spread
// uniformly over its square element (side h). u: relative tangential displacement at the
// element centres (m), the same layout. A = A(body 1) + A(body 2); a rigid body adds nothing.
#pragma once
#include <Eigen/Core>
#include <memory>

#include "torslip/elastic/operator_kind.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/input/scene.hpp"

namespace torslip {

// Cerruti/Love surface kernel of a half-space for a tangential point force Q:
// u_x = Q_x/(2π)[a/r + b x²/r³] + Q_y/(2π) b x y/r³,  u_y = Q_x/(2π) b x y/r³ + Q_y/(2π)[a/r + b y²/r³]
// with, summed over the deformable bodies, a = Σ(1−ν_i)/G_i and b = Σ ν_i/G_i (1/Pa).
struct Compliance {
  double a = 0.0;
  double b = 0.0;
};
Compliance pair_compliance(const BodyConfig& body1, const BodyConfig& body2);

// Exact integrals over the rectangle |ξ| ≤ hx/2, |η| ≤ hy/2 of 1/r, X²/r³, Y²/r³ and XY/r³
// with X = x − ξ, Y = y − η, r = sqrt(X²+Y²), at the field point (x, y) (asinh primitives).
struct RectangleIntegrals {
  double inv_r = 0.0, xx = 0.0, yy = 0.0, xy = 0.0;  // m
};
RectangleIntegrals rectangle_integrals(double x, double y, double hx, double hy);

// The 2×2 block of A: displacement at offset (dx, dy) from the centre of a square element
// of side h carrying unit force (1 N spread over h²). Entries in m/N, [[xx, xy], [xy, yy]].
Eigen::Matrix2d influence_block(const Compliance& c, double dx, double dy, double h);

class InfluenceOperator {
 public:
  virtual ~InfluenceOperator() = default;
  virtual int size() const = 0;  // 2N
  // u = A q
  virtual void apply(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> u) const = 0;
  // The 2×2 diagonal block of element k (its self-compliance), m/N.
  virtual Eigen::Matrix2d self_block(int k) const = 0;
  // The assembled matrix when the operator holds one, else nullptr.
  virtual const Eigen::MatrixXd* dense() const { return nullptr; }
};

// The full 2N × 2N matrix, assembled from one block per lattice offset.
class DenseInfluence final : public InfluenceOperator {
 public:
  DenseInfluence(const ContactGrid& grid, const Compliance& c);
  int size() const override { return static_cast<int>(A_.rows()); }
  void apply(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> u) const override;
  Eigen::Matrix2d self_block(int k) const override { return A_.block<2, 2>(2 * k, 2 * k); }
  const Eigen::MatrixXd* dense() const override { return &A_; }

 private:
  Eigen::MatrixXd A_;
};

// ---- FFT operator ----

struct FftWorkspace;  // FFTW plans and transform buffers (src/elastic/fft_lattice.hpp)

// u = A q as a zero-padded 2D convolution over the elements' lattice: A depends only on the
// lattice offset between two elements, so A q is the kernel convolved with q scattered onto the
// lattice. One apply is 2 forward r2c transforms, a pointwise 2×2 product with the kernel's
// spectrum and 2 inverse c2r transforms on an Mx × My lattice, M the smallest even 2-3-5-smooth
// size >= 2s − 1 (s: the elements' bounding box on the lattice), so that the offsets
// −(s−1)..(s−1) do not wrap onto each other. Each 2D transform is a row pass and a column pass,
// the row passes only over the rows that hold elements. Memory and time scale with the lattice,
// O(M log M) per apply, instead of the dense operator's 32 N² bytes.
//
// Not thread-safe: apply() writes the operator's own transform buffers, so one operator is used
// by one thread at a time (separate operators may run on separate threads).
class FftInfluence final : public InfluenceOperator {
 public:
  FftInfluence(const ContactGrid& grid, const Compliance& c);
  ~FftInfluence() override;
  FftInfluence(const FftInfluence&) = delete;
  FftInfluence& operator=(const FftInfluence&) = delete;

  int size() const override { return 2 * static_cast<int>(cell_.size()); }
  void apply(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> u) const override;
  Eigen::Matrix2d self_block(int k) const override;
  // No assembled matrix: nullptr (the default).

  int fft_nx() const { return mx_; }  // padded transform lattice
  int threads() const;                // FFTW threads of its transforms
  int fft_ny() const { return my_; }
  std::size_t buffer_bytes() const;  // kernel spectra + transform buffers + element indices

 private:
  int mx_ = 0, my_ = 0;
  Eigen::Matrix2d self_ = Eigen::Matrix2d::Zero();
  std::vector<long long> cell_;                 // element k's index in a padded transform array
  std::vector<double> kxx_, kxy_, kyy_;         // real kernel spectra (even/odd kernel), scaled 1/(Mx My)
  mutable std::unique_ptr<FftWorkspace> work_;  // written by apply()
};

// Transform lattices of at least this many cells run FFTW's threaded transforms on every hardware
// thread (TORSLIP_THREADS=n in the environment: n threads); smaller ones use one ("Threads" table
// of `torslip bench`, docs/PERFORMANCE.md).
inline constexpr long long fft_thread_min_cells = 512LL * 512;

// Largest dense operator make_influence builds: 32 N² bytes (N > 23 170 elements is refused).
inline constexpr double max_dense_bytes = 16.0 * 1024 * 1024 * 1024;

// The operator of the kind asked for; automatic takes automatic_operator(grid.size())
// (torslip/elastic/operator_kind.hpp). Throws std::runtime_error (with the size estimate) for a
// dense operator above max_dense_bytes or one that would not fit in memory
// (torslip/common/memory.hpp).
std::unique_ptr<InfluenceOperator> make_influence(const ContactGrid& grid, const Compliance& c,
                                                  OperatorKind kind);

}  // namespace torslip
