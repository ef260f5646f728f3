// The progress line: on a redirected stderr a line every TORSLIP_PROGRESS_INTERVAL seconds for a
// run longer than that, none for a shorter run or with --quiet; on a terminal one line rewritten in
// place and cleared before the log goes on. ProgressLine itself, on fixed times. A wear run's line
// counts the steps it solves and the cycle it reached, not its jumped cycles as steps.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "torslip/run/progress.hpp"

namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) { return torslip::testing::temp_dir("run_report_progress", name); }

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct RunResult {
  int status = -1;
  std::string out, err;
};

// `[ENV] torslip run CONFIG ARGS` with stdout and stderr redirected to files.
RunResult run(const fs::path& d, const std::string& env, const std::string& config,
              const std::string& args = "") {
  const std::string cmd = env + " " + TORSLIP_BINARY + " run " + std::string(TORSLIP_SOURCE_DIR) + "/" +
                          config + " -o " + (d / "out.h5").string() + " --csv " + (d / "out.csv").string() +
                          " " + args + " >" + (d / "stdout").string() + " 2>" + (d / "stderr").string();
  RunResult r;
  r.status = torslip::testing::capture(cmd).status;
  r.out = read_text(d / "stdout");
  r.err = read_text(d / "stderr");
  return r;
}

const std::regex kLine(
    R"(\d+ of 160 steps done, segment [0-2] \(of 0-2\), [0-9.]+ s elapsed(, about [0-9.]+ s left)?)");

}  // namespace

// configs/twist_controlled.yaml: 160 steps in three segments, well over 0.01 s.
TEST(Progress, RedirectedStderrGetsALineEveryInterval) {
  const fs::path d = temp_dir("lines");
  const RunResult r = run(d, "TORSLIP_PROGRESS_INTERVAL=0.01", "configs/twist_controlled.yaml");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> ls = lines(r.err);
  ASSERT_GE(ls.size(), 2u) << r.err;
  for (const std::string& l : ls) EXPECT_TRUE(std::regex_match(l, kLine)) << l;
  EXPECT_EQ(ls.back().rfind("160 of 160 steps done, segment 2 (of 0-2), ", 0), 0u) << ls.back();
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no carriage returns in a file";
  EXPECT_EQ(r.out.find("steps done"), std::string::npos) << "progress goes to stderr, not the log";
  EXPECT_NE(r.out.find("wrote "), std::string::npos) << r.out;
  std::printf("[progress] %zu lines at 0.01 s, the last: %s\n", ls.size(), ls.back().c_str());
}

TEST(Progress, QuietPrintsNothing) {
  const fs::path d = temp_dir("quiet");
  const RunResult r = run(d, "TORSLIP_PROGRESS_INTERVAL=0", "configs/twist_controlled.yaml", "--quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "");
}

// configs/lubkin_axisym.yaml runs in a few hundredths of a second: within the default 5 s.
TEST(Progress, ShortRunPrintsNoProgress) {
  const fs::path d = temp_dir("short");
  const RunResult r = run(d, "", "configs/lubkin_axisym.yaml");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("wrote "), std::string::npos);
}

TEST(Progress, BadIntervalIsBadInput) {
  const fs::path d = temp_dir("bad");
  for (const char* v : {"x", "-1", "1s", "nan", "inf"}) {
    SCOPED_TRACE(v);
    const RunResult r =
        run(d, std::string("TORSLIP_PROGRESS_INTERVAL='") + v + "'", "configs/lubkin_axisym.yaml");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("TORSLIP_PROGRESS_INTERVAL: expected seconds >= 0"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "out.csv"));
  }
}

