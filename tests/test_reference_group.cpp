// The /reference group of a run's HDF5 file (docs/OUTPUT.md, "The /reference group"): every value
// it holds is the C++ closed form (include/torslip/reference/closed_forms.hpp) to rounding, for
// a Lubkin ramp, a Masing cycle and twist control; a contact without a closed form has no group.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "hdf5_reading.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/history/history.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/run/run_scene.hpp"
#include "torslip/run/simulation.hpp"

using namespace torslip;
using namespace torslip::testing;
namespace ref = torslip::reference;
namespace fs = std::filesystem;

namespace {

// Runs `scene` as `torslip run` does into a temporary folder; returns the HDF5 file.
std::string run_into_file(const SceneConfig& scene, const std::string& name) {
  const fs::path d = temp_dir("reference", name);
  RunOptions opt;
  opt.hdf5_path = (d / "run.h5").string();
  opt.csv_path = (d / "run.csv").string();
  opt.quiet = true;
  std::ostringstream log, err;
  EXPECT_EQ(run_scene(scene, opt, log, err), RunStatus::done) << err.str();
  return opt.hdf5_path;
}

SceneConfig spheres_with(HistoryConfig history, bool traction) {
  SceneConfig s = fixture_scene("spheres.yaml");
  s.history = std::move(history);
  s.solver.method = Method::cone;
  s.output.traction = traction;
  return s;
}

std::vector<double> target_values(const SceneConfig& s) {
  std::vector<double> v;
  for (const Target& t : expand_history(s.history)) v.push_back(t.value);
  return v;
}

// The closed-form numbers of the sphere pair.
struct Pair {
  HertzSolution hs;
  double f = 0.0, G = 0.0;
  explicit Pair(const SceneConfig& s)
      : hs(hertz_spheres(s.body1, s.body2, s.contact.hertz->R1, s.contact.hertz->R2, s.contact.hertz->P)),
        f(*s.friction),
        G(ref::pair_shear_modulus(s.body1.shear_modulus(), s.body2.shear_modulus())) {}
  double twist(double M) const { return ref::lubkin_twist(M, f, hs.P, hs.a, G); }
};

void expect_attributes(const File& h, const Pair& p, bool reversed) {
  EXPECT_DOUBLE_EQ(number_attribute(h.id, "/reference", "a"), p.hs.a);
  EXPECT_DOUBLE_EQ(number_attribute(h.id, "/reference", "p0"), p.hs.p0);
  EXPECT_DOUBLE_EQ(number_attribute(h.id, "/reference", "P"), p.hs.P);
  EXPECT_DOUBLE_EQ(number_attribute(h.id, "/reference", "E_star"), p.hs.Estar);
  EXPECT_DOUBLE_EQ(number_attribute(h.id, "/reference", "f"), p.f);
  EXPECT_DOUBLE_EQ(number_attribute(h.id, "/reference", "G_pair"), p.G);
  EXPECT_DOUBLE_EQ(number_attribute(h.id, "/reference", "max_moment"),
                   ref::lubkin_max_moment(p.f, p.hs.P, p.hs.a));
  EXPECT_EQ(number_attribute(h.id, "/reference", "x0"), 0.0);
  EXPECT_EQ(number_attribute(h.id, "/reference", "y0"), 0.0);
  EXPECT_EQ(number_attribute(h.id, "/reference", "hertz", H5T_STD_I32LE), 1.0);
  EXPECT_EQ(number_attribute(h.id, "/reference", "reversed", H5T_STD_I32LE), reversed ? 1.0 : 0.0);
  EXPECT_EQ(string_attribute(h.id, "/reference", "name"), "Lubkin (Hertz pressure)");
}

// `got` equals `want(i)` to rounding at every index.
void expect_each(const std::vector<double>& got, std::size_t n,
                 const std::function<double(std::size_t)>& want, const char* what) {
  ASSERT_EQ(got.size(), n) << what;
  for (std::size_t i = 0; i < n; ++i) EXPECT_DOUBLE_EQ(got[i], want(i)) << what << " [" << i << "]";
}

}  // namespace

