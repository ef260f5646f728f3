// The progress line of a long run: steps done of N, the history segment, elapsed and remaining
// time, e.g. "61 of 160 steps done, segment 1 (of 0-2), 0.2 s elapsed, about 0.3 s left".
#pragma once
#include <cstddef>
#include <ostream>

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
  // Clears the line on a terminal, before other output (a log line, the summary) goes there; the
  // next update draws it again. Nothing otherwise.
  void clear();

 private:
  std::ostream& out_;
  bool terminal_;
  std::size_t total_, segments_;
  double interval_;
  double last_ = -1.0;  // elapsed time of the last line written, s; < 0 before the first
  bool shown_ = false;  // a line stands on the terminal
};

}  // namespace torslip
