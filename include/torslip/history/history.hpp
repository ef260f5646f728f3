// The load history: segments of the scene expanded into one target per step.
#pragma once
#include <limits>
#include <vector>

#include "torslip/input/scene.hpp"

namespace torslip {

struct Target {
  double value = 0.0;  // moment, N·m, or twist, rad (HistoryConfig::control says which)
  int segment = 0;     // index of the top-level history segment the step belongs to
  // The record's time (s) of a step read from a history file with a `time` column; NaN otherwise.
  double time = std::numeric_limits<double>::quiet_NaN();
};

// Expands the segments, starting from the unloaded state (value 0).
// ramp: linear from the current value to `to` in `steps` steps (the last one lands on `to`);
// hold: the current value `steps` times; cycle: mean + A_j w(t), t = i/steps_per_cycle,
// i = 1..cycles*steps_per_cycle, A_j = amplitude*growth^j in cycle j, w = sin(2πt) or the
// triangle wave of the same phase; table/file: each value once; repeat: its segments `times` times.
std::vector<Target> expand_history(const HistoryConfig& history);

// Does some `file` segment (inside a `repeat` too) give its steps times?
bool history_has_times(const HistoryConfig& history);

}  // namespace torslip
