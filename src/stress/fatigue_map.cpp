// The fatigue index at every point of a stress box over a cycle: each point's history gathered from
// the steps' boxes and judged by fatigue_index. docs/THEORY.md, "Fatigue criteria".
#include <stdexcept>
#include <string>

#include "torslip/stress/fatigue.hpp"

namespace torslip {

namespace {

// Every step's box has the first's depths and points.
void check_boxes(const std::vector<StressBox>& boxes) {
  if (boxes.empty() || boxes.front().empty())
    throw std::invalid_argument("fatigue_map: no steps or no depths");
  for (size_t s = 0; s < boxes.size(); ++s) {
    if (boxes[s].size() != boxes.front().size())
      throw std::invalid_argument("fatigue_map: step " + std::to_string(s) + " has another number of depths");
    for (size_t d = 0; d < boxes[s].size(); ++d)
      if (boxes[s][d].cols() != boxes.front().front().cols())
        throw std::invalid_argument("fatigue_map: step " + std::to_string(s) +
                                    " has another number of points");
  }
}

}  // namespace

FatigueMap fatigue_map(const std::vector<StressBox>& boxes, FatigueCriterion criterion,
                       const FatigueLimits& limits, const PlaneSearch& search) {
  check_boxes(boxes);
  check_fatigue_limits(criterion, limits);
  const auto depths = static_cast<Eigen::Index>(boxes.front().size());
  const Eigen::Index points = boxes.front().front().cols();
  const auto steps = static_cast<Eigen::Index>(boxes.size());
  FatigueMap map;
  map.index.resize(depths, points);
  StressHistory history(steps, 6);
  for (Eigen::Index d = 0; d < depths; ++d)
    for (Eigen::Index i = 0; i < points; ++i) {
      for (Eigen::Index s = 0; s < steps; ++s)
        history.row(s) = boxes[static_cast<size_t>(s)][static_cast<size_t>(d)].col(i).transpose();
      const double value = fatigue_index(history, criterion, limits, search);
      map.index(d, i) = value;
      if ((d == 0 && i == 0) || value > map.max) {
        map.max = value;
        map.max_depth = static_cast<int>(d);
        map.max_point = static_cast<int>(i);
      }
    }
  return map;
}

}  // namespace torslip
