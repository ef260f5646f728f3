// The axisymmetric ring path (include/torslip/solvers/axisym.hpp, src/solvers/axisym/), the whole
// solver: against Mindlin, Lubkin, Masing/Deresiewicz and gross slip, and against the 2D cone solver.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "axisym_scenes.hpp"
#include "torslip/history/history.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/reference/scene_reference.hpp"
#include "torslip/run/simulation.hpp"
#include "torslip/solvers/axisym.hpp"
#include "torslip/solvers/factories.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {
constexpr double pi = std::numbers::pi;
}  // namespace

// ---- the whole solver ------------------------------------------------------------------------

// With friction too large to slip anywhere the contact is Mindlin's stuck disc, whose torsional
// stiffness is (16/3) G_pair a³ (Reissner–Sagoci; docs/REFERENCE_DERIVATIONS.md, Mindlin). Its
// traction τ ∝ r/√(a² − r²) is singular at the rim; the graded rings resolve it with an error
// falling as n^{−3/2} (width ∝ (a − r)^{1/3} a^{2/3}/n at the rim): the tolerance 0.6 n^{−3/2}
// follows that law with a little room (the test prints the error; docs/VALIDATION.md), and the
// error falls by at least 2.5 per doubling of n.
TEST(Axisym, FullStickStiffnessIsMindlins) {
  const Spheres sp;
  double previous = 1.0;
  for (int n : {25, 50, 100, 200}) {
    const std::string yaml =
        replaced(spheres_text(24, "  control: twist\n  segments:\n    - ramp: {to: 1.0e-3, steps: 2}\n",
                              "solver: {method: axisym, rings: " + std::to_string(n) + "}\n"),
                 "friction: 0.1", "friction: 1.0e6");
    SceneRun r = run(yaml);
    ASSERT_EQ(r.status, RunStatus::done) << r.message;
    EXPECT_NEAR(r.rows.back().stick_area, pi * sp.a * sp.a, 1e-14 * pi * sp.a * sp.a) << "nothing slips";
    const double stiffness = r.rows.back().M / r.rows.back().twist;
    const double err = std::abs(stiffness / (16.0 / 3.0 * sp.Gpair() * std::pow(sp.a, 3)) - 1.0);
    EXPECT_LT(err, previous / 2.5) << "n = " << n;
    EXPECT_LT(err, 0.6 * std::pow(n, -1.5)) << "n = " << n;
    std::printf("[axisym] full stick, %3d rings: stiffness %.3e from (16/3) G a^3\n", n, err);
    previous = err;
  }
}

// Why the rings are graded: with r_k = a[1 − (1 − k/n)^{3/2}] against uniform rings (g = 1), at the
// same count, the stuck disc's stiffness (whose traction is singular at the rim) and the Lubkin
// ramp's twist (slip starts at the rim, where the Hertz pressure has a square root) are both
// markedly closer to exact; n = 90, 100, 110 so that no lucky position of the stick boundary
// decides it.
TEST(Axisym, GradedRingsBeatUniformOnes) {
  const Spheres sp;
  const std::string stuck =
      replaced(spheres_text(24, moment_ramp(0.3, 1)), "friction: 0.1", "friction: 1.0e6");
  const SceneConfig stuck_scene = parse_scene(stuck, "t.yaml");
  const SceneConfig lubkin = parse_scene(spheres(moment_ramp(0.3, 30)), "t.yaml");
  const std::vector<Target> ramp = expand_history(lubkin.history);
  const double c = 2.0 / sp.G;
  for (int n : {90, 100, 110}) {
    double stiffness_err[2], ramp_err[2];
    for (int k = 0; k < 2; ++k) {
      const double g = k == 0 ? 1.0 : ring_grading;
      {
        const Rings R = build_rings(stuck_scene, n, g);
        const RingProblem p(R, c);
        auto solver = make_axisym_solver(p, stuck_scene.solver);
        ContactState next;
        ASSERT_TRUE(solver->solve(ContactState::unloaded(n), {Control::twist, 1e-3}, next).converged);
        stiffness_err[k] = std::abs(next.M / 1e-3 / (16.0 / 3.0 * sp.Gpair() * std::pow(sp.a, 3)) - 1.0);
      }
      const Rings R = build_rings(lubkin, n, g);
      const RingProblem p(R, c);
      auto solver = make_axisym_solver(p, lubkin.solver);
      ContactState state = ContactState::unloaded(n);
      ramp_err[k] = 0.0;
      for (const Target& t : ramp) {
        ContactState next;
        ASSERT_TRUE(solver->solve(state, {Control::moment, t.value}, next).converged);
        state = std::move(next);
        ramp_err[k] = std::max(ramp_err[k], rel(state.motion.twist, sp.twist(t.value)));
      }
    }
    EXPECT_LT(stiffness_err[1], stiffness_err[0] / 5.0) << "n = " << n;
    EXPECT_LT(ramp_err[1], ramp_err[0] / 2.0) << "n = " << n;
    std::printf(
        "[axisym] %3d rings, uniform / graded: stuck-disc stiffness error %.2e / %.2e, largest Lubkin ramp "
        "twist error %.2e / %.2e\n",
        n, stiffness_err[0], stiffness_err[1], ramp_err[0], ramp_err[1]);
  }
}

