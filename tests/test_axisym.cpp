// The axisymmetric ring path (include/torslip/axisym.hpp, src/axisym.cpp, src/solvers/axisym.cpp):
// the ring kernel and influence coefficients against independent quadratures, the whole solver
// against Mindlin, Lubkin, Masing/Deresiewicz and gross slip, against the 2D cone solver, and the
// program's choice of path, files and exit statuses.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "adaptive_quadrature.hpp"
#include "scene_runner.hpp"
#include "torslip/solvers/axisym.hpp"
#include "torslip/run/simulation.hpp"
#include "torslip/history/history.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "study.hpp"
#include "torslip/reference/scene_reference.hpp"

using namespace torslip;
using torslip::testing::Spheres;

#include "cli_runner.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double pi = std::numbers::pi;

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// The seed paper's sphere pair with a history block, on the ring path (or `method`).
std::string spheres(const std::string& history, int rings = 0, const std::string& method = "axisym") {
  return "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\ncontact:\n"
         "  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: {n: 24}\nhistory:\n" + history +
         "solver: {method: " + method + ", tolerance: 1.0e-10" + (rings ? ", rings: " + std::to_string(rings) : "") +
         "}\n";
}

std::string moment_ramp(double to, int steps) {
  return "  control: moment\n  segments:\n    - ramp: {to: " + num(to) + ", steps: " + std::to_string(steps) + "}\n";
}

struct Row {
  double target = 0, M = 0, twist = 0, dx = 0, dy = 0, stick_area = 0, dissipation = 0, residual = 0;
  int iterations = 0;
};

struct Outcome {
  std::unique_ptr<Simulation> sim;
  std::vector<Row> rows;
  RunStatus status = RunStatus::done;
  std::string message;
};

// Runs a scene through the driver's loop (step splitting and the gross-slip check included).
Outcome run(const std::string& yaml) {
  Outcome r;
  r.sim = std::make_unique<Simulation>(parse_scene(yaml, "test.yaml"));
  const ContactGrid& g = r.sim->grid();
  r.status = r.sim->run(
      [&](const StepData& d) {
        Row row;
        row.target = d.target.value;
        row.M = d.state->M;
        row.twist = d.state->motion.twist;
        row.dx = d.state->motion.dx;
        row.dy = d.state->motion.dy;
        for (int k = 0; k < g.size(); ++k)
          if (!d.state->slip[k]) row.stick_area += g.area[k];
        row.dissipation = d.dissipation;
        row.residual = d.residual;
        row.iterations = d.iterations;
        r.rows.push_back(row);
      },
      nullptr, r.message);
  return r;
}

// W(r, s) by the angle integral of its definition, adaptive Gauss–Kronrod, split at φ = π where the
// integrand of cos φ/|x − x'| is smooth and peaked at φ = 0 (width |r − s|/r).
double kernel_by_angle(double r, double s) {
  const auto f = [&](double phi) {
    const double h = std::sin(0.5 * phi);
    return std::cos(phi) / std::sqrt((r - s) * (r - s) + 4.0 * r * s * h * h);  // ρ² without cancellation
  };
  const double scale = 1.0 / std::max(r, s);
  return 2.0 * torslip::testing::integrate(f, 0.0, pi, 1e-15 * scale);
}

