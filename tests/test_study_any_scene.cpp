// `torslip study` on scenes without a closed form under moment control: the Richardson limit of a
// solver's finest grids (and the extrapolation itself), twist control, and the command-line checks
// that come before the first run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "study.hpp"
#include "torslip/input/scene.hpp"

namespace fs = std::filesystem;
using torslip::richardson_limit;

namespace {

using Result = torslip::testing::CommandResult;

// The built program with a shell command line, stdout and stderr together.
Result run(const std::string& args) {
  return torslip::testing::capture(std::string(TORSLIP_BINARY) + " " + args + " 2>&1");
}

fs::path temp_dir(const std::string& name) { return torslip::testing::temp_dir("study_any", name); }

std::string source(const std::string& rel) { return std::string(TORSLIP_SOURCE_DIR) + "/" + rel; }

// A study table: one map from column to cell per row (the cells hold no commas but the failure's).
std::vector<std::map<std::string, std::string>> read_table(const fs::path& csv) {
  auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
  };
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < head.size() && i < cells.size(); ++i) row[head[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

double number(const std::map<std::string, std::string>& row, const std::string& column) {
  const auto it = row.find(column);
  if (it == row.end() || it->second.empty()) return std::nan("");
  return std::stod(it->second);
}

// Every row's `column` is a number and falls from one grid to the next (the rows come coarse to fine).
void expect_shrinking(const std::vector<std::map<std::string, std::string>>& rows,
                      const std::string& column) {
  ASSERT_GE(rows.size(), 3u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double e = number(rows[i], column);
    ASSERT_TRUE(std::isfinite(e)) << column << " of n = " << rows[i].at("grid_n");
    if (i > 0) {
      EXPECT_LT(e, number(rows[i - 1], column)) << column << " at n = " << rows[i].at("grid_n");
    }
  }
}

}  // namespace

// v(h) = L + C h^p on three grids: the limit and the order come back, for refinement by a
// constant ratio and by unequal ratios, from above and from below.
TEST(RichardsonLimit, RecoversTheLimitAndOrderOfASyntheticSequence) {
  struct Case {
    std::array<double, 3> h;
    double L, C, p;
  };
  const Case cases[] = {{{0.1, 0.05, 0.025}, 1.0, 0.5, 2.0},
                        {{1.0 / 8, 1.0 / 12, 1.0 / 16}, 5.2e-5, 3.0e-5, 1.5},
                        {{1.0 / 48, 1.0 / 64, 1.0 / 96}, -2.0, -4.0, 1.0},
                        {{0.2, 0.1, 0.04}, 73.5, -120.0, 0.7}};
  for (const Case& c : cases) {
    std::array<double, 3> v{};
    for (int i = 0; i < 3; ++i) v[i] = c.L + c.C * std::pow(c.h[i], c.p);
    const auto limit = richardson_limit(c.h, v);
    ASSERT_TRUE(limit.has_value()) << "p = " << c.p;
    EXPECT_NEAR(limit->order, c.p, 1e-9 * c.p);
    EXPECT_NEAR(limit->value, c.L, 1e-9 * std::abs(c.L));
  }
}

// No limit where the three values do not converge monotonically, or converge with an order
// outside [0.1, 8].
TEST(RichardsonLimit, RefusesSequencesWithoutAnOrder) {
  EXPECT_FALSE(richardson_limit({0.1, 0.05, 0.025}, {1.0, 1.2, 1.1}).has_value());  // oscillates
  EXPECT_FALSE(richardson_limit({0.1, 0.05, 0.025}, {1.0, 1.0, 1.0}).has_value());  // no differences
  std::array<double, 3> v{};
  const std::array<double, 3> h = {0.1, 0.05, 0.025};
  for (int i = 0; i < 3; ++i) v[i] = 1.0 + std::pow(h[i], 10.0);
  EXPECT_FALSE(richardson_limit(h, v).has_value());  // order 10
  // Diverging: the finer differences are larger than the coarser.
  EXPECT_FALSE(richardson_limit(h, {1.0, 1.1, 1.3}).has_value());
}

// The seed paper's two squares have no closed form: the table measures the final twist against
// the Richardson limit of the three finest grids, says so, and its error falls with the grid.
TEST(StudyAnyScene, TwoSquaresAgainstTheRichardsonLimit) {
  const fs::path d = temp_dir("squares");
  const fs::path csv = d / "squares.csv";
  const Result r = run("study " + source("configs/paper/two_squares.yaml") + " --grids 8,12,16,24,32 -o " +
                       csv.string() + " --plot-dir " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("Richardson"), std::string::npos) << r.output;
  const auto rows = read_table(csv);
  ASSERT_EQ(rows.size(), 5u);
  const double limit = number(rows[0], "reference_value");
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("quantity"), "twist");
    EXPECT_EQ(row.at("reference"), "richardson");
    EXPECT_EQ(number(row, "reference_value"), limit);
    EXPECT_GT(number(row, "reference_order"), 0.1);
    EXPECT_EQ(row.at("failure"), "\"\"");
  }
  // The twist at 87 N*m falls as the grid is refined: the limit lies below the finest grid's.
  EXPECT_GT(limit, 5.0e-5);
  EXPECT_LT(limit, number(rows.back(), "final_value"));
  expect_shrinking(rows, "error_final");
  expect_shrinking(rows, "error_max");
  // The plot of the new column, where the plot script's interpreter has matplotlib.
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(d / "squares_error_vs_time.png")) << r.output;
  }
  fs::remove_all(d);
}

