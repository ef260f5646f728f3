// Gaussian random self-affine rough surfaces (rough_surface.hpp): the amplitudes from a
// counter-based hash, one inverse FFT written here, and the statistics of a surface.
#include "torslip/geometry/rough_surface.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace torslip {

namespace {

using cplx = std::complex<double>;

// splitmix64's finaliser (Steele, Lea and Flood 2014): a fixed bijection of 64-bit words, so the
// numbers below are the same with any compiler and library.
std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A uniform number in (0, 1] from the counter (seed, kx, ky, which).
double uniform(std::uint64_t seed, std::uint64_t kx, std::uint64_t ky, std::uint64_t which) {
  const std::uint64_t x = mix64(mix64(mix64(mix64(seed) ^ kx) ^ ky) ^ which);
  return static_cast<double>((x >> 11) + 1) * 0x1.0p-53;
}

// A standard complex Gaussian (real and imaginary parts each of unit variance) by Box–Muller.
cplx gaussian(std::uint64_t seed, std::uint64_t kx, std::uint64_t ky) {
  const double r = std::sqrt(-2.0 * std::log(uniform(seed, kx, ky, 0)));
  const double theta = 2.0 * std::numbers::pi * uniform(seed, kx, ky, 1);
  return {r * std::cos(theta), r * std::sin(theta)};
}

int power_of_two_at_least(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}

// In-place radix-2 FFT of n = 2^k points a[0], a[stride], ..., with e^(sign 2πi jk/n).
void fft(cplx* a, int n, int stride, int sign, std::vector<cplx>& tmp) {
  tmp.resize(n);
  for (int i = 0, j = 0; i < n; ++i) {  // bit-reversed copy
    tmp[j] = a[static_cast<long long>(i) * stride];
    for (int bit = n >> 1; bit > 0 && ((j ^= bit) & bit) == 0; bit >>= 1) {
    }
  }
  for (int len = 2; len <= n; len *= 2) {
    const int half = len / 2;
    for (int k = 0; k < half; ++k) {
      const double angle = sign * 2.0 * std::numbers::pi * k / len;
      const cplx w(std::cos(angle), std::sin(angle));
      for (int s = 0; s < n; s += len) {
        const cplx u = tmp[s + k], v = w * tmp[s + k + half];
        tmp[s + k] = u + v;
        tmp[s + k + half] = u - v;
      }
    }
  }
  for (int i = 0; i < n; ++i) a[static_cast<long long>(i) * stride] = tmp[i];
}

// 2D transform of an mx × my array (entry ix + mx iy): rows, then columns.
void fft2(std::vector<cplx>& a, int mx, int my, int sign) {
  std::vector<cplx> tmp;
  for (int iy = 0; iy < my; ++iy) fft(a.data() + static_cast<long long>(mx) * iy, mx, 1, sign, tmp);
  for (int ix = 0; ix < mx; ++ix) fft(a.data() + ix, my, mx, sign, tmp);
}

// Signed wave number of index k on a lattice of m points of side h, rad/m.
double wave_number(int k, int m, double h) {
  const int signed_k = k <= m / 2 ? k : k - m;
  return 2.0 * std::numbers::pi * signed_k / (m * h);
}

void check_spec(const RoughSurfaceSpec& s, int nx, int ny, double h) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("rough surface: " + what); };
  if (!(s.rms > 0.0) || !std::isfinite(s.rms)) bad("rms must be a positive height");
  if (!(s.hurst > 0.0 && s.hurst < 1.0)) bad("hurst must lie strictly between 0 and 1");
  if (!(s.short_wavelength > 0.0) || !(s.short_wavelength < s.long_wavelength) ||
      !std::isfinite(s.long_wavelength))
    bad("short_wavelength must be positive and below long_wavelength");
  if (!(h > 0.0) || nx < 1 || ny < 1) bad("the lattice must have cells of positive side");
  if (s.short_wavelength < 2.0 * h * (1.0 - 1e-12))
    bad("short_wavelength " + std::to_string(s.short_wavelength) +
        " m is below two cells (2h = " + std::to_string(2.0 * h) + " m): the lattice cannot carry it");
}

}  // namespace