// Torsion depends on G alone (docs/REFERENCE_DERIVATIONS.md): ν = 0 and ν = 0.5 at the same G give the same
// ring solution, to rounding of c = Σ(1 − ν)/G + Σ ν/G.
TEST(Axisym, TorsionDependsOnTheShearModulusAlone) {
  std::vector<double> twist;
  for (const char* body : {"{E: 160.0e9, nu: 0.0}", "{E: 240.0e9, nu: 0.5}"}) {
    const std::string yaml =
        std::string("bodies:\n  - ") + body +
        "\n  - rigid\nfriction: 0.1\ncontact:\n  regions:\n"
        "    - {shape: circle, radius: 1.0e-3, pressure: {hertz: {p0: 1.0e9}}}\ngrid: {n: 8}\n"
        "history:\n" +
        moment_ramp(0.03, 3) + "solver: {method: axisym}\n";
    SceneRun r = run(yaml);
    ASSERT_EQ(r.status, RunStatus::done) << r.message;
    twist.push_back(r.rows.back().twist);
  }
  EXPECT_NEAR(twist[0], twist[1], 1e-12 * twist[0]);
}

// Lubkin's twist of the seed paper's sphere pair (configs/lubkin_axisym.yaml: the physics of
// configs/lubkin.yaml, fields [], method auto) with the default ring count: within 0.05 % at the
// end of the ramp and at every step of it, and the stick radius within one ring width.
TEST(Axisym, LubkinRampWithTheDefaultRings) {
  const SceneConfig scene = load_scene(std::string(TORSLIP_SOURCE_DIR) + "/configs/lubkin_axisym.yaml");
  ASSERT_EQ(scene.solver.method, Method::automatic);
  Simulation sim(scene);
  ASSERT_EQ(sim.method(), Method::axisym) << "auto takes the ring path for one circle without fields";
  EXPECT_EQ(sim.problem(), nullptr);
  ASSERT_EQ(sim.grid().size(), default_rings);
  const Spheres sp;
  const ContactGrid& g = sim.grid();
  double worst = 0.0, worst_c = 0.0;
  std::string message;
  const RunStatus status = sim.run(
      [&](const StepData& d) {
        EXPECT_LE(d.residual, 1e-10);
        EXPECT_NEAR(d.state->M, d.target.value, 1e-12 * sp.Mmax());
        const double exact = sp.twist(d.target.value);
        worst = std::max(worst, rel(d.state->motion.twist, exact));
        // The stick rings form a disc from the centre; its radius against Lubkin's c(M).
        double stick = 0.0;
        int last_stick = -1;
        for (int k = 0; k < g.size(); ++k)
          if (!d.state->slip[k]) {
            EXPECT_EQ(last_stick, k - 1) << "stick rings contiguous from the centre, step " << d.index;
            last_stick = k;
            stick += g.area[k];
          }
        const double c = std::sqrt(stick / pi),
                     c_ref = reference::lubkin_stick_radius(d.target.value, sp.f, sp.P, sp.a);
        double width = 0.0;
        for (int k = 0; k < g.size(); ++k)
          if (g.r_inner[k] <= c_ref && c_ref <= g.r_outer[k]) width = g.r_outer[k] - g.r_inner[k];
        EXPECT_LE(std::abs(c - c_ref), width) << "step " << d.index;
        worst_c = std::max(worst_c, std::abs(c - c_ref) / width);
        // The rigid motion is a rotation about the circle's centre (the origin here).
        EXPECT_EQ(d.state->motion.dx, 0.0);
        EXPECT_EQ(d.state->motion.dy, 0.0);
      },
      nullptr, message);
  ASSERT_EQ(status, RunStatus::done) << message;
  const double final_err = rel(sim.state().motion.twist, 2.53424e-3);
  EXPECT_LT(final_err, 5e-4) << "the seed paper's example: exact pair twist 2.53424e-3 rad";
  EXPECT_NEAR(sim.state().motion.twist, sp.twist(0.3), 5e-4 * sp.twist(0.3));
  EXPECT_LT(worst, 5e-4);
  std::printf(
      "[axisym] Lubkin ramp, %d rings: final twist %.4e from exact, largest over the ramp %.2e, "
      "stick radius within %.2f ring widths\n",
      default_rings, rel(sim.state().motion.twist, sp.twist(0.3)), worst, worst_c);
}

