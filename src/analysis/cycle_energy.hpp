// How a cycle table shares out the run's dissipation (docs/OUTPUT.md, "Cycle table"): each step's
// dissipation to the channels it drives, and each channel's share to the rainflow range whose own
// loop or branch the step lies on.
#pragma once
#include <array>
#include <vector>

#include "torslip/analysis/cycles.hpp"

namespace torslip::cycle_energy {

// The cycles a wear jump stood for: ΔN − 1 copies of the stepped cycle of samples first − 1 to
// last, which dissipated `energy` (J) together.
struct Jump {
  std::size_t first = 0, last = 0;
  double cycles = 0.0;
  double energy = 0.0;
};

struct StepEnergy {
  std::vector<double> increment;  // per step i (samples i − 1 to i; entry 0 is 0), J, jumps taken out
  std::vector<Jump> jumps;
};

// The dissipation of each step with the jumped cycles a wear step's `dissipation` counts taken
// out: a step where `cycle` grows by ΔN > 1 ends a stepped cycle that stands for ΔN cycles.
StepEnergy step_energy(const LoopSeries& s);

// Each channel's part of each step's increment (entry 0 is 0); the parts of a step add up to it.
std::array<std::vector<double>, n_cycle_channels> channel_shares(const LoopSeries& s,
                                                                 const std::vector<double>& increment);

// The energy of each range (in the order given, the order of extraction) from one channel's parts
// of the steps: each range takes what is left of the steps of its own loop or branch, after the
// ranges inside it took theirs; what the last turning point leaves (a closing hold) goes to the
// range that ends there.
std::vector<double> range_energies(const std::vector<RainflowRange>& ranges, std::vector<double> share);

}  // namespace torslip::cycle_energy