// Cycles give the dissipation over the last one its own Richardson limit and error.
TEST(StudyAnyScene, DissipationOfTheLastCycle) {
  const fs::path d = temp_dir("cycles");
  const fs::path csv = d / "cycles.csv";
  const Result r = run("study " + source("configs/two_regions_oscillation.yaml") + " --grids 8,16,24,32 -o " +
                       csv.string() + " --no-plot");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rows = read_table(csv);
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    EXPECT_GT(number(row, "dissipation_reference"), 0.0);
    EXPECT_GT(number(row, "dissipation_order"), 0.1);
  }
  expect_shrinking(rows, "dissipation_error");
  expect_shrinking(rows, "error_final");
  fs::remove_all(d);
}

// Twist control of the Hertz pair: the closed form applies (Masing's rule on the twist history),
// so the table measures the moment against it; its final value is the one scripts/plot.py's own
// reference gives (0.523007795836644 N*m after the history's three ramps).
TEST(StudyAnyScene, TwistControlledHertzPairAgainstTheClosedForm) {
  const fs::path d = temp_dir("twist_hertz");
  const fs::path csv = d / "twist.csv";
  const Result r = run("study " + source("configs/twist_controlled.yaml") + " --grids 8,12,16 -o " +
                       csv.string() + " --no-plot");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rows = read_table(csv);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("quantity"), "moment");
    EXPECT_EQ(row.at("reference"), "closed form");
    EXPECT_TRUE(row.at("reference_order").empty());
    EXPECT_NEAR(number(row, "reference_value"), 0.523007795836644, 1e-6);
  }
  expect_shrinking(rows, "error_final");
  expect_shrinking(rows, "error_max");
  fs::remove_all(d);
}

// Twist control of a contact without a closed form: the moment against the Richardson limit.
TEST(StudyAnyScene, TwistControlledSquaresAgainstTheRichardsonLimit) {
  const fs::path d = temp_dir("twist_squares");
  std::ifstream in(source("configs/paper/two_squares.yaml"));
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string moment_history =
      "  control: moment\n  segments:\n    - table: {values: [33, 44, 55, 66, 77, 87]}\n";
  ASSERT_NE(yaml.find(moment_history), std::string::npos);
  yaml.replace(yaml.find(moment_history), moment_history.size(),
               "  control: twist\n  segments:\n    - ramp: {to: 4.0e-5, steps: 4}\n");
  yaml.replace(yaml.find("method: paper-lp"), 16, "method: cone");
  const std::string scene = torslip::testing::write_file(d / "squares_twist.yaml", yaml);
  const fs::path csv = d / "squares_twist.csv";
  const Result r = run("study " + scene + " --grids 8,16,24,32 -o " + csv.string() + " --no-plot");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rows = read_table(csv);
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("quantity"), "moment");
    EXPECT_EQ(row.at("reference"), "richardson");
  }
  // About 73 N*m at 4e-5 rad (87 N*m twist the pair by 5.2e-5 rad under moment control).
  EXPECT_NEAR(number(rows[0], "reference_value"), 73.0, 2.0);
  expect_shrinking(rows, "error_final");
  fs::remove_all(d);
}

