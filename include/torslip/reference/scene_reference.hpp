// The closed-form solution that applies to a scene, if one does: a Hertz circle (Lubkin,
// Masing) or a uniformly loaded circle. Used by the run summary and `torslip study`, never by a
// solver.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "torslip/input/scene.hpp"

namespace torslip {

struct SceneReference {
  std::string name;   // "Lubkin (Hertz pressure)" or "uniform pressure"
  double a = 0.0;     // contact radius, m
  double P = 0.0;     // normal load, N
  double f = 0.0;     // Coulomb coefficient
  double p0 = 0.0;    // peak (Hertz) or uniform pressure, Pa
  double G_pair = 0.0;
  double max_moment = 0.0;  // N*m
  std::function<double(double)> virgin_twist;  // M -> relative twist of the pair on first loading
  std::function<double(double)> stick_radius;  // |M| -> c on first loading
  std::function<double(double, double)> traction;  // (r, c) -> circumferential traction, Pa
};

// The reference of a scene under moment control whose contact is one circle centred anywhere
// with Hertz or uniform pressure, or a Hertz contact; none otherwise.
std::optional<SceneReference> scene_reference(const SceneConfig& scene);

// Twist after each of the moments, from the unloaded state, by Masing's rule with memory.
std::vector<double> reference_twists(const SceneReference& ref, const std::vector<double>& moments);

// True when the moments never decrease in magnitude nor change sign (Lubkin's case).
bool monotonic(const std::vector<double>& moments);

}  // namespace torslip
