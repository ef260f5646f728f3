// Fretting wear of profile contacts: the `wear` map and its errors, the P channel of a profile
// contact (the normal problem solved again at every step), the energy law's volume against the
// dissipation, and the partial-slip torsion of a sphere (an annular scar around a stick zone that
// never wears, the load moving into the stick zone as the annulus wears).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "config_fixture.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/normal/profile_contact.hpp"
#include "wear_runner.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

// A steel ball (R = 12.7 mm) on a steel flat pressed by 500 N (a = 0.345 mm, M_max = 0.0508 N*m
// at f = 0.5), `n` cells across a window of 4a, twisted by a sine cycle of twist (rad): 0.006 rad
// takes the moment to about 0.034 N*m, leaving a stick zone of about 0.7 a.
std::string ball_scene(int n, double amplitude, const std::string& wear, int steps_per_cycle = 8) {
  std::ostringstream t;
  t << "bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - {E: 210.0e9, nu: 0.3}\nfriction: 0.5\n"
    << "contact:\n  profile:\n    body1: {sphere: {R: 0.0127}}\n    body2: {flat: {}}\n    P: 500.0\n"
    << "    window: {size: [1.4e-3, 1.4e-3]}\n"
    << "grid: {n: " << n << "}\nhistory:\n  control: twist\n  segments:\n"
    << "    - cycle: {amplitude: " << amplitude << ", cycles: 1, steps_per_cycle: " << steps_per_cycle
    << "}\n"
    << "solver: {method: cone, tolerance: 1.0e-10}\n"
    << wear;
  return t.str();
}

const double ball_a = 3.4559e-4;  // Hertz radius of the ball at 500 N, m (checked below)

class WearScene : public Config {};

}  // namespace

TEST_F(WearScene, KeysAndErrors) {
  const std::string ok =
      ball_scene(16, 0.006, "wear: {law: energy, coefficient: 1.0e-14, share: [0.3, 0.7], cycles: 50}\n");
  const SceneConfig s = parse(ok);
  ASSERT_TRUE(s.wear);
  EXPECT_EQ(s.wear->law, WearConfig::Law::energy);
  EXPECT_EQ(s.wear->coefficient, 1.0e-14);
  EXPECT_EQ(s.wear->share1, 0.3);
  EXPECT_EQ(s.wear->cycles, 50);
  EXPECT_TRUE(s.history.varying_load) << "the pressure follows the worn shape";
  expect_error(replaced(ok, "law: energy", "law: archerd"), "scene.yaml:17:13", "wear.law", "archard");
  expect_error(replaced(ok, "[0.3, 0.7]", "[0.3, 0.8]"), "scene.yaml:17:50", "wear.share", "sum to 1");
  expect_error(replaced(ok, "coefficient: 1.0e-14", "coefficient: -1"), "scene.yaml:17:34",
               "wear.coefficient");
  expect_error(replaced(ok, "cycles: 50}", "cycles: 50, max_depth_step: 0}"), "scene.yaml:17:90",
               "wear.max_depth_step");
  expect_error(replaced(ok, "    - cycle: {amplitude: 0.006, cycles: 1, steps_per_cycle: 8}",
                        "    - ramp: {to: 0.006, steps: 2}"),
               "scene.yaml:17:7", "wear", "exactly one cycle segment");
  expect_error(replaced(ok, "steps_per_cycle: 8}", "steps_per_cycle: 8, growth: 1.1}"), "scene.yaml:15:7",
               "history.segments", "constant");
  expect_error(replaced(ok, "solver: {method: cone,", "solver: {method: paper-lp,"), "scene.yaml:16:18",
               "solver.method", "wear changes it");
}

TEST_F(WearScene, WearNeedsAProfileContact) {
  const std::string hertz =
      std::string("bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - {E: 210.0e9, nu: 0.3}\n") +
      "friction: 0.5\ncontact:\n  hertz: {R1: 0.0127, P: 500.0}\ngrid: {n: 16}\n" +
      "history:\n  control: moment\n  segments:\n    - cycle: {amplitude: 0.006, cycles: 1, " +
      "steps_per_cycle: 8}\nwear: {law: archard, coefficient: 1.0e-13}\n";
  expect_error(hertz, "scene.yaml:12:7", "wear", "needs contact.profile");
}

