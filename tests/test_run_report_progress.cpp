// The progress line: on a redirected stderr a line every TORSLIP_PROGRESS_INTERVAL seconds for a
// run longer than that, none for a shorter run or with --quiet; on a terminal one line rewritten in
// place and cleared before the log goes on. ProgressLine itself, on fixed times.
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
