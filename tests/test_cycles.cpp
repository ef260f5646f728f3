// Rainflow counting (ASTM E1049-85, 5.4.4) and the per-cycle table of `torslip cycles`.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "torslip/analysis/cycle_balance.hpp"
#include "torslip/analysis/cycles.hpp"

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

// A torsion-only series (moment control) of drive x, twist x / 2 and the given cumulative
// dissipation, all in stick but for the stick fractions given (or 1).
LoopSeries torsion_series(const std::vector<double>& x, const std::vector<double>& dissipation,
                          const std::vector<double>& stick = {}) {
  LoopSeries s;
  for (std::size_t i = 0; i < x.size(); ++i) {
    LoopSample p;
    p.drive[channel_torsion] = p.force[channel_torsion] = x[i];
    p.displacement[channel_torsion] = 0.5 * x[i];
    p.dissipation = dissipation[i];
    p.stick_fraction = stick.empty() ? 1.0 : stick[i];
    s.append(p);
  }
  return s;
}

double table_energy(const std::vector<CycleRow>& rows) {
  double sum = 0.0;
  for (const CycleRow& r : rows) sum += r.energy;
  return sum;
}

TEST(CycleTable, AFullCycleIsItsOwnBranchAndReturn) {
  // 0, 4, 1, 3, −2, 2 with 1 J per step: the cycle 1 → 3 (samples 2 → 3) dissipates 1 J on its
  // branch; no step before the one it closes in (3 → −2, 40 % of the way) resolves its return, so
  // Masing's rule gives the return as much as the branch, 1 J of that step's 1 J. The half cycle
  // 4 → −2 keeps the step 4 → 1 (1 J) and what the closing step has left (0 J).
  const LoopSeries s = torsion_series({0, 4, 1, 3, -2, 2}, {0, 1, 2, 3, 4, 5}, {1, 0.5, 0.9, 0.8, 0.2, 0.6});
  const auto rows = cycle_table(s);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].channel, channel_torsion);
  EXPECT_EQ(rows[0].energy, 2.0);
  EXPECT_DOUBLE_EQ(rows[0].stiffness, 2.0);
  EXPECT_EQ(rows[0].min_stick_fraction, 0.2);  // the loop reaches sample 4 before it closes
  EXPECT_EQ(rows[1].energy, 1.0);              // half cycle 0 → 4: samples 0 to 1
  EXPECT_EQ(rows[2].energy, 1.0);              // half cycle 4 → −2: samples 1 to 2, the rest of 3 to 4
  EXPECT_EQ(rows[3].energy, 1.0);              // half cycle −2 → 2
  EXPECT_DOUBLE_EQ(table_energy(rows), 5.0);
}

TEST(CycleTable, AnEnclosingRangeLeavesItsInnerLoopsTheirEnergy) {
  // 0 → 6 → −6 → 6 with an inner reversal 2 → 0 → 2 inside the last branch, each sample 1 apart
  // in the drive and each step dissipating 1 J: the inner cycle 2 → 0 owns its two steps down and
  // its two steps back (4 J), the half cycle −6 → 6 the other 12 steps of its branch, not 16.
  std::vector<double> x;
  for (int v = 0; v <= 6; ++v) x.push_back(v);
  for (int v = 5; v >= -6; --v) x.push_back(v);
  for (int v = -5; v <= 2; ++v) x.push_back(v);
  for (int v = 1; v >= 0; --v) x.push_back(v);
  for (int v = 1; v <= 6; ++v) x.push_back(v);
  std::vector<double> D;
  for (std::size_t i = 0; i < x.size(); ++i) D.push_back(double(i));
  const auto rows = cycle_table(torsion_series(x, D));
  double inner = -1.0, last_half = -1.0;
  for (const CycleRow& r : rows) {
    if (r.cycle.count == 1.0 && r.cycle.range == 2.0) inner = r.energy;
    if (r.cycle.count == 0.5 && r.cycle.range == 12.0 && x[r.cycle.from] == -6.0) last_half = r.energy;
  }
  EXPECT_EQ(inner, 4.0);
  EXPECT_EQ(last_half, 12.0);
  EXPECT_DOUBLE_EQ(table_energy(rows), D.back());
}

