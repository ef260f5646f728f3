// The driver: expands the history, solves every step from the previous state (splitting a step
// that does not converge), and records each finished step at once.
#include "torslip/run/simulation.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "torslip/solvers/axisym.hpp"
#include "torslip/common/memory.hpp"
#include "torslip/input/solver_choice.hpp"
#include "torslip/elastic/influence.hpp"
#include "torslip/history/history.hpp"
#include "torslip/output/recorders.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/solvers/factories.hpp"
#include "torslip/solvers/problem.hpp"
#include "torslip/reference/scene_reference.hpp"

namespace torslip {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string default_output(const SceneConfig& scene, const std::string& ext) {
  std::filesystem::path p(scene.path.empty() ? "scene" : scene.path);
  return (std::filesystem::path("outputs") / p.stem()).string() + ext;
}

bool finite_state(const ContactState& s) {
  return s.F.allFinite() && s.s.allFinite() && std::isfinite(s.motion.twist) &&
         std::isfinite(s.motion.dx) && std::isfinite(s.motion.dy);
}

// The solve of one recorded step, split in halves (recursively, at most max_bisections deep)
// where a solve does not reach the tolerance.
struct StepOutcome {
  bool converged = true;
  std::string why;
  int iterations = 0, substeps = 0, linear_iterations = 0;
  double residual = 0.0, dissipation = 0.0;
  RigidMotion increment;
};

void solve_split(StepSolver& solver, const ContactState& from, double from_value, double to_value,
                 Control control, int depth, int max_depth, ContactState& to, StepOutcome& out) {
  ContactState trial;
  const StepReport rep = solver.solve(from, {control, to_value}, trial);
  out.iterations += rep.iterations;
  out.linear_iterations += rep.linear_iterations;
  if (rep.converged && finite_state(trial)) {
    to = std::move(trial);
    out.substeps += 1;
    out.residual = rep.residual;
    out.dissipation += rep.dissipation;
    out.increment.twist += rep.increment.twist;
    out.increment.dx += rep.increment.dx;
    out.increment.dy += rep.increment.dy;
    return;
  }
  if (depth >= max_depth) {
    out.converged = false;
    out.why = rep.why.empty() ? "non-finite state" : rep.why;
    out.residual = rep.residual;
    return;
  }
  const double mid = 0.5 * (from_value + to_value);
  ContactState half;
  solve_split(solver, from, from_value, mid, control, depth + 1, max_depth, half, out);
  if (!out.converged) return;
  solve_split(solver, half, mid, to_value, control, depth + 1, max_depth, to, out);
}

}  // namespace

Simulation::~Simulation() = default;

