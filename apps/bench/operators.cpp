// The bench's operator tables: build, apply and memory of the dense and FFT influence operators
// against N, the preconditioner's CG iterations, the extra measurements, the dense/FFT crossover
// and FFTW's threads.
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <thread>

#include "tables.hpp"
#include "torslip/elastic/lattice_inverse.hpp"

namespace torslip::bench {

namespace {

void run_extra(const BenchOptions& o, const ContactGrid& g, const InfluenceOperator& A, const char* kind,
               std::vector<Extra>& out) {
  for (const BenchRow& row : o.extra) {
    if (row.max_elements > 0 && g.size() > row.max_elements) continue;
    if (A.dense() ? !row.dense : !row.fft) continue;
    std::vector<double> t;
    const int reps = row.repeats > 0 ? row.repeats : o.repeats;
    for (int r = 0; r < std::max(1, reps); ++r) t.push_back(row.measure(g, A));
    out.push_back({g.size(), kind, row.label, median(t)});
  }
}

void operator_intro(const BenchOptions& o, std::optional<double> load_average, std::ostream& out) {
  out << "## Influence operator\n\n";
  out << "Circular contact, steel on steel (E = 207 GPa, nu = 0.3), square elements; N is the\n"
         "number of elements. Times are thread CPU time: one operator application u = A q, median\n"
         "of "
      << o.repeats
      << " batches; build is the operator's construction (FFT: FFTW_MEASURE planning\n"
         "included). Memory is the operator's own buffers, computed from their sizes (dense: the\n"
         "2N x 2N matrix, 32 N^2 bytes; FFT: kernel spectra, transform buffers, element indices),\n"
         "not measured from the process. FFT transforms on one thread (TORSLIP_THREADS=1; the\n"
         "Threads table below times both). Dense rows up to N = "
      << o.dense_max << ".\nMachine: " << std::thread::hardware_concurrency() << " hardware threads";
  if (load_average) out << ", load average " << fixed(*load_average, 1) << " at the start";
  out << ".\n\n";
}

// CG iterations for A q = b on a circle in full stick (b = A q* for a random q*), preconditioned
// by the diagonal of A and by the lattice inverse: the model of docs/THEORY.md, "Preconditioner".
int cg_iterations(const InfluenceOperator& A, const LatticeInverse* L, const Eigen::VectorXd& b, double tol) {
  const int n = A.size();
  const Eigen::Matrix2d S = A.self_block(0);
  auto precondition = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
    if (L) {
      L->apply(r, z);
      return;
    }
    for (int i = 0; i < n; ++i) z[i] = r[i] / S(i % 2, i % 2);
  };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), r = -b, z(n), d, q(n);
  precondition(r, z);
  double rz = r.dot(z);
  const double rz0 = rz;
  d = -z;
  int it = 0;
  for (; it < 10 * n && rz > tol * tol * rz0; ++it) {
    A.apply(d, q);
    const double alpha = rz / d.dot(q);
    x += alpha * d;
    r += alpha * q;
    precondition(r, z);
    const double rz_new = r.dot(z);
    d = -z + (rz_new / rz) * d;
    rz = rz_new;
  }
  return it;
}

}  // namespace

void operator_table(const BenchOptions& o, const Compliance& c, std::optional<double> load_average,
                    std::ostream& out, std::vector<Extra>& extras) {
  operator_intro(o, load_average, out);
  out << "| N | lattice | FFT lattice | dense build (s) | dense apply (ms) | dense memory (MiB) "
         "| FFT build (s) | FFT apply (ms) | FFT memory (MiB) |\n"
         "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  LogLogPoints dense_pts, fft_pts;
  for (int target : o.sizes) {
    const ContactGrid g = bench_circle_grid(target);
    const int N = g.size();
    out << "| " << N << " | " << g.nx << " x " << g.ny << " | ";
    std::unique_ptr<FftInfluence> F;
    const double fft_build = time_once([&] { F = std::make_unique<FftInfluence>(g, c); });
    out << F->fft_nx() << " x " << F->fft_ny() << " | ";
    if (target <= o.dense_max) {  // the target, so the grid's rounding does not drop a row
      std::unique_ptr<InfluenceOperator> D;
      const double build = time_once([&] { D = make_influence(g, c, OperatorKind::dense); });
      const double t = time_apply(*D, o);
      dense_pts.emplace_back(N, t);
      out << sig3(build) << " | " << sig3(1e3 * t) << " | " << sig3(mib(32.0 * N * N)) << " | ";
      run_extra(o, g, *D, "dense", extras);
    } else {
      out << "- | - | " << sig3(mib(32.0 * N * N)) << " (not built) | ";
    }
    const double t = time_apply(*F, o);
    fft_pts.emplace_back(N, t);
    out << sig3(fft_build) << " | " << sig3(1e3 * t) << " | "
        << sig3(mib(static_cast<double>(F->buffer_bytes()))) << " |\n";
    run_extra(o, g, *F, "fft", extras);
    out.flush();
  }
  out << "\nFitted slope of log(time per apply) against log(N):";
  write_slope(out, "dense", dense_pts);
  write_slope(out, "FFT", fft_pts);
  out << "\n";
}

