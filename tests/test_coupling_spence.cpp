// CONTACT's Spence deck (configs/validation/spence35.yaml): an elastic sphere (E = 1 MPa, ν = 0,
// R = 121.48 mm) pressed on a rigid flat with f = 0.2986 in 35 loads (k/45)³ N, full coupling. Its
// first load is a contact of one element; Spence's solution (the pressure the coupling changes
// included) keeps c/a = 0.5 while the load grows, CONTACT gives 0.494 at the 35th load.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "torslip/coupling/coupling.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/run/simulation.hpp"

using namespace torslip;

namespace {

SceneConfig deck(double h) {
  SceneConfig s = load_scene(std::string(TORSLIP_SOURCE_DIR) + "/configs/validation/spence35.yaml");
  s.grid.h = h;
  return s;
}

struct DeckRun {
  std::vector<double> stick_ratio;  // c/a after each load, the loading stage's first
  int first_contact = 0;            // elements with load after the first
  double centre_over_hertz = 0.0;   // the pressure at the centre over Hertz's p0, at the last load
};

// The pressure at the origin: the element there, or the mean of the four round it (an even lattice).
double centre_pressure(const ContactGrid& g, const ContactState& state) {
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < g.size(); ++k)
    if (std::abs(g.x[k]) < 0.6 * g.h && std::abs(g.y[k]) < 0.6 * g.h) sum += state.P[k] / g.area[k], ++n;
  return n > 0 ? sum / n : 0.0;
}

DeckRun run_deck(double h) {
  Simulation sim(deck(h));
  DeckRun r;
  EXPECT_NE(sim.loading(), nullptr);
  if (!sim.loading()) return r;
  const ContactState& first = sim.loading()->state;
  r.first_contact = static_cast<int>((first.P.array() > 0.0).count());
  r.stick_ratio.push_back(stick_ratio(sim.grid(), first));
  std::string message;
  const RunStatus status =
      sim.run([&](const StepData& d) { r.stick_ratio.push_back(stick_ratio(sim.grid(), *d.state)); }, nullptr,
              message);
  EXPECT_EQ(status, RunStatus::done) << message;
  // Hertz on the rigid flat: E* = E/(1 − ν²) = 1 MPa, a = (3PR/4E*)^(1/3), p0 = 3P/(2π a²).
  const double P = std::pow(35.0 / 45.0, 3), a = std::cbrt(3.0 * P * 0.12148 / 4.0e6);
  r.centre_over_hertz = centre_pressure(sim.grid(), sim.state()) / (1.5 * P / (std::numbers::pi * a * a));
  return r;
}

}  // namespace

// From its first load, a contact of one element (it failed there: the normal solve from a one-cell
// pressure found no conjugate direction), the deck goes through all 35 loads, and over the last ten
// c/a stays within 0.02 of Spence's 0.5 on CONTACT's lattice (0.2 mm, 17.5 cells on the last radius)
// and on one of half its side: the digitised stick radius moves by about an element, 1/17.5 of a on
// the coarse one, and the stick ratio is self-similar to that. At the centre the coupled pressure
// rises above Hertz's (CONTACT: 1.31 p0).
TEST(Spence, CONTACTDeckFromItsFirstLoad) {
  for (const double h : {2.0e-4, 1.0e-4}) {
    const DeckRun r = run_deck(h);
    ASSERT_EQ(r.stick_ratio.size(), 35u);
    if (h == 2.0e-4) {
      EXPECT_EQ(r.first_contact, 1);  // a = 0.1 mm at the first load: one element
    }
    double lo = 1.0, hi = 0.0;
    for (std::size_t k = 25; k < 35; ++k) {
      EXPECT_NEAR(r.stick_ratio[k], 0.5, 0.02) << "h = " << h << ", load " << k + 1;
      lo = std::min(lo, r.stick_ratio[k]), hi = std::max(hi, r.stick_ratio[k]);
    }
    std::printf(
        "[spence35] h = %.1f mm: c/a %.4f .. %.4f over loads 26-35, %.4f at the 35th; centre "
        "pressure %.3f p0 (Hertz)\n",
        h * 1e3, lo, hi, r.stick_ratio.back(), r.centre_over_hertz);
    // CONTACT's figure, to its 2-digit print and a per cent of the centre's digitisation.
    EXPECT_NEAR(r.centre_over_hertz, 1.31, 0.02) << "h = " << h;
  }
}

// The same first load under moment control (M = 0): a contact of one element carries no moment,
// whatever the twist, and the loading stage's moment equation was 0/0 ("the iteration produced a
// non-finite value ... moment -nan", exit 2). The step is solved at the twist held.
TEST(Spence, MomentControlledLoadingFromOneElement) {
  SceneConfig s = deck(2.0e-4);
  s.history.control = Control::moment;
  s.solver.loading_steps = 2;
  Simulation sim(s);
  ASSERT_NE(sim.loading(), nullptr);
  for (const LoadingStep& step : sim.loading()->steps) EXPECT_EQ(step.stick_ratio, 1.0);
  EXPECT_EQ((sim.loading()->state.P.array() > 0.0).count(), 1);
  EXPECT_EQ(sim.loading()->state.motion.twist, 0.0);
}
