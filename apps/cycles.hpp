// `torslip cycles RUN.h5 [-o FILE.csv]`: the rainflow cycles of a run's recorded history.
#pragma once
#include <ostream>
#include <string>

namespace torslip {

struct CyclesOptions {
  std::string run_path;  // the run's HDF5 file
  std::string csv_path;  // empty: RUN_cycles.csv beside the run's file
};

// Writes one row per counted cycle; returns 0, or 1 with a message on err when the file cannot
// be read or written.
int run_cycles(const CyclesOptions& options, std::ostream& log, std::ostream& err);

}  // namespace torslip