// The twist error over the whole ramp shrinks as the rings refine (n, 2n, 4n, 8n). The stick
// boundary moves from ring to ring, so the error is not a clean power of n, but its largest value
// over the ramp falls by more than 2 per doubling (the test prints it; docs/VALIDATION.md).
TEST(Axisym, TwistErrorShrinksWithTheRingCount) {
  const Spheres sp;
  double previous = 1.0;
  for (int n : {25, 50, 100, 200}) {
    SceneRun r = run(spheres(moment_ramp(0.3, 30), n));
    ASSERT_EQ(r.status, RunStatus::done) << r.message;
    double worst = 0.0;
    for (const Row& row : r.rows) worst = std::max(worst, rel(row.twist, sp.twist(row.target)));
    EXPECT_LT(worst, previous / 2.0) << "n = " << n;
    std::printf("[axisym] Lubkin ramp, %3d rings: largest twist error %.2e, final %.2e\n", n, worst,
                rel(r.rows.back().twist, sp.twist(0.3)));
    previous = worst;
  }
}

// Unloading and reloading. On rings Masing's rule is exact for the discrete problem too: the
// unloading increment is the virgin solution for twice the friction bound, that is
// γ = γ* − 2 γ_v,rings((M* − M)/2) with the rings' own virgin curve (a stuck disc with a slipping
// annulus reversed, and the problem homogeneous in the bound), so it holds to the solver's
// tolerance; and the loop closes exactly. Against the closed form the error is that of the rings.
TEST(Axisym, UnloadingAndReloadingFollowMasing) {
  const Spheres sp;
  for (double fraction : {0.3, 0.6, 0.9}) {
    SCOPED_TRACE(fraction);
    const double Ms = fraction * sp.Mmax();
    const int n = 100;
    SceneRun loop = run(spheres("  control: moment\n  segments:\n    - ramp: {to: " + num(Ms) +
                                    ", steps: 6}\n"
                                    "    - ramp: {to: " +
                                    num(-Ms) + ", steps: 12}\n    - ramp: {to: " + num(Ms) + ", steps: 12}\n",
                                n));
    ASSERT_EQ(loop.status, RunStatus::done) << loop.message;
    // The rings' virgin curve at the half-moments (M* − M)/2 = M*/12, 2M*/12, ..., M*.
    SceneRun virgin = run(spheres(moment_ramp(Ms, 12), n));
    ASSERT_EQ(virgin.status, RunStatus::done) << virgin.message;
    const double gs = loop.rows[5].twist;
    double exact_err = 0.0;
    for (int k = 1; k <= 12; ++k) {
      const double down = loop.rows[5 + k].twist, up = loop.rows[17 + k].twist;
      // M = M* − k M*/6: (M* − M)/2 = k M*/12, the k-th virgin step.
      EXPECT_NEAR(down, gs - 2.0 * virgin.rows[k - 1].twist, 1e-9 * gs) << "unloading step " << k;
      EXPECT_NEAR(up, -gs + 2.0 * virgin.rows[k - 1].twist, 1e-9 * gs) << "reloading step " << k;
      const double M = loop.rows[5 + k].target;
      exact_err = std::max(exact_err,
                           std::abs(down - (sp.twist(Ms) - 2.0 * sp.twist((Ms - M) / 2.0))) / sp.twist(Ms));
    }
    EXPECT_NEAR(loop.rows.back().twist, gs, 1e-9 * gs) << "the loop closes";
    // Against the closed form the branch inherits the virgin curve's error at 100 rings (below
    // 3e-4 of the twist over the Lubkin ramp), doubled by the branch's factor 2 and some margin.
    EXPECT_LT(exact_err, 1e-3) << "against Masing on Lubkin's curve";
    std::printf("[axisym] Masing at %.1f M_max, %d rings: unloading branch %.1e from the closed form\n",
                fraction, n, exact_err);
    // The same with the reference helpers the 2D tests use.
    std::vector<double> moments;
    for (const Row& row : loop.rows) moments.push_back(row.target);
    const std::vector<double> masing = reference_twists(*scene_reference(loop.sim->scene()), moments);
    for (std::size_t i = 0; i < moments.size(); ++i)
      EXPECT_NEAR(loop.rows[i].twist, masing[i], 1e-3 * sp.twist(Ms)) << "step " << i;
  }
}

