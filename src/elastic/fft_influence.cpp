// The influence operator as an FFT convolution over the contact lattice, and the choice between
// it and the dense matrix.
#include <fftw3.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "torslip/common/memory.hpp"
#include "torslip/elastic/influence.hpp"
#include "torslip/elastic/lattice_inverse.hpp"

namespace torslip {

namespace {

// FFTW's planner keeps global state: plan creation and destruction are serialised (execution
// of distinct plans on distinct buffers is thread-safe).
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

// FFTW_MEASURE times several algorithms on the real buffers before it picks one. Measured on
// this machine (2 cores; the two transforms and the two inverses of one apply, square lattice;
// with the full 2D plans that the row-pruned passes below replaced):
//   lattice          72²      240²     720²     1440²    2268²
//   ESTIMATE plan    0.007 s  0.008 s  0.013 s  0.017 s  0.005 s
//   MEASURE plan     0.41 s   1.33 s   2.82 s   4.65 s   3.25 s
//   apply, ESTIMATE  0.072    0.92     11.0     36.7     143 ms
//   apply, MEASURE   0.036    0.42     6.97     33.6     110 ms
// MEASURE pays back after 100 (large lattices) to 11 000 (small) applies, and FFTW keeps the
// plan it found for the rest of the process, so a lattice size is measured once per run. A run
// of hundreds of load steps, each tens to thousands of applies, is well past that; the worst
// case (a very short run) loses at most a few seconds once.
constexpr unsigned kPlannerFlags = FFTW_MEASURE;

// Threads for the transforms of an mx × my lattice: every hardware thread from
// fft_thread_min_cells cells on, one below (small transforms lose more to the threads'
// synchronisation than they gain). The environment variable TORSLIP_THREADS sets the count for
// the large lattices (1: every transform on one thread). On the 2-core machine of
// docs/PERFORMANCE.md ("Threads") two threads apply the operator 1.6 times faster on a 1024²
// lattice and 1.9 times on 2268², measured with the machine otherwise idle (another process busy
// on the second core takes the gain away).
int transform_threads(int mx, int my) {
  int n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (const char* env = std::getenv("TORSLIP_THREADS")) n = std::max(1, std::atoi(env));
  return static_cast<long long>(mx) * my >= fft_thread_min_cells ? n : 1;
}

// Smallest even n >= m whose only prime factors are 2, 3 and 5, the sizes FFTW is fastest for.
// A factor 7 is allowed by FFTW but cost more here: on the 10⁶-element bench circle one apply
// (two threads, wall clock) took 75–84 ms on the 2268² lattice (2² 3⁴ 7) and 46–52 ms on 2304²
// (2⁸ 3²), 3 % more cells; on 50 360 elements 2.6 ms on 504² and 2.3 ms on 512².
int smooth_size(int m) {
  for (int n = std::max(2, m + (m & 1));; n += 2) {
    int r = n;
    for (int p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return n;
  }
}

}  // namespace

struct FftWorkspace {
  // Two transform arrays back to back (x and y components), each in FFTW's in-place r2c layout:
  // my rows of 2(mx/2 + 1) doubles, the last one or two of each row padding for the spectrum.
  double* buf = nullptr;
  std::size_t dist = 0;  // doubles per array
  int mx = 0, my = 0, sy = 0;
  // The 2D transform in its two passes, so that rows known to be zero are left out: only the
  // first sy rows hold elements, so the forward row pass transforms those sy rows, and the
  // inverse row pass only the sy rows read back (a quarter of the work of a full 2D transform).
  // The column passes run over every column of the half spectrum. rows_all: every row, for the
  // kernel's spectrum in the constructor.
  fftw_plan rows_forward = nullptr, rows_all = nullptr, cols_forward = nullptr, cols_inverse = nullptr,
            rows_inverse = nullptr;
  int threads = 1;  // FFTW threads of the plans

