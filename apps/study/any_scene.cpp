// The study of any scene: the response to the control (the twist under moment control, the moment
// under twist control; for a history driven by the x channel alone, dx under force control and Fx
// under displacement control) on each grid and solver, against the closed form where the contact
// has one (under twist control, or Cattaneo and Mindlin's), else against the Richardson limit of
// the solver's own three finest grids.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "common.hpp"
#include "references.hpp"
#include "torslip/history/history.hpp"

namespace torslip::study {

namespace {

struct AnyRow {
  std::string solver;
  int grid_n = 0;
  bool rings = false;
  RowRun run;
  std::vector<double> series;         // the quantity at each step
  std::optional<double> dissipation;  // over the last full cycle of the history, J
  std::optional<double> error_final, error_max, observed_order, dissipation_error;
  std::size_t reference = 0;  // index of the solver's reference
  std::string failure;
};

// The quantity the study measures, and its unit.
struct Quantity {
  std::string name, unit;
};

// A history that moves the x channel and not the moment is studied through x.
bool x_driven(const SceneConfig& scene) {
  if (!scene.history.tangential || scene.history.control != Control::moment) return false;
  for (const Target& t : expand_history(scene.history))
    if (t.value != 0.0) return false;
  return true;
}

Quantity quantity_of(const SceneConfig& scene) {
  if (x_driven(scene)) return scene.history.x == Drive::force ? Quantity{"dx", "m"} : Quantity{"Fx", "N"};
  return scene.history.control == Control::moment ? Quantity{"twist", "rad"} : Quantity{"moment", "N*m"};
}

// The quantity's series of a finished run, and the series of the channel that drives it.
std::pair<const std::vector<double>*, const std::vector<double>*> measured(const SceneConfig& scene,
                                                                           const RunSeries& s) {
  if (x_driven(scene)) return {scene.history.x == Drive::force ? &s.dx : &s.Fx, &s.x_target};
  return {scene.history.control == Control::moment ? &s.twist : &s.moment, &s.M};
}

// One solver's rows, one per grid, appended to `rows`.
void run_solver(const SceneConfig& base, const StudyOptions& opt, const std::string& solver_name,
                std::size_t reference, std::vector<AnyRow>& rows, std::ostream& log) {
  const Method method = method_of(solver_name);
  const Quantity q = quantity_of(base);
  for (int n : opt.grids) {
    AnyRow row;
    row.solver = solver_name;
    row.grid_n = n;
    row.reference = reference;
    const SceneConfig scene = row_scene(base, method, n, row.rings);
    RunSeries s;
    std::string message;
    if (run_row(scene, opt.repeat, row.run, s, message, nullptr) != RunStatus::done || s.twist.empty()) {
      row.failure = message;
      rows.push_back(row);
      continue;
    }
    const auto [quantity, driver] = measured(base, s);
    row.series = *quantity;
    if (const auto cycle = last_cycle(*driver))
      row.dissipation = s.dissipation[std::get<1>(*cycle)] - s.dissipation[std::get<0>(*cycle)];
    log << "  " << std::left << std::setw(9) << solver_name << std::right << " n = " << std::setw(3) << n
        << std::setw(7) << row.run.elements << (row.rings ? " rings     " : " elements  ")
        << std::setprecision(3) << std::setw(8) << row.run.wall_time << " s  final " << q.name << " "
        << std::setprecision(6) << row.series.back() << " " << q.unit << "\n";
    rows.push_back(row);
  }
}

// The errors of one solver's rows against its reference: the quantity relative to the largest
// reference value so far (for a monotonic history: relative at each step), at the last step and
// the largest over the steps; the dissipation over the last full cycle; the observed order of the
// final error between consecutive grids.
void measure_errors(std::vector<AnyRow>& rows, std::size_t first, const SeriesReference& ref) {
  const AnyRow* prev = nullptr;
  for (std::size_t k = first; k < rows.size(); ++k) {
    AnyRow& row = rows[k];
    if (!row.failure.empty()) continue;
    if (!ref.series.empty() && ref.series.size() == row.series.size()) {
      double peak = 0.0, emax = 0.0, e = 0.0;
      for (std::size_t i = 0; i < row.series.size(); ++i) {
        peak = std::max(peak, std::abs(ref.series[i]));
        e = peak > 0.0 ? std::abs(row.series[i] - ref.series[i]) / peak : 0.0;
        emax = std::max(emax, e);
      }
      row.error_final = e;
      row.error_max = emax;
    }
    if (row.dissipation && ref.dissipation)
      row.dissipation_error = std::abs(*row.dissipation / *ref.dissipation - 1.0);
    if (prev && prev->error_final && row.error_final && *prev->error_final > 0.0 && *row.error_final > 0.0)
      row.observed_order =
          std::log(*prev->error_final / *row.error_final) / std::log(prev->run.h / row.run.h);
    prev = &row;
  }
}

// The solver's reference, as the log tells it, and each row's errors.
void log_errors(const std::vector<AnyRow>& rows, std::size_t first, const SeriesReference& ref,
                const Quantity& q, std::ostream& log, std::ostream& err) {
  const std::string& solver = rows[first].solver;
  if (ref.kind == "none") {
    err << "torslip study: " << solver << ": no Richardson limit of the final " << q.name << ": "
        << ref.why_none << "; the table holds the values without their errors (try finer grids)\n";
  } else {
    log << std::setprecision(6) << "  " << solver << ": reference final " << q.name << " "
        << ref.series.back() << " " << q.unit;
    if (ref.order)
      log << std::setprecision(3) << " (Richardson, order " << *ref.order << " from n = " << ref.grids[0]
          << ", " << ref.grids[1] << ", " << ref.grids[2] << ")";
    log << "\n";
  }
  if (ref.dissipation) {
    log << std::setprecision(6) << "  " << solver << ": reference dissipation over the last cycle "
        << *ref.dissipation << " J";
    if (ref.dissipation_order)
      log << std::setprecision(3) << " (Richardson, order " << *ref.dissipation_order << ")";
    log << "\n";
  }
  for (std::size_t k = first; k < rows.size() && rows[k].solver == solver; ++k) {
    const AnyRow& r = rows[k];
    if (!r.error_final && !r.dissipation_error) continue;
    log << "  " << std::left << std::setw(9) << solver << std::right << " n = " << std::setw(3) << r.grid_n;
    if (r.error_final)
      log << "  " << q.name << " error " << std::setw(10) << cell(r.error_final) << " (max "
          << cell(r.error_max) << ")";
    if (r.dissipation_error) log << "  dissipation error " << cell(r.dissipation_error);
    log << "\n";
  }
}

// The table, one line per row; false when the file cannot be written.
bool write_table(const std::string& csv_path, const std::vector<AnyRow>& rows,
                 const std::vector<SeriesReference>& refs, const Quantity& q) {
  std::filesystem::path cp(csv_path);
  if (cp.has_parent_path()) std::filesystem::create_directories(cp.parent_path());
  std::ofstream out(csv_path);
  if (!out) return false;
  out << "solver,grid_n,elements,wall_time,iterations,quantity,reference,reference_order,final_value,"
         "reference_value,error_final,error_max,observed_order,dissipation,dissipation_reference,"
         "dissipation_order,dissipation_error,failure\n";
  for (const AnyRow& r : rows) {
    const SeriesReference& ref = refs[r.reference];
    const std::optional<double> final_value =
        r.series.empty() ? std::nullopt : std::optional(r.series.back());
    const std::optional<double> ref_value =
        ref.series.empty() ? std::nullopt : std::optional(ref.series.back());
    out << r.solver << "," << r.grid_n << "," << r.run.elements << "," << std::setprecision(6)
        << r.run.wall_time << "," << r.run.iterations << "," << q.name << "," << ref.kind << ","
        << cell(ref.order) << "," << cell(final_value) << "," << cell(ref_value) << "," << cell(r.error_final)
        << "," << cell(r.error_max) << "," << cell(r.observed_order) << "," << cell(r.dissipation) << ","
        << cell(ref.dissipation) << "," << cell(ref.dissipation_order) << "," << cell(r.dissipation_error)
        << ",\"" << r.failure << "\"\n";
  }
  out.close();
  return true;
}

}  // namespace

int any_scene_study(const SceneConfig& base, const StudyOptions& opt, std::ostream& log, std::ostream& err) {
  const Quantity q = quantity_of(base);
  const std::optional<SceneReference> twist_closed = twist_control_reference(base);
  const std::optional<SeriesReference> tangential = tangential_closed_form(base);
  const bool closed = twist_closed || tangential;
  log << "torslip study: " << (base.title.empty() ? base.path : base.title) << "\n  reference: ";
  if (twist_closed)
    log << "closed form under twist control, " << twist_closed->name
        << ", the moment by Masing's rule on the twist "
        << "history (a = " << twist_closed->a << " m, M_max = " << twist_closed->max_moment << " N*m)\n";
  else if (tangential)
    log << "closed form of Cattaneo and Mindlin, " << q.name << " by Masing's rule on the x history\n";
  else
    log << "no closed form: the Richardson limit of each solver's three finest grids, the final " << q.name
        << "'s order for every step\n";
  std::vector<SeriesReference> refs;
  if (twist_closed) {
    std::vector<double> twists;
    for (const Target& t : expand_history(base.history)) twists.push_back(t.value);
    refs.push_back(closed_form_moments(base, *twist_closed, twists));
  } else if (tangential) {
    refs.push_back(*tangential);
  }
  std::vector<AnyRow> rows;
  for (const std::string& solver_name : opt.solvers) {
    const std::size_t first = rows.size();
    run_solver(base, opt, solver_name, closed ? 0 : refs.size(), rows, log);
    if (!closed) {
      std::vector<GridSeries> finished;
      for (std::size_t k = first; k < rows.size(); ++k)
        if (rows[k].failure.empty())
          finished.push_back({rows[k].grid_n, rows[k].run.h, &rows[k].series, rows[k].dissipation});
      refs.push_back(richardson_reference(finished));
    }
    measure_errors(rows, first, refs[rows[first].reference]);
    log_errors(rows, first, refs[rows[first].reference], q, log, err);
  }
  const std::string csv_path = study_csv_path(base, opt);
  if (!write_table(csv_path, rows, refs, q)) {
    err << "torslip study: cannot write " << csv_path << "\n";
    return exit_bad_input;
  }
  log << "  wrote " << csv_path << "\n";
  log.flush();  // the plot script writes to the same terminal
  // The plot draws the final error; without any, the script would only say so.
  if (std::any_of(rows.begin(), rows.end(), [](const AnyRow& r) { return r.error_final.has_value(); }))
    plot_table(csv_path, opt, err);
  for (const AnyRow& r : rows)
    if (!r.failure.empty()) {
      err << "torslip study: " << r.solver << " on n = " << r.grid_n << " failed: " << r.failure << "\n";
      return exit_solver_failed;
    }
  return exit_done;
}

}  // namespace torslip::study
