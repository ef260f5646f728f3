// The scene's `stress` map (docs/SCENE.md, "stress"): the bodies, the depths, the box's margin
// beyond the contact and the steps whose stress field is computed.
#pragma once
#include "torslip/input/scene.hpp"
#include "yaml_reader.hpp"

namespace torslip::input {

// Reads `stress` into scene.stress.
void read_stress(const Reader& r, const Node& n, SceneConfig& scene);

}  // namespace torslip::input
