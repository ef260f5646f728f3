// The wear laws and the jump control (torslip/wear/wear.hpp).
#include "torslip/wear/wear.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace torslip {

WearModel::WearModel(const WearConfig& config, const ContactGrid& grid, double approach)
    : config_(config),
      area_(Eigen::VectorXd::Constant(grid.size(), grid.h * grid.h)),
      depth_(Eigen::VectorXd::Zero(grid.size())),
      pending_(Eigen::VectorXd::Zero(grid.size())),
      depth_step_(config.max_depth_step > 0.0 ? config.max_depth_step
                                              : default_depth_step_fraction * std::abs(approach)) {}

Eigen::VectorXd WearModel::step_depth(const Eigen::VectorXd& slip, const Eigen::VectorXd& work,
                                      const Eigen::VectorXd& normal_force) const {
  const Eigen::Index n = area_.size();
  Eigen::VectorXd d(n);
  const double c = config_.coefficient;
  for (Eigen::Index k = 0; k < n; ++k)
    d[k] = config_.law == WearConfig::Law::archard
               ? c * normal_force[k] / area_[k] * slip.segment<2>(2 * k).norm()
               // Energy: the volume is α times the work exactly (no clamping of rounding).
               : c * work[k] / area_[k];
  return d;
}

long long WearModel::jump_size(long long remaining) const {
  // The first stepped cycle stands for itself: the jump's error is measured by how a cycle's wear
  // changes from the last jumped cycle's, and before a second stepped cycle nothing measures it (the
  // first cycle starts from the unloaded state, not from the loop it runs in afterwards). The
  // jumps then grow from 1 by at most doubling, each growth allowed by that measure.
  if (last_jump_ == 0) return 1;
  const double rate = pending_max();
  long long n = remaining;
  if (rate > 0.0) {
    const double fit = std::floor(depth_step_ / rate);
    if (fit < static_cast<double>(n)) n = static_cast<long long>(fit);
  }
  if (last_jump_ > 0 && last_rate_.size() == pending_.size() && rate > 0.0) {
    // Refined where the result changes: the last jump applied the last cycle's wear where this
    // cycle's would have been right; where the two differ over that jump by more than
    // jump_change_limit of the depth step (the pressure it moved answers back) the jump halves,
    // else it may double.
    const double change =
        static_cast<double>(last_jump_) * (pending_ - last_rate_).cwiseAbs().maxCoeff() / depth_step_;
    const long long grown =
        last_jump_ <= std::numeric_limits<long long>::max() / 2 ? 2 * last_jump_ : last_jump_;
    n = std::min(n, change > jump_change_limit ? std::max(1LL, last_jump_ / 2) : grown);
  }
  if (config_.max_jump > 0) n = std::min(n, config_.max_jump);
  return std::max(1LL, std::min(n, remaining));
}

long long WearModel::cycles_to_step(long long remaining) const {
  const double rate = last_rate_.size() ? last_rate_.maxCoeff() : 0.0;
  long long cap = remaining;
  if (rate > 0.0 && depth_step_ / rate < static_cast<double>(cap))
    cap = std::max(1LL, static_cast<long long>(depth_step_ / rate));
  if (config_.max_jump > 0) cap = std::min(cap, config_.max_jump);
  long long n = last_jump_, count = 0;
  while (remaining > 0) {
    n = std::max(1LL, std::min({n == 0 ? 1 : 2 * n, cap, remaining}));
    remaining -= n, ++count;
    if (n >= cap) return count + (remaining + cap - 1) / cap;  // at the cap from here on
  }
  return count;
}

void WearModel::apply(long long cycles, bool jump) {
  depth_ += static_cast<double>(cycles) * pending_;
  if (jump) last_jump_ = cycles, last_rate_ = pending_;
  pending_.setZero();
}

}  // namespace torslip