  FftWorkspace(int mx_, int my_, int sy_) : mx(mx_), my(my_), sy(sy_) {
    const int row = 2 * (mx / 2 + 1), crow = mx / 2 + 1;
    dist = static_cast<std::size_t>(my) * row;
    buf = fftw_alloc_real(2 * dist);
    if (!buf) throw std::bad_alloc();
    auto* spec = reinterpret_cast<fftw_complex*>(buf);
    const int n[1] = {mx}, m[1] = {my};
    std::lock_guard lock(planner_mutex());
    static const bool threads_ready = fftw_init_threads() != 0;
    threads = threads_ready ? transform_threads(mx, my) : 1;
    fftw_plan_with_nthreads(threads);
    // Planning may overwrite the buffer (FFTW_MEASURE): it holds nothing yet. Each plan does one
    // component; apply runs it on the second component's array with fftw_execute_dft*, which
    // keeps the alignment (dist is even).
    rows_forward = fftw_plan_many_dft_r2c(1, n, sy, buf, nullptr, 1, row, spec, nullptr, 1, crow, kPlannerFlags);
    rows_inverse = fftw_plan_many_dft_c2r(1, n, sy, spec, nullptr, 1, crow, buf, nullptr, 1, row, kPlannerFlags);
    cols_forward = fftw_plan_many_dft(1, m, crow, spec, nullptr, crow, 1, spec, nullptr, crow, 1, FFTW_FORWARD,
                                      kPlannerFlags);
    cols_inverse = fftw_plan_many_dft(1, m, crow, spec, nullptr, crow, 1, spec, nullptr, crow, 1, FFTW_BACKWARD,
                                      kPlannerFlags);
    rows_all = fftw_plan_many_dft_r2c(1, n, my, buf, nullptr, 1, row, spec, nullptr, 1, crow, FFTW_ESTIMATE);
    if (!rows_forward || !rows_inverse || !cols_forward || !cols_inverse || !rows_all) {
      release();
      throw std::runtime_error("FftInfluence: FFTW could not plan the transforms");
    }
  }
  ~FftWorkspace() {
    std::lock_guard lock(planner_mutex());
    release();
  }
  FftWorkspace(const FftWorkspace&) = delete;
  FftWorkspace& operator=(const FftWorkspace&) = delete;

  fftw_complex* spectrum(int component) const { return reinterpret_cast<fftw_complex*>(buf + component * dist); }
  double* real(int component) const { return buf + component * dist; }
  // Forward transform of both components; rows sy.. must hold zeros (all rows: every_row).
  void forward(bool every_row = false) const {
    for (int c = 0; c < 2; ++c) {
      fftw_execute_dft_r2c(every_row ? rows_all : rows_forward, real(c), spectrum(c));
      fftw_execute_dft(cols_forward, spectrum(c), spectrum(c));
    }
  }
  // Inverse transform of both components, unnormalised; only rows 0..sy-1 are valid after it.
  void inverse() const {
    for (int c = 0; c < 2; ++c) {
      fftw_execute_dft(cols_inverse, spectrum(c), spectrum(c));
      fftw_execute_dft_c2r(rows_inverse, spectrum(c), real(c));
    }
  }