// ∫_lo^hi W(r, s) s ds by swapping the integrals: the s integral of s/|x − x'| is elementary,
//   ∫ s ds/ρ = ρ + r cos φ asinh((s − r cos φ)/(r sin φ)) (+ a function of φ alone),
// ρ² = s² − 2 r s cos φ + r², which leaves one φ integral with at most a logarithmic singularity
// at φ = 0 (where the ring holds r), for adaptive Gauss–Kronrod. Independent of the elliptic
// integrals and of the library's s quadrature.
double ring_integral_by_angle(double r, double lo, double hi) {
  const auto f = [&](double phi) {
    const double c = std::cos(phi), b = r * std::sin(phi);
    const double x0 = lo - r * c, x1 = hi - r * c;
    const double rho0 = std::hypot(x0, b), rho1 = std::hypot(x1, b);
    // Both differences without cancellation for a narrow ring: ρ1 − ρ0 = (x1² − x0²)/(ρ1 + ρ0), and
    // asinh(x1/b) − asinh(x0/b) = asinh((x1² − x0²)/(x1 ρ0 + x0 ρ1)) where x0, x1 have one sign.
    const double dx2 = (hi - lo) * (x1 + x0);
    const double drho = dx2 / (rho1 + rho0);
    const double dasinh = x0 * x1 > 0.0 ? std::asinh(dx2 / (x1 * rho0 + x0 * rho1))
                                        : std::asinh(x1 / b) - std::asinh(x0 / b);
    return c * (drho + r * c * dasinh);
  };
  const double scale = hi - lo;
  return 2.0 * torslip::testing::integrate(f, 0.0, pi, 1e-15 * scale);
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

// ---- the kernel ------------------------------------------------------------------------------

// W from the series and the AGM against its definition (an angle integral) and, away from the
// singularity and from the cancellation at small m, against std::comp_ellint_1/2 (modulus k = √m).
TEST(RingKernel, MatchesItsDefinitionAndTheEllipticForm) {
  const double r = 1.0e-3;
  double worst_angle = 0.0, worst_std = 0.0;
  for (double alpha : {1e-3, 0.1, 0.3, 0.5, 0.5000001, 0.7, 0.9, 0.99, 0.999, 1.0 - 1e-6}) {
    for (double s : {alpha * r, r / alpha}) {
      const double W = ring_kernel(r, s);
      // The angle integral is resolved to about 1e-14; 1e-12 leaves room for its peaked integrand.
      EXPECT_NEAR(W, kernel_by_angle(r, s), 1e-12 * std::abs(W)) << "s/r = " << s / r;
      worst_angle = std::max(worst_angle, rel(W, kernel_by_angle(r, s)));
      const double m = 4.0 * r * s / ((r + s) * (r + s));
      if (alpha >= 0.3 && 1.0 - m >= 1e-4) {
        // std::comp_ellint_* take the modulus; 1 − m is rounded to about ε/(1 − m) relative.
        const double k = std::sqrt(m);
        const double W_std = 4.0 * ((2.0 - m) * std::comp_ellint_1(k) - 2.0 * std::comp_ellint_2(k)) / ((r + s) * m);
        EXPECT_NEAR(W, W_std, 1e-11 * std::abs(W)) << "s/r = " << s / r;
        worst_std = std::max(worst_std, rel(W, W_std));
      }
    }
  }
  // Far from the ring: W → π s/r² (s ≪ r) with the relative correction (3/8)(s/r)².
  EXPECT_NEAR(ring_kernel(r, 1e-4 * r) / (pi * 1e-4 / r), 1.0, 1e-8);
  // Next to the singularity W ≈ (2/r)[ln(8r/|d|) − 2]: the offset form keeps it finite and right.
  for (double d : {1e-9 * r, -1e-12 * r, 1e-15 * r}) {
    const double W = ring_kernel_offset(r, d), lead = 2.0 / r * (std::log(8.0 * r / std::abs(d)) - 2.0);
    EXPECT_NEAR(W, lead, 1e-6 * lead) << "d/r = " << d / r;
  }
  std::printf("[axisym] kernel: largest difference %.1e from the angle integral, %.1e from std::comp_ellint\n",
              worst_angle, worst_std);
}

// Every coefficient of a 12-ring matrix, and the near and far ones of 100 rings, against the
// swapped-order angle quadrature. Both sides are accurate to about 1e-14 relative; 1e-9 is the
// tolerance the formulation needs (far below the discretisation error of 1e-5 and up).
TEST(RingKernel, InfluenceCoefficientsMatchAnIndependentQuadrature) {
  SceneConfig scene = parse_scene(spheres(moment_ramp(0.1, 1)), "t.yaml");
  double worst = 0.0;
  for (int n : {12, 100}) {
    const Rings R = build_rings(scene, n);
    std::vector<std::pair<int, int>> entries;
    if (n == 12) {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) entries.push_back({i, j});
    } else {
      for (int i : {0, 1, 2, 37, 50, 97, 98, 99})
        for (int j : {0, 1, 2, i - 1, i, i + 1, 49, 98, 99})
          if (j >= 0 && j < n) entries.push_back({i, j});
    }
    for (auto [i, j] : entries) {
      const double lib = ring_integral(R.r[i], R.lo[j], R.hi[j]);
      const double ref = ring_integral_by_angle(R.r[i], R.lo[j], R.hi[j]);
      EXPECT_NEAR(lib, ref, 1e-9 * std::abs(ref)) << "n = " << n << ", C(" << i << ", " << j << ")";
      worst = std::max(worst, rel(lib, ref));
    }
    // The matrix is these integrals times c/2π.
    const Eigen::MatrixXd C = ring_influence(R, 2.0);
    EXPECT_NEAR(C(n / 2, n / 2), ring_integral(R.r[n / 2], R.lo[n / 2], R.hi[n / 2]) / pi, 1e-15 * C(n / 2, n / 2));
  }
  std::printf("[axisym] influence coefficients: largest relative difference %.1e\n", worst);
}

