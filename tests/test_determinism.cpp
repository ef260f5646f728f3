// Identical runs of a scene on one machine give identical series: the FFT plans come from the
// planner's wisdom cache (src/elastic/fft_wisdom.cpp), so every run transforms each lattice with
// the same algorithm, the first run (which measures and stores the plans) included.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_runner.hpp"

namespace torslip {
namespace {

// The CSV's text with the wall_time column cut from every row.
std::string without_wall_time(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream out;
  std::string line;
  int skip = -1;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string field;
    for (int j = 0; std::getline(fields, field, ','); ++j) {
      if (skip < 0 && field == "wall_time") skip = j;
      if (j != skip) out << field << ',';
    }
    out << '\n';
  }
  return out.str();
}

void expect_identical_runs(const std::string& scene) {
  namespace fs = std::filesystem;
  const fs::path dir = testing::temp_dir("determinism", fs::path(scene).stem().string());
  const std::string cache = (dir / "wisdom").string();
  std::string csv[3];
  for (int run = 0; run < 3; ++run) {
    csv[run] = (dir / ("r" + std::to_string(run) + ".csv")).string();
    const std::string cmd = "TORSLIP_FFTW_WISDOM=" + cache + " " + TORSLIP_BINARY + " run " +
                            std::string(TORSLIP_SOURCE_DIR) + "/" + scene + " -o " + (dir / "r.h5").string() +
                            " --csv " + csv[run] + " --quiet 2>&1";
    const auto r = testing::capture(cmd);
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const std::string first = without_wall_time(csv[0]);
  EXPECT_GT(first.size(), 100u);
  EXPECT_EQ(first, without_wall_time(csv[1])) << scene << ": the run that stored the plans and the next";
  EXPECT_EQ(first, without_wall_time(csv[2])) << scene;
  fs::remove_all(dir);
}

TEST(Determinism, LubkinRunsAreIdentical) { expect_identical_runs("configs/lubkin.yaml"); }
TEST(Determinism, DeresiewiczRunsAreIdentical) { expect_identical_runs("configs/deresiewicz.yaml"); }

}  // namespace
}  // namespace torslip
