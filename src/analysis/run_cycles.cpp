// The cycle table of a run, into and out of its HDF5 file (torslip/analysis/run_cycles.hpp).
#include "torslip/analysis/run_cycles.hpp"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>

#include "output/hdf5_io.hpp"

namespace torslip {
namespace {

using Columns = std::map<std::string, std::vector<double>>;

// One dataset of the group into the map (an H5Literate callback).
herr_t read_column(hid_t group, const char* name, const H5L_info_t*, void* data) {
  auto* columns = static_cast<Columns*>(data);
  const hid_t ds = H5Dopen2(group, name, H5P_DEFAULT);
  if (ds < 0) return -1;
  const hid_t space = H5Dget_space(ds);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> values(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  const herr_t status =
      n > 0 ? H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) : 0;
  H5Sclose(space);
  H5Dclose(ds);
  if (status < 0) return -1;
  (*columns)[name] = std::move(values);
  return 0;
}

}  // namespace

const std::vector<std::string>& cycle_columns() {
  static const std::vector<std::string> names = {"cycle",
                                                 "count",
                                                 "from_step",
                                                 "to_step",
                                                 "moment_range",
                                                 "moment_mean",
                                                 "twist_range",
                                                 "energy",
                                                 "energy_per_cycle",
                                                 "stiffness",
                                                 "min_stick_fraction",
                                                 "channel",
                                                 "jumped",
                                                 "range",
                                                 "mean",
                                                 "force_range",
                                                 "displacement_range"};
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
          r.min_stick_fraction,
          static_cast<double>(r.channel),
          r.jumped ? 1.0 : 0.0,
          r.cycle.range,
          r.cycle.mean,
          r.force_range,
          r.displacement_range};
}

void write_cycles_group(const std::string& path, const std::vector<CycleRow>& rows) {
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
  const h5::Handle channel =
      check(H5Dopen2(group.get(), "channel", H5P_DEFAULT), H5Dclose, path, "/cycles/channel");
  h5::write_string_attribute(channel.get(), "codes", "0 torsion, 1 x, 2 y, 3 P", path);
}

Columns read_cycles_group(const std::string& path) {
  Columns columns;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (file.get() < 0) throw std::runtime_error(path + ": cannot open as an HDF5 file");
  if (H5Lexists(file.get(), "cycles", H5P_DEFAULT) <= 0) return columns;
  const h5::Handle group(H5Gopen2(file.get(), "cycles", H5P_DEFAULT), H5Gclose);
  hsize_t idx = 0;
  if (group.get() < 0 || H5Literate(group.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, read_column, &columns) < 0)
    throw std::runtime_error(path + ": the /cycles group could not be read");
  return columns;
}

}  // namespace torslip