// The rings tile the disc and carry exactly the load: areas to π a², forces to P, and the graded
// edges r_k = a[1 − (1 − k/n)^{3/2}].
TEST(RingKernel, RingsTileTheDiscAndCarryTheLoad) {
  for (const char* contact : {"  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\n",
                              "  regions:\n    - {shape: circle, radius: 1.0e-3, center: [2.0e-3, -1.0e-3], pressure: {uniform: 1.0e9}}\n"}) {
    SCOPED_TRACE(contact);
    const std::string yaml = std::string("bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - rigid\nfriction: 0.1\ncontact:\n") +
                             contact + "grid: {n: 8}\nhistory:\n" + moment_ramp(0.01, 1);
    const SceneConfig scene = parse_scene(yaml, "t.yaml");
    const Rings R = build_rings(scene, 50);
    const double a = R.a;
    EXPECT_NEAR(R.area.sum(), pi * a * a, 1e-14 * pi * a * a);
    EXPECT_NEAR(R.P.sum(), R.load, 1e-14 * R.load);
    EXPECT_EQ(R.lo[0], 0.0);
    EXPECT_EQ(R.hi[49], a);
    for (int i = 0; i < 50; ++i) {
      EXPECT_NEAR(R.hi[i], a * (1.0 - std::pow(1.0 - (i + 1) / 50.0, 1.5)), 1e-15 * a);
      if (i > 0) EXPECT_EQ(R.lo[i], R.hi[i - 1]);
      EXPECT_GT(R.r[i], R.lo[i]);
      EXPECT_LT(R.r[i], R.hi[i]);
      EXPECT_GT(R.P[i], 0.0);
    }
    const ContactGrid g = ring_grid(R);
    EXPECT_EQ(g.size(), 50);
    EXPECT_NEAR(g.x[10] - R.centre.x(), R.r[10], 1e-15 * a);
    EXPECT_EQ(g.y[10], R.centre.y());
    EXPECT_NEAR(g.region_load[0], R.load, 1e-14 * R.load);
  }
}

// ---- the whole solver ------------------------------------------------------------------------

