// Symmetries of the contact found on the lattice, and what the solvers leave out because of them:
// the answer must not change, only the work.
#include <gtest/gtest.h>

#include <string>

#include <cstdio>
#include <sstream>

#include "torslip/elastic/influence.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/run/run_scene.hpp"
#include "torslip/solvers/factories.hpp"
#include "torslip/solvers/paper.hpp"
#include "torslip/solvers/problem.hpp"

using namespace torslip;

namespace {

std::string scene_with(const std::string& regions, const std::string& grid = "{n: 20}") {
  return "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.12\n"
         "contact:\n  regions:\n" +
         regions + "grid: " + grid +
         "\n"
         "history:\n  control: moment\n  segments:\n    - ramp: {to: 1.0, steps: 1}\n"
         "solver: {method: cone, tolerance: 1.0e-10}\n";
}

const std::string two_squares =
    "    - {shape: rectangle, center: [-0.0225, 0.0], size: [0.015, 0.015], pressure: {uniform: 140.0e6}}\n"
    "    - {shape: rectangle, center: [0.0225, 0.0], size: [0.015, 0.015], pressure: {uniform: 70.0e6}}\n";

struct Built {
  SceneConfig scene;
  ContactGrid grid;
  std::unique_ptr<DenseInfluence> A;
  std::unique_ptr<ContactProblem> problem;
};

std::unique_ptr<Built> build(const std::string& yaml) {
  auto b = std::make_unique<Built>();
  b->scene = parse_scene(yaml, "sym.yaml");
  b->grid = build_grid(b->scene);
  b->A = std::make_unique<DenseInfluence>(b->grid, pair_compliance(b->scene.body1, b->scene.body2));
  b->problem = std::make_unique<ContactProblem>(b->grid, *b->A);
  return b;
}

}  // namespace

TEST(Symmetry, FoundOnTheLattice) {
  // A Hertz circle: both mirrors and the half turn.
  auto circle = build(scene_with(
      "    - {shape: circle, center: [0.001, -0.002], radius: 0.004, pressure: {hertz: {p0: 1.0e9}}}\n"));
  EXPECT_TRUE(circle->problem->symmetry.mirror_y_line);
  EXPECT_TRUE(circle->problem->symmetry.mirror_x_line);
  EXPECT_TRUE(circle->problem->symmetry.half_turn);

  // The paper's squares: unequal pressures side by side, a mirror about their common axis only.
  auto squares = build(scene_with(two_squares));
  EXPECT_TRUE(squares->problem->symmetry.mirror_y_line);
  EXPECT_FALSE(squares->problem->symmetry.mirror_x_line);
  EXPECT_FALSE(squares->problem->symmetry.half_turn);
  EXPECT_TRUE(squares->problem->symmetry.fixes_dx());
  EXPECT_FALSE(squares->problem->symmetry.fixes_dy());

  // Two equal squares on a diagonal: a half turn, no mirror.
  auto diagonal =
      build(scene_with("    - {shape: rectangle, center: [-0.01, -0.005], size: [0.006, 0.006], pressure: "
                       "{uniform: 100.0e6}}\n"
                       "    - {shape: rectangle, center: [0.01, 0.005], size: [0.006, 0.006], pressure: "
                       "{uniform: 100.0e6}}\n"));
  EXPECT_FALSE(diagonal->problem->symmetry.mirror_y_line);
  EXPECT_FALSE(diagonal->problem->symmetry.mirror_x_line);
  EXPECT_TRUE(diagonal->problem->symmetry.half_turn);

  // Three unequal regions: nothing, and nothing is left out.
  auto none = build(
      scene_with(two_squares +
                 "    - {shape: circle, center: [0.0, 0.02], radius: 0.003, pressure: {uniform: 50.0e6}}\n"));
  EXPECT_FALSE(none->problem->symmetry.mirror_y_line || none->problem->symmetry.mirror_x_line ||
               none->problem->symmetry.half_turn);
  EXPECT_TRUE(none->problem->symmetry.left_out().empty());
}