// The Lubkin ramp of the sphere pair: the attributes, the twist and stick radius of each step, the
// refined curve and the traction after the last step are the closed forms' own values.
TEST(ReferenceGroup, LubkinRampHoldsTheClosedFormsToRounding) {
  const SceneConfig scene = spheres_with(moments({ramp(0.3, 6)}), true);
  const File h(run_into_file(scene, "lubkin"));
  ASSERT_TRUE(h.exists("/reference"));
  const Pair p(scene);
  const double f = p.f, P = p.hs.P, a = p.hs.a;
  expect_attributes(h, p, false);
  const std::vector<double> M = target_values(scene);
  expect_each(
      read_f64(h.id, "/reference/M"), M.size(), [&](std::size_t i) { return M[i]; }, "M");
  expect_each(
      read_f64(h.id, "/reference/twist"), M.size(), [&](std::size_t i) { return p.twist(M[i]); }, "twist");
  expect_each(
      read_f64(h.id, "/reference/stick_radius"), M.size(),
      [&](std::size_t i) { return ref::lubkin_stick_radius(M[i], f, P, a); }, "stick_radius");
  // The curve: every step cut in eight from the unloaded state.
  const std::vector<double> cM = read_f64(h.id, "/reference/curve/M");
  expect_each(
      cM, 8 * M.size() + 1,
      [&](std::size_t k) {
        const std::size_t i = (k + 7) / 8;
        const double from = i <= 1 ? 0.0 : M[i - 2], to = i == 0 ? 0.0 : M[i - 1];
        return k == 0 ? 0.0 : k % 8 == 0 ? to : from + (to - from) * ((k % 8) / 8.0);
      },
      "curve/M");
  expect_each(
      read_f64(h.id, "/reference/curve/twist"), cM.size(), [&](std::size_t k) { return p.twist(cM[k]); },
      "curve/twist");
  // The traction after the last step, from r = 0 to a, and the friction bound f p(r).
  const std::vector<double> r = read_f64(h.id, "/reference/traction/r");
  ASSERT_EQ(r.size(), 600u);
  EXPECT_EQ(r.front(), 0.0);
  EXPECT_EQ(r.back(), a);
  const double c = ref::lubkin_stick_radius(M.back(), f, P, a);
  expect_each(
      read_f64(h.id, "/reference/traction/tau"), r.size(),
      [&](std::size_t j) { return ref::lubkin_traction(r[j], c, f, P, a); }, "traction/tau");
  expect_each(
      read_f64(h.id, "/reference/traction/friction_bound"), r.size(),
      [&](std::size_t j) { return f * p.hs.p0 * std::sqrt((a - r[j]) * (a + r[j])) / a; }, "friction_bound");
  // A history without reversals has no dissipation per cycle to compare with.
  EXPECT_FALSE(h.exists("/reference/cycle"));
  EXPECT_EQ(string_attribute(h.id, "/reference/twist", "units"), "rad");
}

