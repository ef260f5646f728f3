// The cycle table's samples of a run (run/loop_samples.hpp).
#include "run/loop_samples.hpp"

#include <limits>

namespace torslip {

LoopSample start_loop_sample(const SceneConfig& scene, const ContactGrid& grid) {
  LoopSample s;
  double P = grid.P.sum();
  if (scene.contact.hertz) P = scene.contact.hertz->P;
  if (scene.contact.profile && scene.history.varying_load) P = scene.contact.profile->P;
  s.drive[channel_normal] = s.force[channel_normal] = P;
  s.displacement[channel_normal] = std::numeric_limits<double>::quiet_NaN();
  return s;
}

LoopSample step_loop_sample(const StepData& d, double P, double stick_fraction) {
  const ContactState& state = *d.state;
  LoopSample s;
  s.drive = {d.target.value, d.target.side[side_x], d.target.side[side_y], P};
  s.force = {state.M, state.Fx, state.Fy, P};
  s.displacement = {state.motion.twist, state.motion.dx, state.motion.dy,
                    std::numeric_limits<double>::quiet_NaN()};
  s.dissipation = d.dissipation;
  s.stick_fraction = stick_fraction;
  s.cycle = d.wear ? static_cast<double>(d.cycle) : 0.0;
  s.segment = d.target.segment;
  return s;
}

LoopRecorder::LoopRecorder(const Simulation& sim)
    : row_(sim), load_column_(column_index(series_columns(sim), "P")) {
  series_.append(start_loop_sample(sim.scene(), sim.grid()));
}

void LoopRecorder::add(const StepData& d, const std::vector<double>& row) {
  series_.append(step_loop_sample(d, row[load_column_], row[stick_fraction_column]));
}

}  // namespace torslip
