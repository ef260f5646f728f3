// The cross influence of dissimilar bodies: its rectangle integrals in closed form and its
// products over a lattice, dense or by FFT (torslip/coupling/cross_influence.hpp).
#include "torslip/coupling/cross_influence.hpp"

#include <cmath>
#include <complex>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "elastic/fft_lattice.hpp"
#include "torslip/errors.hpp"

namespace torslip {

double dundurs_difference(const BodyConfig& body1, const BodyConfig& body2) {
  double d[2] = {0.0, 0.0};
  const BodyConfig* bodies[2] = {&body1, &body2};
  for (int i = 0; i < 2; ++i)
    if (!bodies[i]->rigid) d[i] = (1.0 - 2.0 * bodies[i]->nu) / bodies[i]->shear_modulus();
  return d[0] - d[1];
}

double dundurs_beta(const BodyConfig& body1, const BodyConfig& body2) {
  double a = 0.0;
  for (const BodyConfig* b : {&body1, &body2})
    if (!b->rigid) a += (1.0 - b->nu) / b->shear_modulus();
  return dundurs_difference(body1, body2) / (2.0 * a);
}

namespace {

// A primitive of X/r² in both variables: ∂²Φ/∂X∂Y = X/(X² + Y²) (∂_Y Φ = 1 + ln r, then ∂_X).
// X atan(Y/X) is continued by 0 at X = 0 and Y ln r² by 0 at r = 0, their limits.
double cross_primitive(double X, double Y) {
  const double a = X == 0.0 ? 0.0 : X * std::atan(Y / X);
  const double r2 = X * X + Y * Y;
  const double b = Y == 0.0 ? 0.0 : 0.5 * Y * std::log(r2);
  return a + b;
}

// ∫∫ X/r² over [x − hx/2, x + hx/2] × [y − hy/2, y + hy/2] for x, y >= 0, the corner sum grouped
// as a difference of differences.
double corner_sum(double x, double y, double hx, double hy) {
  const double X1 = x - hx / 2, X2 = x + hx / 2, Y1 = y - hy / 2, Y2 = y + hy / 2;
  return (cross_primitive(X2, Y2) - cross_primitive(X1, Y2)) -
         (cross_primitive(X2, Y1) - cross_primitive(X1, Y1));
}

double sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

}  // namespace

CrossIntegrals cross_integrals(double x, double y, double hx, double hy) {
  // Evaluated at (|x|, |y|) with the sign of the odd variable, so the symmetries hold to the bit.
  const double ax = std::abs(x), ay = std::abs(y);
  return {sign(x) * corner_sum(ax, ay, hx, hy), sign(y) * corner_sum(ay, ax, hy, hx)};
}

Eigen::Vector2d cross_block(double D, double dx, double dy, double h) {
  const CrossIntegrals I = cross_integrals(dx, dy, h, h);
  const double c = -D / (4.0 * std::numbers::pi * h * h);
  return {c * I.x, c * I.y};
}

// The kernel's spectra on the padded lattice and the transforms they are applied with.
struct CrossWorkspace {
  FftWorkspace fft;
  std::vector<std::complex<double>> kx, ky;  // spectra of the x and y kernels, scaled 1/(mx my)
  CrossWorkspace(int mx, int my, int ny) : fft(mx, my, ny) {}
  std::complex<double>* spec(int c) const { return reinterpret_cast<std::complex<double>*>(fft.spectrum(c)); }
};

namespace {

std::unique_ptr<CrossWorkspace> fft_kernel(const WindowLattice& L, double D) {
  const int mx = fft_lattice::smooth_size(2 * L.nx - 1), my = fft_lattice::smooth_size(2 * L.ny - 1);
  auto w = std::make_unique<CrossWorkspace>(mx, my, L.ny);
  const std::size_t row = 2 * (mx / 2 + 1), nspec = static_cast<std::size_t>(my) * (mx / 2 + 1);
  std::memset(w->fft.buf, 0, 2 * w->fft.dist * sizeof(double));
  for (int j = 1 - L.ny; j < L.ny; ++j)
    for (int i = 1 - L.nx; i < L.nx; ++i) {
      const Eigen::Vector2d c = cross_block(D, i * L.h, j * L.h, L.h);
      const std::size_t at = static_cast<std::size_t>((j + my) % my) * row + (i + mx) % mx;
      w->fft.real(0)[at] = c.x();
      w->fft.real(1)[at] = c.y();
    }
  w->fft.forward(true, 2);
  const double scale = 1.0 / (static_cast<double>(mx) * my);
  w->kx.assign(w->spec(0), w->spec(0) + nspec);
  w->ky.assign(w->spec(1), w->spec(1) + nspec);
  for (std::size_t t = 0; t < nspec; ++t) w->kx[t] *= scale, w->ky[t] *= scale;
  return w;
}

}  // namespace

CrossInfluence::CrossInfluence(const WindowLattice& lattice, double D, Kind kind)
    : D_(D), lattice_(lattice), kind_(kind) {
  if (kind == Kind::fft) {
    work_ = fft_kernel(lattice, D);
    return;
  }
  const long long n = lattice.cells();
  B_.resize(2 * n, n);
  for (long long k = 0; k < n; ++k)
    for (long long l = 0; l < n; ++l) {
      const double dx = (k % lattice.nx - l % lattice.nx) * lattice.h,
                   dy = (k / lattice.nx - l / lattice.nx) * lattice.h;
      B_.block<2, 1>(2 * k, l) = cross_block(D, dx, dy, lattice.h);
    }
}

CrossInfluence::~CrossInfluence() = default;

void CrossInfluence::tangential_of_normal(const Eigen::VectorXd& P, Eigen::VectorXd& u) const {
  const int nx = lattice_.nx, ny = lattice_.ny;
  if (P.size() != lattice_.cells())
    throw std::invalid_argument("CrossInfluence: P does not match the lattice");
  if (kind_ == Kind::dense) {
    u = B_ * P;
    return;
  }
  FftWorkspace& f = work_->fft;
  const std::size_t row = 2 * (f.mx / 2 + 1);
  std::memset(f.buf, 0, 2 * f.dist * sizeof(double));
  for (int iy = 0; iy < ny; ++iy)
    std::memcpy(f.real(0) + iy * row, P.data() + static_cast<std::size_t>(iy) * nx, nx * sizeof(double));
  f.forward(false, 1);
  std::complex<double>*sx = work_->spec(0), *sy = work_->spec(1);
  for (std::size_t t = 0; t < work_->kx.size(); ++t) sy[t] = work_->ky[t] * sx[t], sx[t] *= work_->kx[t];
  f.inverse(2);
  u.resize(2 * lattice_.cells());
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const std::size_t c = static_cast<std::size_t>(iy) * nx + ix;
      u[2 * c] = f.real(0)[iy * row + ix];
      u[2 * c + 1] = f.real(1)[iy * row + ix];
    }
}

