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

#include "torslip/run/simulation.hpp"
#include "torslip/input/solver_choice.hpp"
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

}  // namespace

int run_study(const SceneConfig& base, const StudyOptions& opt, std::ostream& log, std::ostream& err) {
  const std::optional<SceneReference> ref = scene_reference(base);
  if (!ref) {
    err << "torslip study: the scene has no closed-form reference (a Hertz contact or one circle with Hertz or "
           "uniform pressure, under moment control): errors cannot be measured\n";
    return exit_bad_input;
  }
  const std::string csv_path =
      !opt.csv.empty() ? opt.csv
                       : (std::filesystem::path("outputs") /
                          (std::filesystem::path(base.path.empty() ? "scene" : base.path).stem().string() + "_study.csv"))
                             .string();
  log << "torslip study: " << (base.title.empty() ? base.path : base.title) << "\n  reference: " << ref->name
      << " (a = " << ref->a << " m, M_max = " << ref->max_moment << " N*m)\n";

  std::vector<Row> rows;
  for (const std::string& solver_name : opt.solvers) {
    const Method method = method_of(solver_name, base);
    std::vector<std::size_t> mine;
    for (int n : opt.grids) {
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
      // On the ring path the grid value is the number of rings across the radius.
      const bool rings = resolved_method(scene) == Method::axisym;
      if (rings) scene.solver.rings = n;
      Row row;
      row.solver = solver_name;
      row.grid_n = n;
      std::vector<double> times;
      std::vector<double> M, twist, stick_area, dissipation;
      int status = exit_done;
      std::string message;
      std::optional<double> traction_err;
      for (int rep = 0; rep < std::max(1, opt.repeat); ++rep) {
        M.clear(), twist.clear(), stick_area.clear(), dissipation.clear();
        const auto t0 = std::chrono::steady_clock::now();
        Simulation sim(scene);
        int iterations = 0;
        status = sim.run(
            [&](const StepData& d) {
              M.push_back(d.target.value);
              twist.push_back(d.state->motion.twist);
              double s = 0.0;
              for (int k = 0; k < sim.grid().size(); ++k)
                if (!d.state->slip[k]) s += sim.grid().area[k];
              stick_area.push_back(s);
              dissipation.push_back(d.dissipation);
              iterations += d.iterations;
            },
            nullptr, message);
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        row.elements = sim.grid().size();
        row.h = sim.grid().h;
        row.iterations = iterations;
        if (rep == 0 && status == exit_done && ref->traction && monotonic(M))
          traction_err = traction_rms(sim, *ref, base, M.back());
        if (status != exit_done) break;
      }
      std::sort(times.begin(), times.end());
      row.wall_time = times[times.size() / 2];
      if (status != exit_done || twist.empty()) {
        row.failure = message;
        rows.push_back(row);
        continue;
      }
      // Twist: against Masing's rule with memory, relative to the largest reference twist so far
      // (for a monotonic history: relative at each step).
      const std::vector<double> exact = reference_twists(*ref, M);
      double peak = 0.0, emax = 0.0, e = 0.0;
      for (std::size_t i = 0; i < exact.size(); ++i) {
        peak = std::max(peak, std::abs(exact[i]));
        e = peak > 0.0 ? std::abs(twist[i] - exact[i]) / peak : 0.0;
        emax = std::max(emax, e);
      }
      row.twist_error_max = emax;
      row.twist_error_final = e;
      row.twist_final = twist.back();
      // Stick radius from the stick area, over the first (monotonic) loading.
      double cerr = 0.0;
      std::size_t virgin_end = 0;
      for (double last = 0.0; virgin_end < M.size(); ++virgin_end) {
        const double v = M[virgin_end];
        if (std::abs(v) < std::abs(last) || v * last < 0.0) break;
        last = v;
      }
      for (std::size_t i = 0; i < virgin_end; ++i) {
        if (i > 0 && M[i] == M[i - 1]) continue;  // a hold: nothing slips, no stick radius
        cerr = std::max(cerr, std::abs(std::sqrt(stick_area[i] / M_PI) - ref->stick_radius(M[i])) / ref->a);
      }
      if (virgin_end > 0) row.stick_radius_error = cerr;
      row.traction_rms_error = traction_err;
      if (const auto cyc = last_cycle(M)) {
        const auto [i0, i1, Ms] = *cyc;
        const double W = dissipation[i1] - dissipation[i0];
        const double W_ref = reference::cycle_dissipation(ref->virgin_twist, Ms);
        row.dissipation_error = std::abs(W / W_ref - 1.0);
      }
      // Observed order of the final twist error between this grid and the previous one.
      if (!mine.empty()) {
        const Row& prev = rows[mine.back()];
        if (prev.twist_error_final && *prev.twist_error_final > 0 && e > 0)
          row.observed_order = std::log(*prev.twist_error_final / e) / std::log(prev.h / row.h);
      }
      // Richardson extrapolation of the final twist from this grid and the two before.
      if (opt.richardson && mine.size() >= 2) {
        const Row& r0 = rows[mine[mine.size() - 2]];
        const Row& r1 = rows[mine.back()];
        const double b0 = r0.twist_final, b1 = r1.twist_final, b2 = row.twist_final;
        const double d01 = b0 - b1, d12 = b1 - b2;
        if (r0.failure.empty() && r1.failure.empty() && d01 * d12 > 0.0) {
          // Solve (h0^p − h1^p)/(h1^p − h2^p) = d01/d12 for p by bisection.
          auto ratio = [&](double p) {
            return (std::pow(r0.h, p) - std::pow(r1.h, p)) / (std::pow(r1.h, p) - std::pow(row.h, p));
          };
          double lo = 0.1, hi = 8.0;
          const double target = d01 / d12;
          if ((ratio(lo) - target) * (ratio(hi) - target) < 0.0) {
            for (int it = 0; it < 200; ++it) {
              const double mid = 0.5 * (lo + hi);
              ((ratio(lo) - target) * (ratio(mid) - target) <= 0.0 ? hi : lo) = mid;
            }
            const double p = 0.5 * (lo + hi);
            const double extrapolated = b2 + (b2 - b1) / (std::pow(r1.h / row.h, p) - 1.0);
            row.twist_error_richardson = std::abs(extrapolated - exact.back()) / peak;
          }
        }
      }
      mine.push_back(rows.size());
      rows.push_back(row);
      log << "  " << std::left << std::setw(9) << solver_name << std::right << " n = " << std::setw(3) << n
          << std::setw(7) << row.elements << (rings ? " rings     " : " elements  ") << std::setprecision(3) << std::setw(8)
          << row.wall_time << " s  twist error " << std::setw(10) << cell(row.twist_error_final)
          << " (max " << cell(row.twist_error_max) << ")  stick radius " << cell(row.stick_radius_error)
          << " a\n";
    }
  }

  std::filesystem::path cp(csv_path);
  if (cp.has_parent_path()) std::filesystem::create_directories(cp.parent_path());
  std::ofstream out(csv_path);
  if (!out) {
    err << "torslip study: cannot write " << csv_path << "\n";
    return exit_bad_input;
  }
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
  log << "  wrote " << csv_path << "\n";
  if (!opt.plot_script.empty() && std::filesystem::exists(opt.plot_script)) {
    const std::string dir = !opt.plot_dir.empty() ? opt.plot_dir : cp.parent_path().string();
    // Debian's interpreter, which has matplotlib and h5py (another python3 may come first on PATH).
    const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string cmd = python + " '" + opt.plot_script + "' --study '" + csv_path + "'" +
                            (dir.empty() ? "" : " --out '" + dir + "'");
    if (std::system(cmd.c_str()) != 0) err << "torslip study: the plot failed (" << cmd << ")\n";
  }
  for (const Row& r : rows)
    if (!r.failure.empty()) {
      err << "torslip study: " << r.solver << " on n = " << r.grid_n << " failed: " << r.failure << "\n";
      return exit_solver_failed;
    }
  return exit_done;
}

}  // namespace torslip
