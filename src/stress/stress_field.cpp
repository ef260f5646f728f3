// The half-space's stresses from lattice loads (torslip/stress/stress.hpp): the rectangle's
// closed form from its corner functions, the dense sum and the FFT products on the zero-padded
// lattice (the transforms are the tangential operator's, src/elastic/fft_lattice.hpp).
#include <array>
#include <cmath>
#include <complex>
#include <cstring>
#include <stdexcept>

#include "elastic/fft_lattice.hpp"
#include "stress/corner.hpp"
#include "torslip/stress/stress.hpp"

namespace torslip {

using Coefficients = Eigen::Matrix<double, 6, 3>;

Coefficients rectangle_stress(double x, double y, double z, double hx, double hy, double nu) {
  using stress_corner::corner;
  const double x1 = x + 0.5 * hx, x2 = x - 0.5 * hx, y1 = y + 0.5 * hy, y2 = y - 0.5 * hy;
  return stress_corner::corner_sum<Coefficients>(corner(x1, y1, z, nu), corner(x2, y1, z, nu),
                                                 corner(x1, y2, z, nu), corner(x2, y2, z, nu));
}

double von_mises(const StressVector& s) {
  const double a = s(0) - s(1), b = s(1) - s(2), c = s(2) - s(0);
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s(3) * s(3) + s(4) * s(4) + s(5) * s(5)));
}

namespace {

void check_loads(int nx, int ny, const SurfaceLoads& l) {
  const Eigen::Index n = static_cast<Eigen::Index>(nx) * ny;
  if (l.qx.size() != n || l.qy.size() != n || l.p.size() != n)
    throw std::invalid_argument("stress: the loads do not have one value per lattice cell");
}

// The loads as the three columns qx, qy, p of one matrix (cells × 3).
Eigen::Matrix<double, Eigen::Dynamic, 3> load_columns(const SurfaceLoads& l) {
  Eigen::Matrix<double, Eigen::Dynamic, 3> m(l.p.size(), 3);
  m.col(0) = l.qx, m.col(1) = l.qy, m.col(2) = l.p;
  return m;
}

}  // namespace

StressBox stress_dense(int nx, int ny, double h, const std::vector<double>& depths, double nu,
                       const SurfaceLoads& loads) {
  check_loads(nx, ny, loads);
  const auto L = load_columns(loads);
  StressBox out;
  for (double z : depths) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> s = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, nx * ny);
    for (int k = 0; k < nx * ny; ++k)
      for (int j = 0; j < nx * ny; ++j) {
        if (L.row(j).isZero()) continue;
        const double dx = (k % nx - j % nx) * h, dy = (k / nx - j / nx) * h;
        s.col(k) += rectangle_stress(dx, dy, z, h, h, nu) * L.row(j).transpose();
      }
    out.push_back(std::move(s));
  }
  return out;
}

struct StressField::Impl {
  int mx, my;
  FftWorkspace work;
  Impl(int mx_, int my_, int ny) : mx(mx_), my(my_), work(mx_, my_, ny) {}
  std::size_t spectrum_size() const { return static_cast<std::size_t>(my) * (mx / 2 + 1); }
  std::size_t row() const { return 2 * static_cast<std::size_t>(mx / 2 + 1); }
};

StressField::StressField(int nx, int ny, double h, std::vector<double> depths, double nu)
    : nx_(nx), ny_(ny), h_(h), nu_(nu), depths_(std::move(depths)) {
  if (nx < 1 || ny < 1 || !(h > 0.0)) throw std::invalid_argument("StressField: an empty lattice");
  for (double z : depths_)
    if (!(z >= 0.0) || !std::isfinite(z)) throw std::invalid_argument("StressField: a depth below 0");
  impl_ =
      std::make_unique<Impl>(fft_lattice::smooth_size(2 * nx - 1), fft_lattice::smooth_size(2 * ny - 1), ny);
}

StressField::~StressField() = default;

double StressField::bytes_needed(int nx, int ny, int load_sets) {
  const double mx = fft_lattice::smooth_size(2 * nx - 1), my = fft_lattice::smooth_size(2 * ny - 1);
  const double spectrum = my * (mx / 2 + 1) * 16.0;
  const double corners = 4.0 * nx * ny * 18 * 8.0;
  return spectrum * (2.0 + 3.0 + 3.0 * load_sets) + corners;
}

