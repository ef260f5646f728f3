// The closed-form solution that applies to a scene, if one does: a Hertz circle (Lubkin,
// Masing) or a uniformly loaded circle. Used by the run summary, the output's /reference group
// and `torslip study`, never by a solver.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "torslip/input/scene.hpp"

namespace torslip {

struct SceneReference {
  std::string name;                                      // "Lubkin (Hertz pressure)" or "uniform pressure"
  bool hertz = true;                                     // Hertz pressure (Lubkin) or uniform pressure
  double a = 0.0;                                        // contact radius, m
  double P = 0.0;                                        // normal load, N
  double f = 0.0;                                        // Coulomb coefficient
  double p0 = 0.0;                                       // peak (Hertz) or uniform pressure, Pa
  double E_star = 0.0;                                   // contact modulus, 1/E* = Σ (1 − ν_i²)/E_i, Pa
  double G_pair = 0.0;                                   // pair shear modulus, 1/G_pair = Σ 1/G_i, Pa
  double max_moment = 0.0;                               // N*m
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();      // the circle's centre, m
  std::function<double(double)> virgin_twist;            // M -> relative twist of the pair on first loading
  std::function<double(double)> virgin_moment;           // twist -> M on first loading (odd, → ±M_max)
  std::function<double(double)> stick_radius;            // |M| -> c on first loading
  std::function<double(double)> stick_radius_at_twist;   // |twist| -> c on first loading
  std::function<double(double)> moment_at_stick_radius;  // c -> M on first loading
  std::function<double(double)> cycle_dissipation;       // c -> energy per cycle between ±M(c), J
  std::function<double(double)> pressure;                // r -> p(r) about the centre, Pa
  // (r, c) -> circumferential traction, Pa; Hertz pressure only (what `torslip study` measures).
  std::function<double(double, double)> traction;
};

// The closed form of a contact that is one circle centred anywhere with Hertz or uniform
// pressure, or a Hertz contact, whatever the control; none otherwise.
std::optional<SceneReference> contact_reference(const SceneConfig& scene);

// The same under moment control only (the run summary and `torslip study` compare moments).
std::optional<SceneReference> scene_reference(const SceneConfig& scene);

// Twist after each of the moments, from the unloaded state, by Masing's rule with memory.
std::vector<double> reference_twists(const SceneReference& ref, const std::vector<double>& moments);

// The closed form along a history of the control variable (moments or twists) from the unloaded
// state, by Masing's rule with memory: one entry per value.
struct ReferencePath {
  std::vector<double> M, twist;
  std::vector<double> stick_radius;  // of the newest branch (the virgin curve's before a reversal)
  bool reversed = false;  // some value lies on a branch after a reversal (Masing), else Lubkin's curve
};
ReferencePath reference_path(const SceneReference& ref, Control control, const std::vector<double>& values);

// Circumferential traction at each radius (about the centre) after the history `values`: the
// virgin tractions of the Masing branches superposed (Jäger), Pa.
std::vector<double> reference_traction(const SceneReference& ref, Control control,
                                       const std::vector<double>& values, const std::vector<double>& radii);

// True when the moments never decrease in magnitude nor change sign (Lubkin's case).
bool monotonic(const std::vector<double>& moments);

}  // namespace torslip