Simulation::Simulation(const SceneConfig& scene) : scene_(scene) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  method_ = resolved_method(scene_);
  const Compliance compliance = pair_compliance(scene_.body1, scene_.body2);
  if (method_ == Method::axisym) {
    // One circle in rings: no 2D grid, operator or ContactProblem (`grid` is not used).
    rings_ = std::make_unique<Rings>(build_rings(scene_, scene_.solver.rings > 0 ? scene_.solver.rings : default_rings));
    grid_ = ring_grid(*rings_);
    // Torsion depends on G alone: c = Σ 1/G_i = Σ (1 − ν_i)/G_i + Σ ν_i/G_i.
    ring_problem_ = std::make_unique<RingProblem>(*rings_, compliance.a + compliance.b);
    operator_name_ = "none (rings)";
    max_moment_ = ring_problem_->max_moment;
    gross_slip_centre_ = rings_->centre;
    if (!ring_problem_->C.allFinite() || !ring_problem_->bound.allFinite() || !std::isfinite(max_moment_) ||
        !std::isfinite(ring_problem_->rho_mean) || !(ring_problem_->rho_mean > 0.0))
      throw SolverError("at set-up, before step 0: the rings' friction bounds, largest moment or influence "
                        "coefficients are not finite numbers (non-finite: the load, moduli or sizes overflow double "
                        "precision)");
    solver_ = make_axisym_solver(*ring_problem_, scene_.solver);
    targets_ = expand_history(scene_.history);
    state_ = ContactState::unloaded(grid_.size());
    setup_time_ = std::chrono::duration<double>(clock::now() - t0).count();
    return;
  }
  grid_ = build_grid(scene_);
  OperatorKind kind = scene_.solver.operator_kind;
  if (kind == OperatorKind::automatic) {
    const bool paper = scene_.solver.method == Method::paper_lp || scene_.solver.method == Method::paper_nlp;
    // The seed paper's methods read the assembled matrix.
    kind = paper ? OperatorKind::dense : automatic_operator(grid_.size());
  }
  if (kind == OperatorKind::dense) {
    // The matrix and the cone solver's two work matrices of its size: 96 N² bytes.
    const double n = grid_.size();
    const std::string shortfall = memory_shortfall(
        {.bytes = 96.0 * n * n,
         .what = "the dense operator for " + std::to_string(grid_.size()) + " elements",
         .detail = "(matrix and solver work space)",
         .advice = "use solver.operator: fft or auto"});
    if (!shortfall.empty()) throw InputError(scene_.grid.mark, "grid", shortfall);
  }
  try {
    A_ = make_influence(grid_, compliance, kind);
  } catch (const std::runtime_error& e) {
    throw InputError(scene_.grid.mark, "grid", e.what());
  }
  operator_name_ = A_->dense() ? "dense" : "fft";
  problem_ = std::make_unique<ContactProblem>(grid_, *A_);
  max_moment_ = problem_->max_moment;
  gross_slip_centre_ = problem_->gross_slip_centre;
  // A scene whose numbers overflow (a load of 1e300 N, a modulus of 1e-308 Pa) cannot be solved:
  // say so before any step, and never print or store the non-finite values.
  if (!problem_->g.allFinite() || !std::isfinite(problem_->max_moment) || !std::isfinite(problem_->rho) ||
      !std::isfinite(problem_->radius))
    throw SolverError("at set-up, before step 0: the scene's friction bounds, largest moment or element "
                      "stiffness are not finite numbers (non-finite: the load, moduli or sizes overflow double precision)");
  targets_ = expand_history(scene_.history);
  switch (method_) {
    case Method::automatic:
    case Method::axisym:  // resolved above
    case Method::cone: solver_ = make_cone_solver(*problem_, scene_.solver, &compliance); break;
    case Method::paper_lp: solver_ = make_paper_lp_solver(*problem_, scene_.solver); break;
    case Method::paper_nlp: solver_ = make_paper_nlp_solver(*problem_, scene_.solver); break;
  }
  if (!solver_->incremental()) {
    // A total formulation has no memory: it is right only where the load never turns back.
    const std::string name = solver_->name();
    if (scene_.history.control != Control::moment)
      throw InputError(scene_.history.mark, "history.control",
                       name + " is moment-controlled: use control: moment, or the cone solver");
    std::vector<double> values;
    for (const Target& t : targets_) values.push_back(t.value);
    if (!monotonic(values))
      throw InputError(scene_.history.mark, "history.segments",
                       name + " solves each step from scratch (a total formulation, without memory), so "
                       "the history must never unload or change sign; the incremental cone solver "
                       "follows unloading and cycles");
  }
  state_ = ContactState::unloaded(grid_.size());
  setup_time_ = std::chrono::duration<double>(clock::now() - t0).count();
}

