// The samples of the cycle table (torslip/analysis/cycles.hpp) a run's recorder holds: the
// unloaded start and each recorded step, with the values the history prescribed as the drives.
#pragma once
#include "torslip/analysis/cycles.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/run/simulation.hpp"

namespace torslip {

// The unloaded start: every channel at its start value (P at the contact's load), no dissipation.
LoopSample start_loop_sample(const SceneConfig& scene, const ContactGrid& grid);

// A step: its target, state and dissipation; P (N) and the stick fraction as recorded.
LoopSample step_loop_sample(const StepData& d, double P, double stick_fraction);

}  // namespace torslip
