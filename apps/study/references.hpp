// The references of the study of any scene: the closed form under twist control, where the scene's
// contact has one, and the Richardson limit of a solver's finest grids otherwise.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "torslip/input/scene.hpp"
#include "torslip/reference/scene_reference.hpp"

namespace torslip::study {

// What one solver's rows are measured against.
struct SeriesReference {
  std::string kind = "none";    // "closed form", "richardson" or "none"
  std::string why_none;         // kind "none": why there is no reference
  std::optional<double> order;  // richardson: the order the three finest grids show
  std::vector<int> grids;       // richardson: the grids it comes from, coarse to fine
  std::vector<double> series;   // the reference at each step (empty: none)
  std::optional<double> dissipation, dissipation_order;  // over the last full cycle, J
};

// The closed form of a tangential history on a Hertz contact (Cattaneo and Mindlin; Masing's rule
// with memory for unloading and cycles): the x channel alone drives it (the moment and Fy stay 0,
// P constant). Under x force control the displacement dx at each step, under displacement control
// the force Fx; the dissipation over the last full cycle of the driving channel. None for any
// other scene.
std::optional<SeriesReference> tangential_closed_form(const SceneConfig& scene);

// The closed form of a twist-controlled scene whose contact has one under moment control (a Hertz
// contact, or one circle with Hertz or uniform pressure); none otherwise.
std::optional<SceneReference> twist_control_reference(const SceneConfig& scene);

// The moments after each of the twists, from the unloaded state: Masing's rule with memory on the
// virgin moment M_v(β), the inverse of the closed form's virgin twist (it tends to M_max as β grows,
// so a twist history never reaches gross slip in the continuum). The dissipation over the last full
// cycle ±β* of the twists, if they have one, is the closed form's at M* = M_v(β*).
SeriesReference closed_form_moments(const SceneConfig& scene, const SceneReference& ref,
                                    const std::vector<double>& twists);

// One finished row of a solver: its element size (m), the quantity at each step and the
// dissipation over the last full cycle (J), if the history has one.
struct GridSeries {
  int grid_n = 0;
  double h = 0.0;
  const std::vector<double>* series = nullptr;
  std::optional<double> dissipation;
};

// The Richardson limit of the three finest rows (by h): the final value's limit and order from
// richardson_limit, each step's limit from the two finest with that order, and the dissipation's
// limit with the order its own three values show.
SeriesReference richardson_reference(std::vector<GridSeries> rows);

}  // namespace torslip::study