double rough_psd_shape(const RoughSurfaceSpec& s, double q) {
  const double qr = 2.0 * std::numbers::pi / s.long_wavelength;
  const double qs = 2.0 * std::numbers::pi / s.short_wavelength;
  if (q <= 0.0 || q > qs) return 0.0;
  if (q < qr) return s.rolloff ? 1.0 : 0.0;
  return std::pow(q / qr, -2.0 * (1.0 + s.hurst));
}

Eigen::VectorXd rough_surface(const RoughSurfaceSpec& spec, int nx, int ny, double h) {
  check_spec(spec, nx, ny, h);
  const int mx = power_of_two_at_least(nx), my = power_of_two_at_least(ny);
  // White complex noise filtered by sqrt(C). The real part of its inverse transform is the
  // transform of the Hermitian spectrum (c_k + conj(c_−k))/2: a real field of the same spectral
  // shape, each ±k pair one independent Gaussian mode.
  std::vector<cplx> a(static_cast<std::size_t>(mx) * my);
  bool any = false;
  for (int ky = 0; ky < my; ++ky)
    for (int kx = 0; kx < mx; ++kx) {
      const double q = std::hypot(wave_number(kx, mx, h), wave_number(ky, my, h));
      const double c = rough_psd_shape(spec, q);
      if (c > 0.0) a[kx + static_cast<std::size_t>(mx) * ky] = std::sqrt(c) * gaussian(spec.seed, kx, ky);
      any = any || c > 0.0;
    }
  if (!any) throw std::invalid_argument("rough surface: no wave of the spectrum fits on the lattice");
  fft2(a, mx, my, +1);
  Eigen::VectorXd z(static_cast<long long>(nx) * ny);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix)
      z[ix + static_cast<long long>(nx) * iy] = a[ix + static_cast<std::size_t>(mx) * iy].real();
  // Plain loops, not Eigen's reductions: their summation order follows the machine's SIMD width.
  double sum = 0.0;
  for (long long i = 0; i < z.size(); ++i) sum += z[i];
  const double mean = sum / z.size();
  double sum2 = 0.0;
  for (long long i = 0; i < z.size(); ++i) sum2 += (z[i] - mean) * (z[i] - mean);
  const double rms = std::sqrt(sum2 / z.size());
  if (!(rms > 0.0)) throw std::invalid_argument("rough surface: the lattice holds no roughness");
  for (long long i = 0; i < z.size(); ++i) z[i] = (z[i] - mean) * (spec.rms / rms);
  return z;
}

SurfaceStats surface_stats(const Eigen::VectorXd& z, int nx, int ny, double h) {
  if (z.size() != static_cast<long long>(nx) * ny || nx < 3 || ny < 3 || !(h > 0.0))
    throw std::invalid_argument("surface_stats: need an nx × ny field with nx, ny >= 3 and h > 0");
  SurfaceStats st;
  const double mean = z.mean();
  st.rms_height = std::sqrt((z.array() - mean).square().mean());
  double slope2 = 0.0, curv2 = 0.0;
  auto at = [&](int ix, int iy) { return z[ix + static_cast<long long>(nx) * iy]; };
  for (int iy = 1; iy + 1 < ny; ++iy)
    for (int ix = 1; ix + 1 < nx; ++ix) {
      const double gx = (at(ix + 1, iy) - at(ix - 1, iy)) / (2.0 * h);
      const double gy = (at(ix, iy + 1) - at(ix, iy - 1)) / (2.0 * h);
      const double lap =
          (at(ix + 1, iy) + at(ix - 1, iy) + at(ix, iy + 1) + at(ix, iy - 1) - 4.0 * at(ix, iy)) / (h * h);
      slope2 += gx * gx + gy * gy;
      curv2 += lap * lap;
    }
  const double interior = static_cast<double>(nx - 2) * (ny - 2);
  st.rms_slope = std::sqrt(slope2 / interior);
  st.rms_curvature = std::sqrt(curv2 / interior);
  return st;
}

}  // namespace torslip
