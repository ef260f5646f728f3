// Reading a run's HDF5 file back through the HDF5 C API in tests: datasets, their shapes and
// types, and attributes.
#pragma once
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace torslip::testing {

struct File {
  hid_t id = H5I_INVALID_HID;
  explicit File(const std::filesystem::path& p) { id = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT); }
  ~File() {
    if (id >= 0) H5Fclose(id);
  }
  bool exists(const std::string& path) const {
    // H5Lexists on "a/b" needs "a" to exist; check each level.
    std::string prefix;
    std::stringstream ss(path);
    std::string part;
    while (std::getline(ss, part, '/')) {
      if (part.empty()) continue;
      prefix += "/" + part;
      if (H5Lexists(id, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    return true;
  }
};

inline std::vector<hsize_t> dims(hid_t file, const std::string& path) {
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(ds, 0) << path;
  if (ds < 0) return {};
  const hid_t sp = H5Dget_space(ds);
  std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(sp)));
  H5Sget_simple_extent_dims(sp, d.data(), nullptr);
  H5Sclose(sp);
  H5Dclose(ds);
  return d;
}

// The first dimension of the dataset `name` (a series' steps) in the file at `path`: -1 where the
// file does not open, -2 where it holds no such dataset.
inline long first_dimension(const std::string& path, const std::string& name) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return -1;
  long n = -2;
  if (H5Lexists(f, name.c_str(), H5P_DEFAULT) > 0) {
    const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    const hid_t s = H5Dget_space(d);
    hsize_t dims[3] = {0, 0, 0};
    H5Sget_simple_extent_dims(s, dims, nullptr);
    n = static_cast<long>(dims[0]);
    H5Sclose(s);
    H5Dclose(d);
  }
  H5Fclose(f);
  return n;
}

// True when the dataset's file type is exactly `type`.
inline bool has_type(hid_t file, const std::string& path, hid_t type) {
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (ds < 0) return false;
  const hid_t t = H5Dget_type(ds);
  const bool eq = H5Tequal(t, type) > 0;
  H5Tclose(t);
  H5Dclose(ds);
  return eq;
}

template <typename T>
inline std::vector<T> read(hid_t file, const std::string& path, hid_t mem_type) {
  std::size_t n = 1;
  for (hsize_t d : dims(file, path)) n *= d;
  std::vector<T> v(n);
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (ds < 0) return {};
  if (n > 0) {
    EXPECT_GE(H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << path;
  }
  H5Dclose(ds);
  return v;
}

inline std::vector<double> read_f64(hid_t f, const std::string& p) {
  return read<double>(f, p, H5T_NATIVE_DOUBLE);
}
inline std::vector<std::int64_t> read_i64(hid_t f, const std::string& p) {
  return read<std::int64_t>(f, p, H5T_NATIVE_INT64);
}

// A string attribute on `object`, checking that it is a variable-length UTF-8 string.
inline std::string string_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << " @" << name;
  if (a < 0) return {};
  const hid_t t = H5Aget_type(a);
  EXPECT_EQ(H5Tget_class(t), H5T_STRING);
  EXPECT_GT(H5Tis_variable_str(t), 0);
  EXPECT_EQ(H5Tget_cset(t), H5T_CSET_UTF8);
  char* text = nullptr;
  EXPECT_GE(H5Aread(a, t, &text), 0);
  std::string s = text ? text : "";
  H5free_memory(text);
  H5Tclose(t);
  H5Aclose(a);
  return s;
}

// A scalar numeric attribute on `object`, checking that it is stored as the type `type`.
inline double number_attribute(hid_t file, const std::string& object, const std::string& name,
                               hid_t type = H5T_IEEE_F64LE) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << " @" << name;
  if (a < 0) return 0.0;
  const hid_t t = H5Aget_type(a);
  EXPECT_GT(H5Tequal(t, type), 0) << object << " @" << name;
  double v = 0.0;
  EXPECT_GE(H5Aread(a, H5T_NATIVE_DOUBLE, &v), 0);
  H5Tclose(t);
  H5Aclose(a);
  return v;
}

}  // namespace torslip::testing