// With friction too large to slip anywhere the contact is Mindlin's stuck disc, whose torsional
// stiffness is (16/3) G_pair a³ (Reissner–Sagoci; REFERENCES.md, "No slip"). Its traction
// τ ∝ r/√(a² − r²) is singular at the rim; the graded rings resolve it with an error falling as
// n^{−3/2} (width ∝ (a − r)^{1/3} a^{2/3}/n at the rim): the tolerance 0.6 n^{−3/2} follows that
// law (0.53 n^{−3/2} measured at n = 25), and the error falls by at least 2.5 per doubling of n.
TEST(Axisym, FullStickStiffnessIsMindlins) {
  const Spheres sp;
  double previous = 1.0;
  for (int n : {25, 50, 100, 200}) {
    const std::string yaml = "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 1.0e6\ncontact:\n"
                             "  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: {n: 24}\nhistory:\n"
                             "  control: twist\n  segments:\n    - ramp: {to: 1.0e-3, steps: 2}\n"
                             "solver: {method: axisym, rings: " + std::to_string(n) + "}\n";
    Outcome r = run(yaml);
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
  const std::string stuck = "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 1.0e6\ncontact:\n"
                            "  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: {n: 24}\nhistory:\n" + moment_ramp(0.3, 1);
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
    std::printf("[axisym] %3d rings, uniform / graded: stuck-disc stiffness error %.2e / %.2e, largest Lubkin ramp "
                "twist error %.2e / %.2e\n", n, stiffness_err[0], stiffness_err[1], ramp_err[0], ramp_err[1]);
  }
}

