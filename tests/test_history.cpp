// Expansion of the load history into one target per step.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "torslip/history/history.hpp"
#include "torslip/input/scene.hpp"

using namespace torslip;

namespace {

SegmentConfig ramp(double to, int steps) {
  SegmentConfig s;
  s.kind = SegmentConfig::Kind::ramp;
  s.to = to;
  s.steps = steps;
  return s;
}

SegmentConfig hold(int steps) {
  SegmentConfig s;
  s.kind = SegmentConfig::Kind::hold;
  s.steps = steps;
  return s;
}

SegmentConfig cycle(double amplitude, double mean, int cycles, int steps_per_cycle, SegmentConfig::Wave shape,
                    double growth = 1.0) {
  SegmentConfig s;
  s.kind = SegmentConfig::Kind::cycle;
  s.amplitude = amplitude;
  s.mean = mean;
  s.cycles = cycles;
  s.steps_per_cycle = steps_per_cycle;
  s.shape = shape;
  s.growth = growth;
  return s;
}

SegmentConfig table(std::vector<double> values) {
  SegmentConfig s;
  s.kind = SegmentConfig::Kind::table;
  s.values = std::move(values);
  return s;
}

SegmentConfig repeat(int times, std::vector<SegmentConfig> segments) {
  SegmentConfig s;
  s.kind = SegmentConfig::Kind::repeat;
  s.times = times;
  s.segments = std::move(segments);
  return s;
}

HistoryConfig history(std::vector<SegmentConfig> segments) {
  HistoryConfig h;
  h.segments = std::move(segments);
  return h;
}

std::vector<double> values(const std::vector<Target>& t) {
  std::vector<double> v;
  for (const auto& x : t) v.push_back(x.value);
  return v;
}

std::vector<int> segments(const std::vector<Target>& t) {
  std::vector<int> v;
  for (const auto& x : t) v.push_back(x.segment);
  return v;
}

TEST(History, RampFromZeroLandsOnItsEnd) {
  const auto t = expand_history(history({ramp(0.3, 3)}));
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t[0].value, 0.1, 1e-15);
  EXPECT_NEAR(t[1].value, 0.2, 1e-15);
  EXPECT_EQ(t[2].value, 0.3);
}

TEST(History, RampStartsFromTheCurrentValue) {
  const auto t = expand_history(history({ramp(0.3, 3), ramp(-0.1, 4), hold(2)}));
  const std::vector<double> want = {0.1, 0.2, 0.3, 0.2, 0.1, 0.0, -0.1, -0.1, -0.1};
  ASSERT_EQ(t.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(t[i].value, want[i], 1e-15) << i;
  EXPECT_EQ(t[6].value, -0.1);
  EXPECT_EQ(segments(t), (std::vector<int>{0, 0, 0, 1, 1, 1, 1, 2, 2}));
}

TEST(History, HoldAtTheStartHoldsZero) {
  EXPECT_EQ(values(expand_history(history({hold(3)}))), (std::vector<double>{0, 0, 0}));
}

TEST(History, SineCycle) {
  const double A = 0.3, mean = 0.05;
  const int n = 8;
  const auto t = expand_history(history({cycle(A, mean, 2, n, SegmentConfig::Wave::sine)}));
  ASSERT_EQ(t.size(), 16u);
  for (int i = 1; i <= 16; ++i) {
    const double want = mean + A * std::sin(2.0 * std::numbers::pi * i / n);
    EXPECT_NEAR(t[i - 1].value, want, 1e-15) << i;
  }
  // Peaks and zero crossings are exact.
  EXPECT_EQ(t[1].value, mean + A);
  EXPECT_EQ(t[3].value, mean);
  EXPECT_EQ(t[5].value, mean - A);
  EXPECT_EQ(t[7].value, mean);
  EXPECT_EQ(t[15].value, mean);
}

TEST(History, TriangleCycleHitsThePeaksAtTheQuarterPoints) {
  const double A = 2.0;
  const auto t = expand_history(history({cycle(A, 0.0, 1, 8, SegmentConfig::Wave::triangle)}));
  EXPECT_EQ(values(t), (std::vector<double>{1.0, 2.0, 1.0, 0.0, -1.0, -2.0, -1.0, 0.0}));
  // With steps_per_cycle not a multiple of 4 the wave is sampled, not stretched.
  const auto u = expand_history(history({cycle(1.0, 0.0, 1, 6, SegmentConfig::Wave::triangle)}));
  const std::vector<double> want = {2.0 / 3.0, 2.0 / 3.0, 0.0, -2.0 / 3.0, -2.0 / 3.0, 0.0};
  ASSERT_EQ(u.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(u[i].value, want[i], 1e-15) << i;
}

TEST(History, GrowthScalesEachCycle) {
  const auto t = expand_history(history({cycle(1.0, 0.5, 3, 4, SegmentConfig::Wave::triangle, 0.5)}));
  EXPECT_EQ(values(t), (std::vector<double>{1.5, 0.5, -0.5, 0.5,      // A = 1
                                            1.0, 0.5, 0.0, 0.5,       // A = 0.5
                                            0.75, 0.5, 0.25, 0.5}));  // A = 0.25
}

TEST(History, CycleLeavesItsLastValueAsTheCurrentOne) {
  const auto t =
      expand_history(history({ramp(1.0, 1), cycle(0.2, 0.4, 1, 4, SegmentConfig::Wave::sine), hold(1)}));
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[4].value, 0.4);
  EXPECT_EQ(t[5].value, 0.4);
}

TEST(History, TableAndRepeat) {
  const auto t = expand_history(history({
      table({0.1, 0.25, -0.1}),
      repeat(2, {ramp(0.5, 2), table({7.0}), repeat(2, {hold(1)})}),
      ramp(0.0, 1),
  }));
  const std::vector<double> want = {0.1,  0.25, -0.1,            // table
                                    0.2,  0.5,  7.0,  7.0, 7.0,  // first pass
                                    3.75, 0.5,  7.0,  7.0, 7.0,  // second: the ramp starts at 7
                                    0.0};
  ASSERT_EQ(t.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(t[i].value, want[i], 1e-15) << i;
  EXPECT_EQ(segments(t), (std::vector<int>{0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2}));
}

TEST(History, FileSegmentFromAScene) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("torslip_test_history_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "m.txt") << "# moment, N*m\n0.2\n\n-0.1\n";
  const std::string scene = R"(bodies: [{E: 2.0e11, nu: 0.3}, rigid]
friction: 0.1
contact: {hertz: {R1: 0.01, P: 100}}
grid: {n: 8}
history:
  control: moment
  segments:
    - file: {path: m.txt}
    - hold: {steps: 1}
)";
  const SceneConfig s = parse_scene(scene, "scene.yaml", dir.string());
  std::filesystem::remove_all(dir);
  const auto t = expand_history(s.history);
  EXPECT_EQ(values(t), (std::vector<double>{0.2, -0.1, -0.1}));
  EXPECT_EQ(segments(t), (std::vector<int>{0, 0, 1}));
}

}  // namespace