// The cone solver's rigid motion on a symmetric contact: the translation the symmetry fixes comes
// out zero at the centroid, so the centre of rotation lies on the mirror line, under moment and
// twist control.
TEST(Symmetry, ConeSolverCentreLiesOnTheMirrorLine) {
  for (const std::string& regions :
       {two_squares,
        std::string(
            "    - {shape: circle, center: [0.0, 0.0], radius: 0.004, pressure: {hertz: {p0: 1.0e9}}}\n")}) {
    auto b = build(scene_with(regions));
    const ContactProblem& sym = *b->problem;
    ASSERT_TRUE(sym.symmetry.fixes_dx());
    auto solver = make_cone_solver(sym, SolverConfig{});
    for (const StepTarget target :
         {StepTarget{Control::moment, 0.6 * sym.max_moment}, StepTarget{Control::twist, 2e-3}}) {
      ContactState a;
      const StepReport ra = solver->solve(ContactState::unloaded(sym.size()), target, a);
      ASSERT_TRUE(ra.converged) << ra.why;
      // Centre y = dx/θ about the origin; the force balance holds to 1e-10 Σ g, so the centre
      // is on the line to far better than 1e-9 of the radius.
      EXPECT_NEAR(a.motion.dx / a.motion.twist, sym.centroid.y(), 1e-9 * sym.radius);
    }
  }
}

// paper-lp on the squares: the centre is searched along the mirror line, with fewer fixed-centre
// programs than the two-dimensional search, and lands where the two-dimensional search lands.
TEST(Symmetry, PaperLpSearchesAlongTheMirrorLine) {
  auto b = build(scene_with(two_squares));
  const ContactProblem& sym = *b->problem;
  ContactProblem plain = sym;
  plain.symmetry = ContactSymmetry{};
  SolverConfig cfg;
  auto lp_sym = make_paper_lp_solver(sym, cfg), lp_plain = make_paper_lp_solver(plain, cfg);
  int centres_sym = 0, centres_plain = 0;
  for (double M : {33.0, 55.0, 87.0}) {
    ContactState a, c;
    const StepReport ra = lp_sym->solve(ContactState::unloaded(sym.size()), {Control::moment, M}, a);
    const StepReport rc = lp_plain->solve(ContactState::unloaded(sym.size()), {Control::moment, M}, c);
    ASSERT_TRUE(ra.converged) << ra.why;
    ASSERT_TRUE(rc.converged) << rc.why;
    const PaperDiagnostics& da = *paper_diagnostics(*lp_sym);
    const PaperDiagnostics& dc = *paper_diagnostics(*lp_plain);
    EXPECT_EQ(da.centre.y(), sym.centroid.y());  // never moved off the line
    // Both centres zero |Σ F| to 1e-8 Σ g; Σ F changes by about Σ g per contact radius.
    EXPECT_NEAR(da.centre.x(), dc.centre.x(), 1e-6 * sym.radius);
    centres_sym += da.centre_iterations;
    centres_plain += dc.centre_iterations;
  }
  EXPECT_LT(centres_sym, centres_plain);
  // Quoted in docs/THEORY.md ("Symmetry"): build/test_symmetry --gtest_filter=*MirrorLine*
  std::printf("fixed-centre programs for the three moments: %d along the mirror line, %d searching in 2D\n",
              centres_sym, centres_plain);
}

// paper-lp's run says what it left out, in its log (and the same text in the file's `left_out`).
TEST(Symmetry, RunLogSaysWhatWasLeftOut) {
  auto log_of = [](const std::string& regions) {
    const std::string dir = ::testing::TempDir();
    std::string yaml = scene_with(regions);
    yaml.replace(yaml.find("method: cone"), 12, "method: paper-lp");  // its centre search uses it
    SceneConfig sc = parse_scene(yaml, "sym.yaml");
    RunOptions opt;
    opt.hdf5_path = dir + "/sym_left_out.h5";
    opt.csv_path = dir + "/sym_left_out.csv";
    std::ostringstream log, err;
    EXPECT_EQ(run_scene(sc, opt, log, err), RunStatus::done) << err.str();
    return log.str();
  };
  const std::string squares = log_of(two_squares);
  EXPECT_NE(squares.find("left out: mirror-symmetric about the line y = centroid y"), std::string::npos)
      << squares;
  const std::string none =
      log_of(two_squares +
             "    - {shape: circle, center: [0.0, 0.02], radius: 0.003, pressure: {uniform: 50.0e6}}\n");
  EXPECT_EQ(none.find("symmetric"), std::string::npos) << none;
}
