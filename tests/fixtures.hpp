// The test scenes: one YAML file per scene in tests/fixtures/ (tests/fixtures/README.md), read with
// torslip's own reader, and the pieces tests change in them: a history made in C++, or a line of the
// text (for the tests that write scene files or point at a line of one).
#pragma once
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "torslip/input/scene.hpp"

namespace torslip::testing {

inline std::string fixture_path(const std::string& name) {
  return std::string(TORSLIP_SOURCE_DIR) + "/tests/fixtures/" + name;
}

// The file's text, byte for byte.
inline std::string fixture_text(const std::string& name) {
  std::ifstream in(fixture_path(name), std::ios::binary);
  if (!in) throw std::runtime_error("no test fixture " + fixture_path(name));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline SceneConfig fixture_scene(const std::string& name) { return load_scene(fixture_path(name)); }

// A body of modulus E (Pa) and Poisson's ratio nu, and a rigid one.
inline BodyConfig body(double E, double nu) {
  BodyConfig b;
  b.E = E;
  b.nu = nu;
  return b;
}

// The steel of the fixtures' spheres: E = 207 GPa, nu = 0.3.
inline BodyConfig steel() { return body(207.0e9, 0.3); }

inline BodyConfig rigid() {
  BodyConfig b;
  b.rigid = true;
  return b;
}

// `text` with the first `from` replaced by `to`; a fixture without `from` is a broken test.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("the test scene lacks '" + from + "'");
  return text.replace(at, from.size(), to);
}

// `text` with its history block (from "history:" to the next top-level key) replaced by `history`,
// the block's lines below "history:".
inline std::string with_history(const std::string& text, const std::string& history) {
  const auto from = text.find("history:\n");
  if (from == std::string::npos) throw std::logic_error("the test scene has no history block");
  auto to = from + 9;
  while (to < text.size() && text[to] == ' ') {  // its indented lines
    const auto end = text.find('\n', to);
    to = end == std::string::npos ? text.size() : end + 1;
  }
  return text.substr(0, from) + "history:\n" + history + text.substr(to);
}

// The seed paper's sphere pair (tests/fixtures/spheres.yaml) with n elements across and a history
// block, as text; `extra` is appended (a solver or output line).
inline std::string spheres_text(int n, const std::string& history, const std::string& extra = "") {
  return with_history(
             replaced(fixture_text("spheres.yaml"), "grid: {n: 12}", "grid: {n: " + std::to_string(n) + "}"),
             history) +
         extra;
}

// ---- histories made in C++ ----

inline SegmentConfig ramp(double to, int steps) {
  SegmentConfig s;
  s.kind = SegmentConfig::Kind::ramp;
  s.to = to;
  s.steps = steps;
  return s;
}

inline SegmentConfig hold(int steps) {
  SegmentConfig s;
  s.kind = SegmentConfig::Kind::hold;
  s.steps = steps;
  return s;
}

inline SegmentConfig table(std::vector<double> values) {
  SegmentConfig s;
  s.kind = SegmentConfig::Kind::table;
  s.values = std::move(values);
  return s;
}

inline SegmentConfig cycle(double amplitude, int cycles, int steps_per_cycle,
                           SegmentConfig::Wave shape = SegmentConfig::Wave::sine) {
  SegmentConfig s;
  s.kind = SegmentConfig::Kind::cycle;
  s.amplitude = amplitude;
  s.cycles = cycles;
  s.steps_per_cycle = steps_per_cycle;
  s.shape = shape;
  return s;
}

inline HistoryConfig history(Control control, std::vector<SegmentConfig> segments) {
  HistoryConfig h;
  h.control = control;
  h.segments = std::move(segments);
  return h;
}
inline HistoryConfig moments(std::vector<SegmentConfig> segments) {
  return history(Control::moment, std::move(segments));
}
inline HistoryConfig twists(std::vector<SegmentConfig> segments) {
  return history(Control::twist, std::move(segments));
}

}  // namespace torslip::testing
