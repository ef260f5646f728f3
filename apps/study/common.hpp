// What the study's two paths share: a row's scene, its runs and series, the table's path and cells,
// the plot, and the checks of the options against the scene.
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "study.hpp"
#include "torslip/run/simulation.hpp"

namespace torslip::study {

// What one run of a row leaves for the errors: per step, the target (moment or twist, as the
// history controls), the twist, the moment, the stick area and the cumulative dissipation.
struct RunSeries {
  std::vector<double> M, twist, moment, stick_area, dissipation;
  std::vector<double> x_target, dx, Fx;  // the x channel's target, displacement (m) and force (N)
};

// A row's size and cost: elements (or rings), element size h (m), Newton iterations of the last
// run, median wall time (s) over the runs.
struct RowRun {
  int elements = 0, iterations = 0;
  double h = 0.0, wall_time = 0.0;
};

Method method_of(const std::string& name);

// The scene of one row: the base scene on grid n with the given method. `rings` says whether it
// takes the ring path, where n is the number of rings across the radius.
SceneConfig row_scene(const SceneConfig& base, Method method, int n, bool& rings);

// Runs the row's scene `repeat` times (the median wall time is kept) until one fails; fills the
// row's size and iterations and the series of the last run. first_done, if given, is called once,
// after the first run when it finished, with the simulation in its final state.
RunStatus run_row(const SceneConfig& scene, int repeat, RowRun& row, RunSeries& s, std::string& message,
                  const std::function<void(const Simulation&, const RunSeries&)>& first_done);

// The last full cycle ±X* of a control series, if it has one: (index of its start, index of its
// end, X*).
std::optional<std::tuple<std::size_t, std::size_t, double>> last_cycle(const std::vector<double>& x);

std::string cell(const std::optional<double>& v);

// The table's path: --output, else outputs/<scene name>_study.csv.
std::string study_csv_path(const SceneConfig& base, const StudyOptions& opt);

// The error-against-time plot of the table, by opt.plot_script, where there is one.
void plot_table(const std::string& csv_path, const StudyOptions& opt, std::ostream& err);

// Throws StudyOptionError for a solver the scene cannot take (axisym on a contact that is not one
// circle, a total formulation on a history that unloads or under twist control), so that the study
// refuses it before its first run.
void check_solvers_fit(const SceneConfig& base, const StudyOptions& opt);

// The two paths: against the closed form of a scene under moment control, and against the closed
// form under twist control or the Richardson limit of the finest grids for any scene.
int closed_form_study(const SceneConfig& base, const StudyOptions& opt, std::ostream& log, std::ostream& err);
int any_scene_study(const SceneConfig& base, const StudyOptions& opt, std::ostream& log, std::ostream& err);

}  // namespace torslip::study
