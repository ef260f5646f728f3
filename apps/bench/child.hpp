// One scene run in a child process of its own, so that its peak memory is its own and a failure
// cannot take the bench down.
#pragma once
#include <string>

namespace torslip::bench {

// What the child measured; plain data, so that it crosses the pipe as bytes.
struct StepRun {
  bool ok = false;
  int elements = 0, steps = 0, iterations = 0, linear_iterations = 0;
  double setup = 0.0;     // s, wall: grid, operator (FFTW planning), problem
  double step_sum = 0.0;  // s, wall, over the steps
  double step_max = 0.0;
  double twist = 0.0;        // at the end
  double peak_mib = 0.0;     // the child's peak resident memory
  double normal_time = 0.0;  // s, a profile contact's normal solve (in set-up)
  int normal_iterations = 0;
  char why[256] = {};
};

// Runs the scene (YAML text) in a child process and returns what it measured.
StepRun run_in_child(const std::string& yaml);

}  // namespace torslip::bench
