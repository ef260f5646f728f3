// Fretting wear of a profile contact (docs/THEORY.md, "Fretting wear"): each element's worn depth
// per step by Archard's law or the dissipated-energy law, summed over a cycle and applied as the
// wear of ΔN cycles at once (cycle jumping), ΔN chosen so that no element's depth changes by more
// than max_depth_step in one jump.
#pragma once
#include <Eigen/Core>

#include "torslip/geometry/grid.hpp"
#include "torslip/input/scene.hpp"

namespace torslip {

// The largest change of a cycle's wear from the last jumped cycle's, times the last jump (the
// error that jump made in the depth), relative to the depth step, under which the next jump may
// grow; above it the jump halves.
inline constexpr double jump_change_limit = 0.02;

class WearModel {
 public:
  // depth_step: max_depth_step of the scene, or default_depth_step_fraction × approach when it
  // is left out (approach: the elastic approach of the first normal solve, m).
  WearModel(const WearConfig& config, const ContactGrid& grid, double approach);

  // One step's worn depth per element (both bodies, m): Archard k (P_k/A_k) |Δs_k| or energy
  // α (F_k · Δs_k)/A_k, with the step's slip (2N, m), work (N, J) and normal forces (N, N).
  Eigen::VectorXd step_depth(const Eigen::VectorXd& slip, const Eigen::VectorXd& work,
                             const Eigen::VectorXd& normal_force) const;
  // Adds a step's depth to the wear not yet in the gap.
  void add(const Eigen::VectorXd& depth) { pending_ += depth; }
  double pending_max() const { return pending_.maxCoeff(); }

  // The cycles one cycle's pending wear stands for: 1 for the first stepped cycle (nothing yet
  // measures the jump's error); then as many as keep every element's change within the depth step,
  // at most half the last jump where the cycle's wear differs from the last jumped cycle's, over
  // that jump, by more than jump_change_limit of the depth step, else at most twice it; at most
  // max_jump and `remaining`; at least 1.
  long long jump_size(long long remaining) const;
  // An estimate of the stepped cycles that `remaining` cycles take from here: the jumps grow as
  // jump_size lets them where a cycle's wear stays the last jumped cycle's (doubling up to the
  // depth step's fit and max_jump). For the progress line; the run's own jumps decide.
  long long cycles_to_step(long long remaining) const;
  // The pending wear, times `cycles`, into the worn depth; the pending sum starts again at zero.
  // jump: the cycles were jumped over (the next jump is then at most twice as long); false for
  // wear applied within a stepped cycle or outside the cycle segment.
  void apply(long long cycles, bool jump);

  // What a checkpoint keeps (the pending wear, the last jump's wear per element) and restores.
  const Eigen::VectorXd& pending() const { return pending_; }
  const Eigen::VectorXd& last_rate() const { return last_rate_; }
  void restore(const Eigen::VectorXd& depth, const Eigen::VectorXd& pending, const Eigen::VectorXd& last_rate,
               long long last_jump) {
    depth_ = depth, pending_ = pending, last_rate_ = last_rate, last_jump_ = last_jump;
  }
  const Eigen::VectorXd& depth() const { return depth_; }  // worn depth per element, both bodies, m
  double volume() const { return depth_.dot(area_); }      // m³, both bodies
  double max_depth() const { return depth_.size() ? depth_.maxCoeff() : 0.0; }
  double depth_step() const { return depth_step_; }
  long long last_jump() const { return last_jump_; }
  const WearConfig& config() const { return config_; }

 private:
  WearConfig config_;
  Eigen::VectorXd area_;  // each element's square, m²
  Eigen::VectorXd depth_, pending_;
  Eigen::VectorXd last_rate_;  // the wear of the last jumped cycle, per element
  double depth_step_ = 0.0;
  long long last_jump_ = 0;  // 0 before the first jump
};

}  // namespace torslip
