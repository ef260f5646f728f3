// The recorders: what they write is read back through the HDF5 C API (and h5py where present),
// and a writer killed without closing still leaves every finished step readable.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "torslip/output/recorders.hpp"

namespace fs = std::filesystem;
using torslip::Column;
using torslip::ContactGrid;
using torslip::CsvRecorder;
using torslip::FieldsRequest;
using torslip::Hdf5Recorder;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Bit-for-bit equality, NaN equal to NaN.
bool same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b && std::signbit(a) == std::signbit(b);
}

ContactGrid small_grid(int n) {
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

std::vector<Column> columns() {
  return {{"step", true},       {"segment", true},   {"M", false, "N*m"}, {"twist", false, "rad"},
          {"xc", false, "m"},   {"residual", false}, {"iterations", true}};
}

// Row k: awkward values (thirds, tiny, NaN, negative zero, a large integer) to test precision.
std::vector<double> row(int k) {
  return {double(k),
          double(k / 2),
          1.0e-3 * (k + 1) / 3.0,
          -1.0e-300 * (k + 1),
          k == 0 ? kNaN : (k == 1 ? -0.0 : 1.0 / 7.0),
          k * 4.9e-324,
          double(1'000'000'000'000LL + k)};
}

Eigen::VectorXd traction(int n, int k) {
  Eigen::VectorXd t(2 * n);
  for (int i = 0; i < 2 * n; ++i) t[i] = 1.0e6 * (k + 1) + i / 3.0;
  return t;
}

Eigen::VectorXi state(int n, int k) {
  Eigen::VectorXi s(n);
  for (int i = 0; i < n; ++i) s[i] = (i + k) % 2;
  return s;
}

// A long UTF-8 text, like a scene file: > 100 KB, so it could never be a compact attribute.
std::string big_config() {
  std::string s;
  for (int i = 0; s.size() < 100 * 1024; ++i)
    s += "region_" + std::to_string(i) + ": {shape: circle, radius: 1.5e-3, ν: 0.3, µ: 0.25}\n";
  return s;
}

// ---- reading back through the HDF5 C API ----

struct File {
  hid_t id = H5I_INVALID_HID;
  explicit File(const fs::path& p) { id = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT); }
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

std::vector<hsize_t> dims(hid_t file, const std::string& path) {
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

// True when the dataset's file type is exactly `type`.
bool has_type(hid_t file, const std::string& path, hid_t type) {
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (ds < 0) return false;
  const hid_t t = H5Dget_type(ds);
  const bool eq = H5Tequal(t, type) > 0;
  H5Tclose(t);
  H5Dclose(ds);
  return eq;
}

template <typename T>
std::vector<T> read(hid_t file, const std::string& path, hid_t mem_type) {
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

std::vector<double> read_f64(hid_t f, const std::string& p) {
  return read<double>(f, p, H5T_NATIVE_DOUBLE);
}
std::vector<std::int64_t> read_i64(hid_t f, const std::string& p) {
  return read<std::int64_t>(f, p, H5T_NATIVE_INT64);
}

// A string attribute on `object`, checking that it is a variable-length UTF-8 string.
std::string string_attribute(hid_t file, const std::string& object, const std::string& name) {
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

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';  // parameterised names hold slashes
    dir_ = fs::temp_directory_path() /
           ("torslip_test_output_" + std::to_string(getpid()) + "_" + name);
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
int in_child(F body) {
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

const std::vector<std::pair<std::string, std::string>> kAttributes = {
    {"config", big_config()}, {"version", "0.1.0"}, {"solver", "kinsol"}, {"units", "SI"}};

using Hdf5 = TempDir;
using Csv = TempDir;
using H5py = TempDir;

// ---- HDF5 ----

TEST_F(Hdf5, WritesSeriesGridAndAttributes) {
  const ContactGrid grid = small_grid(5);
  const fs::path path = dir_ / "run.h5";
  {
    Hdf5Recorder rec(path.string(), columns(), grid, {}, kAttributes);
    for (int k = 0; k < 3; ++k) rec.append(row(k), nullptr, nullptr);
    rec.close();
  }
  File f(path);
  ASSERT_GE(f.id, 0);
  const auto cols = columns();
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const std::string p = "/series/" + cols[c].name;
    EXPECT_EQ(dims(f.id, p), std::vector<hsize_t>{3}) << p;
    if (cols[c].integer) {
      EXPECT_TRUE(has_type(f.id, p, H5T_STD_I64LE)) << p;
      const auto v = read_i64(f.id, p);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(v[k], static_cast<std::int64_t>(row(k)[c])) << p;
    } else {
      EXPECT_TRUE(has_type(f.id, p, H5T_IEEE_F64LE)) << p;
      const auto v = read_f64(f.id, p);
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(same(v[k], row(k)[c])) << p << "[" << k << "]";
    }
  }
  EXPECT_EQ(string_attribute(f.id, "/series/M", "units"), "N*m");

  const std::vector<std::pair<std::string, const Eigen::VectorXd*>> doubles = {
      {"x", &grid.x}, {"y", &grid.y}, {"area", &grid.area}, {"pressure", &grid.pressure},
      {"friction", &grid.friction}, {"P", &grid.P}};
  for (const auto& [name, values] : doubles) {
    const std::string p = "/grid/" + name;
    EXPECT_EQ(dims(f.id, p), std::vector<hsize_t>{5}) << p;
    EXPECT_TRUE(has_type(f.id, p, H5T_IEEE_F64LE)) << p;
    const auto v = read_f64(f.id, p);
    for (int k = 0; k < 5; ++k) EXPECT_EQ(v[k], (*values)[k]) << p;
  }
  EXPECT_TRUE(has_type(f.id, "/grid/region", H5T_STD_I32LE));
  const auto region = read<std::int32_t>(f.id, "/grid/region", H5T_NATIVE_INT32);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(region[k], grid.region[k]);
  EXPECT_EQ(string_attribute(f.id, "/grid/pressure", "units"), "Pa");

  for (const auto& [name, value] : kAttributes) EXPECT_EQ(string_attribute(f.id, "/", name), value);
  EXPECT_GE(kAttributes[0].second.size(), 100u * 1024u);
  EXPECT_FALSE(f.exists("/fields"));
}

TEST_F(Hdf5, FieldsOnlyWhenRequested) {
  const int n = 4;
  const ContactGrid grid = small_grid(n);
  const auto write = [&](const std::string& name, FieldsRequest req) {
    Hdf5Recorder rec((dir_ / name).string(), columns(), grid, req, {});
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd t = traction(n, k);
      const Eigen::VectorXi s = state(n, k);
      rec.append(row(k), req.traction ? &t : nullptr, req.state ? &s : nullptr);
    }
  };
  write("none.h5", {});
  write("traction.h5", {true, false});
  write("both.h5", {true, true});
  {
    File f(dir_ / "none.h5");
    EXPECT_FALSE(f.exists("/fields"));
  }
  {
    File f(dir_ / "traction.h5");
    EXPECT_TRUE(f.exists("/fields/traction"));
    EXPECT_FALSE(f.exists("/fields/state"));
  }
  File f(dir_ / "both.h5");
  EXPECT_EQ(dims(f.id, "/fields/traction"), (std::vector<hsize_t>{3, n, 2}));
  EXPECT_TRUE(has_type(f.id, "/fields/traction", H5T_IEEE_F64LE));
  EXPECT_EQ(string_attribute(f.id, "/fields/traction", "units"), "Pa");
  const auto t = read_f64(f.id, "/fields/traction");
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 2 * n; ++i) EXPECT_EQ(t[k * 2 * n + i], traction(n, k)[i]);
  EXPECT_EQ(dims(f.id, "/fields/state"), (std::vector<hsize_t>{3, n}));
  EXPECT_TRUE(has_type(f.id, "/fields/state", H5T_STD_I8LE));
  const auto s = read<std::int8_t>(f.id, "/fields/state", H5T_NATIVE_INT8);
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < n; ++i) EXPECT_EQ(s[k * n + i], state(n, k)[i]);
}

TEST_F(Hdf5, SetAttributeAfterConstructionReplacesAndPersists) {
  const fs::path path = dir_ / "attr.h5";
  Hdf5Recorder rec(path.string(), columns(), small_grid(2), {}, {{"solver", "first"}});
  rec.append(row(0), nullptr, nullptr);
  rec.set_attribute("solver", "second");
  rec.set_attribute("summary", "steps: 1\nstatus: ok\n");
  rec.set_attribute("config", big_config());
  rec.close();
  File f(path);
  EXPECT_EQ(string_attribute(f.id, "/", "solver"), "second");
  EXPECT_EQ(string_attribute(f.id, "/", "summary"), "steps: 1\nstatus: ok\n");
  EXPECT_EQ(string_attribute(f.id, "/", "config"), big_config());
}

TEST_F(Hdf5, CloseIsIdempotentAndUseAfterCloseThrows) {
  const fs::path path = dir_ / "close.h5";
  Hdf5Recorder rec(path.string(), columns(), small_grid(2), {}, {});
  rec.append(row(0), nullptr, nullptr);
  rec.close();
  EXPECT_NO_THROW(rec.close());
  EXPECT_THROW(rec.append(row(1), nullptr, nullptr), std::runtime_error);
  EXPECT_THROW(rec.set_attribute("a", "b"), std::runtime_error);
  File f(path);
  EXPECT_EQ(dims(f.id, "/series/M"), std::vector<hsize_t>{1});
}

TEST_F(Hdf5, BadAppendThrowsAndLeavesSeriesEquallyLong) {
  const int n = 3;
  const fs::path path = dir_ / "bad.h5";
  Hdf5Recorder rec(path.string(), columns(), small_grid(n), {true, true}, {});
  const Eigen::VectorXd t = traction(n, 0);
  const Eigen::VectorXi s = state(n, 0);
  const Eigen::VectorXd short_t(2 * n - 1);
  rec.append(row(0), &t, &s);
  auto bad_int = row(1);
  bad_int[0] = kNaN;
  EXPECT_THROW(rec.append(std::vector<double>(3, 1.0), &t, &s), std::runtime_error);
  EXPECT_THROW(rec.append(bad_int, &t, &s), std::runtime_error);
  EXPECT_THROW(rec.append(row(1), nullptr, &s), std::runtime_error);
  EXPECT_THROW(rec.append(row(1), &short_t, &s), std::runtime_error);
  EXPECT_THROW(rec.append(row(1), &t, nullptr), std::runtime_error);
  rec.append(row(1), &t, &s);
  rec.close();
  File f(path);
  for (const Column& c : columns())
    EXPECT_EQ(dims(f.id, "/series/" + c.name), std::vector<hsize_t>{2}) << c.name;
  EXPECT_EQ(dims(f.id, "/fields/traction")[0], 2u);
  EXPECT_EQ(dims(f.id, "/fields/state")[0], 2u);
}

TEST_F(Hdf5, CreatesParentFolderAndTruncatesExistingFile) {
  const fs::path path = dir_ / "a" / "b" / "run.h5";
  {
    Hdf5Recorder rec(path.string(), columns(), small_grid(2), {}, {{"old", "yes"}});
    for (int k = 0; k < 3; ++k) rec.append(row(k), nullptr, nullptr);
  }  // the destructor closes
  {
    Hdf5Recorder rec(path.string(), columns(), small_grid(2), {}, {});
    rec.append(row(0), nullptr, nullptr);
  }
  File f(path);
  ASSERT_GE(f.id, 0);
  EXPECT_EQ(dims(f.id, "/series/step"), std::vector<hsize_t>{1});
  EXPECT_EQ(H5Aexists(f.id, "old"), 0);
}

TEST_F(Hdf5, UnwritablePathThrowsNamingThePath) {
  const auto expect_cannot_write = [](const std::string& path) {
    try {
      Hdf5Recorder rec(path, columns(), small_grid(2), {}, {});
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("cannot write " + path + ": ", 0), 0u) << e.what();
    }
  };
  expect_cannot_write("/proc/nonexistent/x.h5");
  expect_cannot_write(dir_.string());  // a folder, not a file
}

