// Rainflow counting after ASTM E1049-85 (section 5.4.4, "rainflow counting"), and the row of each
// counted range of each driven channel (the energy rule in cycle_energy.cpp).
#include "torslip/analysis/cycles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>
#include <utility>

#include "analysis/cycle_energy.hpp"

namespace torslip {

std::vector<std::size_t> turning_points(const std::vector<double>& x) {
  std::vector<std::size_t> tp;
  if (x.empty()) return tp;
  tp.push_back(0);
  int direction = 0;        // sign of the last non-zero change
  std::size_t extreme = 0;  // where the current run's extreme began (a plateau's first sample)
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double d = x[i] - x[i - 1];
    if (d == 0.0) continue;
    const int s = d > 0.0 ? 1 : -1;
    if (direction != 0 && s != direction) tp.push_back(extreme);
    direction = s;
    extreme = i;
  }
  if (extreme != tp.back()) tp.push_back(extreme);
  return tp;
}

namespace {

// Where, after sample `after`, x first comes back to `level`: the sample index i with the
// crossing between i − 1 and i, and the fraction of that interval (x.size(), 0 when never).
std::pair<std::size_t, double> return_to(const std::vector<double>& x, std::size_t after, double level) {
  for (std::size_t i = after + 1; i < x.size(); ++i) {
    const double a = x[i - 1] - level, b = x[i] - level;
    if (b == 0.0 || (a < 0.0) != (b < 0.0)) return {i, a == b ? 1.0 : a / (a - b)};
  }
  return {x.size(), 0.0};
}

RainflowRange make_range(const std::vector<double>& x, std::size_t from, std::size_t to, double count) {
  RainflowRange r;
  r.range = std::abs(x[to] - x[from]);
  r.mean = 0.5 * (x[to] + x[from]);
  r.count = count;
  r.from = from;
  r.to = to;
  if (count == 1.0) std::tie(r.close, r.close_fraction) = return_to(x, to, x[from]);
  return r;
}

}  // namespace

std::vector<RainflowRange> rainflow(const std::vector<double>& x) {
  std::vector<RainflowRange> out;
  std::vector<std::size_t> stack;  // sample indices of the turning points not yet counted
  for (std::size_t p : turning_points(x)) {
    stack.push_back(p);
    while (stack.size() >= 3) {
      const std::size_t n = stack.size();
      const double X = std::abs(x[stack[n - 1]] - x[stack[n - 2]]);
      const double Y = std::abs(x[stack[n - 2]] - x[stack[n - 3]]);
      if (X < Y) break;
      if (n == 3) {
        // Y holds the starting point: half a cycle, and the start moves on to Y's second point.
        out.push_back(make_range(x, stack[0], stack[1], 0.5));
        stack.erase(stack.begin());
      } else {
        out.push_back(make_range(x, stack[n - 3], stack[n - 2], 1.0));
        stack.erase(stack.end() - 3, stack.end() - 1);
      }
    }
  }
  for (std::size_t i = 0; i + 1 < stack.size(); ++i)
    out.push_back(make_range(x, stack[i], stack[i + 1], 0.5));
  return out;
}

const char* cycle_channel_name(int channel) {
  static const char* const names[n_cycle_channels] = {"torsion", "x", "y", "P"};
  return channel >= 0 && channel < n_cycle_channels ? names[channel] : "?";
}

void LoopSeries::append(const LoopSample& s) {
  for (int c = 0; c < n_cycle_channels; ++c) {
    drive[c].push_back(s.drive[c]);
    force[c].push_back(s.force[c]);
    displacement[c].push_back(s.displacement[c]);
  }
  dissipation.push_back(s.dissipation);
  stick_fraction.push_back(s.stick_fraction);
  cycle.push_back(s.cycle);
  segment.push_back(s.segment);
}

bool LoopSeries::driven(int channel) const {
  const std::vector<double>& x = drive[channel];
  return std::any_of(x.begin(), x.end(), [&](double v) { return v != x.front(); });
}

