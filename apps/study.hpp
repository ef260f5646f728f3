// `torslip study`: error against run time, for each solver and grid, against the closed form.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "exit_status.hpp"
#include "torslip/input/scene.hpp"

namespace torslip {

struct StudyOptions {
  std::vector<int> grids = {8, 12, 16, 24, 32, 48, 64, 96};  // elements across (grid.n)
  std::vector<std::string> solvers = {"cone"};
  int repeat = 1;           // runs per row; wall_time is their median
  std::string csv;          // empty: outputs/<scene name>_study.csv
  bool richardson = false;  // add the Richardson-extrapolated final twist and its error
  std::string plot_script;  // scripts/plot.py to call with --study (empty: no plot)
  std::string plot_dir;     // where the plot goes (empty: beside the CSV)
};

// Returns the program's exit code: exit_done, exit_bad_input (no reference, the table cannot be
// written) or exit_solver_failed (a row failed; the table holds it).
int run_study(const SceneConfig& scene, const StudyOptions& options, std::ostream& log, std::ostream& err);

}  // namespace torslip
