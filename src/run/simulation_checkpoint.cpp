// Simulation::checkpoint and Simulation::resume: run() stopped after a step and taken up again
// from what the next step depends on (torslip/checkpoint/checkpoint.hpp).
#include <stdexcept>

#include "torslip/checkpoint/checkpoint.hpp"
#include "torslip/run/simulation.hpp"

namespace torslip {

std::string Simulation::not_checkpointable() const {
  if (wear_) return "a wear run (its worn depths and jump state are not in a checkpoint yet)";
  if (coupling_ != Coupling::none)
    return "a coupled run (its normal solve's state is not in a checkpoint yet)";
  if (scene_.history.varying_load)
    return "a run whose normal load changes (its normal solve is not in a checkpoint yet)";
  return "";
}

Checkpoint Simulation::checkpoint() const {
  if (const std::string why = not_checkpointable(); !why.empty())
    throw std::runtime_error("checkpoints do not cover " + why);
  Checkpoint c;
  const bool stepped = last_target_ != static_cast<std::size_t>(-1);
  c.target = stepped ? last_target_ + 1 : 0;
  c.step = stepped ? last_step_ + 1 : 0;
  c.state = stepped ? state_ : start_state();
  c.dissipation = stepped ? dissipation_ : 0.0;
  return c;
}

RunStatus Simulation::resume(const Checkpoint& from, const std::function<void(const StepData&)>& on_step,
                             const std::function<bool()>& interrupted, std::string& message) {
  if (const std::string why = not_checkpointable(); !why.empty())
    throw std::runtime_error("cannot resume " + why);
  const auto n = static_cast<Eigen::Index>(grid_.size());
  if (from.state.F.size() != 2 * n || from.state.s.size() != 2 * n || from.state.slip.size() != n ||
      from.target > targets_.size() || from.step > from.target)
    throw std::runtime_error(
        "the checkpoint is not one of this scene's runs: " + std::to_string(from.state.slip.size()) +
        " elements and target " + std::to_string(from.target) + " against the scene's " + std::to_string(n) +
        " elements and " + std::to_string(targets_.size()) + " targets");
  restart();
  state_ = from.state;
  dissipation_ = from.dissipation;
  stepped_ = true;  // run() or resume() again starts from the unloaded state
  last_target_ = from.target == 0 ? static_cast<std::size_t>(-1) : from.target - 1;
  last_step_ = from.step == 0 ? static_cast<std::size_t>(-1) : from.step - 1;
  return walk(from.target, from.step, on_step, interrupted, message);
}

}  // namespace torslip
