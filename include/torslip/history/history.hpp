// The load history: segments of the scene expanded into one target per step.
#pragma once
#include <array>
#include <limits>
#include <vector>

#include "torslip/input/scene.hpp"

namespace torslip {

struct Target {
  double value = 0.0;  // moment, N·m, or twist, rad (HistoryConfig::control says which)
  int segment = 0;     // index of the top-level history segment the step belongs to
  // x (Fx, N, or dx, m), y (Fy or dy) and the normal load P (N), by enum Side.
  std::array<double, n_sides> side{};
  // The record's time (s) of a step read from a history file with a `time` column; NaN otherwise.
  double time = std::numeric_limits<double>::quiet_NaN();
};

// Expands the segments, starting from the unloaded state (value 0).
// ramp: linear from the current value to `to` in `steps` steps (the last one lands on `to`);
// hold: the current value `steps` times; cycle: mean + A_j w(t), t = i/steps_per_cycle,
// i = 1..cycles*steps_per_cycle, A_j = amplitude*growth^j in cycle j, w = sin(2πt) or the
// triangle wave of the same phase; table/file: each value once; repeat: its segments `times` times.
// Every channel follows its own values the same way; a channel a segment does not name holds its
// value. A cycle's channel with phase φ follows mean + A w(t + φ/(2π)). `start` holds the side
// channels' values before the first step (P starts at the contact's load).
std::vector<Target> expand_history(const HistoryConfig& history,
                                   const std::array<double, n_sides>& start = {});

// Does some `file` segment (inside a `repeat` too) give its steps times?
bool history_has_times(const HistoryConfig& history);

}  // namespace torslip
