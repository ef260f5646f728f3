// What survives a stop: an HDF5 writer killed without closing, or stopped by a signal in the
// middle of its appends, leaves every finished step readable (docs/OUTPUT.md, "What survives a stop").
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

class Hdf5Killed : public TempDir, public ::testing::WithParamInterface<bool> {};

TEST_P(Hdf5Killed, FileWithoutCloseHoldsEveryStep) {
  const bool sigkill = GetParam();
  const int n = 6;
  const fs::path path = dir_ / "killed.h5";
  const int status = in_child([&] {
    auto* rec = new Hdf5Recorder(path.string(), columns(), small_grid(n), {true, true}, kAttributes);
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

}  // namespace