void CrossInfluence::gap_of_tangential(const Eigen::VectorXd& F, Eigen::VectorXd& g) const {
  const int nx = lattice_.nx, ny = lattice_.ny;
  if (F.size() != 2 * lattice_.cells())
    throw std::invalid_argument("CrossInfluence: F does not match the lattice");
  if (kind_ == Kind::dense) {
    // The kernel is odd in the offset, so the gap's matrix is −Bᵀ.
    g = -(B_.transpose() * F);
    return;
  }
  FftWorkspace& f = work_->fft;
  const std::size_t row = 2 * (f.mx / 2 + 1);
  std::memset(f.buf, 0, 2 * f.dist * sizeof(double));
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const std::size_t c = static_cast<std::size_t>(iy) * nx + ix;
      f.real(0)[iy * row + ix] = F[2 * c];
      f.real(1)[iy * row + ix] = F[2 * c + 1];
    }
  f.forward(false, 2);
  std::complex<double>*sx = work_->spec(0), *sy = work_->spec(1);
  for (std::size_t t = 0; t < work_->kx.size(); ++t) sx[t] = work_->kx[t] * sx[t] + work_->ky[t] * sy[t];
  f.inverse(1);
  g.resize(lattice_.cells());
  for (int iy = 0; iy < ny; ++iy)
    std::memcpy(g.data() + static_cast<std::size_t>(iy) * nx, f.real(0) + iy * row, nx * sizeof(double));
}

}  // namespace torslip
