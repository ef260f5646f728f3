// The bench's tables, each written by one function (apps/bench.cpp calls them in order), and the
// timing and formatting they share.
#pragma once
#include <algorithm>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "bench.hpp"

namespace torslip::bench {

// ---- clocks and timing ----

// CPU time of this thread: the operators run on one thread, and unlike the wall clock it does
// not count the time other processes on a shared machine take the core away.
double thread_seconds();
double wall_seconds();
double median(std::vector<double> v);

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

// Time per product u = A q with a random q, as time_per_call measures it.
double time_apply(const InfluenceOperator& A, const BenchOptions& o, double (*clock)() = thread_seconds);

long peak_rss_kib();

// ---- formatting ----

using LogLogPoints = std::vector<std::pair<double, double>>;  // (N, time)

std::string fixed(double v, int digits);
std::string sig3(double v);  // three significant digits, in fixed notation for a table
double mib(double bytes);
// One line of a slope list: "- name: slope (N = first to last)".
void write_slope(std::ostream& out, const char* name, const LogLogPoints& pts);

// ---- the tables, in the order of the report ----

// Whole load steps and the moment cycle, each run in a child process (steps.cpp).
void step_section(const BenchOptions& o, std::ostream& out);

// One measurement of BenchOptions::extra on one grid and operator.
struct Extra {
  int N;
  const char* kind;
  std::string label;
  double seconds;
};

// The influence operators (operators.cpp): build, apply and memory against N; the extra
// measurements are collected into `extras` for extras_table.
void operator_table(const BenchOptions& o, const Compliance& c, std::optional<double> load_average,
                    std::ostream& out, std::vector<Extra>& extras);
void preconditioner_table(const BenchOptions& o, const Compliance& c, std::ostream& out);
void extras_table(const std::vector<Extra>& extras, std::ostream& out);
void crossover_table(const BenchOptions& o, const Compliance& c, std::ostream& out);
void threads_table(const BenchOptions& o, const Compliance& c, std::ostream& out);
// What one step's append to the output files costs (recording.cpp).
void recording_table(const BenchOptions& o, std::ostream& out);

}  // namespace torslip::bench