namespace {

using Spectrum = std::vector<std::complex<double>>;

// The forward transform of one lattice array already written into the workspace's first array.
Spectrum transformed(const FftWorkspace& w, std::size_t n, bool every_row) {
  w.forward(every_row, 1);
  const auto* s = reinterpret_cast<const std::complex<double>*>(w.spectrum(0));
  return Spectrum(s, s + n);
}

// The corner functions at every corner (i − nx + ½) h, (j − ny + ½) h, i < 2nx, j < 2ny.
std::vector<Coefficients> corner_lattice(int nx, int ny, double h, double z, double nu) {
  std::vector<Coefficients> f(static_cast<std::size_t>(4) * nx * ny);
  for (int j = 0; j < 2 * ny; ++j)
    for (int i = 0; i < 2 * nx; ++i)
      f[static_cast<std::size_t>(j) * 2 * nx + i] =
          stress_corner::corner((i - nx + 0.5) * h, (j - ny + 0.5) * h, z, nu);
  return f;
}

}  // namespace

namespace {

// The three load spectra of each set (qx, qy, p), each array zero beyond the lattice's cells.
std::vector<std::array<Spectrum, 3>> load_spectra(const FftWorkspace& w, std::size_t n, std::size_t row,
                                                  int nx, int ny, const std::vector<SurfaceLoads>& loads) {
  std::vector<std::array<Spectrum, 3>> out;
  for (const SurfaceLoads& l : loads) {
    check_loads(nx, ny, l);
    std::array<Spectrum, 3> s;
    const Eigen::VectorXd* col[3] = {&l.qx, &l.qy, &l.p};
    for (int c = 0; c < 3; ++c) {
      std::memset(w.buf, 0, w.dist * sizeof(double));
      for (int iy = 0; iy < ny; ++iy)
        std::memcpy(w.buf + iy * row, col[c]->data() + static_cast<std::size_t>(iy) * nx,
                    nx * sizeof(double));
      s[c] = transformed(w, n, false);
    }
    out.push_back(std::move(s));
  }
  return out;
}

// The spectrum of component `comp`'s kernel for load `l` at one depth, from the corner lattice
// f: the rectangle's coefficient at offset (di, dj), |di| < nx, |dj| < ny, written at
// (di mod mx, dj mod my).
Spectrum kernel_spectrum(const FftWorkspace& w, std::size_t n, std::size_t row, int nx, int ny,
                         const std::vector<Coefficients>& f, int comp, int l) {
  const auto at = [&](int i, int j) { return f[static_cast<std::size_t>(j) * 2 * nx + i](comp, l); };
  std::memset(w.buf, 0, w.dist * sizeof(double));
  for (int dj = 1 - ny; dj < ny; ++dj)
    for (int di = 1 - nx; di < nx; ++di) {
      const int i = di + nx, j = dj + ny;
      const double k = at(i, j) - at(i - 1, j) - at(i, j - 1) + at(i - 1, j - 1);
      w.buf[static_cast<std::size_t>((dj + w.my) % w.my) * row + (di + w.mx) % w.mx] = k;
    }
  return transformed(w, n, true);
}

}  // namespace

std::vector<StressBox> StressField::apply(const std::vector<SurfaceLoads>& loads) const {
  const FftWorkspace& w = impl_->work;
  const std::size_t n = impl_->spectrum_size(), row = impl_->row();
  const int nx = nx_, ny = ny_;
  const auto spectra = load_spectra(w, n, row, nx, ny, loads);
  std::vector<StressBox> out(loads.size());
  for (auto& box : out) box.assign(depths_.size(), Eigen::Matrix<double, 6, Eigen::Dynamic>(6, nx * ny));
  const double scale = 1.0 / (static_cast<double>(w.mx) * w.my);
  for (std::size_t d = 0; d < depths_.size(); ++d) {
    const auto f = corner_lattice(nx, ny, h_, depths_[d], nu_);
    for (int comp = 0; comp < stress_components; ++comp) {
      std::array<Spectrum, 3> kernel;
      for (int l = 0; l < 3; ++l) kernel[l] = kernel_spectrum(w, n, row, nx, ny, f, comp, l);
      // Each set: the sum over the loads of kernel × load in the spectrum, transformed back.
      for (std::size_t s = 0; s < loads.size(); ++s) {
        auto* spec = reinterpret_cast<std::complex<double>*>(w.spectrum(0));
        for (std::size_t t = 0; t < n; ++t)
          spec[t] = (kernel[0][t] * spectra[s][0][t] + kernel[1][t] * spectra[s][1][t] +
                     kernel[2][t] * spectra[s][2][t]) *
                    scale;
        w.inverse(1);
        for (int iy = 0; iy < ny; ++iy)
          for (int ix = 0; ix < nx; ++ix) out[s][d](comp, ix + nx * iy) = w.buf[iy * row + ix];
      }
    }
  }
  return out;
}

StressBox StressField::apply(const SurfaceLoads& loads) const {
  return apply(std::vector<SurfaceLoads>{loads}).front();
}

}  // namespace torslip