// Bad command-line values: exit 1, a message that names the option, and nothing run or written.
TEST(StudyAnyScene, BadOptionsAreRefusedBeforeAnyRun) {
  const fs::path d = temp_dir("bad");
  const fs::path csv = d / "bad.csv";
  const std::string scene = source("configs/paper/two_squares.yaml");
  const std::pair<std::string, std::string> cases[] = {
      {"--grids 1", "option --grids: '1' is not a grid size (a whole number of at least 2)"},
      {"--grids 8,abc,16", "option --grids: 'abc' is not a grid size"},
      {"--grids 8,16,1.5", "option --grids: '1.5' is not a grid size"},
      {"--grids 8,0,16", "option --grids: '0' is not a grid size"},
      {"--grids 8,16,8", "option --grids: 8 is given twice"},
      {"--grids 8,16,5000", "option --grids: '5000' is not a grid size"},
      {"--grids 8,16", "option --grids: the scene has no closed-form solution"},
      {"--solvers cone,simplex", "option --solvers: 'simplex' is not a solver"},
      {"--solvers axisym", "option --solvers: axisym solves one circle"},
      {"--repeat 0", "option --repeat: '0' is not a number of runs"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = run("study " + scene + " " + args + " -o " + csv.string() + " --plot-dir " + d.string());
    EXPECT_EQ(r.status, 1) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("torslip study: " + message), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(r.output.find(" n = "), std::string::npos) << args << ": a row ran\n" << r.output;
    EXPECT_TRUE(fs::is_empty(d)) << args << ": a file was written";
  }
  // The command line is checked before the scene is read: a bad grid on a missing scene names --grids.
  const Result missing = run("study " + (d / "none.yaml").string() + " --grids 1");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.output.find("option --grids"), std::string::npos) << missing.output;
  fs::remove_all(d);
}

// The library's entry point applies the same rules to options a caller fills in.
TEST(StudyAnyScene, RunStudyChecksItsOptions) {
  const torslip::SceneConfig scene = torslip::load_scene(source("configs/lubkin.yaml"));
  torslip::StudyOptions opt;
  opt.grids = {8, 1};
  std::ostringstream log, err;
  EXPECT_EQ(torslip::run_study(scene, opt, log, err), torslip::exit_bad_input);
  EXPECT_NE(err.str().find("option --grids: '1'"), std::string::npos) << err.str();
  EXPECT_TRUE(log.str().empty()) << log.str();
  EXPECT_EQ(torslip::parse_study_grids(" 8, 12,16 "), (std::vector<int>{8, 12, 16}));
  EXPECT_THROW(torslip::parse_study_repeat("-1"), torslip::StudyOptionError);
  EXPECT_EQ(torslip::parse_study_repeat("3"), 3);
}

// A history driven by Fx alone is studied through dx against Cattaneo and Mindlin's closed form
// (exact for ν = 0), Masing's rule on the reversal: the final error falls at about second order
// and every error is that of the grid, below 3 % at 12 across.
TEST(StudyAnyScene, CattaneoMindlinRampAgainstTheClosedForm) {
  const fs::path d = temp_dir("cattaneo");
  const fs::path csv = d / "cattaneo.csv";
  const Result r = run("study " + source("configs/validation/cattaneo_mindlin.yaml") +
                       " --grids 12,24,48 -o " + csv.string() + " --no-plot");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("closed form of Cattaneo and Mindlin"), std::string::npos) << r.output;
  const auto rows = read_table(csv);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("quantity"), "dx");
    EXPECT_EQ(row.at("reference"), "closed form");
    EXPECT_LT(number(row, "error_max"), 0.03);
  }
  expect_shrinking(rows, "error_final");
  expect_shrinking(rows, "error_max");
  EXPECT_GT(std::log(number(rows[0], "error_final") / number(rows[2], "error_final")) / std::log(4.0), 1.5);
}
