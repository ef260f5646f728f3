// The recorders' tests (tests/test_output*.cpp): a small grid, rows and fields to append, a
// temporary folder per test, and a child process to kill mid-run.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "torslip/output/recorders.hpp"

namespace torslip::testing {

namespace fs = std::filesystem;

inline const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Bit-for-bit equality, NaN equal to NaN.
inline bool same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b && std::signbit(a) == std::signbit(b);
}

inline ContactGrid small_grid(int n) {
  ContactGrid g;
  g.h = 1.0e-4;
  g.nx = n;
  g.ny = 1;
  g.x0 = -0.5e-3;
  g.y0 = 0.0;
  g.ix.resize(n);
  g.iy.resize(n);
  g.x.resize(n);
  g.y.resize(n);
  g.area.resize(n);
  g.P.resize(n);
  g.pressure.resize(n);
  g.friction.resize(n);
  g.region.resize(n);
  for (int k = 0; k < n; ++k) {
    g.ix[k] = k;
    g.iy[k] = 0;
    g.x[k] = g.x0 + k * g.h;
    g.y[k] = 0.1 / 3.0 * k;
    g.area[k] = g.h * g.h * (k % 3 == 0 ? 0.5 : 1.0);
    g.pressure[k] = 1.0e9 / (k + 1);
    g.P[k] = g.pressure[k] * g.area[k];
    g.friction[k] = 0.3 + 0.01 * k;
    g.region[k] = k % 2;
  }
  g.region_area = {g.area.sum() / 2, g.area.sum() / 2};
  g.region_load = {g.P.sum() / 2, g.P.sum() / 2};
  return g;
}

inline std::vector<Column> columns() {
  return {{"step", true},     {"segment", true},   {"M", false, "N*m"}, {"twist", false, "rad"},
          {"xc", false, "m"}, {"residual", false}, {"iterations", true}};
}

// Row k: awkward values (thirds, tiny, NaN, negative zero, a large integer) to test precision.
inline std::vector<double> row(int k) {
  return {double(k),
          double(k / 2),
          1.0e-3 * (k + 1) / 3.0,
          -1.0e-300 * (k + 1),
          k == 0 ? kNaN : (k == 1 ? -0.0 : 1.0 / 7.0),
          k * 4.9e-324,
          double(1'000'000'000'000LL + k)};
}

inline Eigen::VectorXd traction(int n, int k) {
  Eigen::VectorXd t(2 * n);
  for (int i = 0; i < 2 * n; ++i) t[i] = 1.0e6 * (k + 1) + i / 3.0;
  return t;
}

inline Eigen::VectorXi state(int n, int k) {
  Eigen::VectorXi s(n);
  for (int i = 0; i < n; ++i) s[i] = (i + k) % 2;
  return s;
}

// A long UTF-8 text, like a scene file: > 100 KB, so it could never be a compact attribute.
inline std::string big_config() {
  std::string s;
  for (int i = 0; s.size() < 100 * 1024; ++i)
    s += "region_" + std::to_string(i) + ": {shape: circle, radius: 1.5e-3, ν: 0.3, µ: 0.25}\n";
  return s;
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';  // parameterised names hold slashes
    dir_ = fs::temp_directory_path() / ("torslip_test_output_" + std::to_string(getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

// Runs `body` in a child process and returns its wait status.
template <typename F>
inline int in_child(F body) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      body();
    } catch (...) {
      _exit(3);
    }
    _exit(4);  // body must end the process itself
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

inline const std::vector<std::pair<std::string, std::string>> kAttributes = {
    {"config", big_config()}, {"version", "0.1.0"}, {"solver", "kinsol"}, {"units", "SI"}};

using Hdf5 = TempDir;
using Csv = TempDir;
using H5py = TempDir;

}  // namespace torslip::testing