TEST(CycleTable, StepsThatMoveTwoChannelsShareByTheWorkOfEach) {
  // Torsion and x both move in each step: torsion's moment does 3 times the work of Fx, so it takes
  // 3/4 of each step's dissipation; a step that moves x alone gives x all of it.
  LoopSeries s;
  s.append(LoopSample{});
  for (int i = 1; i <= 4; ++i) {
    LoopSample p;
    const double v = i <= 3 ? i : 3.0;  // torsion holds in the last step
    p.drive[channel_torsion] = p.force[channel_torsion] = v;
    p.displacement[channel_torsion] = 3.0 * v;
    p.drive[channel_x] = p.force[channel_x] = i;
    p.displacement[channel_x] = i;
    p.dissipation = 2.0 * i;
    s.append(p);
  }
  const auto rows = cycle_table(s);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].channel, channel_torsion);
  EXPECT_DOUBLE_EQ(rows[0].energy, 3 * 2.0 * 0.75);
  EXPECT_EQ(rows[1].channel, channel_x);
  EXPECT_DOUBLE_EQ(rows[1].energy, 3 * 2.0 * 0.25 + 2.0);
  EXPECT_DOUBLE_EQ(rows[1].stiffness, 1.0);
}

TEST(CycleTable, AChannelTheHistoryDoesNotMoveIsNotCounted) {
  // x cycled, torsion prescribed 0 throughout with its recorded moment rounding noise.
  LoopSeries s;
  s.append(LoopSample{});
  const std::vector<double> fx = {1, -1, 1, -1, 1};
  for (std::size_t i = 0; i < fx.size(); ++i) {
    LoopSample p;
    p.force[channel_torsion] = (i % 2 ? 1e-19 : -1e-19);
    p.drive[channel_x] = p.force[channel_x] = fx[i];
    p.displacement[channel_x] = 1e-6 * fx[i];
    p.dissipation = double(i + 1);
    s.append(p);
  }
  const auto rows = cycle_table(s);
  for (const CycleRow& r : rows) EXPECT_EQ(r.channel, channel_x);
  EXPECT_DOUBLE_EQ(table_energy(rows), 5.0);
}

TEST(CycleTable, AWearJumpIsARowOfTheCyclesItStoodFor) {
  // Two stepped cycles of 0 → 1 → −1 → 0 (4 steps, 1 J each); the first stands for 10 cycles (its
  // last step's dissipation counts 9 copies of the cycle's 4 J), the second for 1.
  LoopSeries s;
  s.append(LoopSample{});
  const std::vector<double> wave = {1, 0, -1, 0};
  double D = 0.0, cycle = 0.0;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 4; ++i) {
      LoopSample p;
      p.drive[channel_torsion] = p.force[channel_torsion] = p.displacement[channel_torsion] = wave[i];
      D += 1.0;
      if (i == 3) {
        const double n = k == 0 ? 10.0 : 1.0;
        D += (n - 1.0) * 4.0;
        cycle += n;
      }
      p.dissipation = D;
      p.cycle = cycle;
      p.segment = 0;
      s.append(p);
    }
  const auto rows = cycle_table(s);
  double jumped_count = 0.0, jumped_energy = 0.0;
  for (const CycleRow& r : rows)
    if (r.jumped) {
      jumped_count += r.cycle.count;
      jumped_energy += r.energy;
      EXPECT_EQ(r.cycle.range, 2.0);
      EXPECT_EQ(r.cycle.from, 0u);
      EXPECT_EQ(r.cycle.to, 4u);
    }
  EXPECT_EQ(jumped_count, 9.0);
  EXPECT_DOUBLE_EQ(jumped_energy, 36.0);
  EXPECT_DOUBLE_EQ(table_energy(rows), D);
  const CycleEnergyBalance b = cycle_energy_balance(rows, s);
  EXPECT_DOUBLE_EQ(b.table_energy, 44.0);
  EXPECT_DOUBLE_EQ(b.run_dissipation, 44.0);
}

}  // namespace
}  // namespace torslip
