// The fretting-wear bench row (apps/bench/wear.hpp).
#include "wear.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "child.hpp"

namespace torslip::bench {

namespace {

// The ball on a flat of configs/wear_torsion_partial_slip.yaml (a = 0.345 mm at 500 N), its lattice
// of side 2a / across, the default window (1.5 times the contact).
std::string wear_scene(int across, long long cycles) {
  const double a = 3.4536e-4;
  std::ostringstream t;
  t.precision(17);
  t << "bodies:\n  - {E: 210.0e9, nu: 0.3}\n  - {E: 210.0e9, nu: 0.3}\nfriction: 0.5\n"
    << "contact:\n  profile:\n    body1: {sphere: {R: 0.0127}}\n    body2: {flat: {}}\n    P: 500.0\n"
    << "grid: {h: " << 2.0 * a / across << "}\nhistory:\n  control: moment\n  segments:\n"
    << "    - cycle: {amplitude: 0.035, cycles: 1, steps_per_cycle: 12}\n"
    << "wear: {law: archard, coefficient: 1.0e-13, cycles: " << cycles << "}\n"
    << "solver: {method: cone, tolerance: 1.0e-9}\n";
  return t.str();
}

}  // namespace

int wear_section(int across, long long cycles, std::ostream& out) {
  const StepRun r = run_in_child(wear_scene(across, cycles));
  out << "## Fretting wear\n\n"
      << "Partial-slip torsion of a steel ball on a steel flat (configs/wear_torsion_partial_slip.yaml: "
      << "Archard k = 1e-13 1/Pa, 12 steps a cycle), " << across << " elements across the contact, " << cycles
      << " cycles with cycle jumping; one child process.\n\n"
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
  return 0;
}

}  // namespace torslip::bench
