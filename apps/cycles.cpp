#include "cycles.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <stdexcept>

#include "torslip/analysis/cycles.hpp"
#include "torslip/analysis/run_cycles.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/output/run_file.hpp"

namespace torslip {
namespace {

// The channel the history drives: the twist under twist control, else the moment. Read from the
// scene text the run stored; a file without it is taken as moment-controlled.
bool twist_controlled(const RunFile& run) {
  const auto it = run.text_attributes.find("config");
  if (it == run.text_attributes.end()) return false;
  try {
    return parse_scene(it->second, run.path).history.control == Control::twist;
  } catch (const std::exception&) {
    return false;
  }
}

std::string default_csv_path(const std::string& run_path) {
  std::filesystem::path p(run_path);
  return (p.parent_path() / (p.stem().string() + "_cycles.csv")).string();
}

void write_table(const std::vector<CycleRow>& rows, std::ostream& out) {
  const std::vector<std::string>& names = cycle_columns();
  for (std::size_t c = 0; c < names.size(); ++c) out << (c ? "," : "") << names[c];
  out << '\n' << std::setprecision(17);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double> v = cycle_values(rows[i], i);
    for (std::size_t c = 0; c < v.size(); ++c) out << (c ? "," : "") << v[c];
    out << '\n';
  }
}

}  // namespace

int run_cycles(const CyclesOptions& options, std::ostream& log, std::ostream& err) {
  std::vector<CycleRow> rows;
  try {
    const RunFile run = read_run_file(options.run_path);
    rows = cycle_table(loop_series(run, twist_controlled(run)));
  } catch (const std::exception& e) {
    err << "torslip cycles: " << e.what() << '\n';
    return 1;
  }
  const std::string csv = options.csv_path.empty() ? default_csv_path(options.run_path) : options.csv_path;
  std::ofstream out(csv);
  if (out) write_table(rows, out);
  if (!out) {
    err << "torslip cycles: cannot write " << csv << '\n';
    return 1;
  }
  double full = 0.0, half = 0.0;
  for (const CycleRow& r : rows) (r.cycle.count == 1.0 ? full : half) += 1.0;
  log << "torslip cycles: " << rows.size() << " ranges (" << full << " full cycles, " << half
      << " half cycles) from " << options.run_path << "; wrote " << csv << '\n';
  return 0;
}

}  // namespace torslip