// The crash-safety property: a writer that ends without closing (plain _exit, or SIGKILL)
// leaves a file that opens normally and holds every appended step.
class Hdf5Killed : public TempDir, public ::testing::WithParamInterface<bool> {};

TEST_P(Hdf5Killed, FileWithoutCloseHoldsEveryStep) {
  const bool sigkill = GetParam();
  const int n = 6;
  const fs::path path = dir_ / "killed.h5";
  const int status = in_child([&] {
    auto* rec = new Hdf5Recorder(path.string(), columns(), small_grid(n), {true, true},
                                 kAttributes);
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd t = traction(n, k);
      const Eigen::VectorXi s = state(n, k);
      rec->append(row(k), &t, &s);
    }
    if (sigkill) raise(SIGKILL);
    _exit(0);
  });
  if (sigkill) {
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  } else {
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  File f(path);
  ASSERT_GE(f.id, 0) << "a file left by a killed writer must open";
  const auto cols = columns();
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const std::string p = "/series/" + cols[c].name;
    ASSERT_EQ(dims(f.id, p), std::vector<hsize_t>{3}) << p;
    if (!cols[c].integer) {
      const auto v = read_f64(f.id, p);
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(same(v[k], row(k)[c])) << p;
    }
  }
  EXPECT_EQ(read_i64(f.id, "/series/step"), (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(dims(f.id, "/fields/traction"), (std::vector<hsize_t>{3, n, 2}));
  const auto t = read_f64(f.id, "/fields/traction");
  for (int i = 0; i < 2 * n; ++i) EXPECT_EQ(t[2 * 2 * n + i], traction(n, 2)[i]);
  EXPECT_EQ(dims(f.id, "/fields/state"), (std::vector<hsize_t>{3, n}));
  EXPECT_EQ(string_attribute(f.id, "/", "config"), kAttributes[0].second);
}

// SIGTERM (like SIGINT) sent while steps are being appended waits for the step in progress:
// the file is then exactly as after the last whole step, with every series equally long.
TEST_F(Hdf5, StopSignalDuringAppendsLeavesAWholeNumberOfSteps) {
  const int n = 200;
  for (int trial = 0; trial < 5; ++trial) {
    const fs::path path = dir_ / ("stopped" + std::to_string(trial) + ".h5");
    int ready[2];
    ASSERT_EQ(pipe(ready), 0);
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
      alarm(60);  // never outlive a parent that failed to stop us
      ::close(ready[0]);
      try {
        Hdf5Recorder rec(path.string(), columns(), small_grid(n), {true, true}, {});
        for (int k = 0;; ++k) {
          const Eigen::VectorXd t = traction(n, k);
          const Eigen::VectorXi s = state(n, k);
          rec.append(row(k), &t, &s);
          if (k == 0 && ::write(ready[1], "x", 1) != 1) _exit(5);
        }
      } catch (...) {
        _exit(3);
      }
    }
    ::close(ready[1]);
    char byte = 0;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    ::close(ready[0]);
    usleep(static_cast<useconds_t>(1500 * trial + 300));
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;

    File f(path);
    ASSERT_GE(f.id, 0);
    const hsize_t steps = dims(f.id, "/series/step").at(0);
    ASSERT_GE(steps, 1u);
    for (const Column& c : columns())
      EXPECT_EQ(dims(f.id, "/series/" + c.name), std::vector<hsize_t>{steps}) << c.name;
    EXPECT_EQ(dims(f.id, "/fields/traction"), (std::vector<hsize_t>{steps, n, 2}));
    EXPECT_EQ(dims(f.id, "/fields/state"), (std::vector<hsize_t>{steps, n}));
    const auto step = read_i64(f.id, "/series/step");
    for (hsize_t k = 0; k < steps; ++k) ASSERT_EQ(step[k], static_cast<std::int64_t>(k));
    const auto t = read_f64(f.id, "/fields/traction");
    const Eigen::VectorXd last = traction(n, static_cast<int>(steps) - 1);
    for (int i = 0; i < 2 * n; ++i) ASSERT_EQ(t[(steps - 1) * 2 * n + i], last[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(ExitOrSigkill, Hdf5Killed, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "sigkill" : "exit"; });

// ---- CSV ----

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

TEST_F(Csv, HeaderAndRowsRoundTripAtFullPrecision) {
  const fs::path path = dir_ / "sub" / "run.csv";
  {
    CsvRecorder rec(path.string(), columns());
    for (int k = 0; k < 3; ++k) rec.append(row(k));
    rec.close();
    EXPECT_NO_THROW(rec.close());
    EXPECT_THROW(rec.append(row(0)), std::runtime_error);
  }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "step,segment,M,twist,xc,residual,iterations");
  const auto cols = columns();
  for (int k = 0; k < 3; ++k) {
    const auto cells = split(lines[k + 1]);
    ASSERT_EQ(cells.size(), cols.size()) << lines[k + 1];
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const double expected = row(k)[c];
      if (cols[c].integer) {
        EXPECT_EQ(cells[c].find_first_not_of("-0123456789"), std::string::npos) << cells[c];
        EXPECT_EQ(std::stoll(cells[c]), static_cast<long long>(expected));
      } else {
        if (std::isnan(expected)) {
          EXPECT_EQ(cells[c], "nan");
        }
        EXPECT_TRUE(same(std::strtod(cells[c].c_str(), nullptr), expected))
            << cols[c].name << " row " << k << ": " << cells[c];
      }
    }
  }
  EXPECT_EQ(split(lines[3])[6], "1000000000002");
}

TEST_F(Csv, BadRowThrows) {
  CsvRecorder rec((dir_ / "bad.csv").string(), columns());
  EXPECT_THROW(rec.append({1.0, 2.0}), std::runtime_error);
  auto bad = row(0);
  bad[6] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(rec.append(bad), std::runtime_error);
}

TEST_F(Csv, UnwritablePathThrowsNamingThePath) {
  for (const std::string& path : {std::string("/proc/nonexistent/x.csv"), dir_.string()}) {
    try {
      CsvRecorder rec(path, columns());
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("cannot write " + path + ": ", 0), 0u) << e.what();
    }
  }
}

