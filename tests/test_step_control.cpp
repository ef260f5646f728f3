// Step control: a step whose solve does not reach the tolerance is split; the series keeps the
// user's steps and records the sub-steps; past the bound the run stops with exit 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace fs = std::filesystem;

namespace {

int run(const std::string& args, std::string& output) {
  const torslip::testing::CommandResult r =
      torslip::testing::capture(std::string(TORSLIP_BINARY) + " " + args + " 2>&1");
  output = r.output;
  return r.status;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

std::string scene(int max_iterations, int max_bisections) {
  return "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
         "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: {n: 12}\n"
         "history:\n  control: moment\n  segments:\n    - ramp: {to: 0.45, steps: 3}\n"
         "solver: {method: cone, tolerance: 1.0e-10, max_iterations: " +
         std::to_string(max_iterations) + ", max_bisections: " + std::to_string(max_bisections) + "}\n";
}

}  // namespace

TEST(StepControl, AStepThatDoesNotConvergeIsSplitAndTheUsersStepsAreKept) {
  const fs::path d = fs::temp_directory_path() / ("torslip_steps_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "s.yaml") << scene(4, 8);
  std::string out;
  ASSERT_EQ(run("run " + (d / "s.yaml").string() + " -o " + (d / "s.h5").string() + " --csv " +
                    (d / "s.csv").string() + " --quiet",
                out),
            0)
      << out;
  const auto rows = read_csv(d / "s.csv");
  ASSERT_EQ(rows.size(), 4u);  // header + the user's three steps
  const auto& h = rows[0];
  const auto col = [&](const std::string& n) { return std::find(h.begin(), h.end(), n) - h.begin(); };
  int split = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_LE(std::stod(rows[i][col("residual")]), 1e-10);
    // The effort counts the failed attempts too: more iterations than sub-steps.
    EXPECT_GT(std::stoi(rows[i][col("iterations")]), std::stoi(rows[i][col("substeps")]));
    split += std::stoi(rows[i][col("substeps")]) > 1;
  }
  EXPECT_GT(split, 0) << "four Newton iterations cannot take these steps whole";
  EXPECT_NEAR(std::stod(rows[3][col("M")]), 0.45, 1e-9);
}

TEST(StepControl, PastTheBisectionBoundTheRunStopsWithExitTwoSayingWhereAndWhy) {
  const fs::path d = fs::temp_directory_path() / ("torslip_steps2_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "s.yaml") << scene(1, 0);
  std::string out;
  EXPECT_EQ(run("run " + (d / "s.yaml").string() + " -o " + (d / "s.h5").string() + " --csv " +
                    (d / "s.csv").string(),
                out),
            2)
      << out;
  EXPECT_NE(out.find("step 0"), std::string::npos) << out;
  EXPECT_NE(out.find("residual"), std::string::npos) << out;
  EXPECT_EQ(read_csv(d / "s.csv").size(), 1u);  // the header, no step finished
}