 private:
  void release() {
    for (fftw_plan* p : {&rows_forward, &rows_all, &cols_forward, &cols_inverse, &rows_inverse})
      if (*p) fftw_destroy_plan(*p), *p = nullptr;
    fftw_free(buf);
    buf = nullptr;
  }
};

namespace {

// The real spectra of a kernel written on the lattice: K_xx in the first array, K_xy in the
// second and K_yy in yy (an even or an odd-odd real kernel has a real spectrum, so only the real
// parts are kept). Overwrites the workspace's buffers.
void real_spectra(const FftWorkspace& w, const std::vector<double>& yy, std::vector<double>& sxx,
                  std::vector<double>& sxy, std::vector<double>& syy) {
  const std::size_t nspec = w.dist / 2;
  const double* kx = w.real(0);
  const double* ky = w.real(1);
  sxx.resize(nspec);
  sxy.resize(nspec);
  syy.resize(nspec);
  w.forward(true);
  for (std::size_t t = 0; t < nspec; ++t) sxx[t] = kx[2 * t], sxy[t] = ky[2 * t];
  std::copy(yy.begin(), yy.end(), w.real(0));
  std::memset(w.real(1), 0, w.dist * sizeof(double));
  w.forward(true);
  for (std::size_t t = 0; t < nspec; ++t) syy[t] = kx[2 * t];
}

// out = the lattice convolution of in with the real symbol (sxx, sxy, syy), both vectors in the
// elements' interleaved layout, element k at lattice cell cell[k].
void convolve(const FftWorkspace& w, const std::vector<long long>& cell, const std::vector<double>& sxx,
              const std::vector<double>& sxy, const std::vector<double>& syy,
              const Eigen::Ref<const Eigen::VectorXd>& in, Eigen::Ref<Eigen::VectorXd> out) {
  double* bx = w.real(0);
  double* by = w.real(1);
  std::memset(w.buf, 0, 2 * w.dist * sizeof(double));
  const int N = static_cast<int>(cell.size());
  for (int k = 0; k < N; ++k) {
    bx[cell[k]] = in[2 * k];
    by[cell[k]] = in[2 * k + 1];
  }
  w.forward();
  // Û = K̂ Q̂ at each frequency, K̂ real and symmetric.
  const std::size_t nspec = sxx.size();
  const double* kxx = sxx.data();
  const double* kxy = sxy.data();
  const double* kyy = syy.data();
  for (std::size_t t = 0; t < nspec; ++t) {
    const double xr = bx[2 * t], xi = bx[2 * t + 1];
    const double yr = by[2 * t], yi = by[2 * t + 1];
    bx[2 * t] = kxx[t] * xr + kxy[t] * yr;
    bx[2 * t + 1] = kxx[t] * xi + kxy[t] * yi;
    by[2 * t] = kxy[t] * xr + kyy[t] * yr;
    by[2 * t + 1] = kxy[t] * xi + kyy[t] * yi;
  }
  w.inverse();
  for (int k = 0; k < N; ++k) {
    out[2 * k] = bx[cell[k]];
    out[2 * k + 1] = by[cell[k]];
  }
}

// The elements' bounding box on the lattice: its first cell and its size.
struct Box {
  int ix0 = 0, iy0 = 0, sx = 0, sy = 0;
};
Box bounding_box(const ContactGrid& grid) {
  Box b;
  b.ix0 = grid.ix.minCoeff();
  b.iy0 = grid.iy.minCoeff();
  b.sx = grid.ix.maxCoeff() - b.ix0 + 1;
  b.sy = grid.iy.maxCoeff() - b.iy0 + 1;
  return b;
}

// Element k's index in a transform array of w's layout, the box's first cell at (0, 0).
std::vector<long long> cell_indices(const ContactGrid& grid, const Box& b, const FftWorkspace& w) {
  const int row = 2 * (w.mx / 2 + 1);
  std::vector<long long> cell(grid.size());
  for (int k = 0; k < grid.size(); ++k)
    cell[k] = static_cast<long long>(grid.iy[k] - b.iy0) * row + (grid.ix[k] - b.ix0);
  return cell;
}

// Writes the kernel onto the periodic lattice for the offsets |di| < ni, |dj| < nj, offset
// (di, dj) at ((di mod mx), (dj mod my)): K_xx in the workspace's first array, K_xy in its second,
// K_yy in yy (all else zero). The blocks are those DenseInfluence uses, one per |di|, |dj|, the xy
// entry odd in each offset; an offset of half the period has one image for both signs, where the
// odd entry is set to zero. Returns the offset-zero block.
Eigen::Matrix2d place_kernel(const FftWorkspace& w, const Compliance& c, double h, int ni, int nj,
                             std::vector<double>& yy) {
  const int row = 2 * (w.mx / 2 + 1);
  double* kx = w.real(0);
  double* ky = w.real(1);
  std::memset(w.buf, 0, 2 * w.dist * sizeof(double));
  yy.assign(w.dist, 0.0);
  Eigen::Matrix2d self = Eigen::Matrix2d::Zero();
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const Eigen::Matrix2d B = influence_block(c, i * h, j * h, h);
      if (i == 0 && j == 0) self = B;
      const bool half_x = 2 * i == w.mx, half_y = 2 * j == w.my;
      for (int sj : {1, -1}) {
        if ((j == 0 || half_y) && sj < 0) continue;
        for (int si : {1, -1}) {
          if ((i == 0 || half_x) && si < 0) continue;
          const int pi = si > 0 ? i : w.mx - i, pj = sj > 0 ? j : w.my - j;
          const std::size_t t = static_cast<std::size_t>(pj) * row + pi;
          kx[t] = B(0, 0);
          ky[t] = half_x || half_y ? 0.0 : ((si < 0) != (sj < 0) ? -B(0, 1) : B(0, 1));
          yy[t] = B(1, 1);
        }
      }
    }
  return self;
}

}  // namespace

FftInfluence::FftInfluence(const ContactGrid& grid, const Compliance& c) {
  if (grid.size() == 0) return;
  // Offsets within the bounding box are -(s-1)..(s-1), so a period of 2s - 1 or more keeps
  // every pair's offset from wrapping onto another.
  const Box b = bounding_box(grid);
  mx_ = smooth_size(2 * b.sx - 1);
  my_ = smooth_size(2 * b.sy - 1);
  work_ = std::make_unique<FftWorkspace>(mx_, my_, b.sy);
  cell_ = cell_indices(grid, b, *work_);
  std::vector<double> yy;
  self_ = place_kernel(*work_, c, grid.h, b.sx, b.sy, yy);
  // With the inverse transform's 1/(mx my) folded in.
  real_spectra(*work_, yy, kxx_, kxy_, kyy_);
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

void FftInfluence::apply(const Eigen::Ref<const Eigen::VectorXd>& q,
                         Eigen::Ref<Eigen::VectorXd> u) const {
  if (q.size() != size() || u.size() != size())
    throw std::invalid_argument("FftInfluence::apply: vector sizes do not match the operator");
  if (cell_.empty()) return;
  convolve(*work_, cell_, kxx_, kxy_, kyy_, q, u);
}

LatticeInverse::LatticeInverse(const ContactGrid& grid, const Compliance& c) {
  if (grid.size() == 0) return;
  const Box b = bounding_box(grid);
  mx_ = smooth_size(b.sx + lattice_inverse_margin);
  my_ = smooth_size(b.sy + lattice_inverse_margin);
  work_ = std::make_unique<FftWorkspace>(mx_, my_, b.sy);
  cell_ = cell_indices(grid, b, *work_);
  // The kernel at every offset of the periodic lattice, each cell taking its nearest image
  // (−M/2 < d ≤ M/2).
  std::vector<double> yy;
  place_kernel(*work_, c, grid.h, mx_ / 2 + 1, my_ / 2 + 1, yy);
  std::vector<double> sxx, sxy, syy;
  real_spectra(*work_, yy, sxx, sxy, syy);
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
  convolve(*work_, cell_, ixx_, ixy_, iyy_, u, q);
}

std::unique_ptr<InfluenceOperator> make_influence(const ContactGrid& grid, const Compliance& c,
                                                  OperatorKind kind) {
  const double N = grid.size();
  if (kind == OperatorKind::automatic) kind = automatic_operator(grid.size());
  if (kind == OperatorKind::fft) return std::make_unique<FftInfluence>(grid, c);
  const std::string shortfall = memory_shortfall(
      {.bytes = 32.0 * N * N,  // (2N)² doubles
       .what = "a dense influence matrix for " + std::to_string(grid.size()) + " elements",
       .detail = "(32 N^2 bytes)",
       .advice = "use the FFT operator",
       .cap = max_dense_bytes});
  if (!shortfall.empty()) throw std::runtime_error(shortfall);
  return std::make_unique<DenseInfluence>(grid, c);
}

}  // namespace torslip