// A Deresiewicz cycle ±M*: the frictional work of the last cycle against the closed form
// W = 4M*γ* − 8∫_0^{M*} γ_v dM (docs/REFERENCE_DERIVATIONS.md) shrinks as the rings refine, and equals the
// loop area ∮ M dγ up to the time discretisation (trapezoidal area against end-of-step forces).
TEST(Axisym, DeresiewiczCycleDissipation) {
  const Spheres sp;
  const double Ms = 0.6 * sp.Mmax();
  const double W_exact = reference::cycle_dissipation([&](double M) { return sp.twist(M); }, Ms);
  double previous = 1.0;
  for (int n : {25, 50, 100}) {
    SceneRun r = run(spheres("  control: moment\n  segments:\n    - cycle: {amplitude: " + num(Ms) +
                                 ", cycles: 2, steps_per_cycle: 40, shape: triangle}\n",
                             n));
    ASSERT_EQ(r.status, RunStatus::done) << r.message;
    ASSERT_EQ(r.rows.size(), 80u);
    // One loop: from the first peak +M* (step 9) through −M* to the second peak (step 49).
    for (std::size_t i = 1; i < r.rows.size(); ++i)
      EXPECT_GE(r.rows[i].dissipation, r.rows[i - 1].dissipation) << "step " << i;
    const double W = r.rows[49].dissipation - r.rows[9].dissipation;
    double area = 0.0;
    for (std::size_t i = 10; i <= 49; ++i)
      area += 0.5 * (r.rows[i].M + r.rows[i - 1].M) * (r.rows[i].twist - r.rows[i - 1].twist);
    EXPECT_NEAR(W / area, 1.0, 5e-3) << "n = " << n;
    const double err = std::abs(W / W_exact - 1.0);
    EXPECT_LT(err, previous) << "n = " << n;
    std::printf("[axisym] Deresiewicz cycle, %3d rings: dissipation %.2e from the closed form\n", n, err);
    previous = err;
  }
  EXPECT_LT(previous, 2e-3);
}

