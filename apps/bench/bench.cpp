// `torslip bench`: whole load steps, then the influence operators timed on circular contacts
// from 10³ to 10⁶ elements, as one Markdown report (docs/PERFORMANCE.md).
#include "bench.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>

#include "tables.hpp"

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

int run_bench(const BenchOptions& o, std::ostream& out) {
  using namespace bench;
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

  std::vector<Extra> extras;
  operator_table(o, c, have_load ? std::optional<double>(load[0]) : std::nullopt, out, extras);
  if (!o.precond_sizes.empty()) preconditioner_table(o, c, out);
  if (!extras.empty()) extras_table(extras, out);
  if (!o.crossover_sizes.empty()) crossover_table(o, c, out);
  if (!o.thread_sizes.empty()) threads_table(o, c, out);
  recording_table(o, out);

  if (threads_env)
    setenv("TORSLIP_THREADS", threads_saved.c_str(), 1);
  else
    unsetenv("TORSLIP_THREADS");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  out << "\nBench wall time " << fixed(wall, 0) << " s; peak resident memory of the process "
      << sig3(peak_rss_kib() / 1024.0) << " MiB.\n";
  return 0;
}

}  // namespace torslip
