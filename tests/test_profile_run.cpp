// Profile contacts through the whole run: the seed paper's sphere pair given by its profiles
// against the same pair given by Hertz theory, on the same lattice, and both against Lubkin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli_runner.hpp"
#include "hdf5_reading.hpp"
#include "scene_runner.hpp"
#include "torslip/normal/profile_contact.hpp"
#include "torslip/reference/scene_reference.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

// The sphere pair as profiles on a window of `cells` × `cells` elements of side h.
SceneConfig profile_spheres(double h, int cells, HistoryConfig history) {
  std::ostringstream t;
  t.precision(17);
  t << "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
    << "contact:\n  profile:\n    body1: {sphere: {R: 0.025}}\n    body2: {sphere: {R: 0.025}}\n"
    << "    P: 9600.0\n    window: {size: [" << cells * h << ", " << cells * h << "]}\n"
    << "grid: {h: " << h << "}\nhistory:\n  control: moment\n  segments:\n    - hold: {steps: 1}\n";
  SceneConfig s = parse_scene(t.str(), "profile.yaml");
  s.history = std::move(history);
  s.solver.method = Method::cone;
  s.solver.operator_kind = OperatorKind::dense;
  return s;
}

}  // namespace

TEST(ProfileRun, SphereAsProfileMatchesHertzAndLubkin) {
  const Spheres sp;
  double previous = 1.0;
  for (int n : {12, 24}) {
    const SceneConfig hertz = spheres(n, moments({ramp(0.6 * sp.Mmax(), 6)}));
    auto rh = simulate(hertz);
    const double h = rh->grid->h;
    // n + 8 cells across: the same parity as the Hertz lattice's n, so the cell centres coincide.
    auto rp = simulate(profile_spheres(h, n + 8, moments({ramp(0.6 * sp.Mmax(), 6)})));
    ASSERT_EQ(rp->grid->h, h);
    ASSERT_NEAR(std::fmod(std::abs(rp->grid->x0 - rh->grid->x0) / h + 0.5, 1.0), 0.5, 1e-9) << "same lattice";
    ASSERT_EQ(rh->rows.size(), 6u);
    ASSERT_EQ(rp->rows.size(), 6u);
    double err_h = 0.0, err_p = 0.0, apart = 0.0;
    for (std::size_t i = 0; i < 6; ++i) {
      ASSERT_TRUE(rp->rows[i].converged);
      EXPECT_LE(rp->rows[i].residual, 1e-10);
      const double exact = sp.twist(rp->rows[i].target);
      err_h = std::max(err_h, std::abs(rh->rows[i].twist / exact - 1.0));
      err_p = std::max(err_p, std::abs(rp->rows[i].twist / exact - 1.0));
      apart = std::max(apart, std::abs(rp->rows[i].twist - rh->rows[i].twist) / exact);
    }
    std::printf(
        "[profile] sphere pair, %d across: %d / %d elements (profile / Hertz), largest twist error "
        "%.2e / %.2e against Lubkin, %.2e apart\n",
        n, rp->grid->size(), rh->grid->size(), err_p, err_h, apart);
    EXPECT_LT(err_p, h / sp.a) << "first order in h/a, as the Hertz grid";
    EXPECT_LT(err_p, previous) << "n = " << n;
    EXPECT_LT(apart, err_h + err_p) << "within their grid errors of each other";
    previous = err_p;
  }
}

TEST(ProfileRun, ContactFromTheNormalSolveCarriesTheLoad) {
  const Spheres sp;
  auto r = simulate(profile_spheres(sp.a / 10.0, 30, moments({ramp(0.1, 1)})));
  const ProfileContact* pc = r->sim->profile();
  ASSERT_NE(pc, nullptr);
  EXPECT_NEAR(r->grid->P.sum(), sp.P, 1e-9 * sp.P);
  EXPECT_EQ(r->grid->size(), static_cast<int>((pc->normal.pressure.array() > 0.0).count()));
  EXPECT_GT(r->grid->P.minCoeff(), 0.0);
}

TEST(ProfileRun, ContactTorsionSceneOnContactsLattice) {
  // CONTACT's torsion scene on its own lattice (0.05 mm elements over [−1.1, 1.1] mm²): CONTACT has
  // 1 272 elements in contact there and its moment within 0.05 N·mm of Lubkin and Masing.
  SceneConfig scene =
      load_scene(std::string(TORSLIP_SOURCE_DIR) + "/configs/validation/contact_torsion_profile.yaml");
  auto r = simulate(scene);
  ASSERT_EQ(r->status, RunStatus::done) << r->message;
  EXPECT_EQ(r->grid->size(), 1272);
  const std::optional<SceneReference> ref = contact_reference(scene);
  ASSERT_TRUE(ref);
  std::vector<double> twists;
  for (const StepRow& row : r->rows) twists.push_back(row.target);
  const ReferencePath path = reference_path(*ref, Control::twist, twists);
  double worst = 0.0;
  for (std::size_t i = 0; i < r->rows.size(); ++i)
    worst = std::max(worst, std::abs(r->rows[i].M - path.M[i]));
  std::printf(
      "[profile] CONTACT's torsion scene: %d elements in contact, largest moment error %.4f N*mm "
      "(M_max %.2f N*mm)\n",
      r->grid->size(), worst * 1e3, ref->max_moment * 1e3);
  EXPECT_LT(worst, 0.05e-3);
}

TEST(ProfileRun, ProgramWritesApproachContactAreaAndPressure) {
  // configs/lubkin_profile.yaml through `torslip run`: the series approach and contact_area (the
  // normal solution's, at every step), /fields/pressure once, the Lubkin summary.
  const std::filesystem::path d = temp_dir("profile", "program");
  const std::string h5 = (d / "r.h5").string(), csv = (d / "r.csv").string();
  const CommandResult r = capture(std::string(TORSLIP_BINARY) + " run " + TORSLIP_SOURCE_DIR +
                                  "/configs/lubkin_profile.yaml -o " + h5 + " --csv " + csv + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("normal solve: window ["), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Lubkin reference"), std::string::npos) << r.output;
  const File f(h5);
  const std::vector<double> approach = read_f64(f.id, "/series/approach"),
                            area = read_f64(f.id, "/series/contact_area");
  const std::vector<double> p = read_f64(f.id, "/fields/pressure"), grid_p = read_f64(f.id, "/grid/pressure");
  ASSERT_EQ(approach.size(), 30u);
  ASSERT_EQ(area.size(), 30u);
  const Spheres sp;
  // Hertz's approach a²/R (R = 12.5 mm), to the normal solve's grid error (h/a = 1/12 here).
  EXPECT_NEAR(approach.front(), sp.a * sp.a / 0.0125, sp.a * sp.a / 0.0125 / 12.0);
  EXPECT_EQ(approach.front(), approach.back());
  ASSERT_EQ(p.size(), grid_p.size());
  EXPECT_EQ(p, grid_p);
  const double h = 7.70785e-05;  // configs/lubkin_profile.yaml
  EXPECT_NEAR(area.front(), h * h * static_cast<double>(p.size()), 1e-12 * area.front());
  std::filesystem::remove_all(d);
}
