// The program's exit codes (docs/USAGE.md, "Exit status"), and the library's run status mapped to them.
#pragma once
#include "torslip/run/simulation.hpp"

namespace torslip {

enum ExitStatus {
  exit_done = 0,
  exit_bad_input = 1,
  exit_solver_failed = 2,
  exit_gross_slip = 3,
  exit_interrupted = 130
};

inline int exit_code(RunStatus status) {
  switch (status) {
    case RunStatus::done:
      return exit_done;
    case RunStatus::gross_slip:
      return exit_gross_slip;
    case RunStatus::solver_failed:
      return exit_solver_failed;
    case RunStatus::interrupted:
      return exit_interrupted;
  }
  return exit_solver_failed;  // not reached: every status is listed above
}

}  // namespace torslip
