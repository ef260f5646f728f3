// Whether the x channel costs extra: the same load steps with and without a tangential force of
// 0.3 fP beside the moment. The moment reaches 0.26 N·m (half the largest) either way, so both
// start from full stick and end with a slip annulus; the force moves the stick zone off centre.
#include "channels.hpp"

#include <iomanip>
#include <string>

#include "child.hpp"
#include "tables.hpp"

namespace torslip::bench {

namespace {

std::string spheres(int n, const std::string& control, const std::string& segments) {
  return "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
         "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: {n: " +
         std::to_string(n) + "}\nhistory:\n  control: " + control + "\n  segments:\n" + segments +
         "solver: {method: cone, operator: fft}\noutput:\n  fields: []\n";
}

struct Case {
  const char* name;
  std::string control, segments;
};

}  // namespace

void channels_section(int n, std::ostream& out) {
  const std::string one = "    - ramp: {to: 0.26, steps: 1}\n", ten = "    - ramp: {to: 0.26, steps: 10}\n";
  const std::string one_fx = "    - ramp: {to: {M: 0.26, Fx: 288.0}, steps: 1}\n",
                    ten_fx = "    - ramp: {to: {M: 0.26, Fx: 288.0}, steps: 10}\n";
  const Case cases[] = {
      {"moment alone, 1 step", "{torsion: moment}", one},
      {"moment and Fx = 0.3 fP, 1 step", "{torsion: moment, x: force}", one_fx},
      {"moment alone, 10 steps", "{torsion: moment}", ten},
      {"moment and Fx = 0.3 fP, 10 steps", "{torsion: moment, x: force}", ten_fx},
  };
  out << "## Tangential force beside the moment\n\n"
         "The seed paper's spheres (configs/lubkin.yaml) on "
      << n
      << " elements across 2a, cone solver, FFT operator, loaded from the\n"
         "unloaded state to M = 0.26 N*m (half the largest moment), once by the moment alone and once with\n"
         "Fx = 288 N (0.3 fP) beside it (history.control: {x: force}), in one step and in ten. Each row\n"
         "in a child process of its own, the fastest of three runs; the ratio is the time per step against\n"
         "the moment-alone row with the same steps, measured in this run.\n\n"
         "| load | N | set-up (s) | time per step (s) | ratio | Newton iterations | CG iterations | peak "
         "memory "
         "(MiB) |\n"
         "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  double alone = 0.0;
  for (const Case& c : cases) {
    // The fastest of three runs: on a shared machine the others' load only ever adds time.
    StepRun r = run_in_child(spheres(n, c.control, c.segments));
    for (int repeat = 1; repeat < 3 && r.ok; ++repeat) {
      const StepRun again = run_in_child(spheres(n, c.control, c.segments));
      if (again.ok && again.step_sum < r.step_sum) r = again;
    }
    out << "| " << c.name << " | ";
    if (!r.ok) {
      out << "- | - | - | - | - | - | failed: " << r.why << " |\n";
      continue;
    }
    const double per_step = r.step_sum / std::max(1, r.steps);
    const bool moment_alone = c.control == "{torsion: moment}";
    if (moment_alone) alone = per_step;
    out << r.elements << " | " << sig3(r.setup) << " | " << sig3(per_step) << " | "
        << (moment_alone || alone <= 0.0 ? std::string("1") : fixed(per_step / alone, 2)) << " | "
        << r.iterations << " | " << r.linear_iterations << " | " << sig3(r.peak_mib) << " |\n";
    out.flush();
  }
  out << "\n";
}

}  // namespace torslip::bench
