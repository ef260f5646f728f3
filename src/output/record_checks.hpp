// What the HDF5 and CSV recorders both check before they write: the output's folder, and the
// values of integer columns.
#pragma once
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace torslip {

// Creates the parent folder of `path` when it is missing.
inline void make_parent(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec)
    throw std::runtime_error("cannot write " + path + ": cannot create folder " + parent.string() + ": " +
                             ec.message());
}

// Integer columns hold counts; a value that is not a finite integer in int64 range is a bug
// upstream, and int64 cannot hold NaN.
inline std::int64_t to_int64(double v, const std::string& path, const std::string& column) {
  if (!std::isfinite(v) || std::fabs(v) > 9.0e18)
    throw std::runtime_error("cannot write " + path + ": integer column '" + column +
                             "' got a non-integer value");
  return static_cast<std::int64_t>(std::llround(v));
}

}  // namespace torslip
