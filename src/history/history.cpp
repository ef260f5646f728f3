#include "torslip/history/history.hpp"

#include <cmath>
#include <numbers>

namespace torslip {
namespace {

// w(k/n) of the periodic wave, k = 0..n-1. The phase is reduced to a quarter period in integer
// arithmetic, so that the zero crossings and the peaks ±1 come out exact (sin(2π) in floating
// point is -2.4e-16, not 0).
double wave(SegmentConfig::Wave shape, long long k, long long n) {
  const long long quarter = (4 * k) / n;       // 0..3
  const long long rest = 4 * k - quarter * n;  // 0..n-1: position within the quarter, in 1/(4n)
  const double s = static_cast<double>(rest) / static_cast<double>(n);  // 0 <= s < 1
  double rising, falling;  // the wave over the quarter, from 0 up to 1 and from 1 down to 0
  if (shape == SegmentConfig::Wave::sine) {
    rising = std::sin(0.5 * std::numbers::pi * s);
    falling = std::cos(0.5 * std::numbers::pi * s);
  } else {
    rising = s;
    falling = 1.0 - s;
  }
  switch (quarter) {
    case 0:
      return rising;
    case 1:
      return falling;
    case 2:
      return -rising;
    default:
      return -falling;
  }
}

void expand(const SegmentConfig& s, int segment, double& current, std::vector<Target>& out) {
  const auto push = [&](double v) {
    out.push_back({v, segment});
    current = v;
  };
  switch (s.kind) {
    case SegmentConfig::Kind::ramp: {
      const double from = current;
      for (int k = 1; k < s.steps; ++k) push(from + (s.to - from) * (static_cast<double>(k) / s.steps));
      push(s.to);  // lands exactly
      break;
    }
    case SegmentConfig::Kind::hold:
      for (int k = 0; k < s.steps; ++k) push(current);
      break;
    case SegmentConfig::Kind::cycle: {
      const long long n = s.steps_per_cycle;
      for (int j = 0; j < s.cycles; ++j) {
        const double A = s.amplitude * std::pow(s.growth, j);
        // Steps i = j*n + 1 .. (j+1)*n; the last one is t = j+1, where w = 0.
        for (long long k = 1; k <= n; ++k) push(s.mean + A * wave(s.shape, k % n, n));
      }
      break;
    }
    case SegmentConfig::Kind::table:
      for (double v : s.values) push(v);
      break;
    case SegmentConfig::Kind::file:
      for (std::size_t i = 0; i < s.values.size(); ++i) {
        push(s.values[i]);
        if (!s.record_times.empty()) out.back().time = s.record_times[i];
      }
      break;
    case SegmentConfig::Kind::repeat:
      for (int t = 0; t < s.times; ++t)
        for (const auto& inner : s.segments) expand(inner, segment, current, out);
      break;
  }
}

bool has_times(const std::vector<SegmentConfig>& segments) {
  for (const SegmentConfig& s : segments)
    if (!s.record_times.empty() || has_times(s.segments)) return true;
  return false;
}

}  // namespace

bool history_has_times(const HistoryConfig& history) { return has_times(history.segments); }

std::vector<Target> expand_history(const HistoryConfig& history) {
  std::vector<Target> targets;
  double current = 0.0;  // the unloaded state
  for (std::size_t i = 0; i < history.segments.size(); ++i)
    expand(history.segments[i], static_cast<int>(i), current, targets);
  return targets;
}

}  // namespace torslip
