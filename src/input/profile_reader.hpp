// contact.profile of the scene file: the two bodies' shapes, the load and the window
// (docs/SCENE.md, "profile").
#pragma once
#include "torslip/input/scene.hpp"
#include "yaml_reader.hpp"

namespace torslip::input {

ProfileConfig read_profile(const Reader& r, const Node& n, const std::string& path);

}  // namespace torslip::input
