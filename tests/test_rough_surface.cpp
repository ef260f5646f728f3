// The rough-surface generator (torslip/geometry/rough_surface.hpp): RMS as asked, the spectrum's
// slope, reproducibility, and the statistics against the spectral moments of the asked spectrum.
#include <fftw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "torslip/geometry/rough_surface.hpp"

using namespace torslip;

namespace {

constexpr double pi = std::numbers::pi;

double rms_of(const Eigen::VectorXd& z) { return std::sqrt((z.array() - z.mean()).square().mean()); }

double wave_number(int k, int m, double h) { return 2.0 * pi * (k <= m / 2 ? k : k - m) / (m * h); }

// Least-squares slope of log(PSD) against log(q) from the radially averaged periodogram of an
// n × n surface, over logarithmic bins between q_lo and q_hi (FFTW: a transform independent of
// the generator's own).
double fitted_psd_slope(const Eigen::VectorXd& z, int n, double h, double q_lo, double q_hi) {
  std::vector<double> in(z.data(), z.data() + z.size());
  std::vector<fftw_complex> out(static_cast<std::size_t>(n) * (n / 2 + 1));
  fftw_plan p = fftw_plan_dft_r2c_2d(n, n, in.data(), out.data(), FFTW_ESTIMATE);
  fftw_execute(p);
  fftw_destroy_plan(p);
  const int bins = 20;
  std::vector<double> power(bins, 0.0), count(bins, 0.0);
  for (int iy = 0; iy < n; ++iy)          // FFTW's row-major n × n: iy is the slow index
    for (int kx = 1; kx < n / 2; ++kx) {  // half spectrum, kx = 0 and n/2 left out (no double count)
      const double q = std::hypot(wave_number(kx, n, h), wave_number(iy, n, h));
      if (q < q_lo || q >= q_hi) continue;
      const int b = static_cast<int>(bins * std::log(q / q_lo) / std::log(q_hi / q_lo));
      const fftw_complex& c = out[kx + static_cast<std::size_t>(n / 2 + 1) * iy];
      power[b] += c[0] * c[0] + c[1] * c[1];
      count[b] += 1.0;
    }
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (int b = 0; b < bins; ++b) {
    if (count[b] == 0.0) continue;
    const double x = std::log(q_lo * std::pow(q_hi / q_lo, (b + 0.5) / bins));
    const double y = std::log(power[b] / count[b]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, m += 1;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace

TEST(RoughSurface, RmsHeightAsAskedWithMeanRemoved) {
  for (const bool rolloff : {true, false})
    for (const double H : {0.3, 0.8}) {
      const RoughSurfaceSpec s{.rms = 2.5e-7,
                               .hurst = H,
                               .long_wavelength = 2.0e-4,
                               .short_wavelength = 8.0e-6,
                               .seed = 7,
                               .rolloff = rolloff};
      const Eigen::VectorXd z = rough_surface(s, 300, 170, 1.0e-6);  // cut from 512 × 256
      ASSERT_EQ(z.size(), 300 * 170);
      EXPECT_NEAR(rms_of(z) / s.rms, 1.0, 1e-12);
      EXPECT_NEAR(z.mean() / s.rms, 0.0, 1e-12);
    }
}

// A periodogram's bin averages scatter by about 1/sqrt(modes) (some 30 in the lowest of the 20
// logarithmic bins, thousands in the highest), and the roll-off and cut-off edges are left out;
// the fit's slope is then within about 0.02 of the asked one (0.012–0.013 at this seed), 0.1 leaves
// room for other seeds while a wrong exponent (H off by 0.05) fails.
TEST(RoughSurface, RadialPsdFollowsThePowerLawSlope) {
  const int n = 1024;
  const double h = 1.0;
  for (const double H : {0.3, 0.5, 0.8}) {
    const RoughSurfaceSpec s{
        .rms = 1.0, .hurst = H, .long_wavelength = 256.0, .short_wavelength = 4.0, .seed = 2029};
    const Eigen::VectorXd z = rough_surface(s, n, n, h);
    const double qr = 2.0 * pi / s.long_wavelength, qs = 2.0 * pi / s.short_wavelength;
    const double slope = fitted_psd_slope(z, n, h, 1.25 * qr, 0.9 * qs);
    EXPECT_NEAR(slope, -2.0 * (1.0 + H), 0.1) << "H = " << H;
    std::printf("H = %.1f: fitted PSD slope %.4f, asked %.4f\n", H, slope, -2.0 * (1.0 + H));
  }
}

TEST(RoughSurface, SameSeedSameBitsOtherSeedOtherSurface) {
  const RoughSurfaceSpec s{
      .rms = 1.0e-6, .hurst = 0.6, .long_wavelength = 5.0e-5, .short_wavelength = 4.0e-6, .seed = 123456789};
  const Eigen::VectorXd a = rough_surface(s, 200, 130, 1.0e-6);
  const Eigen::VectorXd b = rough_surface(s, 200, 130, 1.0e-6);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * a.size()), 0);
  RoughSurfaceSpec other = s;
  other.seed = 123456790;
  const Eigen::VectorXd c = rough_surface(other, 200, 130, 1.0e-6);
  // Independent surfaces: the RMS of their difference is sqrt(2) rms up to sampling.
  EXPECT_GT(rms_of(a - c) / s.rms, 1.0);
}

// The statistics' expected squares are the asked spectrum's moments with the difference stencils'
// symbols in place of q² and q⁴ (sin²(qh)/h², and 16 sin⁴-sums / h⁴ for the Laplacian): m2 and m4
// of the lattice. Each ±k pair of the real field is one exponential mode of power w_k, so a sum
// over modes scatters by sqrt(2 Σ w²)/Σ w; five times that bounds the statistics.
TEST(RoughSurface, StatisticsMatchTheSpectralMoments) {
  const int n = 1024;
  const double h = 1.0e-6;
  const RoughSurfaceSpec s{
      .rms = 1.0e-6, .hurst = 0.5, .long_wavelength = 32 * h, .short_wavelength = 4 * h, .seed = 99};
  double m0 = 0, m2 = 0, m4 = 0, w0 = 0, w2 = 0, w4 = 0;
  for (int ky = 0; ky < n; ++ky)
    for (int kx = 0; kx < n; ++kx) {
      const double qx = wave_number(kx, n, h), qy = wave_number(ky, n, h);
      const double c = rough_psd_shape(s, std::hypot(qx, qy));
      const double d2 = (std::pow(std::sin(qx * h), 2) + std::pow(std::sin(qy * h), 2)) / (h * h);
      const double d4 = std::pow(
          4.0 * (std::pow(std::sin(qx * h / 2), 2) + std::pow(std::sin(qy * h / 2), 2)) / (h * h), 2);
      m0 += c, m2 += c * d2, m4 += c * d4;
      w0 += c * c, w2 += std::pow(c * d2, 2), w4 += std::pow(c * d4, 2);
    }
  const auto scatter = [](double w, double m) { return std::sqrt(2.0 * w) / m; };
  const SurfaceStats st = surface_stats(rough_surface(s, n, n, h), n, n, h);
  EXPECT_NEAR(st.rms_height / s.rms, 1.0, 1e-12);
  // The ratio of two sums: half the sum of their relative scatters, on the square root.
  const double tol2 = 5.0 * 0.5 * (scatter(w2, m2) + scatter(w0, m0));
  const double tol4 = 5.0 * 0.5 * (scatter(w4, m4) + scatter(w0, m0));
  EXPECT_NEAR(st.rms_slope / (s.rms * std::sqrt(m2 / m0)), 1.0, 0.5 * tol2);
  EXPECT_NEAR(st.rms_curvature / (s.rms * std::sqrt(m4 / m0)), 1.0, 0.5 * tol4);
  EXPECT_LT(tol2, 0.05);  // the check means something
  EXPECT_LT(tol4, 0.05);
  std::printf("slope %.4f curvature %.4f of the lattice moments (tolerances %.4f, %.4f)\n",
              st.rms_slope / (s.rms * std::sqrt(m2 / m0)), st.rms_curvature / (s.rms * std::sqrt(m4 / m0)),
              0.5 * tol2, 0.5 * tol4);
}

TEST(RoughSurface, RefusesWhatTheLatticeCannotCarry) {
  RoughSurfaceSpec s{
      .rms = 1.0e-6, .hurst = 0.5, .long_wavelength = 5.0e-5, .short_wavelength = 1.5e-6, .seed = 1};
  EXPECT_THROW(rough_surface(s, 64, 64, 1.0e-6), std::invalid_argument);  // below 2h
  s.short_wavelength = 2.0e-6;
  EXPECT_NO_THROW(rough_surface(s, 64, 64, 1.0e-6));
  s.hurst = 1.0;
  EXPECT_THROW(rough_surface(s, 64, 64, 1.0e-6), std::invalid_argument);
  s.hurst = 0.5, s.rms = 0.0;
  EXPECT_THROW(rough_surface(s, 64, 64, 1.0e-6), std::invalid_argument);
}
