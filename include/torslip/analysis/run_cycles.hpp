// The cycle table of a recorded run (torslip/analysis/cycles.hpp) from its HDF5 file: read by
// `torslip cycles`, and written into the file as /cycles when a run ends (docs/OUTPUT.md).
#pragma once
#include <string>
#include <vector>

#include "torslip/analysis/cycles.hpp"
#include "torslip/output/run_file.hpp"

namespace torslip {

// The run's series with the unloaded start (M = twist = dissipation = 0, all in stick) in front;
// the drive is the twist when the history was twist-controlled, else the moment. Throws
// std::runtime_error naming the file when a column is missing.
LoopSeries loop_series(const RunFile& run, bool twist_controlled);

// The table's columns, in order (docs/OUTPUT.md, "Cycle table"), and one row's values.
const std::vector<std::string>& cycle_columns();
std::vector<double> cycle_values(const CycleRow& row, std::size_t index);

// Adds /cycles (one float64 dataset per column) to the closed run file at `path`; a run without
// a step gets an empty table. Throws std::runtime_error ("cannot write <path>: ...") on failure.
void write_cycles_group(const std::string& path, bool twist_controlled);

}  // namespace torslip