void preconditioner_table(const BenchOptions& o, const Compliance& c, std::ostream& out) {
  out << "\n### Preconditioner\n\n"
         "Conjugate gradients for A q = b on the circular contact in full stick, b = A q* for a\n"
         "random q*, to a preconditioned residual 1e-6 of the first: preconditioned by the diagonal\n"
         "of A, and by the lattice inverse (the inverse of A's periodic extension on a lattice 8\n"
         "cells larger than the contact, docs/THEORY.md, \"Preconditioner\"), with the thread CPU\n"
         "time of one product of each (transforms on one thread).\n\n"
         "| N | elements across | CG, diagonal | CG, lattice inverse | A apply (ms) | lattice inverse apply "
         "(ms) |\n"
         "|---:|---:|---:|---:|---:|---:|\n";
  for (int target : o.precond_sizes) {
    const ContactGrid g = bench_circle_grid(target);
    const FftInfluence A(g, c);
    const LatticeInverse L(g, c);
    std::mt19937 rng(3);
    std::normal_distribution<double> normal;
    Eigen::VectorXd qs(A.size()), b(A.size()), z(A.size());
    for (double& v : qs) v = normal(rng);
    A.apply(qs, b);
    const int diag = cg_iterations(A, nullptr, b, 1e-6), lat = cg_iterations(A, &L, b, 1e-6);
    const double tl = time_per_call([&] { L.apply(b, z); }, o.repeats, o.min_batch_seconds);
    out << "| " << g.size() << " | " << g.nx << " | " << diag << " | " << lat << " | "
        << sig3(1e3 * time_apply(A, o)) << " | " << sig3(1e3 * tl) << " |\n";
    out.flush();
  }
}

void extras_table(const std::vector<Extra>& extras, std::ostream& out) {
  out << "\n### Further measurements\n\n"
      << "| N | operator | measurement | median time (s) |\n|---:|---|---|---:|\n";
  for (const Extra& e : extras)
    out << "| " << e.N << " | " << e.kind << " | " << e.label << " | " << sig3(e.seconds) << " |\n";
}

void crossover_table(const BenchOptions& o, const Compliance& c, std::ostream& out) {
  out << "\n### Crossover\n\nOne apply of each operator; `auto` takes the dense one up to "
      << dense_operator_max_elements << " elements, choosing per load step:\n\n"
      << "| N | dense apply (ms) | FFT apply (ms) | FFT / dense |\n|---:|---:|---:|---:|\n";
  int first_fft_win = 0;  // 0: the FFT has not won yet
  for (int target : o.crossover_sizes) {
    const ContactGrid g = bench_circle_grid(target);
    const int N = g.size();
    const DenseInfluence D(g, c);
    const FftInfluence F(g, c);
    const double td = time_apply(D, o), tf = time_apply(F, o);
    if (!(tf < td)) {
      first_fft_win = 0;  // the crossover is where the FFT wins from then on
    } else if (first_fft_win == 0) {
      first_fft_win = N;
    }
    out << "| " << N << " | " << sig3(1e3 * td) << " | " << sig3(1e3 * tf) << " | " << fixed(tf / td, 2)
        << " |\n";
    out.flush();
  }
  out << "\nThe FFT apply is faster from N = "
      << (first_fft_win > 0 ? std::to_string(first_fft_win) : "(not within the scan)") << " on.\n";
}

// FFTW's threaded transforms against one thread, on the lattices where they could pay; leaves
// TORSLIP_THREADS at 1.
void threads_table(const BenchOptions& o, const Compliance& c, std::ostream& out) {
  out << "\n### Threads\n\nOne FFT apply (wall time, median of " << o.repeats
      << " batches) with FFTW's transforms on one thread and on every hardware thread ("
      << std::thread::hardware_concurrency() << "), set as TORSLIP_THREADS does:\n\n"
      << "| N | FFT lattice | 1 thread (ms) | " << std::thread::hardware_concurrency()
      << " threads (ms) | speed-up |\n|---:|---:|---:|---:|---:|\n";
  for (int target : o.thread_sizes) {
    const ContactGrid g = bench_circle_grid(target);
    double t[2] = {0.0, 0.0};
    int mx = 0, my = 0;
    for (int k = 0; k < 2; ++k) {
      setenv("TORSLIP_THREADS", k == 0 ? "1" : std::to_string(std::thread::hardware_concurrency()).c_str(),
             1);
      const FftInfluence F(g, c);
      mx = F.fft_nx(), my = F.fft_ny();
      t[k] = time_apply(F, o, wall_seconds);
    }
    out << "| " << g.size() << " | " << mx << " x " << my << " | " << sig3(1e3 * t[0]) << " | "
        << sig3(1e3 * t[1]) << " | " << fixed(t[0] / t[1], 2) << " |\n";
    out.flush();
  }
  setenv("TORSLIP_THREADS", "1", 1);
}

}  // namespace torslip::bench
