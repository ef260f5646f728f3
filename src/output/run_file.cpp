#include "torslip/output/run_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>

namespace torslip {
namespace {

herr_t read_dataset(hid_t group, const char* name, const H5L_info_t*, void* data) {
  auto* run = static_cast<RunFile*>(data);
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
  run->series[name] = std::move(values);
  return 0;
}

herr_t read_attribute(hid_t obj, const char* name, const H5A_info_t*, void* data) {
  auto* run = static_cast<RunFile*>(data);
  const hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  if (attr < 0) return -1;
  const hid_t type = H5Aget_type(attr);
  const hid_t space = H5Aget_space(attr);
  const bool scalar = H5Sget_simple_extent_npoints(space) == 1;
  if (H5Tget_class(type) == H5T_STRING && scalar) {
    char* text = nullptr;
    const hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, H5T_VARIABLE);
    H5Tset_cset(mem, H5T_CSET_UTF8);
    if (H5Tis_variable_str(type) > 0 && H5Aread(attr, mem, &text) >= 0 && text) {
      run->text_attributes[name] = text;
      H5free_memory(text);
    }
    H5Tclose(mem);
  } else if ((H5Tget_class(type) == H5T_FLOAT || H5Tget_class(type) == H5T_INTEGER) && scalar) {
    double v = 0.0;
    if (H5Aread(attr, H5T_NATIVE_DOUBLE, &v) >= 0) run->number_attributes[name] = v;
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(attr);
  return 0;
}

}  // namespace

RunFile read_run_file(const std::string& path) {
  RunFile run;
  run.path = path;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error(path + ": cannot open as an HDF5 file");
  const hid_t series = H5Gopen2(file, "series", H5P_DEFAULT);
  if (series < 0) {
    H5Fclose(file);
    throw std::runtime_error(path + ": no /series group (not a torslip run file)");
  }
  hsize_t idx = 0;
  const herr_t ok = H5Literate(series, H5_INDEX_NAME, H5_ITER_INC, &idx, read_dataset, &run);
  hsize_t aidx = 0;
  H5Aiterate2(file, H5_INDEX_NAME, H5_ITER_INC, &aidx, read_attribute, &run);
  H5Gclose(series);
  H5Fclose(file);
  if (ok < 0) throw std::runtime_error(path + ": a dataset of /series could not be read");
  return run;
}

}  // namespace torslip
