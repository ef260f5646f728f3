// The cycle table (torslip/analysis/cycles.hpp) in a run's HDF5 file: written as /cycles when a
// run ends from the series its recorder held, read back by `torslip cycles` (docs/OUTPUT.md).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "torslip/analysis/cycles.hpp"

namespace torslip {

// The table's columns, in order (docs/OUTPUT.md, "Cycle table"), and one row's values (the
// channel as its code, enum CycleChannel).
const std::vector<std::string>& cycle_columns();
std::vector<double> cycle_values(const CycleRow& row, std::size_t index);

// Adds /cycles (one float64 dataset per column) to the closed run file at `path`; no row gives
// an empty table. Throws std::runtime_error ("cannot write <path>: ...") on failure.
void write_cycles_group(const std::string& path, const std::vector<CycleRow>& rows);

// The /cycles group of a run's file, column -> values; empty where the file has none. Throws
// std::runtime_error naming the file when it cannot be opened or a column read.
std::map<std::string, std::vector<double>> read_cycles_group(const std::string& path);

}  // namespace torslip
