// The progress line of a long run: steps done of N, the history segment, elapsed and remaining
// time, e.g. "61 of 160 steps done, segment 1 (of 0-2), 0.2 s elapsed, about 0.3 s left"; for a
// wear run the steps solved and still to solve (estimated: the jumped cycles are not stepped) and
// the cycle reached.
#pragma once
#include <cstddef>
#include <ostream>
#include <sstream>

namespace torslip {

// Seconds between two progress lines when they do not go to a terminal (README, "The program";
// the environment variable TORSLIP_PROGRESS_INTERVAL overrides it in `torslip run`).
inline constexpr double default_progress_interval = 5.0;

class ProgressLine {
 public:
  // terminal: the line is rewritten in place (at most ten times a second); otherwise a new line
  // is written every `interval` seconds, so that a redirected log can be followed, and a run that
  // ends within the first interval writes none. segments: top-level segments of the history.
  ProgressLine(std::ostream& out, bool terminal, std::size_t total_steps, std::size_t segments,
               double interval = default_progress_interval);
  // After step `done` (1-based count of finished steps) of `segment` (0-based), `elapsed` s
  // into the run.
  void update(std::size_t done, int segment, double elapsed);
  // A wear run's line, whose jumped cycles are not steps to solve: "412 steps done, about 150 to
  // go, cycle 3400 of 10000, segment 0, 12 s elapsed, about 4.4 s left"; `left`: the estimate of
  // the steps still to solve, `cycle` of `cycles` the wear cycles reached (the series' `cycle`).
  void update(std::size_t done, std::size_t left, long long cycle, long long cycles, int segment,
              double elapsed);
  // Clears the line on a terminal, before other output (a log line, the summary) goes there; the
  // next update draws it again. Nothing otherwise.
  void clear();

 private:
  // Whether a line is due after `done` steps (`last`: the run's last step) at `elapsed`.
  bool due(bool last, double elapsed);
  // Writes `line` followed by the segment, the time elapsed and `left` steps' time estimated.
  void draw(std::ostringstream& line, std::size_t done, std::size_t left, int segment, double elapsed);
  std::ostream& out_;
  bool terminal_;
  std::size_t total_, segments_;
  double interval_;
  double last_ = -1.0;  // elapsed time of the last line written, s; < 0 before the first
  bool shown_ = false;  // a line stands on the terminal
};

}  // namespace torslip
