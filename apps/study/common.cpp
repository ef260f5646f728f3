// The parts of `torslip study` both of its paths use.
#include "common.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "torslip/history/history.hpp"
#include "torslip/input/solver_choice.hpp"
#include "torslip/reference/scene_reference.hpp"

namespace torslip::study {

Method method_of(const std::string& name) {
  if (name == "cone") return Method::cone;
  if (name == "auto") return Method::automatic;
  if (name == "paper-lp") return Method::paper_lp;
  if (name == "paper-nlp") return Method::paper_nlp;
  if (name == "axisym") return Method::axisym;
  throw StudyOptionError("option --solvers: '" + name +
                         "' is not a solver (cone, auto, paper-lp, paper-nlp, axisym)");
}

SceneConfig row_scene(const SceneConfig& base, Method method, int n, bool& rings) {
  SceneConfig scene = base;
  scene.grid.n = n;
  scene.grid.h = 0.0;
  scene.solver.method = method;
  scene.solver.rings = 0;
  if (method == Method::axisym) {
    // The study records no field, and the rings have no operator to choose.
    scene.output.traction = scene.output.state = false;
    scene.output.slip = scene.output.slip_accumulated = scene.output.dissipation_density = false;
    scene.solver.operator_kind = OperatorKind::automatic;
  }
  rings = resolved_method(scene) == Method::axisym;
  if (rings) scene.solver.rings = n;
  return scene;
}

RunStatus run_row(const SceneConfig& scene, int repeat, RowRun& row, RunSeries& s, std::string& message,
                  const std::function<void(const Simulation&, const RunSeries&)>& first_done) {
  std::vector<double> times;
  RunStatus status = RunStatus::done;
  for (int rep = 0; rep < std::max(1, repeat); ++rep) {
    s = RunSeries{};
    const auto t0 = std::chrono::steady_clock::now();
    Simulation sim(scene);
    int iterations = 0;
    status = sim.run(
        [&](const StepData& d) {
          s.M.push_back(d.target.value);
          s.twist.push_back(d.state->motion.twist);
          s.moment.push_back(d.state->M);
          s.x_target.push_back(d.target.side[side_x]);
          s.dx.push_back(d.state->motion.dx);
          s.Fx.push_back(d.state->Fx);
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
    if (rep == 0 && status == RunStatus::done && first_done) first_done(sim, s);
    if (status != RunStatus::done) break;
  }
  std::sort(times.begin(), times.end());
  row.wall_time = times[times.size() / 2];
  return status;
}

std::optional<std::tuple<std::size_t, std::size_t, double>> last_cycle(const std::vector<double>& x) {
  std::vector<std::size_t> peaks;
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (x[i] > 0.0 && x[i] >= x[i - 1] && x[i] > x[i + 1]) peaks.push_back(i);
  for (std::size_t j = peaks.size(); j-- > 1;) {
    const std::size_t i0 = peaks[j - 1], i1 = peaks[j];
    const double xs = x[i1];
    if (std::abs(x[i0] - xs) > 1e-12 * xs) continue;
    const double low = *std::min_element(x.begin() + i0, x.begin() + i1);
    if (std::abs(low + xs) <= 1e-12 * xs) return std::make_tuple(i0, i1, xs);
  }
  return std::nullopt;
}

std::string cell(const std::optional<double>& v) {
  if (!v) return "";
  std::ostringstream s;
  s << std::setprecision(6) << *v;
  return s.str();
}

std::string study_csv_path(const SceneConfig& base, const StudyOptions& opt) {
  if (!opt.csv.empty()) return opt.csv;
  return (std::filesystem::path("outputs") /
          (std::filesystem::path(base.path.empty() ? "scene" : base.path).stem().string() + "_study.csv"))
      .string();
}

void plot_table(const std::string& csv_path, const StudyOptions& opt, std::ostream& err) {
  if (opt.plot_script.empty() || !std::filesystem::exists(opt.plot_script)) return;
  const std::string dir =
      !opt.plot_dir.empty() ? opt.plot_dir : std::filesystem::path(csv_path).parent_path().string();
  // Debian's interpreter, which has matplotlib and h5py (another python3 may come first on PATH).
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " '" + opt.plot_script + "' --study '" + csv_path + "'" +
                          (dir.empty() ? "" : " --out '" + dir + "'");
  if (std::system(cmd.c_str()) != 0) err << "torslip study: the plot failed (" << cmd << ")\n";
}

void check_solvers_fit(const SceneConfig& base, const StudyOptions& opt) {
  const std::vector<Target> targets = expand_history(base.history);
  std::vector<double> values;
  for (const Target& t : targets) values.push_back(t.value);
  for (const std::string& name : opt.solvers) {
    const Method method = method_of(name);
    if (method == Method::axisym) {
      const std::string obstacle = axisymmetric_contact_obstacle(base);
      if (!obstacle.empty())
        throw StudyOptionError(
            "option --solvers: axisym solves one circle with an axisymmetric pressure in "
            "rings, but " +
            obstacle);
    }
    if (method == Method::paper_lp || method == Method::paper_nlp) {
      if (base.history.control != Control::moment)
        throw StudyOptionError("option --solvers: " + name +
                               " is moment-controlled and the scene is under twist control; use cone");
      if (!monotonic(values))
        throw StudyOptionError("option --solvers: " + name +
                               " solves each step from scratch, so the history must never unload or "
                               "change sign; use cone");
    }
    // Anything else the scene's solver block cannot take with this method, before a run.
    try {
      bool rings = false;
      row_scene(base, method, opt.grids.front(), rings);
    } catch (const InputError& e) {
      throw StudyOptionError("option --solvers: " + name + ": " + e.what());
    }
  }
}

}  // namespace torslip::study
