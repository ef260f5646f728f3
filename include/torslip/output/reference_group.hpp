// The /reference group of a run's HDF5 file: the closed form of the scene's contact along the
// steps the file holds, so that plots and readers need no physics of their own (docs/OUTPUT.md,
// "The /reference group").
#pragma once
#include <string>
#include <vector>

#include "torslip/history/history.hpp"
#include "torslip/input/scene.hpp"

namespace torslip {

// Opens the closed HDF5 file at `path` and adds /reference for the first /series/step-many
// targets; writes nothing when the scene has no closed form (contact_reference) or its numbers
// are not finite. Throws std::runtime_error ("cannot write <path>: ...") when HDF5 fails.
void write_reference_group(const std::string& path, const SceneConfig& scene,
                           const std::vector<Target>& targets);

}  // namespace torslip
