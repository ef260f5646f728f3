// The cycles of a recorded load history: rainflow counting (ASTM E1049-85, section 5.4.4) of
// the controlling channel, and per counted cycle what a fretting analysis reads off a loop.
#pragma once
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

// The series a cycle table is made from, one entry per sample (the unloaded start included).
struct LoopSeries {
  std::vector<double> drive;        // the counted channel: M under moment control, else twist
  std::vector<double> M, twist;     // N·m, rad
  std::vector<double> dissipation;  // cumulative, J
  std::vector<double> stick_fraction;
};

struct CycleRow {
  RainflowRange cycle;        // in the drive channel
  double moment_range = 0.0;  // N·m, between the cycle's two turning points
  double moment_mean = 0.0;   // N·m
  double twist_range = 0.0;   // rad
  double energy = 0.0;        // J dissipated over the cycle (full: the closed loop; half: the branch)
  double stiffness = 0.0;     // secant torsional stiffness ΔM/Δtwist, N·m/rad (NaN where Δtwist = 0)
  double min_stick_fraction = 0.0;  // smallest stick fraction reached over the cycle
};

// One row per rainflow range of series.drive.
std::vector<CycleRow> cycle_table(const LoopSeries& series);

}  // namespace torslip
