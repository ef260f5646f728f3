// The closed form of a scene's contact along a run, as the run file's /reference group holds it
// (docs/OUTPUT.md, "The /reference group"): computed here, written by torslip/output. The sample
// points of the curves are those scripts/plot.py draws.
#pragma once
#include <optional>
#include <vector>

#include "torslip/reference/scene_reference.hpp"

namespace torslip {

// The scene's closed form (contact_reference) where its numbers are finite and positive
// (a, P, f, p0, E*, G_pair, M_max and f p0/G_pair); none otherwise.
std::optional<SceneReference> usable_reference(const SceneConfig& scene);

struct ReferenceCurves {
  ReferencePath steps;  // at each of the values (the recorded steps' targets)
  // The history from the unloaded state with each step cut in equal pieces: 8 a step, fewer (down
  // to 1) beyond 1000 steps, where the closed form's cost (tens of microseconds a point) would grow
  // past that of the run itself.
  ReferencePath curve;
  // Where some value lies on a branch after a reversal: the energy per cycle between ±M(c) against
  // the stick radius c (200 radii geometric towards a, then 199 even to 0) and the amplitude M(c).
  std::vector<double> cycle_stick_radius, cycle_amplitude, cycle_dissipation;
  // Where asked and there are values: the traction after the last value at 600 radii from 0 to a,
  // and the friction bound f p(r) there.
  std::vector<double> traction_r, traction_tau, friction_bound;
};

// The curves of `ref` along the control's `values` (moments or twists) from the unloaded state.
ReferenceCurves reference_curves(const SceneReference& ref, Control control,
                                 const std::vector<double>& values, bool traction);

}  // namespace torslip
