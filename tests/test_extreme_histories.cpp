// Extreme scenes (configs/extreme/), long and reversing histories: 10^4 steps of cycles, and the
// moment reversed at every step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "extreme_runner.hpp"

using namespace torslip;
using namespace torslip::testing;

// ---- 10^4 steps: 250 cycles of ±0.6 M_max ---------------------------------------------------
// After the first reversal every cycle runs the same Masing loop: the twist at the turning
// points and the dissipation per cycle repeat. On square elements the slip directions turn a
// little within a loop, so a loop closes with a defect of order 1e-5 that decays geometrically
// over the first cycles (shakedown to a fixed discrete loop); after that nothing may move.
TEST(Extreme, TenThousandStepsWithoutDrift) {
  const auto s = load("long_history_1e4");
  const std::vector<double> targets = scene_targets(s->scene);
  ASSERT_EQ(targets.size(), 10000u);
  EXPECT_NEAR(targets[9] / s->problem.max_moment, 0.6, 1e-9);
  const Outcome r = run(*s);
  ASSERT_TRUE(r.all_converged()) << "step " << r.rows.size() - 1 << ": " << r.rows.back().why;
  ASSERT_EQ(r.rows.size(), 10000u);
  for (const Row& row : r.rows) ASSERT_LE(row.residual, s->scene.solver.tolerance);
  // 40 steps per cycle: +A at step 40j + 9, −A at 40j + 29 (0-based), back to 0 at 40j + 39.
  const auto top = [&](int j) { return r.rows[40 * j + 9].twist; };
  const auto bottom = [&](int j) { return r.rows[40 * j + 29].twist; };
  const auto W = [&](int j) { return r.rows[40 * j + 39].dissipation - r.rows[40 * j - 1].dissipation; };
  // Shakedown, cycles 2 to 25: small and shrinking (by a factor of about 0.4 a cycle).
  double settle = 0.0;
  for (int j = 2; j <= 25; ++j) {
    settle = std::max({settle, rel(top(j), top(1)), rel(bottom(j), bottom(1))});
    EXPECT_LE(std::abs(top(j + 1) - top(j)), std::abs(top(j) - top(j - 1)) + 1e-10 * top(1)) << "cycle " << j;
  }
  EXPECT_LE(settle, 3e-5);
  // Cycles 26 to 250: the loop is fixed; 225 cycles move it by no more than the solver tolerance.
  double drift = 0.0, wdrift = 0.0;
  for (int j = 26; j < 250; ++j) {
    drift = std::max({drift, rel(top(j), top(25)), rel(bottom(j), bottom(25))});
    wdrift = std::max(wdrift, rel(W(j), W(25)));
  }
  EXPECT_LE(drift, 1e-9);
  EXPECT_LE(wdrift, 1e-9);
  EXPECT_GT(W(25), 0.0);
  // Masing: the loop is symmetric, and the first peak (virgin curve) is the loop's tip.
  EXPECT_NEAR(bottom(25), -top(25), 1e-6 * top(25));
  EXPECT_NEAR(top(0), top(25), 1e-3 * top(25));
  summary(
      "long_history_1e4", r,
      fmt("shakedown over cycles 2-25: %.1e; then turning-point twists drift %.1e and dissipation per cycle "
          "%.1e over 225 cycles (relative); loop tips %+.1e of each other",
          settle, drift, wdrift, (bottom(25) + top(25)) / top(25)));
}

// ---- the moment reversed at every step ------------------------------------------------------
// ±M* alternately: from +M* the first reversal runs the whole Masing branch in one step,
// θ = θ* − 2θ_v(M*) = −θ*; from then on the twist alternates between two values.
TEST(Extreme, SignReversalAtEveryStep) {
  const auto s = load("sign_reversal");
  const std::vector<double> targets = scene_targets(s->scene);
  std::vector<double> fr;
  for (int k = 0; k < 20; ++k) fr.push_back(k % 2 ? -0.5 : 0.5);
  expect_fractions(*s, targets, fr);
  const Outcome r = run(*s);
  ASSERT_TRUE(r.all_converged()) << "step " << r.rows.size() - 1 << ": " << r.rows.back().why;
  ASSERT_EQ(r.rows.size(), 20u);
  const double t0 = r.rows[0].twist;
  double alt = 0.0;
  for (std::size_t k = 2; k < r.rows.size(); ++k) {
    EXPECT_NEAR(r.rows[k].twist, r.rows[k - 2].twist, 1e-6 * std::abs(t0)) << "step " << k;
    alt = std::max(alt, std::abs(r.rows[k].twist - r.rows[k - 2].twist) / std::abs(t0));
  }
  EXPECT_NEAR(r.rows[1].twist, -t0, 1e-3 * std::abs(t0));
  EXPECT_NEAR(r.rows[2].twist, t0, 1e-3 * std::abs(t0));
  // Each reversal dissipates the same energy (half a Masing loop).
  const double W2 = r.rows[2].dissipation - r.rows[1].dissipation;
  for (std::size_t k = 3; k < r.rows.size(); ++k)
    EXPECT_NEAR(r.rows[k].dissipation - r.rows[k - 1].dissipation, W2, 1e-6 * W2);
  summary("sign_reversal", r,
          fmt("twist alternates %.6g / %.6g rad, repeating to %.1e; first reversal lands at %+.2e of -theta*",
              r.rows[2].twist, r.rows[3].twist, alt, (r.rows[1].twist + t0) / t0));
}
