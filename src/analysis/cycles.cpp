// Rainflow counting after ASTM E1049-85 (section 5.4.4, "rainflow counting"), and the loop
// quantities of each counted cycle read off the series by linear interpolation between samples.
#include "torslip/analysis/cycles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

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

std::vector<CycleRow> cycle_table(const LoopSeries& s) {
  std::vector<CycleRow> rows;
  for (const RainflowRange& c : rainflow(s.drive)) {
    CycleRow row;
    row.cycle = c;
    row.moment_range = std::abs(s.M[c.to] - s.M[c.from]);
    row.moment_mean = 0.5 * (s.M[c.to] + s.M[c.from]);
    row.twist_range = std::abs(s.twist[c.to] - s.twist[c.from]);
    row.stiffness =
        row.twist_range > 0.0 ? row.moment_range / row.twist_range : std::numeric_limits<double>::quiet_NaN();
    // A full cycle's loop runs from `from` through `to` and back to the level of `from`. By
    // Masing's rule its return branch is its first branch turned by a half turn, so it dissipates
    // as much: the loop's energy is twice the first branch's, which the steps resolve, where the
    // return usually ends inside a step that runs on far past it (a noisy record's small loops).
    const bool closed = c.count == 1.0 && c.close < s.drive.size();
    const double branch = s.dissipation[c.to] - s.dissipation[c.from];
    row.energy = closed ? 2.0 * branch : branch;
    const std::size_t last = closed ? c.close : c.to;
    row.min_stick_fraction =
        *std::min_element(s.stick_fraction.begin() + c.from, s.stick_fraction.begin() + last + 1);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace torslip
