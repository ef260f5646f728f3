// Time to accuracy on CONTACT's torsion scene (apps/bench/accuracy.cpp).
#pragma once
#include <vector>

namespace torslip::bench {

struct AccuracyRow {
  int across = 0, elements = 0;
  double setup_cold = 0.0, run_cold = 0.0;  // s: the first run, with an empty FFTW wisdom cache
  double setup_warm = 0.0, run_warm = 0.0;  // s: the second, with the wisdom the first left
  double step_mean = 0.0;                   // s, the second run's mean time per step
  double error = 0.0;                       // N·m: largest |M − Lubkin/Masing| over the 30 steps
};

// One row per grid (elements across 2a), each run twice by the program in a process of its own.
std::vector<AccuracyRow> accuracy_rows(const std::vector<int>& grids);

// The closed form's largest moment of the scene, 3πfPa/16, N·m.
double torsion_max_moment();

}  // namespace torslip::bench

#include <ostream>
#include <string>

namespace torslip::bench {

// The section's Markdown tables on `out` (one per grid, then the time to each accuracy level
// beside CONTACT's figures); the rows also as CSV at `csv` unless it is empty.
void accuracy_section(const std::vector<int>& grids, const std::string& csv, std::ostream& out);

}  // namespace torslip::bench
