// Reading back what `torslip run` wrote, for tests/test_run_report*.cpp: root attributes (text or
// numbers), datasets as doubles, their shape and their filters.
#pragma once
#include <hdf5.h>

#include <optional>
#include <string>
#include <vector>

namespace torslip::testing {

// An open file, closed on scope exit; get() < 0 when it did not open.
class H5File {
 public:
  explicit H5File(const std::string& path) : id_(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5File() {
    if (id_ >= 0) H5Fclose(id_);
  }
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
};

// The type class of an attribute on "/" (H5T_STRING, H5T_FLOAT, H5T_INTEGER), H5T_NO_CLASS if absent.
inline H5T_class_t attribute_class(const H5File& f, const char* name) {
  if (H5Aexists(f.get(), name) <= 0) return H5T_NO_CLASS;
  const hid_t a = H5Aopen(f.get(), name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  const H5T_class_t c = H5Tget_class(t);
  H5Tclose(t);
  H5Aclose(a);
  return c;
}

// A variable-length string attribute on "/"; nullopt when absent or not a string.
inline std::optional<std::string> text_attribute(const H5File& f, const char* name) {
  if (attribute_class(f, name) != H5T_STRING) return std::nullopt;
  const hid_t a = H5Aopen(f.get(), name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  char* s = nullptr;
  std::optional<std::string> value;
  if (H5Tis_variable_str(t) > 0 && H5Aread(a, t, &s) >= 0 && s) value = std::string(s);
  H5free_memory(s);
  H5Tclose(t);
  H5Aclose(a);
  return value;
}

// A numeric attribute on "/" converted to double by HDF5; nullopt when absent or not a number.
inline std::optional<double> number_attribute(const H5File& f, const char* name) {
  const H5T_class_t c = attribute_class(f, name);
  if (c != H5T_FLOAT && c != H5T_INTEGER) return std::nullopt;
  const hid_t a = H5Aopen(f.get(), name, H5P_DEFAULT);
  double v = 0.0;
  const bool ok = H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0;
  H5Aclose(a);
  return ok ? std::optional<double>(v) : std::nullopt;
}

// Every attribute name on "/".
inline std::vector<std::string> attribute_names(const H5File& f) {
  std::vector<std::string> names;
  H5Aiterate2(
      f.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->emplace_back(name);
        return 0;
      },
      &names);
  return names;
}

inline bool exists(const H5File& f, const char* path) { return H5Lexists(f.get(), path, H5P_DEFAULT) > 0; }

// A dataset's dimensions; empty when it is absent.
inline std::vector<hsize_t> shape(const H5File& f, const char* path) {
  if (!exists(f, path)) return {};
  const hid_t d = H5Dopen2(f.get(), path, H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
  H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  H5Sclose(s);
  H5Dclose(d);
  return dims;
}

// The whole dataset converted to double (row-major); empty when it is absent.
inline std::vector<double> doubles(const H5File& f, const char* path) {
  std::size_t n = 1;
  const std::vector<hsize_t> dims = shape(f, path);
  if (dims.empty()) return {};
  for (hsize_t d : dims) n *= static_cast<std::size_t>(d);
  std::vector<double> v(n);
  const hid_t d = H5Dopen2(f.get(), path, H5P_DEFAULT);
  if (n > 0) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  return v;
}

// A dataset's filters as H5Pget_filter2 reports them: (filter id, first client value, e.g. the
// deflate level), in pipeline order.
inline std::vector<std::pair<H5Z_filter_t, unsigned>> filters(const H5File& f, const char* path) {
  std::vector<std::pair<H5Z_filter_t, unsigned>> out;
  const hid_t d = H5Dopen2(f.get(), path, H5P_DEFAULT);
  const hid_t p = H5Dget_create_plist(d);
  for (int i = 0; i < H5Pget_nfilters(p); ++i) {
    unsigned flags = 0, values[8] = {0};
    std::size_t n_values = 8;
    char name[64];
    const H5Z_filter_t id =
        H5Pget_filter2(p, static_cast<unsigned>(i), &flags, &n_values, values, sizeof name, name, nullptr);
    out.emplace_back(id, n_values > 0 ? values[0] : 0u);
  }
  H5Pclose(p);
  H5Dclose(d);
  return out;
}

// Bytes the dataset takes in the file.
inline hsize_t storage_bytes(const H5File& f, const char* path) {
  const hid_t d = H5Dopen2(f.get(), path, H5P_DEFAULT);
  const hsize_t n = H5Dget_storage_size(d);
  H5Dclose(d);
  return n;
}

}  // namespace torslip::testing