// Torsion depends on G alone (REFERENCES.md): ν = 0 and ν = 0.5 at the same G give the same ring
// solution, to rounding of c = Σ(1 − ν)/G + Σ ν/G.
TEST(Axisym, TorsionDependsOnTheShearModulusAlone) {
  std::vector<double> twist;
  for (const char* body : {"{E: 160.0e9, nu: 0.0}", "{E: 240.0e9, nu: 0.5}"}) {
    const std::string yaml = std::string("bodies:\n  - ") + body + "\n  - rigid\nfriction: 0.1\ncontact:\n  regions:\n"
                             "    - {shape: circle, radius: 1.0e-3, pressure: {hertz: {p0: 1.0e9}}}\ngrid: {n: 8}\n"
                             "history:\n" + moment_ramp(0.03, 3) + "solver: {method: axisym}\n";
    Outcome r = run(yaml);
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
        const double c = std::sqrt(stick / pi), c_ref = reference::lubkin_stick_radius(d.target.value, sp.f, sp.P, sp.a);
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
  std::printf("[axisym] Lubkin ramp, %d rings: final twist %.4e from exact, largest over the ramp %.2e, "
              "stick radius within %.2f ring widths\n",
              default_rings, rel(sim.state().motion.twist, sp.twist(0.3)), worst, worst_c);
}

// The twist error over the whole ramp shrinks as the rings refine (n, 2n, 4n, 8n). The stick
// boundary moves from ring to ring, so the error is not a clean power of n, but its largest value
// over the ramp falls by more than 2 per doubling (measured: 3.7e-3, 7.3e-4, 2.7e-4, 4.8e-5).
TEST(Axisym, TwistErrorShrinksWithTheRingCount) {
  const Spheres sp;
  double previous = 1.0;
  for (int n : {25, 50, 100, 200}) {
    Outcome r = run(spheres(moment_ramp(0.3, 30), n));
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
    Outcome loop = run(spheres("  control: moment\n  segments:\n    - ramp: {to: " + num(Ms) + ", steps: 6}\n"
                           "    - ramp: {to: " + num(-Ms) + ", steps: 12}\n    - ramp: {to: " + num(Ms) +
                               ", steps: 12}\n", n));
    ASSERT_EQ(loop.status, RunStatus::done) << loop.message;
    // The rings' virgin curve at the half-moments (M* − M)/2 = M*/12, 2M*/12, ..., M*.
    Outcome virgin = run(spheres(moment_ramp(Ms, 12), n));
    ASSERT_EQ(virgin.status, RunStatus::done) << virgin.message;
    const double gs = loop.rows[5].twist;
    double exact_err = 0.0;
    for (int k = 1; k <= 12; ++k) {
      const double down = loop.rows[5 + k].twist, up = loop.rows[17 + k].twist;
      // M = M* − k M*/6: (M* − M)/2 = k M*/12, the k-th virgin step.
      EXPECT_NEAR(down, gs - 2.0 * virgin.rows[k - 1].twist, 1e-9 * gs) << "unloading step " << k;
      EXPECT_NEAR(up, -gs + 2.0 * virgin.rows[k - 1].twist, 1e-9 * gs) << "reloading step " << k;
      const double M = loop.rows[5 + k].target;
      exact_err = std::max(exact_err, std::abs(down - (sp.twist(Ms) - 2.0 * sp.twist((Ms - M) / 2.0))) / sp.twist(Ms));
    }
    EXPECT_NEAR(loop.rows.back().twist, gs, 1e-9 * gs) << "the loop closes";
    // Against the closed form the branch inherits the virgin curve's error at 100 rings (below
    // 3e-4 of the twist over the Lubkin ramp), doubled by the branch's factor 2 and some margin.
    EXPECT_LT(exact_err, 1e-3) << "against Masing on Lubkin's curve";
    std::printf("[axisym] Masing at %.1f M_max, %d rings: unloading branch %.1e from the closed form\n", fraction, n,
                exact_err);
    // The same with the reference helpers the 2D tests use.
    std::vector<double> moments;
    for (const Row& row : loop.rows) moments.push_back(row.target);
    const std::vector<double> masing = reference_twists(*scene_reference(loop.sim->scene()), moments);
    for (std::size_t i = 0; i < moments.size(); ++i)
      EXPECT_NEAR(loop.rows[i].twist, masing[i], 1e-3 * sp.twist(Ms)) << "step " << i;
  }
}

// A Deresiewicz cycle ±M*: the frictional work of the last cycle against the closed form
// W = 4M*γ* − 8∫_0^{M*} γ_v dM (REFERENCES.md) shrinks as the rings refine, and equals the loop
// area ∮ M dγ up to the time discretisation (trapezoidal area against end-of-step forces).
TEST(Axisym, DeresiewiczCycleDissipation) {
  const Spheres sp;
  const double Ms = 0.6 * sp.Mmax();
  const double W_exact = reference::cycle_dissipation([&](double M) { return sp.twist(M); }, Ms);
  double previous = 1.0;
  for (int n : {25, 50, 100}) {
    Outcome r = run(spheres("  control: moment\n  segments:\n    - cycle: {amplitude: " + num(Ms) +
                            ", cycles: 2, steps_per_cycle: 40, shape: triangle}\n", n));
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
  Outcome r = run(spheres("  control: twist\n  segments:\n    - ramp: {to: 0.02, steps: 10}\n    - ramp: {to: 0.2, steps: 3}\n"
                      "    - ramp: {to: 0.0, steps: 4}\n"));
  ASSERT_EQ(r.status, RunStatus::done) << r.message;
  const RingProblem& p = *r.sim->rings();
  EXPECT_NEAR(p.max_moment, (p.bound.array() * p.rings.moment.array()).sum(), 1e-15 * p.max_moment);
  const Spheres sp;
  EXPECT_NEAR(p.max_moment / sp.Mmax(), 1.0, 1e-4) << "3 pi f P a / 16 within the rings' error";
  std::printf("[axisym] largest moment, %d rings: %.8g N*m, %.1e from 3 pi f P a/16\n", p.size(), p.max_moment,
              p.max_moment / sp.Mmax() - 1.0);
  EXPECT_NEAR(r.sim->max_moment(), p.max_moment, 0.0);
  for (std::size_t i = 10; i <= 12; ++i) {
    EXPECT_NEAR(r.rows[i].M, p.max_moment, 1e-12 * p.max_moment) << "step " << i;
    EXPECT_EQ(r.rows[i].stick_area, 0.0);
  }
  EXPECT_LT(r.rows[13].M, 0.9 * p.max_moment);

  Outcome over = run(spheres(moment_ramp(0.6, 10)));
  EXPECT_EQ(over.status, RunStatus::gross_slip);
  EXPECT_EQ(over.rows.size(), 8u) << "0.06 ... 0.48 N*m below M_max = 0.523 N*m";
  EXPECT_NE(over.message.find("largest moment the contact can carry"), std::string::npos) << over.message;

  // Just below it only the innermost rings stick, and the step converges.
  Outcome near = run(spheres("  control: moment\n  segments:\n    - table: {values: [" + num(0.999999 * p.max_moment) + "]}\n"));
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
  Outcome rings = run(spheres(moment_ramp(0.3, 10)));
  ASSERT_EQ(rings.status, RunStatus::done) << rings.message;
  double previous = 1.0, previous_final = 1.0;
  for (int n : {12, 24}) {
    std::string yaml = spheres(moment_ramp(0.3, 10), 0, "cone");
    yaml.replace(yaml.find("grid: {n: 24}"), 13, "grid: {n: " + std::to_string(n) + "}");
    Outcome grid = run(yaml);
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
    std::printf("[axisym] 2D grid n = %d against the rings: twist difference %.2e at the end (2D error %.2e), "
                "%.2e the largest over the ramp\n", n, final_diff, grid_err, diff);
    previous = diff;
    previous_final = final_diff;
  }
}

// ---- the choice of path, the files and the exit statuses --------------------------------------

TEST(AxisymChoice, AutoTakesTheRingsOnlyWhereTheSceneQualifies) {
  const std::string base = spheres(moment_ramp(0.1, 1), 0, "auto");
  EXPECT_EQ(resolved_method(parse_scene(base, "t.yaml")), Method::axisym);
  EXPECT_EQ(resolved_method(parse_scene(base + "output: {fields: [state]}\n", "t.yaml")), Method::cone);
  std::string op = base;
  op.replace(op.find("method: auto"), 12, "method: auto, operator: fft");
  EXPECT_EQ(resolved_method(parse_scene(op, "t.yaml")), Method::cone);
  EXPECT_EQ(resolved_method(load_scene(std::string(TORSLIP_SOURCE_DIR) + "/configs/lubkin.yaml")), Method::cone)
      << "lubkin.yaml asks for fields: it stays on the 2D grid";
  const std::string two = "bodies: [{E: 207.0e9, nu: 0.3}, rigid]\nfriction: 0.1\ncontact:\n  regions:\n"
                          "    - {shape: circle, radius: 1.0e-3, pressure: {uniform: 1.0e8}}\n"
                          "    - {shape: circle, radius: 1.0e-3, center: [5.0e-3, 0.0], pressure: {uniform: 1.0e8}}\n"
                          "grid: {n: 8}\nhistory:\n" + moment_ramp(0.01, 1);
  EXPECT_EQ(resolved_method(parse_scene(two, "t.yaml")), Method::cone);
  const std::string ellipse = "bodies: [{E: 207.0e9, nu: 0.3}, rigid]\nfriction: 0.1\ncontact:\n  regions:\n"
                              "    - {shape: ellipse, semi_axes: [1.0e-3, 1.0e-3], pressure: {uniform: 1.0e8}}\n"
                              "grid: {n: 8}\nhistory:\n" + moment_ramp(0.01, 1);
  EXPECT_EQ(resolved_method(parse_scene(ellipse, "t.yaml")), Method::cone) << "only the shape circle";

  // The keys themselves.
  const SceneConfig forced = parse_scene(spheres(moment_ramp(0.1, 1), 50), "t.yaml");
  EXPECT_EQ(forced.solver.method, Method::axisym);
  EXPECT_EQ(forced.solver.rings, 50);
  for (const char* bad : {"rings: 1", "rings: 5000", "rings: 2.5"}) {
    std::string yaml = spheres(moment_ramp(0.1, 1));
    yaml.replace(yaml.find("tolerance: 1.0e-10"), 18, bad);
    try {
      parse_scene(yaml, "t.yaml");
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "solver.rings") << bad;
      EXPECT_EQ(e.mark().line, 12) << bad;
    }
  }
}

// `torslip study --solvers axisym`: the grid values are ring counts, the rows join the table.
TEST(AxisymChoice, StudyTakesAxisymAsASolver) {
  const fs::path d = fs::temp_directory_path() / ("torslip_axisym_study_" + std::to_string(::getpid()));
  fs::create_directories(d);
  StudyOptions opt;
  opt.grids = {25, 50};
  opt.solvers = {"axisym"};
  opt.csv = (d / "s.csv").string();
  std::ostringstream log, err;
  // lubkin.yaml asks for fields: the study drops them for axisym (it records none).
  const SceneConfig scene = load_scene(std::string(TORSLIP_SOURCE_DIR) + "/configs/lubkin.yaml");
  ASSERT_EQ(run_study(scene, opt, log, err), exit_done) << err.str();
  std::ifstream in(opt.csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].rfind("axisym,25,25,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("axisym,50,50,", 0), 0u) << rows[1];
  EXPECT_NE(log.str().find("25 rings"), std::string::npos) << log.str();
  fs::remove_all(d);
}

namespace {

using Cli = torslip::testing::CommandResult;
using torslip::testing::write_file;

Cli cli(const std::string& args) {
  return torslip::testing::capture(std::string(TORSLIP_BINARY) + " " + args + " 2>&1");
}

fs::path temp_dir(const std::string& name) { return torslip::testing::temp_dir("axisym", name); }

std::string header(const std::string& csv) {
  std::ifstream in(csv);
  std::string h;
  std::getline(in, h);
  return h;
}

std::string attribute(const std::string& file, const char* name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  std::string value;
  if (f >= 0 && H5Aexists(f, name) > 0) {
    const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
    const hid_t t = H5Aget_type(a);
    char* s = nullptr;
    if (H5Aread(a, t, &s) >= 0 && s) value = s;
    H5free_memory(s);
    H5Tclose(t);
    H5Aclose(a);
  }
  if (f >= 0) H5Fclose(f);
  return value;
}

bool exists(const std::string& file, const char* path) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const bool ok = f >= 0 && H5Lexists(f, path, H5P_DEFAULT) > 0;
  if (f >= 0) H5Fclose(f);
  return ok;
}

}  // namespace

// The ring path writes exactly the names the 2D path writes (INTERFACE.md), plus its own
// attributes, and says in its log which path it took.
TEST(AxisymCli, WritesTheSameSeriesAndSaysWhichPathItTook) {
  const fs::path d = temp_dir("files");
  const std::string history = "  control: moment\n  segments:\n    - ramp: {to: 0.3, steps: 5}\n";
  const Cli rings = cli("run " + write_file(d / "r.yaml", spheres(history, 0, "auto") + "output: {fields: []}\n") + " -o " +
                        (d / "r.h5").string() + " --csv " + (d / "r.csv").string());
  ASSERT_EQ(rings.status, 0) << rings.output;
  EXPECT_NE(rings.output.find("axisymmetric path: 100 rings across the radius"), std::string::npos) << rings.output;
  EXPECT_NE(rings.output.find("grid key is not used"), std::string::npos) << rings.output;
  EXPECT_NE(rings.output.find("ring widths"), std::string::npos) << rings.output;
  const Cli grid = cli("run " + write_file(d / "g.yaml", spheres(history, 0, "cone")) + " -o " + (d / "g.h5").string() +
                       " --csv " + (d / "g.csv").string() + " --quiet");
  ASSERT_EQ(grid.status, 0) << grid.output;
  EXPECT_EQ(header((d / "r.csv").string()), header((d / "g.csv").string()));
  const std::string h5 = (d / "r.h5").string();
  EXPECT_EQ(attribute(h5, "solver"), "axisym");
  EXPECT_EQ(attribute(h5, "operator"), "none (rings)");
  EXPECT_NE(attribute(h5, "geometry").find("axisymmetric rings"), std::string::npos);
  EXPECT_NE(attribute((d / "g.h5").string(), "geometry").find("square elements"), std::string::npos);
  for (const char* p : {"/series/M", "/series/twist", "/series/xc", "/series/stick_fraction_0", "/grid/x", "/grid/area",
                        "/grid/r_inner", "/grid/r_outer"})
    EXPECT_TRUE(exists(h5, p)) << p;
  EXPECT_FALSE(exists(h5, "/fields"));
  EXPECT_FALSE(exists(h5, "/grid/ix"));
}

// Bad input: axisym on a scene that cannot be axisymmetric, or with an operator;
// rings on the 2D path. Exit 1 before anything is written, naming file:line:column and the key.
TEST(AxisymCli, BadInputNamesTheKey) {
  const fs::path d = temp_dir("bad");
  const std::string squares = "bodies: [{E: 207.0e9, nu: 0.3}, rigid]\nfriction: 0.1\ncontact:\n  regions:\n"
                              "    - {shape: rectangle, center: [-0.0225, 0.0], size: [0.015, 0.015], pressure: {uniform: 1.4e8}}\n"
                              "    - {shape: rectangle, center: [0.0225, 0.0], size: [0.015, 0.015], pressure: {uniform: 7.0e7}}\n"
                              "grid: {n: 8}\nhistory:\n" + moment_ramp(1.0, 2);
  const std::string sph = spheres(moment_ramp(0.1, 2), 0, "auto");
  struct Case {
    const char* name;
    std::string text, where, key, says;
  } cases[] = {
      {"two_rectangles", squares + "solver: {method: axisym}\n", ":12:18:", "solver.method", "the contact has 2 regions"},
      {"operator", replace_all(sph, "method: auto", "method: axisym, operator: dense"), ":12:36:", "solver.operator",
       "no influence operator"},
      {"rings_on_the_grid", replace_all(sph, "method: auto", "method: cone, rings: 50"), ":12:31:", "solver.rings",
       "does not take"},
      {"rings_with_fields", replace_all(sph, "method: auto", "method: auto, rings: 50") + "output: {fields: [state]}\n",
       ":12:31:", "solver.rings", "fields"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write_file(d / (std::string(c.name) + ".yaml"), c.text);
    const Cli r = cli("run " + path + " -o " + (d / "out.h5").string() + " --csv " + (d / "out.csv").string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(path + c.where), std::string::npos) << "expected " << c.where << " in: " << r.output;
    EXPECT_NE(r.output.find("key '" + c.key + "'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.csv")) << r.output;
    std::printf("[axisym] bad input %-18s exit %d: %s", c.name, r.status, r.output.c_str());
  }
}

// Exit statuses through the program: gross slip under moment control exits 3 with every finished
// step in the files; a compliance that overflows (E = 1e-308 Pa) exits 2 before step 0 without
// printing a non-finite number.
TEST(AxisymCli, ExitStatuses) {
  const fs::path d = temp_dir("exit");
  const Cli gross = cli("run " + write_file(d / "g.yaml", spheres(moment_ramp(0.6, 10))) + " -o " + (d / "g.h5").string() +
                        " --csv " + (d / "g.csv").string());
  EXPECT_EQ(gross.status, 3) << gross.output;
  std::ifstream in(d / "g.csv");
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 1 + 8);
  std::string tiny = spheres(moment_ramp(0.1, 2));
  tiny = replace_all(tiny, "E: 207.0e9", "E: 1.0e-308");
  const Cli nonfinite = cli("run " + write_file(d / "n.yaml", tiny) + " -o " + (d / "n.h5").string() + " --csv " +
                            (d / "n.csv").string());
  EXPECT_EQ(nonfinite.status, 2) << nonfinite.output;
  for (const char* w : {"nan", "inf "}) EXPECT_EQ(nonfinite.output.find(w), std::string::npos) << nonfinite.output;
}
