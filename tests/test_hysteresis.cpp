// Memory of the load history: Masing's rule on unloading and reloading, loop closure, dissipation
// against loop area and the closed form, memory erasure, gross slip under twist control, no drift.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_runner.hpp"
#include "torslip/reference/closed_forms.hpp"

using namespace torslip;
using namespace torslip::testing;

class MasingBranches : public ::testing::TestWithParam<double> {};

TEST_P(MasingBranches, UnloadingAndReloadingFollowMasingWithinTheGridError) {
  const Spheres sp;
  const double Ms = GetParam() * sp.Mmax();
  const double gs = sp.twist(Ms);
  double previous = 1.0;
  for (int n : {10, 16, 24}) {
    auto r = simulate(spheres(n, moments({ramp(Ms, 6), ramp(-Ms, 12), ramp(Ms, 12)})));
    ASSERT_EQ(r->rows.size(), 30u);
    double err = 0.0;
    for (std::size_t i = 6; i < 30; ++i) {
      ASSERT_TRUE(r->rows[i].converged) << "step " << i;
      const double M = r->rows[i].target;
      const double exact = i < 18 ? gs - 2.0 * sp.twist((Ms - M) / 2.0)    // unloading
                                  : -gs + 2.0 * sp.twist((M + Ms) / 2.0);  // reloading
      err = std::max(err, std::abs(r->rows[i].twist - exact) / gs);
    }
    EXPECT_LT(err, previous) << "n = " << n;
    previous = err;
    // The loop closes: back at M* the state is the one of the first loading. Square elements
    // make the slip directions turn slightly with the load, so the discrete state depends a
    // little on the step sizes (6 steps up, 12 back): 1e-4 of the twist, far below the grid error.
    EXPECT_NEAR(r->rows[29].twist, r->rows[5].twist, 1e-4 * gs) << "n = " << n;
  }
  EXPECT_LT(previous, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Amplitudes, MasingBranches, ::testing::Values(0.3, 0.6, 0.9));

TEST(Hysteresis, DissipationPerCycleIsTheLoopAreaAndConvergesToTheClosedForm) {
  const Spheres sp;
  const double Ms = 0.6 * sp.Mmax();
  const double W_exact = reference::cycle_dissipation([&](double M) { return sp.twist(M); }, Ms);
  double previous = 1.0;
  for (int n : {10, 16, 24}) {
    // First loading, then one full cycle M* -> -M* -> M*.
    auto r = simulate(spheres(n, moments({ramp(Ms, 10), ramp(-Ms, 40), ramp(Ms, 40)})));
    ASSERT_EQ(r->rows.size(), 90u);
    double area = 0.0;
    for (std::size_t i = 10; i < 90; ++i)
      area += 0.5 * (r->rows[i].M + r->rows[i - 1].M) * (r->rows[i].twist - r->rows[i - 1].twist);
    const double W = r->rows[89].dissipation - r->rows[9].dissipation;
    // Frictional work and loop area differ only by the time discretisation (second order).
    EXPECT_NEAR(W / area, 1.0, 5e-3) << "n = " << n;
    const double err = std::abs(W / W_exact - 1.0);
    EXPECT_LT(err, previous) << "n = " << n;
    previous = err;
  }
  EXPECT_LT(previous, 0.05);
}

TEST(Hysteresis, AnInnerLoopIsForgottenWhenTheBranchReachesItsTurningPoint) {
  // 0 -> M1 -> M2 -> M3 -> M1 -> M4 with M2 < M3 < M1 < M4: past M1 the contact is on its virgin
  // curve again, in exactly the state a monotonic loading to M4 reaches.
  const Spheres sp;
  const double M1 = 0.6 * sp.Mmax(), M2 = 0.1 * sp.Mmax(), M3 = 0.4 * sp.Mmax(), M4 = 0.8 * sp.Mmax();
  const int n = 16;
  auto looped =
      simulate(spheres(n, moments({ramp(M1, 6), ramp(M2, 5), ramp(M3, 3), ramp(M1, 2), ramp(M4, 2)})));
  auto straight = simulate(spheres(n, moments({ramp(M1, 6), ramp(M4, 2)})));
  ASSERT_TRUE(looped->rows.back().converged && straight->rows.back().converged);
  const double g4 = straight->rows.back().twist;
  // Up to the step-size dependence of the discrete path (see the loop-closure test).
  EXPECT_NEAR(looped->rows[15].twist, straight->rows[5].twist, 1e-4 * g4) << "back at M1";
  EXPECT_NEAR(looped->rows.back().twist, g4, 1e-4 * g4) << "at M4";
  // And the inner loop itself follows Masing's rule with memory, as the closed form does.
  reference::MasingMemory memory([&](double M) { return sp.twist(M); });
  double err = 0.0;
  for (const StepRow& row : looped->rows) err = std::max(err, std::abs(row.twist - memory.twist(row.target)));
  EXPECT_LT(err / g4, 0.02);
}

TEST(Hysteresis, TwistControlPassesGrossSlipAndTheMomentLevelsOffAtTheMaximum) {
  const int n = 16;
  auto r = simulate(spheres(n, twists({ramp(0.02, 10), ramp(0.2, 3), ramp(0.0, 4)})));
  ASSERT_EQ(r->rows.size(), 17u);
  for (const StepRow& row : r->rows) ASSERT_TRUE(row.converged);
  const double Mmax = r->problem->max_moment;
  // Far past gross slip every element slips and the moment is the computed largest moment.
  EXPECT_NEAR(r->rows[12].M / Mmax, 1.0, 5e-3);
  EXPECT_LE(r->rows[12].M, Mmax * (1.0 + 1e-9));
  EXPECT_EQ(r->rows[12].stick_area, 0.0);
  // Reversing from rigid spin unloads elastically: the moment falls below the maximum at once.
  EXPECT_LT(r->rows[13].M, 0.9 * Mmax);
}

TEST(Hysteresis, TenCyclesAtNinetyPercentShowNoDrift) {
  const Spheres sp;
  const double Ms = 0.9 * sp.Mmax();
  auto r = simulate(spheres(12, moments({cycle(Ms, 10, 24, SegmentConfig::Wave::triangle)})));
  ASSERT_EQ(r->rows.size(), 240u);
  // Turning points at i = 6 + 24 j (positive) and 18 + 24 j (negative); every cycle after the
  // first repeats the second's.
  const double up = r->rows[6 + 24].twist, down = r->rows[18 + 24].twist;
  for (int j = 1; j < 10; ++j) {
    ASSERT_TRUE(r->rows[18 + 24 * j].converged);
    EXPECT_NEAR(r->rows[6 + 24 * j].twist / up, 1.0, 1e-6) << "cycle " << j;
    EXPECT_NEAR(r->rows[18 + 24 * j].twist / down, 1.0, 1e-6) << "cycle " << j;
  }
}
