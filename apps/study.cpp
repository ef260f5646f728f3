// The study: reruns a scene on each grid with each solver and measures its error against the
// closed-form solution and its run time.
#include "study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "torslip/input/solver_choice.hpp"
#include "torslip/run/simulation.hpp"
#include "torslip/reference/closed_forms.hpp"
#include "torslip/reference/scene_reference.hpp"

namespace torslip {

namespace {

struct Row {
  std::string solver;
  int grid_n = 0, elements = 0, iterations = 0;
  double h = 0.0, wall_time = 0.0, twist_final = 0.0;
  std::optional<double> twist_error_max, twist_error_final, stick_radius_error, traction_rms_error,
      dissipation_error, observed_order, twist_error_richardson;
  std::string failure;
};

Method method_of(const std::string& name, const SceneConfig& scene) {
  if (name == "cone") return Method::cone;
  if (name == "auto") return Method::automatic;
  if (name == "paper-lp") return Method::paper_lp;
  if (name == "paper-nlp") return Method::paper_nlp;
  if (name == "axisym") return Method::axisym;
  throw InputError({scene.path, 0, 0}, "--solvers",
                   "unknown solver '" + name + "' (cone, auto, paper-lp, paper-nlp, axisym)");
}

// Dissipation over the last full cycle ±M* of the history, if it has one: (index of its start,
// index of its end, M*).
std::optional<std::tuple<std::size_t, std::size_t, double>> last_cycle(const std::vector<double>& M) {
  std::vector<std::size_t> peaks;
  for (std::size_t i = 1; i + 1 < M.size(); ++i)
    if (M[i] > 0.0 && M[i] >= M[i - 1] && M[i] > M[i + 1]) peaks.push_back(i);
  for (std::size_t j = peaks.size(); j-- > 1;) {
    const std::size_t i0 = peaks[j - 1], i1 = peaks[j];
    const double Ms = M[i1];
    if (std::abs(M[i0] - Ms) > 1e-12 * Ms) continue;
    const double low = *std::min_element(M.begin() + i0, M.begin() + i1);
    if (std::abs(low + Ms) <= 1e-12 * Ms) return std::make_tuple(i0, i1, Ms);
  }
  return std::nullopt;
}

// RMS over the contact (area-weighted) of the traction's distance from the closed form, in units
// of f p0, at the end of a monotonic history with final moment M.
double traction_rms(const Simulation& sim, const SceneReference& ref, const SceneConfig& base, double M) {
  const ContactGrid& g = sim.grid();
  const ContactState& st = sim.state();
  const double cx = base.contact.hertz ? 0.0 : base.contact.regions[0].center.x();
  const double cy = base.contact.hertz ? 0.0 : base.contact.regions[0].center.y();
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

std::string cell(const std::optional<double>& v) {
  if (!v) return "";
  std::ostringstream s;
  s << std::setprecision(6) << *v;
  return s.str();
}

// The table's path: --output, else outputs/<scene name>_study.csv.
std::string study_csv_path(const SceneConfig& base, const StudyOptions& opt) {
  if (!opt.csv.empty()) return opt.csv;
  return (std::filesystem::path("outputs") /
          (std::filesystem::path(base.path.empty() ? "scene" : base.path).stem().string() + "_study.csv"))
      .string();
}

// The scene of one row: the base scene on grid n with the given method. `rings` says whether it
// takes the ring path, where n is the number of rings across the radius.
SceneConfig row_scene(const SceneConfig& base, Method method, int n, bool& rings) {
  SceneConfig scene = base;
  scene.grid.n = n;
  scene.grid.h = 0.0;
  scene.solver.method = method;
  scene.solver.rings = 0;
  if (method == Method::axisym) {
    // The study records no field, and the rings have no operator to choose.
    scene.output.traction = scene.output.state = false;
    scene.solver.operator_kind = OperatorKind::automatic;
  }
  rings = resolved_method(scene) == Method::axisym;
  if (rings) scene.solver.rings = n;
  return scene;
}

// What one run of a row leaves for the errors: per step, the target moment, the twist, the stick
// area and the cumulative dissipation.
struct RunSeries {
  std::vector<double> M, twist, stick_area, dissipation;
};

// Runs the row's scene opt.repeat times (the median wall time is kept) until one fails; fills
// the row's size and iterations, the series of the last run and, on the first, the traction
// error at the end of a monotonic history.
RunStatus run_row(const SceneConfig& scene, const SceneConfig& base, const StudyOptions& opt,
                  const SceneReference& ref, Row& row, RunSeries& s, std::string& message,
                  std::optional<double>& traction_err) {
  std::vector<double> times;
  RunStatus status = RunStatus::done;
  for (int rep = 0; rep < std::max(1, opt.repeat); ++rep) {
    s.M.clear(), s.twist.clear(), s.stick_area.clear(), s.dissipation.clear();
    const auto t0 = std::chrono::steady_clock::now();
    Simulation sim(scene);
    int iterations = 0;
    status = sim.run(
        [&](const StepData& d) {
          s.M.push_back(d.target.value);
          s.twist.push_back(d.state->motion.twist);
          double a = 0.0;
          for (int k = 0; k < sim.grid().size(); ++k)
            if (!d.state->slip[k]) a += sim.grid().area[k];
          s.stick_area.push_back(a);
          s.dissipation.push_back(d.dissipation);
          iterations += d.iterations;
        },
        nullptr, message);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    row.elements = sim.grid().size();
    row.h = sim.grid().h;
    row.iterations = iterations;
    if (rep == 0 && status == RunStatus::done && ref.traction && monotonic(s.M))
      traction_err = traction_rms(sim, ref, base, s.M.back());
    if (status != RunStatus::done) break;
  }
  std::sort(times.begin(), times.end());
  row.wall_time = times[times.size() / 2];
  return status;
}

// The row's errors against the reference: the twist against Masing's rule with memory, relative
// to the largest reference twist so far (for a monotonic history: relative at each step); the
// stick radius over the first loading; the dissipation over the last full cycle. Returns the
// largest reference twist.
double measure_errors(const RunSeries& s, const SceneReference& ref, const std::vector<double>& exact, Row& row) {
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

// Richardson extrapolation of the final twist from grids r0, r1 and row (coarse to fine): the
// error of the extrapolated twist, relative to the largest reference twist `peak`, where the
// three final twists converge monotonically with an order p in [0.1, 8].
std::optional<double> richardson_error(const Row& r0, const Row& r1, const Row& row, double exact_final,
                                       double peak) {
  const double b0 = r0.twist_final, b1 = r1.twist_final, b2 = row.twist_final;
  const double d01 = b0 - b1, d12 = b1 - b2;
  if (!(r0.failure.empty() && r1.failure.empty() && d01 * d12 > 0.0)) return std::nullopt;
  // Solve (h0^p − h1^p)/(h1^p − h2^p) = d01/d12 for p by bisection.
  auto ratio = [&](double p) {
    return (std::pow(r0.h, p) - std::pow(r1.h, p)) / (std::pow(r1.h, p) - std::pow(row.h, p));
  };
  double lo = 0.1, hi = 8.0;
  const double target = d01 / d12;
  if (!((ratio(lo) - target) * (ratio(hi) - target) < 0.0)) return std::nullopt;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((ratio(lo) - target) * (ratio(mid) - target) <= 0.0 ? hi : lo) = mid;
  }
  const double p = 0.5 * (lo + hi);
  const double extrapolated = b2 + (b2 - b1) / (std::pow(r1.h / row.h, p) - 1.0);
  return std::abs(extrapolated - exact_final) / peak;
}

// One solver's rows, one per grid, appended to `rows`; each row's observed order and Richardson
// error come from the grids before it.
void study_solver(const SceneConfig& base, const StudyOptions& opt, const SceneReference& ref,
                  const std::string& solver_name, std::vector<Row>& rows, std::ostream& log) {
  const Method method = method_of(solver_name, base);
  std::vector<std::size_t> mine;
  for (int n : opt.grids) {
    bool rings = false;
    const SceneConfig scene = row_scene(base, method, n, rings);
    Row row;
    row.solver = solver_name;
    row.grid_n = n;
    RunSeries s;
    std::string message;
    std::optional<double> traction_err;
    const RunStatus status = run_row(scene, base, opt, ref, row, s, message, traction_err);
    if (status != RunStatus::done || s.twist.empty()) {
      row.failure = message;
      rows.push_back(row);
      continue;
    }
    const std::vector<double> exact = reference_twists(ref, s.M);
    const double peak = measure_errors(s, ref, exact, row);
    const double e = *row.twist_error_final;
    row.traction_rms_error = traction_err;
    // Observed order of the final twist error between this grid and the previous one.
    if (!mine.empty()) {
      const Row& prev = rows[mine.back()];
      if (prev.twist_error_final && *prev.twist_error_final > 0 && e > 0)
        row.observed_order = std::log(*prev.twist_error_final / e) / std::log(prev.h / row.h);
    }
    if (opt.richardson && mine.size() >= 2)
      row.twist_error_richardson = richardson_error(rows[mine[mine.size() - 2]], rows[mine.back()], row,
                                                    exact.back(), peak);
    mine.push_back(rows.size());
    rows.push_back(row);
    log << "  " << std::left << std::setw(9) << solver_name << std::right << " n = " << std::setw(3) << n
        << std::setw(7) << row.elements << (rings ? " rings     " : " elements  ") << std::setprecision(3) << std::setw(8)
        << row.wall_time << " s  twist error " << std::setw(10) << cell(row.twist_error_final)
        << " (max " << cell(row.twist_error_max) << ")  stick radius " << cell(row.stick_radius_error)
        << " a\n";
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
    out << r.solver << "," << r.grid_n << "," << r.elements << "," << std::setprecision(6) << r.wall_time << ","
        << r.iterations << "," << cell(r.twist_error_max) << "," << cell(r.twist_error_final) << ","
        << cell(r.stick_radius_error) << "," << cell(r.traction_rms_error) << "," << cell(r.dissipation_error)
        << "," << cell(r.observed_order);
    if (opt.richardson) out << "," << cell(r.twist_error_richardson);
    out << ",\"" << r.failure << "\"\n";
  }
  out.close();
  return true;
}

// The error-against-time plot of the table, by opt.plot_script, where there is one.
void plot_table(const std::string& csv_path, const StudyOptions& opt, std::ostream& err) {
  if (opt.plot_script.empty() || !std::filesystem::exists(opt.plot_script)) return;
  const std::string dir = !opt.plot_dir.empty() ? opt.plot_dir : std::filesystem::path(csv_path).parent_path().string();
  // Debian's interpreter, which has matplotlib and h5py (another python3 may come first on PATH).
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " '" + opt.plot_script + "' --study '" + csv_path + "'" +
                          (dir.empty() ? "" : " --out '" + dir + "'");
  if (std::system(cmd.c_str()) != 0) err << "torslip study: the plot failed (" << cmd << ")\n";
}

}  // namespace

int run_study(const SceneConfig& base, const StudyOptions& opt, std::ostream& log, std::ostream& err) {
  const std::optional<SceneReference> ref = scene_reference(base);
  if (!ref) {
    err << "torslip study: the scene has no closed-form reference (a Hertz contact or one circle with Hertz or "
           "uniform pressure, under moment control): errors cannot be measured\n";
    return exit_bad_input;
  }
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
  plot_table(csv_path, opt, err);
  for (const Row& r : rows)
    if (!r.failure.empty()) {
      err << "torslip study: " << r.solver << " on n = " << r.grid_n << " failed: " << r.failure << "\n";
      return exit_solver_failed;
    }
  return exit_done;
}

}  // namespace torslip