int Simulation::run(const std::function<void(const StepData&)>& on_step,
                    const std::function<bool()>& interrupted, std::string& message) {
  using clock = std::chrono::steady_clock;
  const Control control = scene_.history.control;
  state_ = ContactState::unloaded(grid_.size());
  double value = 0.0, dissipation = 0.0;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    if (interrupted && interrupted()) {
      message = "interrupted before step " + std::to_string(i) + "; the files hold every finished step";
      return exit_interrupted;
    }
    const Target& tg = targets_[i];
    if (control == Control::moment && std::abs(tg.value) >= max_moment_) {
      std::ostringstream m;
      m << std::setprecision(6) << "gross slip at step " << i << ": the target moment " << tg.value
        << " N*m is beyond the largest moment the contact can carry, " << max_moment_
        << " N*m (centre of gross slip (" << gross_slip_centre_.x() << ", "
        << gross_slip_centre_.y() << ") m); the moment reached is " << state_.M
        << " N*m; the files hold every finished step";
      message = m.str();
      return exit_gross_slip;
    }
    const auto t0 = clock::now();
    ContactState next;
    StepOutcome out;
    solve_split(*solver_, state_, value, tg.value, control, 0, scene_.solver.max_bisections, next, out);
    const double wall = std::chrono::duration<double>(clock::now() - t0).count();
    if (!out.converged) {
      std::ostringstream m;
      m << "solver failed at step " << i << " (segment " << tg.segment << ", target " << tg.value
        << (control == Control::moment ? " N*m" : " rad") << "), after splitting it "
        << scene_.solver.max_bisections << " times: " << out.why << "; the files hold every finished step";
      message = m.str();
      return exit_solver_failed;
    }
    state_ = std::move(next);
    value = tg.value;
    dissipation += out.dissipation;
    StepData d;
    d.index = i;
    d.target = tg;
    d.state = &state_;
    d.increment = out.increment;
    d.iterations = out.iterations;
    d.linear_iterations = out.linear_iterations;
    d.substeps = out.substeps;
    d.residual = out.residual;
    d.dissipation = dissipation;
    d.wall_time = wall;
    if (on_step) on_step(d);
  }
  return exit_done;
}

