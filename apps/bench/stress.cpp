// The stress box's bench row (apps/bench/stress.hpp).
#include "stress.hpp"

#include <chrono>
#include <iomanip>
#include <sstream>
#include <string>

#include "torslip/input/scene.hpp"
#include "torslip/run/simulation.hpp"
#include "torslip/stress/subsurface.hpp"

namespace torslip::bench {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The seed paper's spheres (a = 0.925 mm), one moment step to 0.26 N·m on the 2D grid.
std::string stress_scene(int across) {
  std::ostringstream t;
  t << "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
    << "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\n"
    << "grid: {n: " << across << "}\nhistory:\n  control: moment\n  segments:\n"
    << "    - ramp: {to: 0.26, steps: 1}\nsolver: {method: cone}\n"
    << "stress: {depths: {to: 1.3875e-3, count: 32}, margin: 0.25, steps: last}\n";
  return t.str();
}

}  // namespace

int stress_section(const std::vector<int>& across, std::ostream& out) {
  out << "| across | elements | box points | tangential step (s) | stress set-up (s) | stress box, one step "
         "(s) "
         "| ratio | per step, 8 steps at once (s) | ratio | memory of the box (MiB) |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
  for (int n : across) {
    const SceneConfig scene = parse_scene(stress_scene(n), "bench.yaml");
    Simulation sim(scene);
    double step = 0.0;
    Eigen::VectorXd F, P = sim.grid().P;
    std::string message;
    sim.run(
        [&](const StepData& d) {
          step = d.wall_time;
          F = d.state->F;
        },
        nullptr, message);
    auto t0 = std::chrono::steady_clock::now();
    SubsurfaceStress stress(scene, sim.grid(), false, 1);
    const double setup = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    stress.record(0, F, P);
    const double box = seconds_since(t0);
    const StressRecord& r = stress.result();
    // The kernels of each depth made once for 8 load sets (what `apply` does for several steps).
    const StressField field(r.nx, r.ny, sim.grid().h, r.depths, scene.body1.nu);
    const std::vector<SurfaceLoads> eight(
        8, body_loads(sim.grid(), (r.nx - sim.grid().nx) / 2, r.nx, r.ny, F, P, 1));
    t0 = std::chrono::steady_clock::now();
    field.apply(eight);
    const double batch = seconds_since(t0) / 8;
    const double bytes = StressField::bytes_needed(r.nx, r.ny, 1) + 7.0 * 8.0 * r.x.size() * r.depths.size();
    out << "| " << n << " | " << sim.grid().size() << " | " << r.nx << " x " << r.ny << " | "
        << std::setprecision(3) << step << " | " << setup << " | " << box << " | " << box / step << " | "
        << batch << " | " << batch / step << " | " << std::setprecision(4) << bytes / (1 << 20) << " |\n"
        << std::flush;
  }
  return 0;
}

}  // namespace torslip::bench
