// Test helper: runs a wear scene through Simulation::run and keeps, per step, the series the
// wear adds and, at the end of each stepped cycle, the worn depth and the normal forces.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "invariants.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/normal/profile_contact.hpp"
#include "torslip/run/simulation.hpp"
#include "torslip/wear/wear.hpp"

namespace torslip::testing {

struct WearRow {
  long long cycle = 0, jump = 0;
  int substeps = 0;
  double volume = 0.0, depth_max = 0.0, dissipation = 0.0, stick_area = 0.0, contact_area = 0.0;
  double M = 0.0, twist = 0.0, load = 0.0;  // the moment, twist and Σ normal forces at the step
  double gap_min = 0.0;                     // smallest gap of the normal solution over the window
  Eigen::VectorXd depth, force;             // at a cycle's last step only (jump > 0)
};

struct WearRun {
  std::unique_ptr<Simulation> sim;
  std::vector<WearRow> rows;
  RunStatus status = RunStatus::done;
  std::string message;
  RunSeries series;  // the run's series, checked against the invariants (tests/invariants.hpp)
  // The rows that end a stepped cycle.
  std::vector<const WearRow*> cycle_ends() const {
    std::vector<const WearRow*> ends;
    for (const WearRow& r : rows)
      if (r.jump > 0) ends.push_back(&r);
    return ends;
  }
};

inline std::unique_ptr<WearRun> run_wear(const SceneConfig& scene) {
  auto run = std::make_unique<WearRun>();
  run->sim = std::make_unique<Simulation>(scene);
  const ContactGrid& g = run->sim->grid();
  run->status = run->sim->run(
      [&](const StepData& d) {
        WearRow row;
        row.cycle = d.cycle;
        row.jump = d.jump;
        row.substeps = d.substeps;
        row.dissipation = d.dissipation;
        row.M = d.state->M;
        row.twist = d.state->motion.twist;
        if (d.wear) row.volume = d.wear->volume(), row.depth_max = d.wear->max_depth();
        const Eigen::VectorXd& area = d.contact_area ? *d.contact_area : g.area;
        for (int k = 0; k < g.size(); ++k) {
          row.contact_area += area[k];
          if (!d.state->slip[k]) row.stick_area += area[k];
        }
        if (d.normal_force) row.load = d.normal_force->sum();
        if (const ProfileContact* pc = run->sim->profile()) row.gap_min = pc->normal.gap.minCoeff();
        if (d.jump > 0 && d.wear) row.depth = d.wear->depth();
        if (d.jump > 0 && d.normal_force) row.force = *d.normal_force;
        run->rows.push_back(std::move(row));
        add_step(run->series, d, *run->sim);
      },
      nullptr, run->message);
  run->series.status = run->status, run->series.message = run->message;
  expect_invariants(scene.path.empty() ? "run_wear()" : scene.path, run->sim->scene(), run->series,
                    run->sim->targets().size());
  return run;
}

}  // namespace torslip::testing