namespace {

double range_of(const std::vector<double>& v, std::size_t a, std::size_t b) { return std::abs(v[b] - v[a]); }

double secant(double force_range, double displacement_range) {
  return displacement_range > 0.0 ? force_range / displacement_range
                                  : std::numeric_limits<double>::quiet_NaN();
}

// A counted range's row: its loop quantities between its turning points, and its energy.
CycleRow range_row(const LoopSeries& s, int c, const RainflowRange& r, double energy) {
  CycleRow row;
  row.channel = c;
  row.cycle = r;
  row.moment_range = range_of(s.force[channel_torsion], r.from, r.to);
  row.moment_mean = 0.5 * (s.force[channel_torsion][r.to] + s.force[channel_torsion][r.from]);
  row.twist_range = range_of(s.displacement[channel_torsion], r.from, r.to);
  row.force_range = range_of(s.force[c], r.from, r.to);
  row.displacement_range = range_of(s.displacement[c], r.from, r.to);
  row.stiffness = secant(row.force_range, row.displacement_range);
  row.energy = energy;
  const bool closed = r.count == 1.0 && r.close < s.size();
  const std::size_t last = closed ? r.close : r.to;
  row.min_stick_fraction =
      *std::min_element(s.stick_fraction.begin() + r.from, s.stick_fraction.begin() + last + 1);
  return row;
}

// max − min and their mean over samples a..b.
std::pair<double, double> spread(const std::vector<double>& v, std::size_t a, std::size_t b) {
  const auto [lo, hi] = std::minmax_element(v.begin() + a, v.begin() + b + 1);
  return {*hi - *lo, 0.5 * (*hi + *lo)};
}

// The row of the cycles a wear jump stood for, in channel c: the stepped cycle's spreads, and
// the channel's part of the jumped energy (its part of the stepped cycle's own dissipation).
CycleRow jump_row(const LoopSeries& s, int c, const cycle_energy::Jump& j, double share, double stepped) {
  CycleRow row;
  row.channel = c;
  row.jumped = true;
  row.cycle.from = j.first - 1;
  row.cycle.to = j.last;
  row.cycle.count = j.cycles;
  std::tie(row.cycle.range, row.cycle.mean) = spread(s.drive[c], j.first - 1, j.last);
  std::tie(row.moment_range, row.moment_mean) = spread(s.force[channel_torsion], j.first - 1, j.last);
  row.twist_range = spread(s.displacement[channel_torsion], j.first - 1, j.last).first;
  row.force_range = spread(s.force[c], j.first - 1, j.last).first;
  row.displacement_range = spread(s.displacement[c], j.first - 1, j.last).first;
  row.stiffness = secant(row.force_range, row.displacement_range);
  row.energy = stepped > 0.0 ? j.energy * share / stepped : 0.0;
  row.min_stick_fraction =
      *std::min_element(s.stick_fraction.begin() + j.first - 1, s.stick_fraction.begin() + j.last + 1);
  return row;
}

}  // namespace

std::vector<CycleRow> cycle_table(const LoopSeries& s) {
  std::vector<CycleRow> rows;
  if (s.size() < 2) return rows;
  const cycle_energy::StepEnergy steps = cycle_energy::step_energy(s);
  const auto shares = cycle_energy::channel_shares(s, steps.increment);
  for (int c = 0; c < n_cycle_channels; ++c) {
    if (!s.driven(c)) continue;
    const std::vector<RainflowRange> ranges = rainflow(s.drive[c]);
    const std::vector<double> energy = cycle_energy::range_energies(ranges, shares[c]);
    for (std::size_t k = 0; k < ranges.size(); ++k) rows.push_back(range_row(s, c, ranges[k], energy[k]));
    for (const cycle_energy::Jump& j : steps.jumps) {
      const auto sum = [&](const std::vector<double>& v) {
        return std::accumulate(v.begin() + j.first, v.begin() + j.last + 1, 0.0);
      };
      const CycleRow row = jump_row(s, c, j, sum(shares[c]), sum(steps.increment));
      if (row.cycle.range > 0.0 || row.energy > 0.0) rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace torslip
