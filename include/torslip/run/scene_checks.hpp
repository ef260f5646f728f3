// What can be said of a scene before its first step: warnings about scenes that are legal but
// implausible, and the first step of a moment history that asks for more than the contact carries.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "torslip/geometry/grid.hpp"
#include "torslip/history/history.hpp"
#include "torslip/input/scene.hpp"

namespace torslip {

// Each warning reads "file:line:column: key 'k': what is doubtful", like an input error:
//  - a Hertz contact with a/R > 0.1 (Hertz theory assumes a contact small against the radii);
//  - a region fewer than min_elements_across elements across (its stick/slip pattern is not resolved);
//  - a history segment whose first step jumps by more than twice the largest step within it and
//    within the segment before it (a `cycle` of mean 0 after a `ramp` to its peak drops the load
//    in one step).
inline constexpr double hertz_max_a_over_R = 0.1;
inline constexpr int min_elements_across = min_resolved_across;
std::vector<std::string> scene_warnings(const SceneConfig& scene, const ContactGrid& grid,
                                        const std::vector<Target>& targets);

// Under moment control: which segment and step first asks for |M| >= max_moment, as a message
// that suggests twist control; nothing when every target is below it or the history is twist-driven.
std::optional<std::string> beyond_capacity(const SceneConfig& scene, const std::vector<Target>& targets,
                                           double max_moment);

}  // namespace torslip
