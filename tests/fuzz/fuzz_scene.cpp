// libFuzzer target on the scene parser: any input must either parse or be refused with an
// InputError. Any other exception escapes (libFuzzer reports it as a crash), and so does every
// fault the sanitizers see. Built and run by tests/fuzz/run_fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "torslip/errors.hpp"
#include "torslip/history/history.hpp"
#include "torslip/input/scene.hpp"

namespace {

// Steps a segment list expands into, counted independently of history.cpp.
double steps_of(const std::vector<torslip::SegmentConfig>& segments) {
  using Kind = torslip::SegmentConfig::Kind;
  double n = 0.0;
  for (const auto& s : segments) {
    switch (s.kind) {
      case Kind::ramp:
      case Kind::hold:
        n += s.steps;
        break;
      case Kind::cycle:
        n += static_cast<double>(s.cycles) * s.steps_per_cycle;
        break;
      case Kind::table:
      case Kind::file:
        n += static_cast<double>(s.values.size());
        break;
      case Kind::repeat:
        n += s.times * steps_of(s.segments);
        break;
    }
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // Relative history paths resolve against the working directory, where run_fuzz.sh puts a
    // copy of configs/histories/.
    const torslip::SceneConfig scene = torslip::parse_scene(text, "fuzz.yaml", ".");
    const double n = steps_of(scene.history.segments);
    // The parser promises a non-empty history within the cap.
    if (!(n >= 1.0 && n <= static_cast<double>(torslip::max_history_steps))) __builtin_trap();
    // Expanding is linear in the steps: do it where it stays cheap, and check the count.
    if (n <= 100000.0 && static_cast<double>(torslip::expand_history(scene.history).size()) != n)
      __builtin_trap();
  } catch (const torslip::InputError&) {
    // Refused with file:line:column and key: the expected outcome for bad input.
  }
  return 0;
}
