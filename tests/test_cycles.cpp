// Rainflow counting (ASTM E1049-85, 5.4.4) and the per-cycle table of `torslip cycles`.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "cli_runner.hpp"
#include "torslip/analysis/cycles.hpp"
#include "torslip/analysis/run_cycles.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/output/run_file.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/reference/scene_reference.hpp"

namespace torslip {
namespace {

// Counts by range: range -> total count.
std::map<double, double> histogram(const std::vector<RainflowRange>& ranges) {
  std::map<double, double> h;
  for (const RainflowRange& r : ranges) h[r.range] += r.count;
  return h;
}

TEST(Rainflow, TheStandardsExample) {
  // ASTM E1049-85, Fig. 6: the loads −2, 1, −3, 5, −1, 3, −4, 4, −2 count as ranges 3 (½ cycle),
  // 4 (1½), 6 (½), 8 (1) and 9 (½).
  const auto h = histogram(rainflow({-2, 1, -3, 5, -1, 3, -4, 4, -2}));
  const std::map<double, double> expected{{3, 0.5}, {4, 1.5}, {6, 0.5}, {8, 1.0}, {9, 0.5}};
  EXPECT_EQ(h, expected);
}

TEST(Rainflow, AHandCountedHistory) {
  // 0, 4, 1, 3, −2, 2: the inner reversal 1 → 3 closes as a full cycle when the load falls
  // through 1 again, 40 % of the way from 3 to −2; the rest are half cycles.
  const std::vector<double> x{0, 4, 1, 3, -2, 2};
  const auto r = rainflow(x);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].range, 2.0);
  EXPECT_EQ(r[0].count, 1.0);
  EXPECT_EQ(r[0].mean, 2.0);
  EXPECT_EQ(r[0].from, 2u);
  EXPECT_EQ(r[0].to, 3u);
  EXPECT_EQ(r[0].close, 4u);
  EXPECT_DOUBLE_EQ(r[0].close_fraction, 0.4);
  EXPECT_EQ(std::make_pair(r[1].range, r[1].count), std::make_pair(4.0, 0.5));
  EXPECT_EQ(std::make_pair(r[2].range, r[2].count), std::make_pair(6.0, 0.5));
  EXPECT_EQ(std::make_pair(r[3].range, r[3].count), std::make_pair(4.0, 0.5));
}

TEST(Rainflow, TurningPointsSkipRampsAndTakePlateausAtTheirStart) {
  const std::vector<double> x{0, 1, 2, 2, 2, 1, 0, 0, 1};
  EXPECT_EQ(turning_points(x), (std::vector<std::size_t>{0, 2, 6, 8}));
  EXPECT_TRUE(rainflow({1.0, 1.0, 1.0}).empty());
}

TEST(CycleTable, EnergyOfAFullCycleIsTwiceItsFirstBranch) {
  // Dissipation growing by 1 J per sample: the cycle 1 → 3 (samples 2 → 3) closes at sample 3.4;
  // its first branch dissipates 1 J, its return as much by Masing's rule: 2 J.
  LoopSeries s;
  s.drive = s.M = {0, 4, 1, 3, -2, 2};
  s.twist = {0, 2, 0.5, 1.5, -1, 1};
  s.dissipation = {0, 1, 2, 3, 4, 5};
  s.stick_fraction = {1, 0.5, 0.9, 0.8, 0.2, 0.6};
  const auto rows = cycle_table(s);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].energy, 2.0);
  EXPECT_DOUBLE_EQ(rows[0].stiffness, 2.0);
  EXPECT_EQ(rows[0].min_stick_fraction, 0.2);  // the loop reaches sample 4 before it closes
  EXPECT_EQ(rows[1].energy, 1.0);              // half cycle 0 → 4: samples 0 to 1
}

// The Deresiewicz loop scene (±M* = ±0.6 M_max, two triangle cycles) run by the program: every
// range of 2 M* dissipates, per cycle, the closed-form loop energy of Masing's rule within the
// scene's grid error (2 % at 24 elements across in docs/VALIDATION.md's study table).
TEST(CycleTable, DeresiewiczLoopEnergyAgainstMasing) {
  namespace fs = std::filesystem;
  const fs::path dir = testing::temp_dir("cycles", "deresiewicz");
  const std::string src = TORSLIP_SOURCE_DIR;
  const std::string scene_path = src + "/configs/validation/deresiewicz_loop.yaml";
  const std::string h5 = (dir / "r.h5").string(), csv = (dir / "c.csv").string();
  ASSERT_EQ(testing::capture(std::string(TORSLIP_BINARY) + " run " + scene_path + " -o " + h5 + " --csv " +
                             (dir / "r.csv").string() + " --quiet 2>&1")
                .status,
            0);
  const auto cli = testing::capture(std::string(TORSLIP_BINARY) + " cycles " + h5 + " -o " + csv + " 2>&1");
  ASSERT_EQ(cli.status, 0) << cli.output;
  EXPECT_TRUE(fs::exists(csv));

  const SceneConfig scene = load_scene(scene_path);
  const auto ref = scene_reference(scene);
  ASSERT_TRUE(ref.has_value());
  const double M_star = scene.history.segments[0].amplitude;
  const double W_ref = reference::cycle_dissipation(ref->virgin_twist, M_star);

  const LoopSeries s = loop_series(read_run_file(h5), false);
  int checked = 0;
  for (const CycleRow& r : cycle_table(s)) {
    if (std::abs(r.moment_range - 2 * M_star) > 1e-9 * M_star) continue;
    EXPECT_NEAR(r.energy / r.cycle.count, W_ref, 0.04 * W_ref);
    EXPECT_LT(r.min_stick_fraction, 1.0);
    ++checked;
  }
  EXPECT_EQ(checked, 3);  // three reversals of 2 M* in two cycles from the unloaded start
  fs::remove_all(dir);
}

}  // namespace
}  // namespace torslip
