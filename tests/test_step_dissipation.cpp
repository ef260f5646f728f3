// A step's dissipation is a sum of non-negative terms: the work F_k · s_k of each element that
// slipped (Coulomb's flow rule puts its force along its slip), nothing for an element that sticks,
// whose slip increment is the iteration's residual. So the series' `dissipation` never falls, and a
// step in which every element sticks (the first step after a reversal) adds exactly zero.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fixtures.hpp"
#include "torslip/run/simulation.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

struct Increment {
  double dissipation = 0.0, work = 0.0;  // the step's, J: from the series and summed over elements
  bool all_stick = false;
};

std::vector<Increment> increments(const SceneConfig& scene) {
  Simulation sim(scene);
  std::vector<Increment> out;
  double last = 0.0;
  std::string message;
  const RunStatus status = sim.run(
      [&](const StepData& d) {
        Increment i;
        i.dissipation = d.dissipation - last;
        last = d.dissipation;
        i.work = d.work ? d.work->sum() : 0.0;
        i.all_stick = (d.state->slip.array() == 0).all();
        out.push_back(i);
      },
      nullptr, message);
  EXPECT_EQ(status, RunStatus::done) << message;
  return out;
}

// Returns the steps in which every element sticks.
int expect_never_negative(const std::vector<Increment>& steps, const std::string& what) {
  int stuck = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_GE(steps[i].dissipation, 0.0) << what << ", step " << i;
    EXPECT_GE(steps[i].work, 0.0) << what << ", step " << i;
    if (steps[i].all_stick) {
      ++stuck;
      EXPECT_EQ(steps[i].dissipation, 0.0) << what << ", step " << i << ": every element sticks";
    }
  }
  return stuck;
}

}  // namespace

// Two squares of unequal pressure under an oscillating moment (its first unloading steps stick
// throughout: before, their sums of residual terms came to -8.6e-18 J), and the seed paper's spheres
// cycled between ±0.57 of the largest moment in rings and on the 2D grid.
TEST(StepDissipation, NeverNegativeAndZeroWhereEveryElementSticks) {
  const int stuck = expect_never_negative(
      increments(load_scene(std::string(TORSLIP_SOURCE_DIR) + "/configs/two_regions_oscillation.yaml")),
      "two_regions_oscillation");
  EXPECT_GT(stuck, 0) << "the squares' first steps after a reversal stick throughout";
  const std::string history =
      "  control: moment\n  segments:\n    - ramp: {to: 0.3, steps: 4}\n    - ramp: {to: -0.3, steps: 8}\n"
      "    - ramp: {to: 0.3, steps: 8}\n";
  for (const char* method : {"cone", "axisym"}) {
    const SceneConfig scene =
        parse_scene(spheres_text(16, history, std::string("solver: {method: ") + method + "}\n"), "s.yaml");
    expect_never_negative(increments(scene), method);
  }
}