int run_scene(const SceneConfig& scene, const RunOptions& opt, std::ostream& log, std::ostream& err) {
  Simulation sim(scene);
  const ContactGrid& grid = sim.grid();
  const bool axisym = sim.method() == Method::axisym;
  const std::vector<Target>& targets = sim.targets();
  const Control control = scene.history.control;
  const int n_regions = static_cast<int>(grid.region_area.size());

  // ---- recorders ----
  std::vector<Column> columns = {
      {"step", true, "1"},         {"segment", true, "1"},   {"M", false, "N*m"},
      {"twist", false, "rad"},     {"dx", false, "m"},       {"dy", false, "m"},
      {"xc", false, "m"},          {"yc", false, "m"},       {"xc_step", false, "m"},
      {"yc_step", false, "m"},     {"stick_fraction", false, "1"}};
  for (int r = 0; r < n_regions; ++r)
    columns.push_back({"stick_fraction_" + std::to_string(r), false, "1"});
  columns.push_back({"dissipation", false, "J"});
  columns.push_back({"iterations", true, "1"});
  columns.push_back({"substeps", true, "1"});
  columns.push_back({"residual", false, "1"});
  columns.push_back({"wall_time", false, "s"});

  const std::string h5 = !opt.hdf5_path.empty() ? opt.hdf5_path
                         : !scene.output.file.empty() ? scene.output.file
                                                      : default_output(scene, ".h5");
  const std::string csv = !opt.csv_path.empty() ? opt.csv_path
                          : !scene.output.csv.empty() ? scene.output.csv
                                                      : default_output(scene, ".csv");
  std::ostringstream mm;
  mm << std::setprecision(17) << sim.max_moment();
  std::vector<std::pair<std::string, std::string>> attrs = {
      {"config", scene.text},
      {"version", TORSLIP_VERSION},
      {"solver", sim.solver().name()},
      {"operator", sim.operator_name()},
      {"formulation", sim.solver().incremental()
                          ? "incremental: each step starts from the previous state"
                          : "total: each step solved from scratch for its target"},
      {"units", "SI: m, N, Pa, rad, N*m, J, s"},
      {"title", scene.title},
      {"control", control == Control::moment ? "moment" : "twist"},
      {"max_moment", mm.str()},
      {"geometry", axisym ? "axisymmetric rings: element i is ring i, /grid/r_inner <= r <= /grid/r_outer about "
                            "the circle's centre (/grid attributes x0, y0); /grid/x - x0 is its moment radius "
                            "(2/3)(r_outer^3 - r_inner^3)/(r_outer^2 - r_inner^2), /grid/y = y0, and its force is "
                            "circumferential (the y component)"
                          : "square elements of side h on one lattice: /grid/x, /grid/y are their centres"}};
  if (axisym) attrs.push_back({"rings", std::to_string(grid.size())});
  // What this run leaves out because its scene does not need it (the log says it too).
  std::vector<std::string> left_out;
  if (axisym)
    left_out.push_back(std::string(scene.solver.method == Method::automatic ? "auto chose rings: " : "") +
                       "the 2D grid and its influence operator (one circle with an axisymmetric pressure, "
                       "solved as a one-dimensional problem in rings)");
  else if (sim.problem() && sim.solver().name() == "paper-lp" && !sim.problem()->symmetry.left_out().empty())
    left_out.push_back(sim.problem()->symmetry.left_out());
  if (!scene.output.traction && !scene.output.state)
    left_out.push_back("the per-element fields (output.fields asks for none): neither computed nor stored");
  else if (!scene.output.traction)
    left_out.push_back("the traction field (not in output.fields)");
  else if (!scene.output.state)
    left_out.push_back("the state field (not in output.fields)");
  std::string left_out_text;
  for (const std::string& l : left_out) left_out_text += (left_out_text.empty() ? "" : "; ") + l;
  attrs.push_back({"left_out", left_out_text.empty() ? "nothing" : left_out_text});
  // An output path from the scene that cannot be written is bad input at its key.
  auto open_output = [&](auto make, bool from_scene, const Mark& mark, const char* key) {
    try {
      return make();
    } catch (const std::runtime_error& e) {
      if (from_scene) throw InputError(mark, key, e.what());
      throw;
    }
  };
  std::unique_ptr<Hdf5Recorder> hdf5_ptr = open_output(
      [&] { return std::make_unique<Hdf5Recorder>(h5, columns, grid, FieldsRequest{scene.output.traction, scene.output.state}, attrs); },
      opt.hdf5_path.empty() && !scene.output.file.empty(), scene.output.file_mark, "output.file");
  std::unique_ptr<CsvRecorder> csv_ptr = open_output([&] { return std::make_unique<CsvRecorder>(csv, columns); },
                                                     opt.csv_path.empty() && !scene.output.csv.empty(),
                                                     scene.output.csv_mark, "output.csv");
  Hdf5Recorder& hdf5 = *hdf5_ptr;
  CsvRecorder& csv_rec = *csv_ptr;

  if (!opt.quiet) {
    log << "torslip " << TORSLIP_VERSION << ": " << (scene.title.empty() ? scene.path : scene.title) << "\n";
    if (axisym)
      log << "  axisymmetric path: " << grid.size() << " rings across the radius (a = " << sim.rings()->rings.a
          << " m; the grid key is not used), " << targets.size() << " steps, " << sim.solver().name()
          << " solver, set up in " << std::setprecision(3) << sim.setup_time() << " s\n";
    else
      log << "  " << grid.size() << " elements (h = " << grid.h << " m), " << targets.size() << " steps, "
          << sim.solver().name() << " solver, " << sim.operator_name() << " operator, set up in "
          << std::setprecision(3) << sim.setup_time() << " s\n";
    log << "  largest moment the contact can carry: " << std::setprecision(6) << sim.max_moment() << " N*m\n";
    for (const std::string& l : left_out) log << "  left out: " << l << "\n";
  }

  const double total_area = grid.area.sum();
  Eigen::VectorXd traction(2 * grid.size());
  double max_twist = 0.0, dissipation = 0.0;
  auto record = [&](const StepData& d) {
    const ContactState& state = *d.state;
    max_twist = std::max(max_twist, std::abs(state.motion.twist));
    dissipation = d.dissipation;
    // Centre of rotation: where the rigid motion's displacement vanishes; undefined (NaN) when
    // the rotation is zero against the largest twist seen so far (a pure translation or none).
    auto centre = [&](const RigidMotion& m, double& xc, double& yc) {
      if (std::abs(m.twist) > 1e-12 * max_twist && m.twist != 0.0) {
        xc = 0.0 - m.dy / m.twist;  // 0.0 − : an exact zero prints as 0, not −0
        yc = m.dx / m.twist;
      } else {
        xc = yc = nan;
      }
    };
    double xc, yc, xs, ys;
    centre(state.motion, xc, yc);
    centre(d.increment, xs, ys);
    std::vector<double> stick_area(n_regions, 0.0);
    double stick_total = 0.0;
    for (int k = 0; k < grid.size(); ++k)
      if (!state.slip[k]) {
        stick_area[grid.region[k]] += grid.area[k];
        stick_total += grid.area[k];
      }
    std::vector<double> row = {double(d.index), double(d.target.segment), state.M, state.motion.twist,
                               state.motion.dx, state.motion.dy, xc, yc, xs, ys,
                               stick_total / total_area};
    for (int r = 0; r < n_regions; ++r) row.push_back(stick_area[r] / grid.region_area[r]);
    row.insert(row.end(), {d.dissipation, double(d.iterations), double(d.substeps), d.residual, d.wall_time});

    const Eigen::VectorXd* tr = nullptr;
    if (scene.output.traction) {
      // The mean traction over the element's square (the force is spread over it).
      for (int k = 0; k < grid.size(); ++k)
        traction.segment<2>(2 * k) = state.F.segment<2>(2 * k) / (grid.h * grid.h);
      tr = &traction;
    }
    hdf5.append(row, tr, scene.output.state ? &state.slip : nullptr);
    csv_rec.append(row);
  };
  std::string stop_message;
  const int status = sim.run(record, opt.interrupted, stop_message);
  hdf5.close();
  csv_rec.close();

  if (status != exit_done) {
    err << "torslip: " << stop_message << "\n";
    return status;
  }
  if (opt.quiet) return exit_done;
  const ContactState& state = sim.state();

  // ---- summary, with the closed-form reference where the scene has one ----
  double stick_area = 0.0;
  for (int k = 0; k < grid.size(); ++k)
    if (!state.slip[k]) stick_area += grid.area[k];
  log << std::setprecision(6) << "  final: M = " << state.M << " N*m, twist = " << state.motion.twist
      << " rad, stick fraction " << stick_area / total_area << ", dissipation " << dissipation << " J\n";
  // The same reference `torslip study` measures against (src/validation.cpp); the summary
  // prints it for Hertz contacts.
  const std::optional<SceneReference> ref = scene.contact.hertz ? scene_reference(scene) : std::nullopt;
  if (ref) {
    std::vector<double> moments;
    for (const Target& t : targets) moments.push_back(t.value);
    const std::vector<double> exact = reference_twists(*ref, moments);
    const bool virgin = monotonic(moments);
    double exact_peak = 0.0;
    for (double e : exact) exact_peak = std::max(exact_peak, std::abs(e));
    const double exact_twist = exact.back();
    // After reversals the final twist may be near zero: compare against the largest twist then.
    const double scale = virgin ? std::abs(exact_twist) : exact_peak;
    log << "  " << (virgin ? "Lubkin" : "Lubkin/Masing") << " reference (a = " << ref->a
        << " m, M_max = 3 pi f P a/16 = " << ref->max_moment << " N*m):\n"
        << "    twist        " << std::setw(12) << state.motion.twist << " rad   exact " << std::setw(12)
        << exact_twist << " rad   difference " << std::showpos << std::setprecision(3)
        << 100.0 * (state.motion.twist - exact_twist) / scale << std::noshowpos
        << (virgin ? " %\n" : " % of the largest twist\n");
    if (virgin) {
      const double c_num = std::sqrt(stick_area / M_PI);
      const double c_ref = ref->stick_radius(state.M);
      // In elements of side h, or in widths of the ring that holds the exact stick radius.
      double unit = grid.h;
      if (axisym)
        for (int i = 0; i < grid.size(); ++i)
          if (grid.r_inner[i] <= c_ref && c_ref <= grid.r_outer[i]) unit = grid.r_outer[i] - grid.r_inner[i];
      log << std::setprecision(6) << "    stick radius " << std::setw(12) << c_num / ref->a << " a     exact "
          << std::setw(12) << c_ref / ref->a << " a     difference " << std::showpos << std::setprecision(3)
          << (c_num - c_ref) / unit << std::noshowpos << (axisym ? " ring widths\n" : " elements\n");
    }
  }
  log << "  wrote " << h5 << " and " << csv << "\n";
  return exit_done;
}

}  // namespace torslip
