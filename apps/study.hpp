// `torslip study`: error against run time, for each solver and grid. The reference is the closed
// form where one applies, else the Richardson limit of the study's own finest grids.
#pragma once
#include <array>
#include <optional>
#include <ostream>
#include <stdexcept>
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
  bool richardson = false;  // closed form: add the Richardson-extrapolated final twist and its error
  std::string plot_script;  // scripts/plot.py to call with --study (empty: no plot)
  std::string plot_dir;     // where the plot goes (empty: beside the CSV)
};

// Returns the program's exit code: exit_done, exit_bad_input (options the scene cannot take, the
// table cannot be written; nothing has run then) or exit_solver_failed (a row failed; the table
// holds it).
int run_study(const SceneConfig& scene, const StudyOptions& options, std::ostream& log, std::ostream& err);

// A command-line value the study cannot take; what() names the option, e.g. "option --grids: '1' is
// not a grid size (a whole number of at least 2)".
struct StudyOptionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The command line's comma-separated lists and the run count, checked before anything runs.
std::vector<int> parse_study_grids(const std::string& text);
std::vector<std::string> parse_study_solvers(const std::string& text);
int parse_study_repeat(const std::string& text);
// The same rules for options filled in by a caller; throws StudyOptionError.
void check_study_options(const StudyOptions& options);

// The limit of a quantity that converges like v(h) = L + C h^p, from its values v on three grids of
// element size h (coarse to fine), and the order p they show. None unless the three converge
// monotonically (the two differences have one sign) with an order in [0.1, 8].
struct RichardsonLimit {
  double value = 0.0, order = 0.0;
};
std::optional<RichardsonLimit> richardson_limit(const std::array<double, 3>& h,
                                                const std::array<double, 3>& v);

}  // namespace torslip
