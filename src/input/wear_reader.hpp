// The scene's `wear` map (docs/SCENE.md, "wear"): the law, its coefficient, the share of the two
// bodies, the number of cycles and the jump control.
#pragma once
#include "torslip/input/scene.hpp"
#include "yaml_reader.hpp"

namespace torslip::input {

// Reads `wear` into scene.wear and checks it against the rest of the scene (read before it):
// a profile contact, one top-level cycle segment of constant amplitude, the cone solver.
void read_wear(const Reader& r, const Node& n, SceneConfig& scene);

}  // namespace torslip::input
