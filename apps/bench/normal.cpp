// `torslip bench --normal`: the normal solve of a Hertz sphere from 10³ to 10⁶ elements in contact,
// a table of iterations, time, memory and the slope of the time against N.
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <numbers>

#include "bench.hpp"
#include "tables.hpp"
#include "torslip/normal/normal.hpp"
#include "torslip/reference/normal_contact.hpp"

namespace torslip {

namespace {

struct NormalRow {
  long long cells = 0, contact = 0;
  int iterations = 0;
  double seconds = 0.0, bytes = 0.0, residual = 0.0, p0_error = 0.0, approach_error = 0.0;
};

// CONTACT's sphere (R = 0.1 m on a flat, steel, a = 1 mm) with about `elements` in contact: the
// window 2.5 a across, so that the contact is (2/2.5)² π/4 of its cells.
NormalRow normal_row(int elements) {
  const double E_star = 207.0e9 / (2.0 * (1.0 - 0.09)), P = 1516.4835, R = 0.1;
  const reference::HertzEllipse hz = reference::hertz_ellipse(0.5 / R, 0.5 / R, P, E_star);
  GridConfig g;
  g.n = static_cast<int>(std::lround(1.25 * std::sqrt(4.0 * elements / std::numbers::pi)));
  const WindowLattice L = window_lattice(Eigen::Vector2d(2.5 * hz.a, 2.5 * hz.a), g);
  Eigen::VectorXd g0(L.cells());
  for (int iy = 0; iy < L.ny; ++iy)
    for (int ix = 0; ix < L.nx; ++ix)
      g0[ix + static_cast<long long>(L.nx) * iy] = (L.x(ix) * L.x(ix) + L.y(iy) * L.y(iy)) / (2.0 * R);
  const NormalOperator K(L, E_star);
  const NormalSolution s = solve_normal(K, g0, P);
  NormalRow row;
  row.cells = L.cells();
  row.contact = (s.pressure.array() > 0.0).count();
  row.iterations = s.iterations;
  row.seconds = s.wall_time;
  // The transform arrays (two, in FFTW's padded layout), the kernel's spectrum and the solver's
  // six vectors over the window.
  const double spectrum = static_cast<double>(K.fft_ny()) * (K.fft_nx() / 2 + 1);
  row.bytes = 8.0 * (4.0 * spectrum + spectrum + 6.0 * L.cells());
  row.residual = s.residual.max();
  row.p0_error = std::abs(s.pressure.maxCoeff() / hz.p0 - 1.0);
  row.approach_error = std::abs(s.approach / hz.approach - 1.0);
  return row;
}

}  // namespace

int run_normal_bench(const std::vector<int>& sizes, std::ostream& out) {
  out << "### The normal solve (Polonsky and Keer's CG, FFT products)\n\n"
      << "Hertz sphere R = 0.1 m on a flat, steel, P = 1516.4835 N (a = 1 mm), on a window 2.5 a across; "
         "tolerance 1e-10.\n\n"
      << "| target N | cells | in contact | iterations | time (s) | time per iteration (s) | slope of time "
         "against N | memory (MB) | residual | p0 error | approach error |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  NormalRow previous;
  for (int n : sizes) {
    const NormalRow r = normal_row(n);
    out << "| " << n << " | " << r.cells << " | " << r.contact << " | " << r.iterations << " | "
        << bench::sig3(r.seconds) << " | " << bench::sig3(r.seconds / std::max(1, r.iterations)) << " | ";
    if (previous.contact > 0)
      out << std::setprecision(2) << std::fixed
          << std::log(r.seconds / previous.seconds) / std::log(double(r.contact) / previous.contact)
          << std::defaultfloat;
    else
      out << "-";
    out << " | " << bench::sig3(r.bytes / 1e6) << " | " << std::setprecision(2) << r.residual << " | "
        << r.p0_error << " | " << r.approach_error << " |\n"
        << std::flush;
    previous = r;
  }
  return 0;
}

}  // namespace torslip
