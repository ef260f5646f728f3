// The study of a scene under moment control with a closed-form solution: reruns it on each grid
// with each solver and measures its error against the closed form and its run time.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "common.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/reference/scene_reference.hpp"

namespace torslip::study {

namespace {

struct Row {
  std::string solver;
  int grid_n = 0;
  RowRun run;
  double twist_final = 0.0;
  std::optional<double> twist_error_max, twist_error_final, stick_radius_error, traction_rms_error,
      dissipation_error, observed_order, twist_error_richardson;
  std::string failure;
};

// RMS over the contact (area-weighted) of the traction's distance from the closed form, in units
// of f p0, at the end of a monotonic history with final moment M.
double traction_rms(const Simulation& sim, const SceneReference& ref, const SceneConfig& base, double M) {
  const ContactGrid& g = sim.grid();
  const ContactState& st = sim.state();
  const double cx = base.contact.regions.empty() ? 0.0 : base.contact.regions[0].center.x();
  const double cy = base.contact.regions.empty() ? 0.0 : base.contact.regions[0].center.y();
  const double c = ref.stick_radius(M);
  double s2 = 0.0, area = 0.0;
  for (int k = 0; k < g.size(); ++k) {
    const double x = g.x[k] - cx, y = g.y[k] - cy, r = std::hypot(x, y);
    const double tau = r < ref.a ? ref.traction(r, c) : 0.0;
    const double ex = r > 0 ? -y / r : 0.0, ey = r > 0 ? x / r : 0.0;
    // The element's mean traction over its part inside the contact.
    const double tx = st.F[2 * k] / g.area[k], ty = st.F[2 * k + 1] / g.area[k];
    s2 += g.area[k] * (std::pow(tx - tau * ex, 2) + std::pow(ty - tau * ey, 2));
    area += g.area[k];
  }
  return std::sqrt(s2 / area) / (ref.f * ref.p0);
}

// The row's errors against the reference: the twist against Masing's rule with memory, relative
// to the largest reference twist so far (for a monotonic history: relative at each step); the
// stick radius over the first loading; the dissipation over the last full cycle. Returns the
// largest reference twist.
double measure_errors(const RunSeries& s, const SceneReference& ref, const std::vector<double>& exact,
                      Row& row) {
  double peak = 0.0, emax = 0.0, e = 0.0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    peak = std::max(peak, std::abs(exact[i]));
    e = peak > 0.0 ? std::abs(s.twist[i] - exact[i]) / peak : 0.0;
    emax = std::max(emax, e);
  }
  row.twist_error_max = emax;
  row.twist_error_final = e;
  row.twist_final = s.twist.back();
  // Stick radius from the stick area, over the first (monotonic) loading.
  double cerr = 0.0;
  std::size_t virgin_end = 0;
  for (double last = 0.0; virgin_end < s.M.size(); ++virgin_end) {
    const double v = s.M[virgin_end];
    if (std::abs(v) < std::abs(last) || v * last < 0.0) break;
    last = v;
  }
  for (std::size_t i = 0; i < virgin_end; ++i) {
    if (i > 0 && s.M[i] == s.M[i - 1]) continue;  // a hold: nothing slips, no stick radius
    cerr = std::max(cerr, std::abs(std::sqrt(s.stick_area[i] / M_PI) - ref.stick_radius(s.M[i])) / ref.a);
  }
  if (virgin_end > 0) row.stick_radius_error = cerr;
  if (const auto cyc = last_cycle(s.M)) {
    const auto [i0, i1, Ms] = *cyc;
    const double W = s.dissipation[i1] - s.dissipation[i0];
    const double W_ref = reference::cycle_dissipation(ref.virgin_twist, Ms);
    row.dissipation_error = std::abs(W / W_ref - 1.0);
  }
  return peak;
}

// The error of the final twist extrapolated from grids r0, r1 and row (coarse to fine), relative
// to the largest reference twist `peak`.
std::optional<double> richardson_error(const Row& r0, const Row& r1, const Row& row, double exact_final,
                                       double peak) {
  if (!(r0.failure.empty() && r1.failure.empty())) return std::nullopt;
  const auto limit =
      richardson_limit({r0.run.h, r1.run.h, row.run.h}, {r0.twist_final, r1.twist_final, row.twist_final});
  if (!limit) return std::nullopt;
  return std::abs(limit->value - exact_final) / peak;
}

// One solver's rows, one per grid, appended to `rows`; each row's observed order and Richardson
// error come from the grids before it.
void study_solver(const SceneConfig& base, const StudyOptions& opt, const SceneReference& ref,
                  const std::string& solver_name, std::vector<Row>& rows, std::ostream& log) {
  const Method method = method_of(solver_name);
  std::vector<std::size_t> mine;
  for (int n : opt.grids) {
    bool rings = false;
    const SceneConfig scene = row_scene(base, method, n, rings);
    Row row;
    row.solver = solver_name;
    row.grid_n = n;
    RunSeries s;
    std::string message;
    const RunStatus status =
        run_row(scene, opt.repeat, row.run, s, message, [&](const Simulation& sim, const RunSeries& first) {
          if (ref.traction && monotonic(first.M))
            row.traction_rms_error = traction_rms(sim, ref, base, first.M.back());
        });
    if (status != RunStatus::done || s.twist.empty()) {
      row.failure = message;
      row.traction_rms_error.reset();  // a later run of the row failed: the row holds no errors
      rows.push_back(row);
      continue;
    }
    const std::vector<double> exact = reference_twists(ref, s.M);
    const double peak = measure_errors(s, ref, exact, row);
    const double e = *row.twist_error_final;
    // Observed order of the final twist error between this grid and the previous one.
    if (!mine.empty()) {
      const Row& prev = rows[mine.back()];
      if (prev.twist_error_final && *prev.twist_error_final > 0 && e > 0)
        row.observed_order = std::log(*prev.twist_error_final / e) / std::log(prev.run.h / row.run.h);
    }
    if (opt.richardson && mine.size() >= 2)
      row.twist_error_richardson =
          richardson_error(rows[mine[mine.size() - 2]], rows[mine.back()], row, exact.back(), peak);
    mine.push_back(rows.size());
    rows.push_back(row);
    log << "  " << std::left << std::setw(9) << solver_name << std::right << " n = " << std::setw(3) << n
        << std::setw(7) << row.run.elements << (rings ? " rings     " : " elements  ") << std::setprecision(3)
        << std::setw(8) << row.run.wall_time << " s  twist error " << std::setw(10)
        << cell(row.twist_error_final) << " (max " << cell(row.twist_error_max) << ")  stick radius "
        << cell(row.stick_radius_error) << " a\n";
  }
}

// The table, one line per row; false when the file cannot be written.
bool write_table(const std::string& csv_path, const std::vector<Row>& rows, const StudyOptions& opt) {
  std::filesystem::path cp(csv_path);
  if (cp.has_parent_path()) std::filesystem::create_directories(cp.parent_path());
  std::ofstream out(csv_path);
  if (!out) return false;
  out << "solver,grid_n,elements,wall_time,iterations,twist_error_max,twist_error_final,stick_radius_error,"
         "traction_rms_error,dissipation_error,observed_order"
      << (opt.richardson ? ",twist_error_richardson" : "") << ",failure\n";
  for (const Row& r : rows) {
    out << r.solver << "," << r.grid_n << "," << r.run.elements << "," << std::setprecision(6)
        << r.run.wall_time << "," << r.run.iterations << "," << cell(r.twist_error_max) << ","
        << cell(r.twist_error_final) << "," << cell(r.stick_radius_error) << "," << cell(r.traction_rms_error)
        << "," << cell(r.dissipation_error) << "," << cell(r.observed_order);
    if (opt.richardson) out << "," << cell(r.twist_error_richardson);
    out << ",\"" << r.failure << "\"\n";
  }
  out.close();
  return true;
}

}  // namespace

int closed_form_study(const SceneConfig& base, const StudyOptions& opt, std::ostream& log,
                      std::ostream& err) {
  const std::optional<SceneReference> ref = scene_reference(base);
  const std::string csv_path = study_csv_path(base, opt);
  log << "torslip study: " << (base.title.empty() ? base.path : base.title) << "\n  reference: " << ref->name
      << " (a = " << ref->a << " m, M_max = " << ref->max_moment << " N*m)\n";

  std::vector<Row> rows;
  for (const std::string& solver_name : opt.solvers) study_solver(base, opt, *ref, solver_name, rows, log);

  if (!write_table(csv_path, rows, opt)) {
    err << "torslip study: cannot write " << csv_path << "\n";
    return exit_bad_input;
  }
  log << "  wrote " << csv_path << "\n";
  log.flush();  // the plot script writes to the same terminal
  plot_table(csv_path, opt, err);
  for (const Row& r : rows)
    if (!r.failure.empty()) {
      err << "torslip study: " << r.solver << " on n = " << r.grid_n << " failed: " << r.failure << "\n";
      return exit_solver_failed;
    }
  return exit_done;
}

}  // namespace torslip::study
