// The solver-choice policy: which step solver a scene runs with, and why a contact cannot take
// the axisymmetric ring path. The scene reader applies it, so a choice a scene cannot take is bad
// input when the file is read, not at set-up.
#pragma once
#include <string>

#include "torslip/input/scene.hpp"

namespace torslip {

// Why the contact cannot be solved in rings (empty when it can): it must be one circle with an
// axisymmetric pressure, that is contact.hertz or a single circle region (uniform or Hertz pressure).
std::string axisymmetric_contact_obstacle(const SceneConfig& scene);

// The step solver the scene runs with: `auto` becomes `axisym` when the contact can be solved in
// rings, no per-element field is asked for (output.fields: traction and state maps need the 2D
// grid) and solver.operator is left at auto (an explicit operator asks for the 2D grid), and `cone`
// otherwise (an explicit `axisym` records the fields per ring). Throws InputError for a choice that
// cannot hold: `axisym` on a scene that is not axisymmetric (key solver.method) or with an explicit
// operator (solver.operator); `solver.rings` on a scene that runs on the 2D grid (solver.rings).
Method resolved_method(const SceneConfig& scene);

}  // namespace torslip