// Twist control through gross slip: the moment levels off at Σ bound_i m_i, every ring slipping;
// a reversal unloads elastically at once. Under moment control a target at or past it stops the
// run with exit 3 before the step, every finished step kept.
TEST(Axisym, GrossSlip) {
  SceneRun r = run(spheres(
      "  control: twist\n  segments:\n    - ramp: {to: 0.02, steps: 10}\n    - ramp: {to: 0.2, steps: 3}\n"
      "    - ramp: {to: 0.0, steps: 4}\n"));
  ASSERT_EQ(r.status, RunStatus::done) << r.message;
  const RingProblem& p = *r.sim->rings();
  EXPECT_NEAR(p.max_moment, (p.bound.array() * p.rings.moment.array()).sum(), 1e-15 * p.max_moment);
  const Spheres sp;
  EXPECT_NEAR(p.max_moment / sp.Mmax(), 1.0, 1e-4) << "3 pi f P a / 16 within the rings' error";
  std::printf("[axisym] largest moment, %d rings: %.8g N*m, %.1e from 3 pi f P a/16\n", p.size(),
              p.max_moment, p.max_moment / sp.Mmax() - 1.0);
  EXPECT_NEAR(r.sim->max_moment(), p.max_moment, 0.0);
  for (std::size_t i = 10; i <= 12; ++i) {
    EXPECT_NEAR(r.rows[i].M, p.max_moment, 1e-12 * p.max_moment) << "step " << i;
    EXPECT_EQ(r.rows[i].stick_area, 0.0);
  }
  EXPECT_LT(r.rows[13].M, 0.9 * p.max_moment);

  SceneRun over = run(spheres(moment_ramp(0.6, 10)));
  EXPECT_EQ(over.status, RunStatus::gross_slip);
  EXPECT_EQ(over.rows.size(), 8u) << "0.06 ... 0.48 N*m below M_max = 0.523 N*m";
  EXPECT_NE(over.message.find("largest moment the contact can carry"), std::string::npos) << over.message;

  // Just below it only the innermost rings stick, and the step converges.
  SceneRun near = run(spheres("  control: moment\n  segments:\n    - table: {values: [" +
                              num(0.999999 * p.max_moment) + "]}\n"));
  ASSERT_EQ(near.status, RunStatus::done) << near.message;
  EXPECT_GT(near.rows[0].stick_area, 0.0);
  EXPECT_LT(near.rows[0].stick_area, 0.01 * pi * sp.a * sp.a);
}

// The rings and the 2D cone solver on the same scene agree within the 2D grid's error: their
// difference is the grid's own error (the rings' is below 3e-4 here) and shrinks as the grid
// refines like it: at the end of the ramp second order (3.2 % at n = 12, 0.88 % at n = 24,
// docs/VALIDATION.md), so by more than 3 from n = 12 to 24; over the ramp the smallest moments
// dominate, where the nearly stuck traction's rim singularity makes it first order in h/a
// (WholeScene.LubkinTwistAndStickRadiusAlongTheRamp), so by more than 1.5.
TEST(Axisym, AgreesWithTheConeSolverWithinTheGridError) {
  const Spheres sp;
  SceneRun rings = run(spheres(moment_ramp(0.3, 10)));
  ASSERT_EQ(rings.status, RunStatus::done) << rings.message;
  double previous = 1.0, previous_final = 1.0;
  for (int n : {12, 24}) {
    const std::string yaml = replaced(spheres(moment_ramp(0.3, 10), 0, "cone"), "grid: {n: 24}",
                                      "grid: {n: " + std::to_string(n) + "}");
    SceneRun grid = run(yaml);
    ASSERT_EQ(grid.status, RunStatus::done) << grid.message;
    ASSERT_EQ(grid.sim->method(), Method::cone);
    double diff = 0.0;
    for (std::size_t i = 0; i < rings.rows.size(); ++i) {
      diff = std::max(diff, rel(grid.rows[i].twist, rings.rows[i].twist));
      EXPECT_NEAR(grid.rows[i].M, rings.rows[i].M, 1e-9 * sp.Mmax());
    }
    // The 2D error at the end, measured against Lubkin: the rings sit at its side.
    const double grid_err = rel(grid.rows.back().twist, sp.twist(0.3));
    const double final_diff = rel(grid.rows.back().twist, rings.rows.back().twist);
    EXPECT_NEAR(final_diff, grid_err, 0.02 * grid_err) << "n = " << n;
    EXPECT_LT(final_diff, previous_final / 3.0) << "n = " << n;
    EXPECT_LT(diff, previous / 1.5) << "n = " << n;
    std::printf(
        "[axisym] 2D grid n = %d against the rings: twist difference %.2e at the end (2D error %.2e), "
        "%.2e the largest over the ramp\n",
        n, final_diff, grid_err, diff);
    previous = diff;
    previous_final = final_diff;
  }
}