TEST(Progress, EmptyIntervalMeansTheDefault) {
  const fs::path d = temp_dir("empty");
  const RunResult r = run(d, "TORSLIP_PROGRESS_INTERVAL=", "configs/lubkin_axisym.yaml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(ProgressLine, RedirectedEveryIntervalAndTheLastStep) {
  std::ostringstream out;
  torslip::ProgressLine p(out, false, 10, 2, 1.0);
  p.update(1, 0, 0.5);
  EXPECT_EQ(out.str(), "") << "within the first interval";
  p.update(2, 0, 1.2);
  EXPECT_EQ(out.str(), "2 of 10 steps done, segment 0 (of 0-1), 1.2 s elapsed, about 4.8 s left\n");
  p.update(3, 1, 1.5);
  EXPECT_EQ(lines(out.str()).size(), 1u) << "within the interval since the last line";
  p.update(9, 1, 2.3);
  p.update(10, 1, 2.4);
  p.clear();
  EXPECT_EQ(lines(out.str()).back(), "10 of 10 steps done, segment 1 (of 0-1), 2.4 s elapsed");
  EXPECT_EQ(lines(out.str()).size(), 3u);
}

TEST(ProgressLine, ShortRunWritesNothingWhenRedirected) {
  std::ostringstream out;
  torslip::ProgressLine p(out, false, 3, 1);
  for (std::size_t i = 1; i <= 3; ++i) p.update(i, 0, 0.1 * static_cast<double>(i));
  p.clear();
  EXPECT_EQ(out.str(), "");
}

TEST(ProgressLine, TerminalRewritesInPlaceAndClears) {
  std::ostringstream out;
  torslip::ProgressLine p(out, true, 100, 1);
  p.update(1, 0, 0.0);
  EXPECT_EQ(out.str(), "\r1 of 100 steps done, segment 0, 0.0 s elapsed, about 0.0 s left\x1b[K");
  p.update(2, 0, 0.05);
  EXPECT_EQ(out.str().find("2 of 100"), std::string::npos) << "at most ten redraws a second";
  p.update(3, 0, 75.0);
  EXPECT_NE(
      out.str().find("\r3 of 100 steps done, segment 0, 1 min 15 s elapsed, about 40 min 25 s left\x1b[K"),
      std::string::npos)
      << out.str();
  const std::size_t before = out.str().size();
  p.clear();
  EXPECT_EQ(out.str().substr(before), "\r\x1b[K");
  p.clear();
  EXPECT_EQ(out.str().size(), before + 4) << "nothing to clear the second time";
  EXPECT_EQ(out.str().find('\n'), std::string::npos);
}

TEST(ProgressLine, WearRunCountsSteppedWorkAndTheCycle) {
  std::ostringstream out;
  torslip::ProgressLine p(out, false, 0, 1, 1.0);
  p.update(5, 40, 100, 3000, 0, 1.2);
  EXPECT_EQ(out.str(),
            "5 steps done, about 40 to go, cycle 100 of 3000, segment 0, 1.2 s elapsed, about 9.6 s left\n");
  p.update(45, 0, 3000, 3000, 0, 1.3);
  EXPECT_EQ(lines(out.str()).back(), "45 steps done, cycle 3000 of 3000, segment 0, 1.3 s elapsed")
      << "the last step is written within the interval";
}

namespace {

// A ball twisted by a moment cycle in partial slip (40 cycles with wear, 8 steps a cycle), then
// loaded beyond the largest moment it carries: gross slip after the cycles, exit 3.
const char* kWearScene =
    "bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - {E: 210.0e9, nu: 0.3}\nfriction: 0.4\n"
    "contact:\n  profile:\n    body1: {sphere: {R: 0.01}}\n    body2: {flat: {}}\n    P: 300.0\n"
    "    window: {size: [1.2e-3, 1.2e-3]}\n"
    "grid: {n: 16}\nhistory:\n  control: moment\n  segments:\n"
    "    - cycle: {amplitude: 0.008, cycles: 1, steps_per_cycle: 8}\n"
    "    - ramp: {to: 0.03, steps: 3}\n"
    "solver: {method: cone, tolerance: 1.0e-10}\n"
    "wear: {law: energy, coefficient: 2.0e-12, cycles: 40}\n";

}  // namespace

// Every step's line (interval 0) counts the steps solved, 1 to K, the steps still to solve as
// estimated (never more than the 8 x 40 + 3 that stepping every cycle would take) and the cycle
// reached; the stop message says K steps were kept and the cycle they reached, not K of 323.
TEST(Progress, WearRunCountsSteppedWorkAndTheCycle) {
  const fs::path d = temp_dir("wear");
  torslip::testing::write_file(d / "wear.yaml", kWearScene);
  const std::string cmd = "TORSLIP_PROGRESS_INTERVAL=0 " + std::string(TORSLIP_BINARY) + " run " +
                          (d / "wear.yaml").string() + " -o " + (d / "out.h5").string() + " --csv " +
                          (d / "out.csv").string() + " >" + (d / "stdout").string() + " 2>" +
                          (d / "stderr").string();
  ASSERT_EQ(torslip::testing::capture(cmd).status, 3) << read_text(d / "stderr");
  const std::regex line(
      R"((\d+) steps done(, about (\d+) to go)?, cycle (\d+) of 40, segment [01] \(of 0-1\), .*)");
  std::size_t done = 0;
  long long cycle = 0;
  for (const std::string& l : lines(read_text(d / "stderr"))) {
    std::smatch m;
    if (!std::regex_match(l, m, line)) continue;
    ++done;
    EXPECT_EQ(std::stoul(m[1]), done) << l;
    const std::size_t left = m[3].matched ? std::stoul(m[3]) : 0;
    EXPECT_LE(done + left, 8u * 40u + 3u) << l;
    EXPECT_GE(std::stoll(m[4]), cycle) << l;
    cycle = std::stoll(m[4]);
  }
  EXPECT_EQ(cycle, 40);
  ASSERT_GT(done, 8u);
  EXPECT_LT(done, 8u * 40u) << "cycles were jumped over";
  const std::string kept = "kept " + std::to_string(done) + " solved steps, to cycle 40 of 40, in ";
  EXPECT_NE(read_text(d / "stderr").find(kept), std::string::npos) << read_text(d / "stderr");
}