// The P channel of a profile contact: the normal problem is solved at every step's load, so the
// load is carried in full and the contact radius follows Hertz's a ∝ P^(1/3) to within the
// lattice's resolution (an element at the edge), which shrinks with h.
TEST(Wear, ProfileLoadChannelSolvesTheNormalProblemAtEachStep) {
  double previous = INFINITY;
  for (int n : {24, 48}) {
    const std::string text =
        replaced(ball_scene(n, 0.0, ""), "    - cycle: {amplitude: 0, cycles: 1, steps_per_cycle: 8}\n",
                 "    - ramp: {to: {twist: 0.002, P: 1000.0}, steps: 4}\n    - ramp: {to: {twist: 0.0, P: "
                 "250.0}, steps: 4}\n");
    const SceneConfig scene = parse_scene(text, "load.yaml");
    ASSERT_TRUE(scene.history.varying_load);
    const auto run = run_wear(scene);
    ASSERT_EQ(run->status, RunStatus::done) << run->message;
    const double h = run->sim->grid().h;
    const std::vector<double> loads = {625, 750, 875, 1000, 812.5, 625, 437.5, 250};
    ASSERT_EQ(run->rows.size(), loads.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < loads.size(); ++i) {
      EXPECT_NEAR(run->rows[i].load, loads[i], 1e-9 * loads[i]) << "the load carried in full";
      const double a = hertz_spheres(scene.body1, scene.body2, 0.0127, INFINITY, loads[i]).a;
      worst = std::max(worst, std::abs(std::sqrt(run->rows[i].contact_area / M_PI) - a));
      EXPECT_GE(run->rows[i].gap_min, -1e-9 * a * a / 0.0127) << "no overlap beyond the solver's tolerance";
    }
    EXPECT_LE(worst, h) << n << " across";
    EXPECT_LT(worst, previous);
    previous = worst;
  }
}

// Energy law: each element's depth is α × its work / its area, so the worn volume is α × the
// dissipated energy, jumped cycles included, to rounding at every step.
TEST(Wear, EnergyLawVolumeIsAlphaTimesDissipation) {
  const double alpha = 2.0e-12;
  const auto run = run_wear(parse_scene(
      ball_scene(16, 0.006, "wear: {law: energy, coefficient: 2.0e-12, cycles: 300}\n"), "energy.yaml"));
  ASSERT_EQ(run->status, RunStatus::done) << run->message;
  ASSERT_EQ(run->rows.back().cycle, 300);
  ASSERT_GT(run->cycle_ends().size(), 2u) << "some cycles were jumped over";
  ASSERT_LT(run->cycle_ends().size(), 300u);
  // At every recorded cycle (a stepped cycle's wear enters the gap, and the volume, at its end).
  for (const WearRow* r : run->cycle_ends())
    EXPECT_NEAR(r->volume, alpha * r->dissipation, 1e-12 * alpha * r->dissipation) << "cycle " << r->cycle;
}

