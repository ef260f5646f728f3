// The fretting-wear bench row (apps/bench/wear.hpp).
#include "wear.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

#include "child.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/run/simulation.hpp"
#include "torslip/wear/wear.hpp"

namespace torslip::bench {

namespace {

// The ball on a flat of configs/wear_torsion_partial_slip.yaml (a = 0.346 mm at 500 N), its lattice
// of side 2a / across on a window of 4a.
std::string wear_scene(int across, long long cycles, const std::string& extra = "") {
  const double a = 3.4536e-4;
  std::ostringstream t;
  t.precision(17);
  t << "bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - {E: 210.0e9, nu: 0.3}\nfriction: 0.5\n"
    << "contact:\n  profile:\n    body1: {sphere: {R: 0.0127}}\n    body2: {flat: {}}\n    P: 500.0\n"
    << "    window: {size: [1.4e-3, 1.4e-3]}\n"
    << "grid: {h: " << 2.0 * a / across << "}\nhistory:\n  control: twist\n  segments:\n"
    << "    - cycle: {amplitude: 0.006, cycles: 1, steps_per_cycle: 12}\n"
    << "wear: {law: archard, coefficient: 1.0e-13, cycles: " << cycles << extra << "}\n"
    << "solver: {method: cone, tolerance: 1.0e-9}\n";
  return t.str();
}

// One run in this process: the worn depth after it, the cycles stepped, the wall time.
struct JumpRun {
  Eigen::VectorXd depth;
  int stepped = 0;
  double wall = 0.0, depth_step = 0.0;
};

JumpRun run_jumps(int across, long long cycles, double depth_step) {
  std::ostringstream extra;
  extra.precision(17);
  if (depth_step > 0.0) extra << ", max_depth_step: " << depth_step;
  Simulation sim(parse_scene(wear_scene(across, cycles, extra.str()), "bench.yaml"));
  JumpRun r;
  std::string message;
  const auto t0 = std::chrono::steady_clock::now();
  sim.run([&](const StepData& d) { r.stepped += d.jump > 0 ? 1 : 0; }, nullptr, message);
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() + sim.setup_time();
  r.depth = sim.wear()->depth();
  r.depth_step = sim.wear()->depth_step();
  return r;
}

}  // namespace

// The jumping's error: the scar after `cycles` cycles with the depth step (so the largest jump)
// halved three times from the default, each against the next finer one.
void wear_jump_table(int across, long long cycles, std::ostream& out) {
  std::vector<JumpRun> runs = {run_jumps(across, cycles, 0.0)};
  for (int i = 1; i <= 3; ++i)
    runs.push_back(run_jumps(across, cycles, runs[0].depth_step / std::ldexp(1.0, i)));
  out << "\n### The error of the jumping\n\nThe scar after " << cycles << " cycles, " << across
      << " elements across the contact, with max_depth_step halved from the default; the change is the "
      << "largest |w − w_finer| over the elements, against the largest depth w_max.\n\n"
      << "| max_depth_step (m) | cycles stepped | largest depth (m) | change when halved (of w_max) | wall "
         "time (s) |\n"
      << "|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const JumpRun& r = runs[i];
    out << std::setprecision(4) << "| " << r.depth_step << " | " << r.stepped << " | " << r.depth.maxCoeff()
        << " | ";
    if (i + 1 < runs.size())
      out << (r.depth - runs[i + 1].depth).cwiseAbs().maxCoeff() / runs[i + 1].depth.maxCoeff();
    else
      out << "–";
    out << " | " << r.wall << " |\n";
  }
}

int wear_section(int across, long long cycles, std::ostream& out) {
  const StepRun r = run_in_child(wear_scene(across, cycles));
  out << "## Fretting wear\n\n"
      << "Partial-slip torsion of a steel ball on a steel flat (configs/wear_torsion_partial_slip.yaml: "
      << "Archard k = 1e-13 1/Pa, twist amplitude 0.006 rad, 12 steps a cycle), " << across
      << " elements across the contact, " << cycles << " cycles with cycle jumping; one child process.\n\n"
      << "| elements (window) | cycles | steps stepped | wall time (s) | time per step (ms) | peak memory "
         "(MiB) |\n"
      << "|---|---|---|---|---|---|\n";
  if (!r.ok) {
    out << "| – | " << cycles << " | failed: " << r.why << " | | | |\n";
    return 2;
  }
  const double wall = r.setup + r.step_sum;
  out << std::setprecision(4) << "| " << r.elements << " | " << cycles << " | " << r.steps << " | " << wall
      << " | " << 1e3 * r.step_sum / std::max(1, r.steps) << " | " << r.peak_mib << " |\n";
  wear_jump_table(across, 10000, out);
  return 0;
}

}  // namespace torslip::bench
