// Faults of the run's surroundings: SIGINT or SIGTERM during a run close the files cleanly with
// every finished step (exit 130); after SIGKILL the CSV holds every finished step as complete
// rows and the HDF5 file still opens (HDF5 C API here, h5py from Debian for the killed run).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "hdf5_reading.hpp"

namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) { return torslip::testing::temp_dir("faults", name); }

// A run long enough to be stopped half-way: the sphere pair on a 24-element grid (484 elements),
// 100 cycles of 80 steps.
std::string long_scene(const fs::path& d) {
  const fs::path p = d / "long.yaml";
  std::ofstream(p) << torslip::testing::spheres_text(
      24, "  control: moment\n  segments:\n    - cycle: {amplitude: 0.3, cycles: 100, steps_per_cycle: 80}\n",
      "output: {fields: [traction, state]}\n");
  return p.string();
}

struct Csv {
  int rows = 0;          // complete data rows (ending in a newline, every column present)
  bool partial = false;  // a last line without its newline
  int columns = 0;
};

Csv read_csv(const fs::path& p) {
  Csv c;
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::size_t start = 0;
  bool header = true;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) {
      c.partial = true;
      break;
    }
    const std::string line = text.substr(start, nl - start);
    const int commas = static_cast<int>(std::count(line.begin(), line.end(), ','));
    if (header) {
      c.columns = commas + 1;
      header = false;
    } else if (commas + 1 == c.columns) {
      ++c.rows;
    } else {
      c.partial = true;
    }
    start = nl + 1;
  }
  return c;
}

// Starts `torslip run` with its output in `d`, waits until the CSV holds `rows` data rows, sends
// `sig` and waits for the exit. Returns the wait status; `rows_at_signal` is the CSV's count then.
int run_and_signal(const fs::path& d, int sig, int rows, int& rows_at_signal, std::string& log) {
  const std::string scene = long_scene(d), h5 = (d / "out.h5").string(), csv = (d / "out.csv").string();
  const std::string log_path = (d / "log.txt").string();
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(TORSLIP_BINARY, TORSLIP_BINARY, "run", scene.c_str(), "-o", h5.c_str(), "--csv", csv.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  rows_at_signal = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    rows_at_signal = read_csv(csv).rows;
    if (rows_at_signal >= rows) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  std::ifstream in(log_path);
  std::stringstream ss;
  ss << in.rdbuf();
  log = ss.str();
  return status;
}

long series_length(const std::string& file, const std::string& name) {
  return torslip::testing::first_dimension(file, name);
}

void stop_cleanly(int sig, const char* name) {
  const fs::path d = temp_dir(name);
  int at_signal = 0;
  std::string log;
  const int st = run_and_signal(d, sig, 3, at_signal, log);
  ASSERT_GE(at_signal, 3) << "the run did not reach 3 steps: " << log;
  ASSERT_TRUE(WIFEXITED(st)) << "killed by signal " << (WIFSIGNALED(st) ? WTERMSIG(st) : 0) << ": " << log;
  EXPECT_EQ(WEXITSTATUS(st), 130) << log;
  EXPECT_NE(log.find("interrupted"), std::string::npos) << log;
  const Csv csv = read_csv(d / "out.csv");
  EXPECT_FALSE(csv.partial);
  EXPECT_GE(csv.rows, at_signal);
  EXPECT_LT(csv.rows, 8000) << "stopped half-way";
  // Closed cleanly: every series and field holds exactly the finished steps.
  const std::string h5 = (d / "out.h5").string();
  for (const char* s :
       {"/series/M", "/series/twist", "/series/residual", "/fields/traction", "/fields/state"})
    EXPECT_EQ(series_length(h5, s), csv.rows) << s;
  std::printf("[faults] %s after %d rows: exit %d, CSV %d complete rows, HDF5 /series/M %ld\n", name,
              at_signal, WEXITSTATUS(st), csv.rows, series_length(h5, "/series/M"));
}

}  // namespace

TEST(Faults, SigintClosesTheFilesWithEveryFinishedStep) { stop_cleanly(SIGINT, "sigint"); }

TEST(Faults, SigtermClosesTheFilesWithEveryFinishedStep) { stop_cleanly(SIGTERM, "sigterm"); }

TEST(Faults, SigkillLeavesCompleteRowsAndAReadableHdf5File) {
  const fs::path d = temp_dir("sigkill");
  int at_signal = 0;
  std::string log;
  const int st = run_and_signal(d, SIGKILL, 3, at_signal, log);
  ASSERT_GE(at_signal, 3) << log;
  ASSERT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL) << log;
  const Csv csv = read_csv(d / "out.csv");
  EXPECT_FALSE(csv.partial) << "each row is written and flushed whole";
  EXPECT_GE(csv.rows, at_signal);
  // h5py (Debian's python3-h5py, hence /usr/bin/python3) opens the killed file; the HDF5 file is
  // flushed before the CSV row of the same step, so it holds at least as many steps.
  const std::string h5 = (d / "out.h5").string();
  const std::string cmd =
      "/usr/bin/python3 -c \"import h5py, sys; f = h5py.File(sys.argv[1], 'r'); "
      "m = f['/series/M'][:]; t = f['/fields/traction']; k = min(len(m), t.shape[0]); "
      "print(len(m), t.shape[0], int((m[:k] == m[:k]).all()))\" " +
      h5 + " 2>&1";
  const torslip::testing::CommandResult py = torslip::testing::capture(cmd);
  const std::string& out = py.output;
  ASSERT_EQ(py.status, 0) << out;
  long n = -1, nt = -1, finite = -1;
  std::istringstream(out) >> n >> nt >> finite;
  // A kill inside an append (SIGKILL cannot be held off) may leave one dataset a step longer than
  // another (docs/OUTPUT.md: read the shortest length); every step before it is whole.
  const long whole = std::min(n, nt);
  EXPECT_GE(whole, csv.rows) << out;
  EXPECT_LE(std::max(n, nt), csv.rows + 1) << "at most the step being written when the kill came" << out;
  EXPECT_EQ(finite, 1) << "no NaN fill in the whole steps of /series/M: " << out;
  EXPECT_EQ(series_length(h5, "/series/M"), n);
  std::printf("[faults] SIGKILL after %d rows: CSV %d complete rows, h5py reads /series/M of %ld\n",
              at_signal, csv.rows, n);
}
