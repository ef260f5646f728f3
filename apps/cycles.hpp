// `torslip cycles RUN.h5 [-o FILE.csv]`: the rainflow cycle table of a run (its /cycles group) as CSV.
#pragma once
#include <ostream>
#include <string>

namespace torslip {

struct CyclesOptions {
  std::string run_path;  // the run's HDF5 file
  std::string csv_path;  // empty: RUN_cycles.csv beside the run's file
};

// Writes one row per counted range; returns 0, or 1 with a message on err when the file cannot
// be read, has no /cycles group, or the CSV cannot be written.
int run_cycles(const CyclesOptions& options, std::ostream& log, std::ostream& err);

}  // namespace torslip