// A cycle ±M*: the twists follow Masing's rule with memory on Lubkin's curve, the stick radius is
// that of the newest branch's half-span, and the dissipation per cycle is the closed form's.
TEST(ReferenceGroup, MasingCycleHoldsTheBranchesAndTheDissipationPerCycle) {
  const SceneConfig scene = spheres_with(moments({ramp(0.3, 3), ramp(-0.3, 6), ramp(0.1, 2)}), true);
  const File h(run_into_file(scene, "masing"));
  ASSERT_TRUE(h.exists("/reference/cycle"));
  const Pair p(scene);
  const double f = p.f, P = p.hs.P, a = p.hs.a;
  expect_attributes(h, p, true);
  const std::vector<double> M = target_values(scene);
  ref::MasingMemory memory([&](double m) { return p.twist(m); });
  expect_each(
      read_f64(h.id, "/reference/twist"), M.size(), [&](std::size_t i) { return memory.twist(M[i]); },
      "twist");
  // Up to 0.3, back to −0.3 (half-span (0.3 − M)/2), up again from −0.3 (half-span (M + 0.3)/2).
  expect_each(
      read_f64(h.id, "/reference/stick_radius"), M.size(),
      [&](std::size_t i) {
        const double u = i < 3 ? M[i] : i < 9 ? 0.5 * (0.3 - M[i]) : 0.5 * (M[i] + 0.3);
        return ref::lubkin_stick_radius(u, f, P, a);
      },
      "stick_radius");
  // The traction after the last step: the three Lubkin tractions superposed (Jäger).
  const std::vector<double> r = read_f64(h.id, "/reference/traction/r");
  // Virgin to 0.3, the branch of half-span 0.3 down to −0.3, the branch of half-span 0.2 up to 0.1.
  const double c03 = ref::lubkin_stick_radius(0.3, f, P, a),
               c02 = ref::lubkin_stick_radius(0.5 * (0.1 + 0.3), f, P, a);
  expect_each(
      read_f64(h.id, "/reference/traction/tau"), r.size(),
      [&](std::size_t j) {
        return ref::lubkin_traction(r[j], c03, f, P, a) - 2.0 * ref::lubkin_traction(r[j], c03, f, P, a) +
               2.0 * ref::lubkin_traction(r[j], c02, f, P, a);
      },
      "traction/tau");
  const std::vector<double> c = read_f64(h.id, "/reference/cycle/stick_radius");
  ASSERT_EQ(c.size(), 399u);
  EXPECT_DOUBLE_EQ(c.front(), a * (1.0 - 1e-6));
  EXPECT_EQ(c.back(), 0.0);
  expect_each(
      read_f64(h.id, "/reference/cycle/amplitude"), c.size(),
      [&](std::size_t i) { return ref::lubkin_moment(c[i], f, P, a); }, "cycle/amplitude");
  const std::vector<double> W = read_f64(h.id, "/reference/cycle/dissipation");
  ASSERT_EQ(W.size(), c.size());
  EXPECT_TRUE(std::isinf(W.back())) << "gross slip: no finite cycle";
  for (std::size_t i = 0; i + 1 < c.size(); ++i)
    EXPECT_DOUBLE_EQ(W[i], ref::lubkin_cycle_dissipation(c[i], f, P, a, p.G))
        << "cycle/dissipation [" << i << "]";
}

// Under twist control the moment is the closed form's response to the twist, on Lubkin's curve
// here (no reversal); the group does not depend on the control the summary understands.
TEST(ReferenceGroup, TwistControlHoldsTheMomentOfEachTwist) {
  const SceneConfig scene = spheres_with(twists({ramp(2.0e-3, 4)}), false);
  const File h(run_into_file(scene, "twist"));
  ASSERT_TRUE(h.exists("/reference"));
  const Pair p(scene);
  const double f = p.f, P = p.hs.P, a = p.hs.a;
  const std::vector<double> g = target_values(scene);
  expect_each(
      read_f64(h.id, "/reference/twist"), g.size(), [&](std::size_t i) { return g[i]; }, "twist");
  expect_each(
      read_f64(h.id, "/reference/M"), g.size(),
      [&](std::size_t i) { return ref::lubkin_moment_at_twist(g[i], f, P, a, p.G); }, "M");
  expect_each(
      read_f64(h.id, "/reference/stick_radius"), g.size(),
      [&](std::size_t i) { return ref::lubkin_stick_radius_at_twist(g[i], f, P, a, p.G); }, "stick_radius");
  EXPECT_FALSE(h.exists("/reference/traction")) << "no traction field, no traction curve";
}

// The seed paper's two squares have no closed form: no group.
TEST(ReferenceGroup, NoGroupWithoutAClosedForm) {
  SceneConfig scene = fixture_scene("two_squares.yaml");
  scene.history = moments({ramp(33.0, 1)});
  const File h(run_into_file(scene, "squares"));
  EXPECT_TRUE(h.exists("/series/M"));
  EXPECT_FALSE(h.exists("/reference"));
}
