// The fatigue criteria by name, the checks of their limits, and Ruiz's fretting damage parameter.
// docs/THEORY.md, "Fatigue criteria".
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "torslip/stress/fatigue.hpp"

namespace torslip {

namespace {

constexpr std::array<std::pair<const char*, FatigueCriterion>, 5> criterion_names{{
    {"crossland", FatigueCriterion::crossland},
    {"dang_van", FatigueCriterion::dang_van},
    {"findley", FatigueCriterion::findley},
    {"swt", FatigueCriterion::swt},
    {"ruiz", FatigueCriterion::ruiz},
}};

}  // namespace

FatigueCriterion parse_fatigue_criterion(std::string_view name) {
  for (const auto& [text, criterion] : criterion_names)
    if (name == text) return criterion;
  throw std::invalid_argument("fatigue criterion '" + std::string(name) +
                              "' is not one of crossland, dang_van, findley, swt, ruiz");
}

std::string fatigue_criterion_name(FatigueCriterion criterion) {
  for (const auto& [text, c] : criterion_names)
    if (c == criterion) return text;
  return "unknown";
}

void check_fatigue_limits(FatigueCriterion criterion, const FatigueLimits& limits) {
  const std::string name = fatigue_criterion_name(criterion);
  if (!(limits.sigma_w > 0.0) || !std::isfinite(limits.sigma_w))
    throw std::invalid_argument(name + ": sigma_w must be a positive number of Pa");
  if (criterion == FatigueCriterion::swt || criterion == FatigueCriterion::ruiz) return;
  if (!(limits.tau_w > 0.0) || !std::isfinite(limits.tau_w))
    throw std::invalid_argument(name + ": tau_w must be a positive number of Pa");
  const double ratio = limits.tau_w / limits.sigma_w;
  // Findley's k = (2τw − σw) / (2 √(τw (σw − τw))) is real and positive only in this range.
  if (criterion == FatigueCriterion::findley && !(ratio > 0.5 && ratio < 1.0))
    throw std::invalid_argument("findley: tau_w/sigma_w is " + std::to_string(ratio) +
                                "; the criterion can be calibrated only for 0.5 < tau_w/sigma_w < 1");
}

Eigen::VectorXd ruiz_parameter(const Eigen::VectorXd& tangential_stress, const Eigen::VectorXd& traction,
                               const Eigen::VectorXd& slip_amplitude, double reference) {
  if (tangential_stress.size() != traction.size() || traction.size() != slip_amplitude.size())
    throw std::invalid_argument("ruiz: the tangential stress, traction and slip amplitude differ in size");
  if (!(reference > 0.0)) throw std::invalid_argument("ruiz: the reference must be positive");
  // Only tension opens a crack: a compressive tangential stress gives no damage.
  return tangential_stress.cwiseMax(0.0)
             .cwiseProduct(traction.cwiseAbs())
             .cwiseProduct(slip_amplitude.cwiseAbs()) /
         reference;
}

double fatigue_index(const StressHistory& history, FatigueCriterion criterion, const FatigueLimits& limits,
                     const PlaneSearch& search) {
  switch (criterion) {
    case FatigueCriterion::crossland:
      return invariant_indices(history, limits).crossland;
    case FatigueCriterion::dang_van:
      check_fatigue_limits(criterion, limits);
      return invariant_indices(history, limits).dang_van;
    case FatigueCriterion::findley:
      return findley(history, limits, search).value;
    case FatigueCriterion::swt:
      return smith_watson_topper(history, limits, search).value;
    case FatigueCriterion::ruiz:
      break;
  }
  throw std::invalid_argument(
      "ruiz: Ruiz's parameter needs the surface traction and slip amplitude, not a stress history "
      "(use ruiz_parameter)");
}

}  // namespace torslip
