// The cycle table's energy rule (analysis/cycle_energy.hpp; docs/OUTPUT.md, "Cycle table").
#include "analysis/cycle_energy.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace torslip::cycle_energy {
namespace {

// The first sample of the stepped cycle that ends at sample k: the steps of k's segment that
// began at k's count of cycles reached (sample j is the end of the step that began at j − 1).
std::size_t stepped_cycle_start(const LoopSeries& s, std::size_t k) {
  std::size_t first = k;
  while (first > 1 && s.segment[first - 1] == s.segment[k] && s.cycle[first - 2] == s.cycle[k - 1]) --first;
  return first;
}

// Work of a tangential channel's generalised force over its displacement in step i (trapezoid).
double channel_work(const LoopSeries& s, int c, std::size_t i) {
  const double f = 0.5 * (s.force[c][i - 1] + s.force[c][i]);
  const double w = f * (s.displacement[c][i] - s.displacement[c][i - 1]);
  return std::isfinite(w) ? w : 0.0;
}

// Weights of the channels in step i (summing to 1 unless no channel is driven): the driven
// channels whose prescribed value moves, by the magnitude of the work each does (equally where
// none does work, a move of P alone); where none moves, every driven channel by its work; where
// none does work either, as in the step before.
std::array<double, n_cycle_channels> step_weights(const LoopSeries& s, std::size_t i,
                                                  const std::array<bool, n_cycle_channels>& driven,
                                                  const std::array<double, n_cycle_channels>& before) {
  std::array<bool, n_cycle_channels> moving{};
  for (int c = 0; c < n_cycle_channels; ++c) moving[c] = driven[c] && s.drive[c][i] != s.drive[c][i - 1];
  const bool any_moving = std::find(moving.begin(), moving.end(), true) != moving.end();
  const std::array<bool, n_cycle_channels>& set = any_moving ? moving : driven;
  std::array<double, n_cycle_channels> w{};
  for (int c = 0; c < channel_normal; ++c)
    if (set[c]) w[c] = std::abs(channel_work(s, c, i));
  double total = std::accumulate(w.begin(), w.end(), 0.0);
  if (total == 0.0 && !any_moving) return before;
  if (total == 0.0)
    for (int c = 0; c < n_cycle_channels; ++c) w[c] = set[c] ? 1.0 : 0.0;
  total = std::accumulate(w.begin(), w.end(), 0.0);
  for (double& x : w) x = total > 0.0 ? x / total : 0.0;
  return w;
}

}  // namespace

StepEnergy step_energy(const LoopSeries& s) {
  StepEnergy e;
  const std::size_t n = s.size();
  e.increment.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) e.increment[i] = s.dissipation[i] - s.dissipation[i - 1];
  if (s.cycle.size() != n) return e;
  for (std::size_t k = 1; k < n; ++k) {
    const double cycles = s.cycle[k] - s.cycle[k - 1];
    if (!(cycles > 1.0)) continue;
    // The step's dissipation counts the ΔN − 1 jumped cycles as copies of the stepped one, so
    // the stepped cycle's samples first − 1 to k hold ΔN times its own dissipation.
    const std::size_t first = stepped_cycle_start(s, k);
    const double total = s.dissipation[k] - s.dissipation[first - 1];
    const double jumped = total * (cycles - 1.0) / cycles;
    e.increment[k] -= jumped;
    e.jumps.push_back({first, k, cycles - 1.0, jumped});
  }
  return e;
}

std::array<std::vector<double>, n_cycle_channels> channel_shares(const LoopSeries& s,
                                                                 const std::vector<double>& increment) {
  std::array<std::vector<double>, n_cycle_channels> share;
  for (auto& v : share) v.assign(s.size(), 0.0);
  std::array<double, n_cycle_channels> w{};
  std::array<bool, n_cycle_channels> driven{};
  int counted = 0;
  for (int c = 0; c < n_cycle_channels; ++c) counted += (driven[c] = s.driven(c)) ? 1 : 0;
  for (int c = 0; c < n_cycle_channels; ++c) w[c] = driven[c] ? 1.0 / counted : 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    w = step_weights(s, i, driven, w);
    for (int c = 0; c < n_cycle_channels; ++c) share[c][i] = w[c] * increment[i];
  }
  return share;
}

namespace {

// Takes what is left of steps (a, b] of `share`.
double take(std::vector<double>& share, std::size_t a, std::size_t b) {
  double sum = 0.0;
  for (std::size_t i = a + 1; i <= b && i < share.size(); ++i) {
    sum += share[i];
    share[i] = 0.0;
  }
  return sum;
}

// A full cycle's loop: its first branch (from, to], its return up to the step in which it comes
// back to its start, and that step's part of the return. That step also runs on along the
// enclosing loop, and its samples do not say how its dissipation divides; Masing's rule (the
// return dissipates as much as the first branch) gives the return what the earlier steps of the
// return left short of the branch, at most what the step has left.
double full_cycle_energy(const RainflowRange& r, std::vector<double>& share) {
  const double branch = take(share, r.from, r.to);
  if (r.close >= share.size()) return branch;
  const double returned = take(share, r.to, r.close - 1);
  double& closing = share[r.close];
  const double part = r.close_fraction >= 1.0 ? closing : std::max(0.0, std::min(branch - returned, closing));
  closing -= part;
  return branch + returned + part;
}

}  // namespace

std::vector<double> range_energies(const std::vector<RainflowRange>& ranges, std::vector<double> share) {
  std::vector<double> energy;
  std::size_t last = 0;  // the range that ends at the last turning point
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const RainflowRange& r = ranges[k];
    energy.push_back(r.count == 1.0 ? full_cycle_energy(r, share) : take(share, r.from, r.to));
    if (r.to >= ranges[last].to) last = k;
  }
  if (!ranges.empty()) energy[last] += std::accumulate(share.begin(), share.end(), 0.0);
  return energy;
}

}  // namespace torslip::cycle_energy