TEST_F(Csv, KilledWriterLeavesEveryFinishedLine) {
  const fs::path path = dir_ / "killed.csv";
  const int status = in_child([&] {
    auto* rec = new CsvRecorder(path.string(), columns());
    for (int k = 0; k < 2; ++k) rec->append(row(k));
    raise(SIGKILL);
  });
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(split(lines[2]).size(), columns().size());
}

// ---- h5py ----

// The first interpreter that imports h5py (Debian's h5py lives with /usr/bin/python3, which a
// python3 earlier on PATH may shadow); empty when there is none.
std::string python_with_h5py() {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    const std::string cmd = std::string(python) + " -c 'import h5py' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return python;
  }
  return {};
}

TEST_F(H5py, ReadsSeriesAndAttributesAsStr) {
  const std::string python = python_with_h5py();
  if (python.empty()) GTEST_SKIP() << "python3 with h5py not found";
  const int n = 4;
  const fs::path closed = dir_ / "closed.h5", killed = dir_ / "killed.h5";
  const auto write = [&](const fs::path& path) {
    auto* rec = new Hdf5Recorder(path.string(), columns(), small_grid(n), {true, true},
                                 kAttributes);
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd t = traction(n, k);
      const Eigen::VectorXi s = state(n, k);
      rec->append(row(k), &t, &s);
    }
    return rec;
  };
  {
    std::unique_ptr<Hdf5Recorder> rec(write(closed));
    rec->set_attribute("summary", "steps: 3");
  }
  const int status = in_child([&] {
    write(killed);
    raise(SIGKILL);
  });
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  {
    std::ofstream(dir_ / "config.txt", std::ios::binary) << kAttributes[0].second;
  }
  const fs::path script = dir_ / "check.py";
  std::ofstream(script) << R"(import sys, h5py, numpy as np
