// The bench's load-step tables: one step of the seed paper's spheres on grids from 10³ to 10⁶
// elements and on rings, and one moment cycle; every row in a child process of its own.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>

#include "child.hpp"
#include "tables.hpp"

namespace torslip::bench {

namespace {

// The seed paper's spheres (configs/lubkin.yaml) with the solver and history given.
std::string sphere_scene(const std::string& grid, const std::string& solver, const std::string& history) {
  return "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
         "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: " +
         grid +
         "\n"
         "history:\n  control: moment\n  segments:\n" +
         history + "solver: " + solver + "\noutput:\n  fields: []\n";
}

// The columns both step tables open with, "| solver | operator | N | set-up | mean time per step | ",
// or the failure across the row's seven value columns; returns whether the run succeeded.
bool step_row_start(std::ostream& out, const char* solver, const char* op, const StepRun& r) {
  out << "| " << solver << " | " << op << " | ";
  if (!r.ok) {
    out << "- | - | - | - | - | - | failed: " << r.why << " |\n";
    return false;
  }
  out << r.elements << " | " << sig3(r.setup) << " | " << sig3(r.step_sum / std::max(1, r.steps)) << " | ";
  return true;
}

// One row of the load-step table.
void step_row(std::ostream& out, const char* solver, const char* op, const StepRun& r) {
  if (!step_row_start(out, solver, op, r)) return;
  out << r.iterations << " | " << (r.linear_iterations > 0 ? std::to_string(r.linear_iterations) : "-")
      << " | " << sig3(r.peak_mib) << " | " << std::setprecision(6) << r.twist << " |\n";
  out.flush();
}

void step_intro(std::ostream& out) {
  out << "## Load steps\n\n"
         "The seed paper's spheres (configs/lubkin.yaml: steel, R = 25 mm, P = 9600 N, f = 0.1,\n"
         "largest moment 0.523 N*m) loaded in one step from the unloaded state to 0.26 N*m, about\n"
         "half the largest moment: every element starts in stick, so it is the hardest step of a\n"
         "ramp. Each row runs in a child process of its own: peak memory is that process's peak\n"
         "resident memory (grid, operator, solver and all), time per step is wall time (set-up,\n"
         "the grid, operator and FFTW planning, is apart). N: elements (rings for axisym). From\n"
         "2 000 elements cone starts each step from the step solved on a grid twice as coarse\n"
         "(recursively); its Newton and CG iterations are those of the finest grid (CG: the\n"
         "conjugate-gradient iterations of the FFT path, each one operator product and one\n"
         "product with the lattice inverse that preconditions it). The rows with the nested start\n"
         "off (solver.nested_start: off) start from the previous state; those with the diagonal\n"
         "preconditioner (solver.preconditioner: diagonal) precondition CG by the diagonal of\n"
         "the Newton matrix instead, one operator product per iteration.\n\n"
         "| solver | operator | N | set-up (s) | time per step (s) | Newton iterations | CG iterations | "
         "peak memory (MiB) | twist (rad) |\n"
         "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
}

// The cycle table: one sine cycle of the moment on the cycle_n-across grid and on rings.
void cycle_table(const BenchOptions& o, std::ostream& out) {
  const std::string cycle = "    - cycle: {amplitude: 0.4, mean: 0.0, cycles: 1, steps_per_cycle: " +
                            std::to_string(o.cycle_steps) + ", shape: sine}\n";
  out << "\n### A moment cycle\n\nOne sine cycle of amplitude 0.4 N*m (0.76 of the largest moment) in "
      << o.cycle_steps << " steps, from the unloaded state:\n\n"
      << "| solver | operator | N | set-up (s) | mean time per step (s) | longest step (s) | total (s) | "
         "Newton iterations | peak memory (MiB) |\n"
      << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  auto cycle_row = [&](const char* solver, const char* op, const StepRun& r) {
    if (!step_row_start(out, solver, op, r)) return;
    out << sig3(r.step_max) << " | " << sig3(r.setup + r.step_sum) << " | " << r.iterations << " | "
        << sig3(r.peak_mib) << " |\n";
    out.flush();
  };
  cycle_row("cone", "fft",
            run_in_child(sphere_scene("{n: " + std::to_string(o.cycle_n) + "}",
                                      "{method: cone, operator: fft}", cycle)));
  cycle_row("axisym", "rings", run_in_child(sphere_scene("{n: 24}", "{method: axisym}", cycle)));
}

}  // namespace

void step_section(const BenchOptions& o, std::ostream& out) {
  step_intro(out);
  const std::string one_step = "    - ramp: {to: 0.26, steps: 1}\n";
  LogLogPoints fft_pts, fft_pts_1e4, dense_pts, ring_pts;
  for (int target : o.step_sizes) {
    const int n = std::max(2, static_cast<int>(std::lround(std::sqrt(4.0 * target / std::numbers::pi))));
    const std::string grid = "{n: " + std::to_string(n) + "}";
    if (target <= o.step_dense_max) {
      const StepRun d = run_in_child(sphere_scene(grid, "{method: cone, operator: dense}", one_step));
      step_row(out, "cone", "dense", d);
      if (d.ok) dense_pts.emplace_back(d.elements, d.step_sum);
    }
    const StepRun f = run_in_child(sphere_scene(grid, "{method: cone, operator: fft}", one_step));
    step_row(out, "cone", "fft", f);
    if (std::find(o.step_plain_sizes.begin(), o.step_plain_sizes.end(), target) != o.step_plain_sizes.end()) {
      step_row(
          out, "cone, nested start off", "fft",
          run_in_child(sphere_scene(grid, "{method: cone, operator: fft, nested_start: off}", one_step)));
      step_row(out, "cone, diagonal preconditioner", "fft",
               run_in_child(
                   sphere_scene(grid, "{method: cone, operator: fft, preconditioner: diagonal}", one_step)));
    }
    if (f.ok) {
      fft_pts.emplace_back(f.elements, f.step_sum);
      if (f.elements >= 9000) fft_pts_1e4.emplace_back(f.elements, f.step_sum);
    }
  }
  for (int rings : o.step_rings) {
    const StepRun a = run_in_child(
        sphere_scene("{n: 24}", "{method: axisym, rings: " + std::to_string(rings) + "}", one_step));
    step_row(out, "axisym", "rings", a);
    if (a.ok) ring_pts.emplace_back(a.elements, a.step_sum);
  }
  out << "\nFitted slope of log(time per step) against log(N):";
  write_slope(out, "cone, dense", dense_pts);
  write_slope(out, "cone, FFT", fft_pts);
  write_slope(out, "cone, FFT, from 10^4 on", fft_pts_1e4);
  write_slope(out, "axisym (rings)", ring_pts);
  out << "\n";
  if (o.cycle_n > 0) cycle_table(o, out);
  out << "\n";
}

}  // namespace torslip::bench
