// The invariant checker of tests/invariants.hpp, itself tested: each invariant catches the fault
// it is for on a series made to break it, and the energy bracket of a closed cycle,
// W_T − ΔU <= D <= W_R − ΔU, holds on the sphere pair's Masing cycles with a gap W_R − W_T of
// first order in the moment step (halving the step halves it).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "invariants.hpp"
#include "scene_runner.hpp"

namespace torslip::testing {
namespace {

bool says(const std::vector<std::string>& lines, const std::string& what) {
  for (const std::string& l : lines)
    if (l.find(what) != std::string::npos) return true;
  return false;
}

// The sphere pair with 12 elements across: a ramp to 0.6 M_max and `cycles` cycles of ±0.6 M_max
// in `per_cycle` steps each.
SceneConfig cycled(int per_cycle, int cycles = 3) {
  const double M = 0.6 * Spheres().Mmax();
  SegmentConfig c = cycle(M, cycles, per_cycle, SegmentConfig::Wave::triangle);
  c.torsion_phase = M_PI / 2;  // starts at the peak the ramp reached
  return spheres(12, moments({ramp(M, per_cycle / 4), c}));
}

struct Ran {
  SceneConfig scene;
  RunSeries series;
  std::size_t targets = 0;
};

Ran ran(const SceneConfig& scene) {
  Ran r{scene, {}, 0};
  const auto run = simulate(scene);  // the runner checks the invariants too
  r.series = run->series;
  r.targets = run->sim->targets().size();
  return r;
}

TEST(Invariants, MasingCyclesHoldTheEnergyBracketWithAGapOfFirstOrderInTheStep) {
  double gap[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const Ran r = ran(cycled(i == 0 ? 16 : 32));
    ASSERT_EQ(r.series.status, RunStatus::done) << r.series.message;
    EXPECT_TRUE(invariant_violations(r.scene, r.series, r.targets).empty());
    const auto cycles = closed_cycles(r.scene, r.series);
    ASSERT_EQ(cycles.size(), 2u);  // periods 1 -> 2 and 2 -> 3
    for (const auto& [a, b] : cycles) {
      const CycleWork w = cycle_work(r.series, a, b);
      ASSERT_TRUE(w.known_dU);
      EXPECT_GE(w.dissipation + w.dU, w.trapezoid);
      EXPECT_LE(w.dissipation + w.dU, w.right);
      // Masing: the loop closes, so the end states agree but for the discrete memory of the ramp.
      EXPECT_LT(std::abs(w.dU), 1e-3 * w.dissipation) << a << " -> " << b;
      gap[i] = w.right - w.trapezoid;
    }
  }
  // W_R − W_T = ½ Σ ΔM Δθ = ½ ΔM Σ |Δθ| on a triangle wave: the step ΔM times the twist's total
  // variation over the cycle, which the step hardly changes; so halved with the step.
  EXPECT_NEAR(gap[1] / gap[0], 0.5, 0.02) << gap[0] << " " << gap[1];
}

TEST(Invariants, EachCatchesTheFaultItIsFor) {
  const Ran good = ran(cycled(16));
  ASSERT_TRUE(invariant_violations(good.scene, good.series, good.targets).empty());
  {  // a value that is not finite
    RunSeries s = good.series;
    s.twist[5] = std::nan("");
    EXPECT_TRUE(says(invariant_violations(good.scene, s, good.targets), "twist is not finite at step 5"));
  }
  {  // a dissipation that falls by more than the rounding of its sum
    RunSeries s = good.series;
    s.dissipation[10] = s.dissipation[9] * (1 - 1e-9);
    EXPECT_TRUE(says(invariant_violations(good.scene, s, good.targets), "dissipation falls"));
  }
  {  // a step whose dissipation is 1e-6 off the work put in less the energy stored
    RunSeries s = good.series;
    const double extra = 1e-6 * (s.dissipation[20] - s.dissipation[19]);
    for (std::size_t t = 20; t < s.size(); ++t) s.dissipation[t] += extra;
    EXPECT_TRUE(says(invariant_violations(good.scene, s, good.targets), "step 20: the dissipation"));
  }
  {  // a cycle that dissipates 3 % less than the work put in (a slip's work lost), seen from the
     // series alone (no forces: the program's file), as the bracket's lower side (D lies 1.5 %
     // above W_T here, ½ Σ ΔF·s, at 16 steps a cycle)
    RunSeries s = good.series;
    s.energy.assign(s.size(), std::nan(""));
    const auto [a, b] = closed_cycles(good.scene, s).back();
    const double lost = 0.03 * (s.dissipation[b] - s.dissipation[a]);
    for (std::size_t t = b; t < s.size(); ++t) s.dissipation[t] -= lost;
    EXPECT_TRUE(says(invariant_violations(good.scene, s, good.targets), "closed cycle"));
  }
  {  // done, with a step missing
    RunSeries s = good.series;
    s.M.pop_back();
    EXPECT_TRUE(says(invariant_violations(good.scene, s, good.targets), "steps recorded of"));
  }
  {  // a stop whose message does not say where
    RunSeries s = good.series;
    s.status = RunStatus::solver_failed;
    s.message = "solver failed";
    EXPECT_TRUE(says(invariant_violations(good.scene, s, good.targets), "does not name step"));
  }
  {  // the cycle table's energy, where it does not add up (a row's energy counted twice)
    ASSERT_TRUE(good.series.loops);
    const LoopSeries& loops = good.series.loops->series();
    std::vector<CycleRow> rows = cycle_table(loops);
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(cycle_table_violation(rows, loops), "");
    rows.back().energy *= 2.0;
    EXPECT_NE(cycle_table_violation(rows, loops).find("the cycle table's energy"), std::string::npos);
  }
}

TEST(Invariants, AWearRunsCycleColumnEndsAtWearCycles) {
  RunSeries s;
  s.status = RunStatus::done;
  s.cycle = {1, 2, 5};
  SceneConfig scene = cycled(16);
  scene.wear = WearConfig{};
  scene.wear->cycles = 6;
  EXPECT_TRUE(says(invariant_violations(scene, s, 0), "not at wear.cycles = 6"));
  s.cycle.back() = 6;
  EXPECT_FALSE(says(invariant_violations(scene, s, 0), "wear.cycles"));
}

}  // namespace
}  // namespace torslip::testing
