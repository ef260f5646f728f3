// The scene's `wear` map (wear_reader.hpp).
#include "wear_reader.hpp"

#include <climits>
#include <cmath>
#include <sstream>

namespace torslip::input {

namespace {

// share: [s1, s2], each in [0, 1], summing to 1.
double read_share(const Reader& r, const Map& m) {
  if (!m.has("share")) return 0.5;
  const Node s = m.require("share");
  const std::string key = m.path("share");
  if (!s.IsSequence() || s.size() != 2) r.fail(s, key, "expected [s1, s2], got " + describe(s));
  const double s1 = r.number(s[0], item(key, 0)), s2 = r.number(s[1], item(key, 1));
  if (!(s1 >= 0.0 && s2 >= 0.0)) r.fail(s, key, "the fractions must be >= 0");
  if (!(std::abs(s1 + s2 - 1.0) <= 1e-12)) {
    std::ostringstream m2;
    m2 << "the fractions of the wear on body 1 and body 2 must sum to 1, got " << s1 << " + " << s2;
    r.fail(s, key, m2.str());
  }
  return s1;
}

// The index of the one top-level cycle segment, refusing none, several or one inside a repeat.
void check_cycle_segment(const Reader& r, const Node& n, const SceneConfig& scene) {
  int cycles = 0;
  for (const SegmentConfig& s : scene.history.segments) {
    if (s.kind == SegmentConfig::Kind::repeat)
      for (const SegmentConfig& inner : s.segments)
        if (inner.kind == SegmentConfig::Kind::cycle)
          throw InputError(inner.mark, "history.segments",
                           "with wear the cycle segment must be at the top level of the history (not "
                           "inside a repeat), since wear.cycles sets its number of cycles");
    if (s.kind != SegmentConfig::Kind::cycle) continue;
    ++cycles;
    if (s.growth != 1.0)
      throw InputError(s.mark, "history.segments",
                       "with wear the cycle's amplitude must be constant (growth 1): a jump applies one "
                       "cycle's wear to the cycles it stands for");
  }
  if (cycles != 1)
    r.fail(n, "wear",
           "wear needs exactly one cycle segment at the top level of the history (its cycles are "
           "jumped over), found " +
               std::to_string(cycles));
}

// Wear changes the surfaces and the pressure: a profile contact on the cone solver's 2D grid.
void check_contact(const Reader& r, const Node& n, const SceneConfig& scene) {
  if (!scene.contact.profile)
    r.fail(n, "wear",
           "wear deepens the gap between the bodies' surfaces, so it needs contact.profile (the "
           "pressure of contact.hertz or contact.regions is prescribed and cannot follow the worn shape)");
  const Method m = scene.solver.method;
  if (m == Method::axisym || m == Method::paper_lp || m == Method::paper_nlp)
    throw InputError(scene.solver.method_mark.line ? scene.solver.method_mark : scene.solver.mark,
                     "solver.method",
                     std::string(method_words[static_cast<int>(m)]) +
                         " keeps the pressure it starts with, but wear changes it at every jump; use "
                         "method: cone (or auto)");
}

}  // namespace

void read_wear(const Reader& r, const Node& n, SceneConfig& scene) {
  const Map m(r, n, "wear", {"law", "coefficient", "share", "cycles", "max_depth_step", "max_jump"});
  WearConfig w;
  w.mark = r.mark(n);
  w.law = static_cast<WearConfig::Law>(r.word(m.require("law"), m.path("law"), "law", {"archard", "energy"}));
  w.coefficient = m.positive("coefficient");
  w.coefficient_mark = r.mark(m.require("coefficient"));
  w.share1 = read_share(r, m);
  if (m.has("cycles")) w.cycles = m.integer("cycles", 1, INT_MAX);
  if (m.has("max_depth_step")) w.max_depth_step = m.positive("max_depth_step");
  if (m.has("max_jump")) w.max_jump = m.integer("max_jump", 1, INT_MAX);
  check_contact(r, n, scene);
  check_cycle_segment(r, n, scene);
  scene.wear = w;
  scene.history.varying_load = true;  // the pressure follows the worn shape
}

}  // namespace torslip::input
