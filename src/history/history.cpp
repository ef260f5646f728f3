#include "torslip/history/history.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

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

// The periodic wave at a phase t in periods (any real t), for a channel with a phase offset.
double wave_at(SegmentConfig::Wave shape, double t) {
  const double u = t - std::floor(t);  // 0 <= u < 1
  if (shape == SegmentConfig::Wave::sine) return std::sin(2.0 * std::numbers::pi * u);
  if (u < 0.25) return 4.0 * u;
  if (u < 0.75) return 2.0 - 4.0 * u;
  return 4.0 * u - 4.0;
}

// Channel c of a target: 0 the torsion channel, 1 + Side the others.
constexpr int n_all = 1 + n_sides;
double& channel(Target& t, int c) { return c == 0 ? t.value : t.side[c - 1]; }

std::optional<double> named_to(const SegmentConfig& s, int c) {
  if (c == 0) return s.torsion ? std::optional<double>(s.to) : std::nullopt;
  return s.to_sides[c - 1];
}

// The value of table row i for channel c, if the row names it.
std::optional<double> named_row(const SegmentConfig& s, std::size_t i, int c) {
  if (c == 0) return std::isnan(s.values[i]) ? std::nullopt : std::optional<double>(s.values[i]);
  if (s.rows_sides.empty()) return std::nullopt;
  return s.rows_sides[i][c - 1];
}

// Channel c at step k (1..n) of cycle j, if the cycle drives it.
std::optional<double> cycle_value(const SegmentConfig& s, int c, int j, long long k) {
  const long long n = s.steps_per_cycle;
  if (c == 0) {
    if (!s.torsion) return std::nullopt;
    const double A = s.amplitude * std::pow(s.growth, j);
    const double w =
        s.torsion_phase == 0.0
            ? wave(s.shape, k % n, n)
            : wave_at(s.shape, static_cast<double>(k) / n + s.torsion_phase / (2.0 * std::numbers::pi));
    return s.mean + A * w;
  }
  const auto& amplitude = s.amplitude_sides[c - 1];
  const auto& mean = s.mean_sides[c - 1];
  if (!amplitude && !mean) return std::nullopt;
  const double A = amplitude.value_or(0.0) * std::pow(s.growth, j);
  const double phase = s.phase_sides[c - 1].value_or(0.0);
  const double w = phase == 0.0
                       ? wave(s.shape, k % n, n)
                       : wave_at(s.shape, static_cast<double>(k) / n + phase / (2.0 * std::numbers::pi));
  return mean.value_or(0.0) + A * w;
}

void expand(const SegmentConfig& s, int segment, Target& current, std::vector<Target>& out) {
  const auto push = [&](Target t) {
    t.segment = segment;
    t.time = std::numeric_limits<double>::quiet_NaN();  // a file's record time is set after the push
    out.push_back(t);
    current = t;
  };
  switch (s.kind) {
    case SegmentConfig::Kind::ramp: {
      const Target from = current;
      for (int k = 1; k <= s.steps; ++k) {
        Target t = from;
        for (int c = 0; c < n_all; ++c) {
          const auto to = named_to(s, c);
          if (!to) continue;
          // The last step lands exactly.
          channel(t, c) =
              k == s.steps ? *to : channel(t, c) + (*to - channel(t, c)) * (static_cast<double>(k) / s.steps);
        }
        push(t);
      }
      break;
    }
    case SegmentConfig::Kind::hold:
      for (int k = 0; k < s.steps; ++k) push(current);
      break;
    case SegmentConfig::Kind::cycle:
      for (int j = 0; j < s.cycles; ++j) {
        // Steps i = j*n + 1 .. (j+1)*n; the last one is t = j+1, where w = 0.
        for (long long k = 1; k <= s.steps_per_cycle; ++k) {
          Target t = current;
          for (int c = 0; c < n_all; ++c)
            if (const auto v = cycle_value(s, c, j, k)) channel(t, c) = *v;
          push(t);
        }
      }
      break;
    case SegmentConfig::Kind::table:
    case SegmentConfig::Kind::file:
      for (std::size_t i = 0; i < s.values.size(); ++i) {
        Target t = current;
        for (int c = 0; c < n_all; ++c)
          if (const auto v = named_row(s, i, c)) channel(t, c) = *v;
        push(t);
        if (s.kind == SegmentConfig::Kind::file && !s.record_times.empty())
          out.back().time = s.record_times[i];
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

std::vector<Target> expand_history(const HistoryConfig& history, const std::array<double, n_sides>& start) {
  std::vector<Target> targets;
  Target current;  // the unloaded state
  current.side = start;
  for (std::size_t i = 0; i < history.segments.size(); ++i)
    expand(history.segments[i], static_cast<int>(i), current, targets);
  return targets;
}

}  // namespace torslip
