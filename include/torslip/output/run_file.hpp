// A run's HDF5 file read back: the series and the attributes on "/" (for `torslip cycles`, the
// tests and anyone analysing a run in C++).
#pragma once
#include <map>
#include <string>
#include <vector>

namespace torslip {

struct RunFile {
  std::string path;
  std::map<std::string, std::vector<double>> series;   // /series/<name>, integers as doubles
  std::map<std::string, std::string> text_attributes;  // string attributes on "/"
  std::map<std::string, double> number_attributes;     // numeric scalar attributes on "/"
  std::size_t steps() const { return series.empty() ? 0 : series.begin()->second.size(); }
};

// Throws std::runtime_error naming the file when it cannot be opened or has no /series group.
RunFile read_run_file(const std::string& path);

}  // namespace torslip
