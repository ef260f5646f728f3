// Does a run's cycle table add up to its dissipation? The count-weighted energy of the table
// (Σ count × energy_per_cycle, which is Σ energy) against the series' last `dissipation`.
#pragma once
#include <string>
#include <vector>

#include "torslip/analysis/cycles.hpp"

namespace torslip {

struct CycleEnergyBalance {
  double table_energy = 0.0;     // J: Σ count × energy_per_cycle over the table's rows
  double run_dissipation = 0.0;  // J: the run's last `dissipation` (0 without a step)
  std::size_t rows = 0;          // rows of the table
  double difference() const { return table_energy - run_dissipation; }
  // difference / run_dissipation (0 where both are 0). The table shares out every step's
  // dissipation, so only rounding separates the two: a few 1e-16 per step of the run.
  double relative_difference() const;
};

// Of a run's HDF5 file: its /cycles group and /series/dissipation. Throws std::runtime_error
// naming the file where it cannot be read or has no /cycles group.
CycleEnergyBalance cycle_energy_balance(const std::string& run_path);

// Of a table made from `series` (cycle_table(series)).
CycleEnergyBalance cycle_energy_balance(const std::vector<CycleRow>& rows, const LoopSeries& series);

}  // namespace torslip