// Torsion of a sphere in partial slip (Ciavarella and Hills 1999): the stick zone of radius c never
// slips, so it never wears; the scar is the annulus c < r <= a; as it deepens, the annulus gives
// its load up to the stick zone and the wear rate falls.
TEST(Wear, PartialSlipTorsionWearsAnAnnulusAndLoadsTheStickZone) {
  const std::string wear = "wear: {law: archard, coefficient: 2.0e-13, cycles: 20000}\n";
  const auto run = run_wear(parse_scene(ball_scene(32, 0.006, wear), "partial.yaml"));
  ASSERT_EQ(run->status, RunStatus::done) << run->message;
  const Simulation& sim = *run->sim;
  const ContactGrid& g = sim.grid();
  EXPECT_NEAR(hertz_spheres(sim.scene().body1, sim.scene().body2, 0.0127, INFINITY, 500.0).a, ball_a, 1e-8);
  // The stick radius at the first peak (step 2 of 8: M = amplitude).
  const double c = std::sqrt(run->rows[1].stick_area / M_PI);
  ASSERT_GT(c, 0.3 * ball_a);
  ASSERT_LT(c, 0.9 * ball_a);
  const auto ends = run->cycle_ends();
  ASSERT_GE(ends.size(), 4u);
  const Eigen::VectorXd& depth = ends.back()->depth;
  const double deepest = depth.maxCoeff();
  double annulus_load_first = 0.0, annulus_load_last = 0.0;
  for (int k = 0; k < g.size(); ++k) {
    const double r = std::hypot(g.x[k], g.y[k]);
    // Inside the stick zone (an element's half-diagonal in), nothing wears: the solver leaves a
    // stuck element a slip of the tolerance's order only.
    if (r < c - 0.71 * g.h) {
      EXPECT_LE(depth[k], 1e-6 * deepest) << "element at r = " << r / ball_a << " a";
    }
    // Beyond the contact's edge nothing wears, but for the cells the edge reaches as the approach
    // grows with the worn annulus (less than an element here).
    if (r > ball_a + 2.0 * g.h) {
      EXPECT_EQ(depth[k], 0.0) << "outside the contact, r = " << r / ball_a << " a";
    }
    if (r > c + 0.71 * g.h)
      annulus_load_first += ends.front()->force[k], annulus_load_last += ends.back()->force[k];
  }
  // The deepest point of the scar is in the annulus.
  Eigen::Index at = 0;
  depth.maxCoeff(&at);
  const double r_deep = std::hypot(g.x[at], g.y[at]);
  EXPECT_GT(r_deep, c);
  EXPECT_LT(r_deep, ball_a + g.h);
  // The annulus gives its load up, and the wear rate (depth per cycle of the deepest element) falls.
  EXPECT_LT(annulus_load_last, 0.5 * annulus_load_first);
  const double rate_first = ends[0]->depth_max / ends[0]->cycle;
  const double rate_last = (ends.back()->depth_max - ends[ends.size() - 2]->depth_max) /
                           double(ends.back()->cycle - ends[ends.size() - 2]->cycle);
  EXPECT_LT(rate_last, 0.5 * rate_first);
  std::printf(
      "[wear] partial-slip torsion, %d elements: c = %.3f a, deepest at r = %.3f a; load outside c %.4g N "
      "after cycle %lld, %.4g N after cycle %lld; wear rate %.3g m/cycle, then %.3g m/cycle\n",
      g.size(), c / ball_a, r_deep / ball_a, annulus_load_first, ends.front()->cycle, annulus_load_last,
      ends.back()->cycle, rate_first, rate_last);
}

// The jumping's error is that of an explicit step in the number of cycles: the scar after 3000
// cycles changes less each time the depth step (so every jump) is halved, by about half as much.
TEST(Wear, ScarConvergesAsTheJumpsShrink) {
  std::vector<Eigen::VectorXd> scars;
  for (double D : {4e-7, 2e-7, 1e-7}) {
    std::ostringstream w;
    w << "wear: {law: archard, coefficient: 2.0e-13, cycles: 3000, max_depth_step: " << D << "}\n";
    const auto run = run_wear(parse_scene(ball_scene(16, 0.006, w.str()), "jumps.yaml"));
    ASSERT_EQ(run->status, RunStatus::done) << run->message;
    scars.push_back(run->cycle_ends().back()->depth);
  }
  const double w_max = scars.back().maxCoeff();
  const double coarse = (scars[0] - scars[1]).cwiseAbs().maxCoeff() / w_max;
  const double fine = (scars[1] - scars[2]).cwiseAbs().maxCoeff() / w_max;
  std::printf(
      "[wear] scar after 3000 cycles: change %.4f of w_max when D halves from 4e-7 m, %.4f from 2e-7 m\n",
      coarse, fine);
  EXPECT_LT(fine, 0.75 * coarse);
  EXPECT_LT(fine, 0.1);
}
