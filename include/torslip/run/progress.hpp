// The progress line of a long run: step i of N, the history segment, elapsed and remaining time.
#pragma once
#include <cstddef>
#include <ostream>

namespace torslip {

class ProgressLine {
 public:
  // terminal: the line is rewritten in place (at most ten times a second); otherwise a new line
  // is written every `interval` seconds, so that a redirected log can be followed.
  ProgressLine(std::ostream& out, bool terminal, std::size_t total_steps, double interval = 5.0);
  // After step `done` (1-based count of finished steps) of `segment`, `elapsed` s into the run.
  void update(std::size_t done, int segment, double elapsed);
  // Clears the line on a terminal (the summary follows); nothing otherwise.
  void finish();

 private:
  std::ostream& out_;
  bool terminal_;
  std::size_t total_;
  double interval_;
  double last_ = -1.0;  // elapsed time of the last line written, s
  bool shown_ = false;
};

}  // namespace torslip
