// The /profile group of a run's file (docs/OUTPUT.md, "/profile"): each rough body's generated
// roughness on the window's lattice.
#pragma once
#include <string>

#include "torslip/geometry/profile.hpp"
#include "torslip/input/scene.hpp"

namespace torslip {

// Opens the closed HDF5 file at `path` and writes /profile/body1/roughness and/or
// /profile/body2/roughness for the bodies with `rough`, on `lattice`; nothing without roughness.
// Throws std::runtime_error ("cannot write <path>: ...") when HDF5 fails.
void write_profile_group(const std::string& path, const ProfileConfig& profile, const WindowLattice& lattice);

}  // namespace torslip
