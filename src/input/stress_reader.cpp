// The scene's `stress` map (stress_reader.hpp).
#include "stress_reader.hpp"

#include <climits>
#include <cmath>
#include <sstream>

namespace torslip::input {

namespace {

// body: 1 | 2 | both.
void read_body(const Reader& r, const Map& m, StressConfig& s) {
  if (!m.has("body")) return;
  const Node b = m.require("body");
  const std::string word = b.IsScalar() ? std::string(trim(b.Scalar())) : "";
  if (word == "1" || word == "2" || word == "both") {
    s.body1 = word != "2";
    s.body2 = word != "1";
    return;
  }
  r.fail(b, m.path("body"), "expected 1, 2 or both, got " + describe(b));
}

// depths: {to: Z, count: N} (N evenly from 0 to Z) or a list [z1, z2, ...], ascending, >= 0.
void read_depths(const Reader& r, const Map& m, StressConfig& s) {
  const Node d = m.require("depths");
  const std::string key = m.path("depths");
  if (d.IsMap()) {
    const Map dm(r, d, key, {"to", "count"});
    const double to = dm.positive("to");
    const int count = dm.integer("count", 2, 100000);
    for (int i = 0; i < count; ++i) s.depths.push_back(to * i / (count - 1));
    return;
  }
  if (!d.IsSequence() || d.size() == 0)
    r.fail(d, key, "expected {to: Z, count: N} or a list of depths [z1, z2, ...] (m), got " + describe(d));
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double z = r.number(d[i], item(key, i));
    if (!(z >= 0.0)) r.fail(d[i], item(key, i), "a depth below the surface must be >= 0 (m)");
    if (i > 0 && !(z > s.depths.back())) r.fail(d[i], item(key, i), "the depths must increase");
    s.depths.push_back(z);
  }
}

// steps: all | last | [i1, i2, ...] (0-based rows of the series, increasing).
void read_steps(const Reader& r, const Map& m, StressConfig& s) {
  if (!m.has("steps")) return;
  const Node n = m.require("steps");
  const std::string key = m.path("steps");
  if (n.IsScalar()) {
    s.steps = static_cast<StressConfig::Steps>(r.word(n, key, "steps", {"all", "last"}));
    return;
  }
  if (!n.IsSequence() || n.size() == 0)
    r.fail(n, key, "expected all, last or a list of step indices [i1, i2, ...], got " + describe(n));
  s.steps = StressConfig::Steps::list;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const long long k = r.integer(n[i], item(key, i), 0, INT_MAX);
    if (i > 0 && k <= s.step_list.back()) r.fail(n[i], item(key, i), "the step indices must increase");
    s.step_list.push_back(k);
  }
}

}  // namespace

void read_stress(const Reader& r, const Node& n, SceneConfig& scene) {
  const Map m(r, n, "stress", {"body", "depths", "margin", "steps", "fatigue"});
  StressConfig s;
  s.mark = r.mark(n);
  read_body(r, m, s);
  read_depths(r, m, s);
  if (m.has("margin")) {
    s.margin = m.number("margin");
    if (!(s.margin >= 0.0) || !(s.margin <= 10.0))
      r.fail(m.require("margin"), m.path("margin"),
             "the margin must be between 0 and 10 (times the contact's size)");
  }
  read_steps(r, m, s);
  if (m.has("fatigue"))
    r.fail(m.require("fatigue"), m.path("fatigue"),
           "the fatigue criteria are not computed by this version of torslip; leave stress.fatigue out");
  scene.stress = s;
}

}  // namespace torslip::input
