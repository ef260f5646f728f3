// The ring path's tests (tests/test_axisym*.cpp): the seed paper's sphere pair as text, on the ring
// path or another method, and a run through the driver's loop.
#pragma once
#include <cmath>
#include <sstream>
#include <string>

#include "scene_runner.hpp"

namespace torslip::testing {

inline std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// The seed paper's sphere pair (tests/fixtures/spheres.yaml) on 24 elements across with a history
// block, on the ring path (or `method`); its solver line is line 12.
inline std::string spheres(const std::string& history, int rings = 0, const std::string& method = "axisym") {
  return spheres_text(24, history,
                      "solver: {method: " + method + ", tolerance: 1.0e-10" +
                          (rings ? ", rings: " + std::to_string(rings) : "") + "}\n");
}

inline std::string moment_ramp(double to, int steps) {
  return "  control: moment\n  segments:\n    - ramp: {to: " + num(to) + ", steps: " + std::to_string(steps) +
         "}\n";
}

using Row = StepRow;

// Runs a scene through the driver's loop (step splitting and the gross-slip check included): the
// rows of the finished steps.
inline SceneRun run(const std::string& yaml) {
  std::unique_ptr<SceneRun> r = simulate(parse_scene(yaml, "test.yaml"));
  if (r->status != RunStatus::done) r->rows.pop_back();
  return std::move(*r);
}

inline double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

inline std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

}  // namespace torslip::testing
