// The cycle table of a recorded run, from and into its HDF5 file (torslip/analysis/run_cycles.hpp).
#include "torslip/analysis/run_cycles.hpp"

#include <hdf5.h>

#include <stdexcept>

#include "output/hdf5_io.hpp"

namespace torslip {
namespace {

const std::vector<double>& column(const RunFile& run, const std::string& name) {
  const auto it = run.series.find(name);
  if (it == run.series.end()) throw std::runtime_error(run.path + ": no /series/" + name);
  return it->second;
}

std::vector<double> with_start(double start, const std::vector<double>& v) {
  std::vector<double> out{start};
  out.insert(out.end(), v.begin(), v.end());
  return out;
}

}  // namespace

LoopSeries loop_series(const RunFile& run, bool twist_controlled) {
  LoopSeries s;
  s.M = with_start(0.0, column(run, "M"));
  s.twist = with_start(0.0, column(run, "twist"));
  s.dissipation = with_start(0.0, column(run, "dissipation"));
  s.stick_fraction = with_start(1.0, column(run, "stick_fraction"));
  s.drive = twist_controlled ? s.twist : s.M;
  return s;
}

const std::vector<std::string>& cycle_columns() {
  static const std::vector<std::string> names = {
      "cycle",       "count",  "from_step",        "to_step",   "moment_range",      "moment_mean",
      "twist_range", "energy", "energy_per_cycle", "stiffness", "min_stick_fraction"};
  return names;
}

std::vector<double> cycle_values(const CycleRow& r, std::size_t index) {
  // Sample 0 is the unloaded start, so sample s is step s − 1 (−1: the start itself).
  return {static_cast<double>(index),
          r.cycle.count,
          static_cast<double>(r.cycle.from) - 1.0,
          static_cast<double>(r.cycle.to) - 1.0,
          r.moment_range,
          r.moment_mean,
          r.twist_range,
          r.energy,
          r.energy / r.cycle.count,
          r.stiffness,
          r.min_stick_fraction};
}

void write_cycles_group(const std::string& path, bool twist_controlled) {
  const RunFile run = read_run_file(path);
  const std::vector<CycleRow> rows =
      run.steps() == 0 ? std::vector<CycleRow>{} : cycle_table(loop_series(run, twist_controlled));
  const std::vector<std::string>& names = cycle_columns();
  std::vector<std::vector<double>> columns(names.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double> v = cycle_values(rows[i], i);
    for (std::size_t c = 0; c < names.size(); ++c) columns[c].push_back(v[c]);
  }
  using h5::check;
  const h5::Handle file =
      check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, path, "opening the file");
  const h5::Handle group = check(H5Gcreate2(file.get(), "/cycles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                 H5Gclose, path, "/cycles");
  for (std::size_t c = 0; c < names.size(); ++c)
    h5::write_vector_at(group.get(), "/cycles", names[c], H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                        columns[c].data(), columns[c].size(), "", path);
}

}  // namespace torslip
