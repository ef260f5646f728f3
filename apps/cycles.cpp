#include "cycles.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <stdexcept>

#include "torslip/analysis/cycles.hpp"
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

const std::vector<double>& column(const RunFile& run, const std::string& name) {
  const auto it = run.series.find(name);
  if (it == run.series.end()) throw std::runtime_error(run.path + ": no /series/" + name);
  return it->second;
}

// The series with the unloaded start (M = twist = dissipation = 0, all in stick) in front.
LoopSeries loop_series(const RunFile& run) {
  auto with_start = [](double start, const std::vector<double>& v) {
    std::vector<double> out{start};
    out.insert(out.end(), v.begin(), v.end());
    return out;
  };
  LoopSeries s;
  s.M = with_start(0.0, column(run, "M"));
  s.twist = with_start(0.0, column(run, "twist"));
  s.dissipation = with_start(0.0, column(run, "dissipation"));
  s.stick_fraction = with_start(1.0, column(run, "stick_fraction"));
  s.drive = twist_controlled(run) ? s.twist : s.M;
  return s;
}

std::string default_csv_path(const std::string& run_path) {
  std::filesystem::path p(run_path);
  return (p.parent_path() / (p.stem().string() + "_cycles.csv")).string();
}

void write_table(const std::vector<CycleRow>& rows, std::ostream& out) {
  out << "cycle,count,from_step,to_step,moment_range,moment_mean,twist_range,energy,"
         "energy_per_cycle,stiffness,min_stick_fraction\n";
  out << std::setprecision(17);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const CycleRow& r = rows[i];
    // Sample 0 is the unloaded start, so sample s is step s − 1 (−1: the start itself).
    out << i << ',' << r.cycle.count << ',' << static_cast<long long>(r.cycle.from) - 1 << ','
        << static_cast<long long>(r.cycle.to) - 1 << ',' << r.moment_range << ',' << r.moment_mean << ','
        << r.twist_range << ',' << r.energy << ',' << r.energy / r.cycle.count << ',' << r.stiffness << ','
        << r.min_stick_fraction << '\n';
  }
}

}  // namespace

int run_cycles(const CyclesOptions& options, std::ostream& log, std::ostream& err) {
  std::vector<CycleRow> rows;
  try {
    rows = cycle_table(loop_series(read_run_file(options.run_path)));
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
