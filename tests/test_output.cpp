// The HDF5 recorder: what it writes is read back through the HDF5 C API and through h5py where
// present; its errors name the path.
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
#include "hdf5_reading.hpp"
#include "recorder_fixture.hpp"
#include "torslip/output/recorders.hpp"

namespace fs = std::filesystem;
using torslip::Column;
using torslip::ContactGrid;
using torslip::CsvRecorder;
using torslip::FieldsRequest;
using torslip::Hdf5Recorder;
using namespace torslip::testing;

namespace {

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

  const std::vector<std::pair<std::string, const Eigen::VectorXd*>> doubles = {{"x", &grid.x},
                                                                               {"y", &grid.y},
                                                                               {"area", &grid.area},
                                                                               {"pressure", &grid.pressure},
                                                                               {"friction", &grid.friction},
                                                                               {"P", &grid.P}};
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
    auto* rec = new Hdf5Recorder(path.string(), columns(), small_grid(n), {true, true}, kAttributes);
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
  { std::ofstream(dir_ / "config.txt", std::ios::binary) << kAttributes[0].second; }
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
  const std::string cmd = python + " " + script.string() + " " + closed.string() + " " + killed.string() +
                          " " + (dir_ / "config.txt").string() + " 2>&1";
  const torslip::testing::CommandResult py = torslip::testing::capture(cmd);
  const std::string& out = py.output;
  EXPECT_EQ(py.status, 0) << out;
  EXPECT_NE(out.find("h5py ok"), std::string::npos) << out;
}

}  // namespace
