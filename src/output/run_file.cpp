#include "torslip/output/run_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>

#include "output/hdf5_io.hpp"

namespace torslip {
namespace {

using h5::Handle;

herr_t read_dataset(hid_t group, const char* name, const H5L_info_t*, void* data) {
  auto* run = static_cast<RunFile*>(data);
  const Handle ds(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  if (ds.get() < 0) return -1;
  const Handle space(H5Dget_space(ds.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<double> values(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (n > 0 && H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    return -1;
  run->series[name] = std::move(values);
  return 0;
}

// A scalar variable-length string attribute's text into `out`; false where it is none.
bool read_text(hid_t attr, hid_t type, std::string& out) {
  const Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem.get(), H5T_VARIABLE);
  H5Tset_cset(mem.get(), H5T_CSET_UTF8);
  char* text = nullptr;
  if (H5Tis_variable_str(type) <= 0 || H5Aread(attr, mem.get(), &text) < 0 || !text) return false;
  out = text;
  H5free_memory(text);
  return true;
}

herr_t read_attribute(hid_t obj, const char* name, const H5A_info_t*, void* data) {
  auto* run = static_cast<RunFile*>(data);
  const Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (attr.get() < 0) return -1;
  const Handle type(H5Aget_type(attr.get()), H5Tclose), space(H5Aget_space(attr.get()), H5Sclose);
  const bool scalar = H5Sget_simple_extent_npoints(space.get()) == 1;
  const H5T_class_t kind = H5Tget_class(type.get());
  std::string text;
  if (kind == H5T_STRING && scalar) {
    if (read_text(attr.get(), type.get(), text)) run->text_attributes[name] = text;
  } else if ((kind == H5T_FLOAT || kind == H5T_INTEGER) && scalar) {
    double v = 0.0;
    if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) >= 0) run->number_attributes[name] = v;
  }
  return 0;
}

}  // namespace

RunFile read_run_file(const std::string& path) {
  RunFile run;
  run.path = path;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (file.get() < 0) throw std::runtime_error(path + ": cannot open as an HDF5 file");
  const Handle series(H5Gopen2(file.get(), "series", H5P_DEFAULT), H5Gclose);
  if (series.get() < 0) throw std::runtime_error(path + ": no /series group (not a torslip run file)");
  hsize_t idx = 0;
  const herr_t ok = H5Literate(series.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, read_dataset, &run);
  hsize_t aidx = 0;
  H5Aiterate2(file.get(), H5_INDEX_NAME, H5_ITER_INC, &aidx, read_attribute, &run);
  if (ok < 0) throw std::runtime_error(path + ": a dataset of /series could not be read");
  return run;
}

}  // namespace torslip
