// Simulation::step, the contact driven one target at a time (the Python module's Simulation.step):
// through a scene's own history it reaches the states Simulation::run reaches, bit for bit (the
// same solver on the same steps), a moment beyond the largest is refused without touching the
// state, and reset() starts again from the unloaded state.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fixtures.hpp"
#include "torslip/run/simulation.hpp"

namespace torslip::testing {
namespace {

// Each step's moment, twist and cumulative dissipation.
struct Row {
  double M, twist, dissipation;
};

std::vector<Row> run_rows(const SceneConfig& scene) {
  Simulation sim(scene);
  std::vector<Row> rows;
  std::string message;
  const RunStatus status = sim.run(
      [&](const StepData& d) {
        rows.push_back({d.state->M, d.state->motion.twist, d.dissipation});
      },
      nullptr, message);
  EXPECT_EQ(status, RunStatus::done) << message;
  return rows;
}

TEST(SimulationStep, ThroughTheHistoryReachesTheStatesOfRun) {
  // two_regions.yaml loads, unloads past zero and reloads: the steps carry their memory.
  const SceneConfig scene = fixture_scene("two_regions.yaml");
  const std::vector<Row> expected = run_rows(scene);
  Simulation sim(scene);
  ASSERT_EQ(expected.size(), sim.targets().size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const DrivenStep s = sim.step(sim.targets()[i]);
    ASSERT_EQ(s.status, RunStatus::done) << s.message;
    EXPECT_EQ(s.data.index, i);
    EXPECT_EQ(s.data.state->M, expected[i].M) << "step " << i;
    EXPECT_EQ(s.data.state->motion.twist, expected[i].twist) << "step " << i;
    EXPECT_EQ(s.data.dissipation, expected[i].dissipation) << "step " << i;
  }
}

TEST(SimulationStep, BeyondTheLargestMomentLeavesTheStateAndResetStartsAgain) {
  Simulation sim(fixture_scene("spheres.yaml"));
  const double half = 0.5 * sim.max_moment();
  const DrivenStep first = sim.step({half, 0});
  ASSERT_EQ(first.status, RunStatus::done) << first.message;
  const double twist = sim.state().motion.twist;
  const DrivenStep beyond = sim.step({1.01 * sim.max_moment(), 0});
  EXPECT_EQ(beyond.status, RunStatus::gross_slip);
  EXPECT_NE(beyond.message.find("beyond the largest moment"), std::string::npos) << beyond.message;
  EXPECT_EQ(sim.state().motion.twist, twist);
  sim.reset();
  const DrivenStep again = sim.step({half, 0});
  ASSERT_EQ(again.status, RunStatus::done);
  EXPECT_EQ(again.data.index, 0u);
  EXPECT_EQ(sim.state().motion.twist, twist);  // the same first step from the unloaded state
}

}  // namespace
}  // namespace torslip::testing
