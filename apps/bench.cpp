// `torslip bench`: the influence operators timed on circular contacts from 10³ to 10⁶ elements.
#include "bench.hpp"
#include "torslip/run/simulation.hpp"
#include "torslip/output/recorders.hpp"
#include "torslip/elastic/lattice_inverse.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

namespace torslip {

ContactGrid bench_circle_grid(int elements) {
  RegionConfig circle;
  circle.shape = Shape::circle;
  circle.radius = 1e-3;
  circle.pressure = {PressureConfig::Kind::hertz, 1e9};
  GridConfig g;
  // A circle n elements across holds about π n²/4 of them.
  g.n = std::max(2, static_cast<int>(std::lround(std::sqrt(4.0 * elements / std::numbers::pi))));
  return build_grid({circle}, g, 0.1);
}

Compliance bench_compliance() {
  BodyConfig steel;
  steel.E = 207.0e9;
  steel.nu = 0.3;
  return pair_compliance(steel, steel);
}

namespace {

// CPU time of this thread: the operators run on one thread, and unlike the wall clock it does
// not count the time other processes on a shared machine take the core away.
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Median over `repeats` batches of the time per call, by `clock` (thread CPU time unless said); a
// batch calls fn until min_seconds passed.
template <class Fn>
double time_per_call(Fn&& fn, int repeats, double min_seconds, double (*clock)() = thread_seconds) {
  std::vector<double> t;
  for (int r = 0; r < std::max(1, repeats); ++r) {
    const double t0 = clock();
    int calls = 0;
    double dt = 0.0;
    do {
      fn();
      ++calls;
      dt = clock() - t0;
    } while (dt < min_seconds);
    t.push_back(dt / calls);
  }
  return median(t);
}

template <class Fn>
double time_once(Fn&& fn) {
  const double t0 = thread_seconds();
  fn();
  return thread_seconds() - t0;
}

double time_apply(const InfluenceOperator& A, const BenchOptions& o, double (*clock)() = thread_seconds) {
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  Eigen::VectorXd q(A.size()), u(A.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = normal(rng);
  A.apply(q, u);  // first touch of the buffers outside the timing
  return time_per_call([&] { A.apply(q, u); }, o.repeats, o.min_batch_seconds, clock);
}

// Least-squares slope of log t against log N.
std::optional<double> loglog_slope(const std::vector<std::pair<double, double>>& pts) {
  if (pts.size() < 2) return std::nullopt;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (auto [n, t] : pts) {
    const double x = std::log(n), y = std::log(t);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double m = static_cast<double>(pts.size());
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// One line of a slope list: "- name: slope (N = first to last)".
void write_slope(std::ostream& out, const char* name, const std::vector<std::pair<double, double>>& pts) {
  out << "\n- " << name << ": ";
  if (auto s = loglog_slope(pts))
    out << fixed(*s, 2) << " (N = " << fixed(pts.front().first, 0) << " to " << fixed(pts.back().first, 0) << ")";
  else
    out << "fewer than two rows";
}

// Three significant digits, in fixed notation for a table.
std::string sig3(double v) {
  if (!(v > 0.0)) return fixed(v, 0);
  const int digits = std::max(0, 2 - static_cast<int>(std::floor(std::log10(v))));
  return fixed(v, digits);
}

double mib(double bytes) { return bytes / (1024.0 * 1024.0); }

long peak_rss_kib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;  // KiB on Linux
}

struct Extra {
  int N;
  const char* kind;
  std::string label;
  double seconds;
};

void run_extra(const BenchOptions& o, const ContactGrid& g, const InfluenceOperator& A,
               const char* kind, std::vector<Extra>& out) {
  for (const BenchRow& row : o.extra) {
    if (row.max_elements > 0 && g.size() > row.max_elements) continue;
    if (A.dense() ? !row.dense : !row.fft) continue;
    std::vector<double> t;
    const int reps = row.repeats > 0 ? row.repeats : o.repeats;
    for (int r = 0; r < std::max(1, reps); ++r) t.push_back(row.measure(g, A));
    out.push_back({g.size(), kind, row.label, median(t)});
  }
}

// ---- whole load steps ----

// The seed paper's spheres (configs/lubkin.yaml) with the solver and history given.
std::string sphere_scene(const std::string& grid, const std::string& solver, const std::string& history) {
  return "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
         "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: " + grid + "\n"
         "history:\n  control: moment\n  segments:\n" + history +
         "solver: " + solver + "\noutput:\n  fields: []\n";
}

struct StepRun {
  bool ok = false;
  int elements = 0, steps = 0, iterations = 0, linear_iterations = 0;
  double setup = 0.0;      // s, wall: grid, operator (FFTW planning), problem
  double step_sum = 0.0;   // s, wall, over the steps
  double step_max = 0.0;
  double twist = 0.0;      // at the end
  double peak_mib = 0.0;   // the child's peak resident memory
  char why[256] = {};
};

// Runs the scene in a child process (so that its peak memory is its own and a failure cannot
// take the bench down) and returns what it measured.
StepRun run_in_child(const std::string& yaml) {
  StepRun r;
  int fd[2];
  if (pipe(fd) != 0) {
    std::snprintf(r.why, sizeof r.why, "pipe failed");
    return r;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    StepRun c;
    try {
      const SceneConfig scene = parse_scene(yaml, "bench.yaml");
      Simulation sim(scene);
      c.elements = sim.grid().size();
      c.setup = sim.setup_time();
      std::string message;
      const int status = sim.run(
          [&](const StepData& d) {
            ++c.steps;
            c.iterations += d.iterations;
            c.linear_iterations += d.linear_iterations;
            c.step_sum += d.wall_time;
            c.step_max = std::max(c.step_max, d.wall_time);
          },
          nullptr, message);
      c.twist = sim.state().motion.twist;
      c.ok = status == exit_done;
      if (!c.ok) std::snprintf(c.why, sizeof c.why, "%s", message.c_str());
    } catch (const std::exception& e) {
      std::snprintf(c.why, sizeof c.why, "%s", e.what());
    }
    const ssize_t w = write(fd[1], &c, sizeof c);
    _exit(w == static_cast<ssize_t>(sizeof c) ? 0 : 1);
  }
  close(fd[1]);
  if (pid < 0) {
    close(fd[0]);
    std::snprintf(r.why, sizeof r.why, "fork failed");
    return r;
  }
  StepRun c;
  const ssize_t got = read(fd[0], &c, sizeof c);
  close(fd[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  if (got != static_cast<ssize_t>(sizeof c)) {
    std::snprintf(r.why, sizeof r.why, "the child process ended without a result (status %d)", status);
    return r;
  }
  c.peak_mib = ru.ru_maxrss / 1024.0;  // KiB on Linux
  return c;
}

// The columns both step tables open with, "| solver | operator | N | set-up | mean time per step | ",
// or the failure across the row's seven value columns; returns whether the run succeeded.
bool step_row_start(std::ostream& out, const char* solver, const char* op, const StepRun& r) {
  out << "| " << solver << " | " << op << " | ";
  if (!r.ok) {
    out << "- | - | - | - | - | - | failed: " << r.why << " |\n";
    return false;
  }
  out << r.elements << " | " << sig3(r.setup) << " | " << sig3(r.step_sum / std::max(1, r.steps)) << " | ";
  return true;
}

void step_section(const BenchOptions& o, std::ostream& out) {
  out << "## Load steps\n\n"
         "The seed paper's spheres (configs/lubkin.yaml: steel, R = 25 mm, P = 9600 N, f = 0.1,\n"
         "largest moment 0.523 N*m) loaded in one step from the unloaded state to 0.26 N*m, about\n"
         "half the largest moment: every element starts in stick, so it is the hardest step of a\n"
         "ramp. Each row runs in a child process of its own: peak memory is that process's peak\n"
         "resident memory (grid, operator, solver and all), time per step is wall time (set-up,\n"
         "the grid, operator and FFTW planning, is apart). N: elements (rings for axisym). From\n"
         "2 000 elements cone starts each step from the step solved on a grid twice as coarse\n"
         "(recursively); its Newton and CG iterations are those of the finest grid (CG: the\n"
         "conjugate-gradient iterations of the FFT path, each one operator product and one\n"
         "product with the lattice inverse that preconditions it). The rows with the nested start\n"
         "off (solver.nested_start: off) start from the previous state; those with the diagonal\n"
         "preconditioner (solver.preconditioner: diagonal) precondition CG by the diagonal of\n"
         "the Newton matrix instead, one operator product per iteration.\n\n"
         "| solver | operator | N | set-up (s) | time per step (s) | Newton iterations | CG iterations | peak memory (MiB) | twist (rad) |\n"
         "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  const std::string one_step = "    - ramp: {to: 0.26, steps: 1}\n";
  std::vector<std::pair<double, double>> fft_pts, fft_pts_1e4, dense_pts, ring_pts;
  auto row = [&](const char* solver, const char* op, const StepRun& r) {
    if (!step_row_start(out, solver, op, r)) return;
    out << r.iterations << " | " << (r.linear_iterations > 0 ? std::to_string(r.linear_iterations) : "-")
        << " | " << sig3(r.peak_mib) << " | " << std::setprecision(6) << r.twist << " |\n";
    out.flush();
  };
  for (int target : o.step_sizes) {
    const int n = std::max(2, static_cast<int>(std::lround(std::sqrt(4.0 * target / std::numbers::pi))));
    const std::string grid = "{n: " + std::to_string(n) + "}";
    if (target <= o.step_dense_max) {
      const StepRun d = run_in_child(sphere_scene(grid, "{method: cone, operator: dense}", one_step));
      row("cone", "dense", d);
      if (d.ok) dense_pts.emplace_back(d.elements, d.step_sum);
    }
    const StepRun f = run_in_child(sphere_scene(grid, "{method: cone, operator: fft}", one_step));
    row("cone", "fft", f);
    if (std::find(o.step_plain_sizes.begin(), o.step_plain_sizes.end(), target) != o.step_plain_sizes.end()) {
      row("cone, nested start off", "fft",
          run_in_child(sphere_scene(grid, "{method: cone, operator: fft, nested_start: off}", one_step)));
      row("cone, diagonal preconditioner", "fft",
          run_in_child(sphere_scene(grid, "{method: cone, operator: fft, preconditioner: diagonal}", one_step)));
    }
    if (f.ok) {
      fft_pts.emplace_back(f.elements, f.step_sum);
      if (f.elements >= 9000) fft_pts_1e4.emplace_back(f.elements, f.step_sum);
    }
  }
  for (int rings : o.step_rings) {
    const StepRun a = run_in_child(
        sphere_scene("{n: 24}", "{method: axisym, rings: " + std::to_string(rings) + "}", one_step));
    row("axisym", "rings", a);
    if (a.ok) ring_pts.emplace_back(a.elements, a.step_sum);
  }
  out << "\nFitted slope of log(time per step) against log(N):";
  auto slope = [&out](const char* name, const std::vector<std::pair<double, double>>& pts) {
    write_slope(out, name, pts);
  };
  slope("cone, dense", dense_pts);
  slope("cone, FFT", fft_pts);
  slope("cone, FFT, from 10^4 on", fft_pts_1e4);
  slope("axisym (rings)", ring_pts);
  out << "\n";

  if (o.cycle_n > 0) {
    const std::string cycle = "    - cycle: {amplitude: 0.4, mean: 0.0, cycles: 1, steps_per_cycle: " +
                              std::to_string(o.cycle_steps) + ", shape: sine}\n";
    out << "\n### A moment cycle\n\nOne sine cycle of amplitude 0.4 N*m (0.76 of the largest moment) in "
        << o.cycle_steps << " steps, from the unloaded state:\n\n"
        << "| solver | operator | N | set-up (s) | mean time per step (s) | longest step (s) | total (s) | Newton iterations | peak memory (MiB) |\n"
        << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    auto cycle_row = [&](const char* solver, const char* op, const StepRun& r) {
      if (!step_row_start(out, solver, op, r)) return;
      out << sig3(r.step_max) << " | " << sig3(r.setup + r.step_sum) << " | " << r.iterations << " | "
          << sig3(r.peak_mib) << " |\n";
      out.flush();
    };
    cycle_row("cone", "fft", run_in_child(sphere_scene("{n: " + std::to_string(o.cycle_n) + "}",
                                                      "{method: cone, operator: fft}", cycle)));
    cycle_row("axisym", "rings", run_in_child(sphere_scene("{n: 24}", "{method: axisym}", cycle)));
  }
  out << "\n";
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

void preconditioner_section(const BenchOptions& o, const Compliance& c, std::ostream& out) {
  out << "\n### Preconditioner\n\n"
         "Conjugate gradients for A q = b on the circular contact in full stick, b = A q* for a\n"
         "random q*, to a preconditioned residual 1e-6 of the first: preconditioned by the diagonal\n"
         "of A, and by the lattice inverse (the inverse of A's periodic extension on a lattice 8\n"
         "cells larger than the contact, docs/THEORY.md, \"Preconditioner\"), with the thread CPU\n"
         "time of one product of each (transforms on one thread).\n\n"
         "| N | elements across | CG, diagonal | CG, lattice inverse | A apply (ms) | lattice inverse apply (ms) |\n"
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
    out << "| " << g.size() << " | " << g.nx << " | " << diag << " | " << lat << " | " << sig3(1e3 * time_apply(A, o))
        << " | " << sig3(1e3 * tl) << " |\n";
    out.flush();
  }
}

}  // namespace

int run_bench(const BenchOptions& o, std::ostream& out) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Compliance c = bench_compliance();
  double load[1] = {0.0};
  const bool have_load = getloadavg(load, 1) == 1;
  // First, while this process is small: the children start from a copy of it.
  if (!o.step_sizes.empty() || !o.step_rings.empty() || o.cycle_n > 0) step_section(o, out);
  // The operator tables time one thread's CPU: the FFT transforms stay on that thread (the
  // "Threads" table times both, by the wall clock).
  const char* threads_env = std::getenv("TORSLIP_THREADS");
  const std::string threads_saved = threads_env ? threads_env : "";
  setenv("TORSLIP_THREADS", "1", 1);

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
      << o.dense_max << ".\nMachine: " << std::thread::hardware_concurrency()
      << " hardware threads";
  if (have_load) out << ", load average " << fixed(load[0], 1) << " at the start";
  out << ".\n\n";

  out << "| N | lattice | FFT lattice | dense build (s) | dense apply (ms) | dense memory (MiB) "
         "| FFT build (s) | FFT apply (ms) | FFT memory (MiB) |\n"
         "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<std::pair<double, double>> dense_pts, fft_pts;
  std::vector<Extra> extras;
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
  auto slope = [&out](const char* name, const std::vector<std::pair<double, double>>& pts) {
    write_slope(out, name, pts);
  };
  slope("dense", dense_pts);
  slope("FFT", fft_pts);
  out << "\n";
  if (!o.precond_sizes.empty()) preconditioner_section(o, c, out);

  if (!extras.empty()) {
    out << "\n### Further measurements\n\n"
        << "| N | operator | measurement | median time (s) |\n|---:|---|---|---:|\n";
    for (const Extra& e : extras)
      out << "| " << e.N << " | " << e.kind << " | " << e.label << " | " << sig3(e.seconds)
          << " |\n";
  }

  if (!o.crossover_sizes.empty()) {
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
      out << "| " << N << " | " << sig3(1e3 * td) << " | " << sig3(1e3 * tf) << " | "
          << fixed(tf / td, 2) << " |\n";
      out.flush();
    }
    out << "\nThe FFT apply is faster from N = "
        << (first_fft_win > 0 ? std::to_string(first_fft_win) : "(not within the scan)")
        << " on.\n";
  }

  // Threads: FFTW's threaded transforms against one thread, on the lattices where they could pay.
  if (!o.thread_sizes.empty()) {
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
        setenv("TORSLIP_THREADS", k == 0 ? "1" : std::to_string(std::thread::hardware_concurrency()).c_str(), 1);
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

  // Recording: what one step's append to the output files costs, flush included (the files are
  // flushed after every step so that a stopped run keeps every finished step).
  {
    const ContactGrid g = bench_circle_grid(1000);
    std::vector<Column> cols;
    for (const char* c : {"step", "segment", "M", "twist", "dx", "dy", "xc", "yc", "stick_fraction",
                          "dissipation", "iterations", "residual", "wall_time"})
      cols.push_back({c, false, ""});
    const std::vector<double> row(cols.size(), 1.0);
    const Eigen::VectorXd traction = Eigen::VectorXd::Ones(2 * g.size());
    const Eigen::VectorXi state = Eigen::VectorXi::Zero(g.size());
    const std::string dir = std::filesystem::temp_directory_path().string();
    out << "\n### Recording\n\nTime per step of appending to the HDF5 file (and flushing it), " << g.size()
        << " elements, " << cols.size() << " series, in the system's temporary folder; median of "
        << o.repeats << " batches:\n\n| what is recorded | time per append (ms) |\n|---|---:|\n";
    for (const bool fields : {true, false}) {
      const std::string path = dir + "/torslip_bench_record.h5";
      Hdf5Recorder rec(path, cols, g, {fields, fields}, {{"config", std::string(8192, 'x')}});
      const double t = time_per_call(
          [&] { rec.append(row, fields ? &traction : nullptr, fields ? &state : nullptr); }, o.repeats,
          o.min_batch_seconds);
      rec.close();
      std::filesystem::remove(path);
      out << "| " << (fields ? "series, traction and state fields" : "series only") << " | "
          << std::setprecision(3) << 1e3 * t << " |\n";
    }
  }

  if (threads_env)
    setenv("TORSLIP_THREADS", threads_saved.c_str(), 1);
  else
    unsetenv("TORSLIP_THREADS");
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  out << "\nBench wall time " << fixed(wall, 0) << " s; peak resident memory of the process "
      << sig3(peak_rss_kib() / 1024.0) << " MiB.\n";
  return 0;
}

}  // namespace torslip
