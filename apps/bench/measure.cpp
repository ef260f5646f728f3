// The bench's clocks, timing and table formatting.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <random>
#include <sstream>

#include "tables.hpp"

namespace torslip::bench {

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

double time_apply(const InfluenceOperator& A, const BenchOptions& o, double (*clock)()) {
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  Eigen::VectorXd q(A.size()), u(A.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = normal(rng);
  A.apply(q, u);  // first touch of the buffers outside the timing
  return time_per_call([&] { A.apply(q, u); }, o.repeats, o.min_batch_seconds, clock);
}

long peak_rss_kib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;  // KiB on Linux
}

namespace {

// Least-squares slope of log t against log N.
std::optional<double> loglog_slope(const LogLogPoints& pts) {
  if (pts.size() < 2) return std::nullopt;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (auto [n, t] : pts) {
    const double x = std::log(n), y = std::log(t);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double m = static_cast<double>(pts.size());
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

void write_slope(std::ostream& out, const char* name, const LogLogPoints& pts) {
  out << "\n- " << name << ": ";
  if (auto s = loglog_slope(pts))
    out << fixed(*s, 2) << " (N = " << fixed(pts.front().first, 0) << " to " << fixed(pts.back().first, 0)
        << ")";
  else
    out << "fewer than two rows";
}

std::string sig3(double v) {
  if (!(v > 0.0)) return fixed(v, 0);
  const int digits = std::max(0, 2 - static_cast<int>(std::floor(std::log10(v))));
  return fixed(v, digits);
}

double mib(double bytes) { return bytes / (1024.0 * 1024.0); }

}  // namespace torslip::bench
