// The cycles of a recorded load history: rainflow counting (ASTM E1049-85, section 5.4.4) of
// each channel the history drives, and per counted cycle what a fretting analysis reads off a loop.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

namespace torslip {

// One range counted by the rainflow method: between the turning points at sample indices
// `from` and `to` of the series (from < to), a full cycle (count 1) or a half cycle (0.5).
struct RainflowRange {
  double range = 0.0;  // |x[to] − x[from]|
  double mean = 0.0;   // (x[to] + x[from]) / 2
  double count = 0.0;  // 1 or 0.5
  std::size_t from = 0, to = 0;
  // A full cycle closes where the series, after `to`, first comes back to x[from]: between
  // samples close - 1 and close (close > to), at the fraction close_fraction of that interval.
  std::size_t close = 0;
  double close_fraction = 0.0;
};

// Sample indices of the turning points of x (peaks and valleys, plateaus taken at their first
// sample), the first and last samples included.
std::vector<std::size_t> turning_points(const std::vector<double>& x);

// The rainflow count of x, in the order in which the ranges are extracted (ASTM E1049-85 5.4.4:
// a range is counted when the next range is at least as large; a range that contains the start
// is counted as a half cycle and the start discarded; what is left at the end, as half cycles).
std::vector<RainflowRange> rainflow(const std::vector<double>& x);

// The load channels of a history, in the order of the table's `channel` codes.
enum CycleChannel { channel_torsion = 0, channel_x = 1, channel_y = 2, channel_normal = 3 };
inline constexpr int n_cycle_channels = 4;
// "torsion", "x", "y", "P".
const char* cycle_channel_name(int channel);

// One sample of the history: the unloaded start, then the end of each step.
struct LoopSample {
  // What the history prescribes: M (N·m) or twist (rad); Fx (N) or dx (m); Fy or dy; P (N).
  std::array<double, n_cycle_channels> drive{};
  // Each channel's generalised force and displacement: (M, twist), (Fx, dx), (Fy, dy), (P, NaN).
  std::array<double, n_cycle_channels> force{}, displacement{};
  double dissipation = 0.0;     // cumulative, J (with wear: the jumped cycles' counted too)
  double stick_fraction = 1.0;  // 1
  double cycle = 0.0;           // with wear: the cycles of the cycle segment reached; else 0
  int segment = -1;             // the top-level history segment (−1: the unloaded start)
};

// The series a cycle table is made from, one entry per sample (the unloaded start first). A
// channel is counted when its prescribed value changes somewhere in the series.
struct LoopSeries {
  std::array<std::vector<double>, n_cycle_channels> drive, force, displacement;
  std::vector<double> dissipation, stick_fraction, cycle;
  std::vector<int> segment;
  void append(const LoopSample& s);
  std::size_t size() const { return dissipation.size(); }
  bool driven(int channel) const;
};

struct CycleRow {
  int channel = channel_torsion;    // the channel counted
  RainflowRange cycle;              // in that channel's drive; a jumped row has count ΔN − 1
  bool jumped = false;              // the cycles a wear jump stood for (docs/OUTPUT.md, "Cycle table")
  double moment_range = 0.0;        // N·m, of M between the range's two turning points
  double moment_mean = 0.0;         // N·m
  double twist_range = 0.0;         // rad
  double force_range = 0.0;         // the channel's generalised force: N·m (torsion), N (x, y, P)
  double displacement_range = 0.0;  // the channel's generalised displacement: rad, m (NaN for P)
  double energy = 0.0;              // J: the dissipation of the range's own loop (or branch)
  double stiffness = 0.0;           // secant stiffness force_range / displacement_range (NaN where 0 or NaN)
  double min_stick_fraction = 0.0;  // smallest stick fraction reached over the range
};

// One row per rainflow range of each driven channel (torsion, x, y, P in that order), each
// channel's jumped rows after its ranges. Σ energy over the rows is the series' last dissipation
// (to rounding); docs/OUTPUT.md, "Cycle table", says how each step's dissipation is shared.
std::vector<CycleRow> cycle_table(const LoopSeries& series);

}  // namespace torslip