closed, killed, config = sys.argv[1:4]
expected = open(config, encoding="utf-8", newline="").read()
for name in (closed, killed):
    with h5py.File(name, "r") as f:
        for key in ("config", "version", "solver", "units"):
            assert isinstance(f.attrs[key], str), (name, key, type(f.attrs[key]))
        assert f.attrs["config"] == expected
        assert f["series/step"].dtype == np.int64
        assert list(f["series/step"][:]) == [0, 1, 2], f["series/step"][:]
        assert f["series/M"].dtype == np.float64 and f["series/M"].shape == (3,)
        assert np.isnan(f["series/xc"][0])
        assert f["fields/traction"].shape == (3, 4, 2)
        assert f["fields/state"].dtype == np.int8
        assert f["grid/region"].dtype == np.int32
with h5py.File(closed, "r") as f:
    assert f.attrs["summary"] == "steps: 3"
print("h5py ok")
)";
  const std::string cmd = python + " " + script.string() + " " + closed.string() + " " +
                          killed.string() + " " + (dir_ / "config.txt").string() + " 2>&1";
  const torslip::testing::CommandResult py = torslip::testing::capture(cmd);
  const std::string& out = py.output;
  EXPECT_EQ(py.status, 0) << out;
  EXPECT_NE(out.find("h5py ok"), std::string::npos) << out;
}

}  // namespace
