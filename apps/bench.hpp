// `torslip bench`: timing and memory of the influence operators on circular contacts, as a
// Markdown report (docs/PERFORMANCE.md). Its tables are written in apps/bench/.
#pragma once
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "torslip/elastic/influence.hpp"
#include "torslip/geometry/grid.hpp"

namespace torslip {

// Extension point: one more timed quantity per (grid, operator) of the bench, e.g. the time of
// one load step of a solver on ContactProblem(grid, A). Returns seconds for one run; the bench
// reports the median over BenchOptions::repeats runs.
using BenchMeasure = std::function<double(const ContactGrid& grid, const InfluenceOperator& A)>;

struct BenchRow {
  std::string label;  // e.g. "cone solver, time per load step"
  BenchMeasure measure;
  int max_elements = 0;  // skip grids larger than this (0: no limit)
  bool dense = true;     // run it with the dense operator (where the bench builds one)
  bool fft = true;       // run it with the FFT operator
  int repeats = 0;       // runs per number (0: BenchOptions::repeats)
};

struct BenchOptions {
  // Target element counts of the main table (the circle gets sqrt(4N/π) elements across).
  std::vector<int> sizes = {1000, 2000, 5000, 10000, 20000, 50000, 100000, 200000, 500000, 1000000};
  // Dense rows up to this many elements: 32 N² bytes, 3.2 GB at 10⁴.
  int dense_max = 10000;
  // Element counts of the dense/FFT crossover scan (empty: no scan).
  std::vector<int> crossover_sizes = {100, 125, 150, 175,  200,  250,  300,
                                      400, 500, 700, 1000, 2000, 5000, 10000};
  int repeats = 5;  // timed batches per number; the median is reported
  // A batch repeats the apply until it has run this long, so short applies are timed above
  // the clock's resolution.
  double min_batch_seconds = 0.02;
  std::vector<BenchRow> extra;  // the extension point, see BenchMeasure
  // CG on A q = b over a circle in full stick, diagonal against lattice-inverse preconditioner.
  std::vector<int> precond_sizes = {1000, 4000, 16000, 64000, 256000};
  // FFT applies on one thread against every hardware thread (lattices from fft_thread_min_cells).
  std::vector<int> thread_sizes = {100000, 200000, 500000, 1000000};

  // ---- whole load steps, each grid in a child process of its own (its peak memory) ----
  // The seed paper's spheres loaded in one step from the unloaded state to 0.26 N·m, about half
  // the largest moment: the hardest step of a ramp (every element starts in stick).
  std::vector<int> step_sizes = {1000, 2000, 5000, 10000, 20000, 50000, 100000, 200000, 500000, 1000000};
  int step_dense_max = 2100;  // dense operator rows up to this many elements
  // Sizes that also get a row with the cone solver's nested start off (solver.nested_start: off).
  std::vector<int> step_plain_sizes = {10000, 100000, 1000000};
  std::vector<int> step_rings = {25, 50, 100, 200, 400, 800};  // the axisymmetric path
  int cycle_n = 256;      // the cycle row: elements across the contact (0: no cycle row)
  int cycle_steps = 100;  // steps of its one moment cycle
};

// The normal solve's table (apps/bench/normal.cpp): a Hertz sphere with about each of `sizes`
// elements in contact; returns 0.
int run_normal_bench(const std::vector<int>& sizes, std::ostream& out);

// Writes the report to `out`; returns 0 (a process exit code).
int run_bench(const BenchOptions& options, std::ostream& out);

// The circular test contact of the bench with about `elements` elements (steel on steel).
ContactGrid bench_circle_grid(int elements);
Compliance bench_compliance();

}  // namespace torslip
