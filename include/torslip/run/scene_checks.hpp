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

// Fewer elements than this across the slip annulus of the history's largest load leave the twist
// (or displacement) and the loops' energy off by up to several percent.
inline constexpr double min_slip_elements = 2.0;
// Warnings at `grid` (or `solver.rings`) where the slip annulus a - c of the history's largest load
// is under min_slip_elements elements (rings) wide, with the grid.h (grid.n, solver.rings) that
// resolves it: the torsion channel's from the closed form's stick radius (Lubkin's for Hertz
// pressure, the uniform pressure's; under moment or twist control), else under moment control a
// coarse estimate (a circle of the contact's area, Hertz pressure for a profile contact or a
// region of Hertz pressure, uniform pressure for another single region, at the same M/M_max); the
// tangential load's from Cattaneo's c = a (1 - Q/(f P))^(1/3) (or, under displacement control,
// c = a sqrt(1 - δ/δ_slide)) where the pressure is Hertz's (or the contact a profile). Nothing
// where the history changes the normal load or the contact is several regions.
std::vector<std::string> slip_zone_warnings(const SceneConfig& scene, const ContactGrid& grid,
                                            const std::vector<Target>& targets, double max_moment);

// Under moment control: which segment and step first asks for |M| >= max_moment, as a message
// that suggests twist control; nothing when every target is below it or the history is twist-driven.
std::optional<std::string> beyond_capacity(const SceneConfig& scene, const std::vector<Target>& targets,
                                           double max_moment);

}  // namespace torslip
