// The contact as the solvers see it: one regular grid of square elements over all regions,
// each element with its normal force P_k, friction coefficient f_k and region index.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "torslip/input/scene.hpp"

namespace torslip {

// The regions of the scene; a Hertz contact becomes one circle of radius a with Hertz pressure
// (torslip/geometry/hertz.hpp).
std::vector<RegionConfig> contact_regions(const SceneConfig& scene);

struct ContactGrid {
  double h = 0.0;             // element side, m
  int nx = 0, ny = 0;         // lattice size (cells of the bounding lattice)
  double x0 = 0.0, y0 = 0.0;  // centre of lattice cell (0, 0), m
  // One entry per contact element (lattice cells with a positive normal force):
  Eigen::VectorXi ix, iy;    // lattice indices: x_k = x0 + ix*h, y_k = y0 + iy*h
  Eigen::VectorXd x, y;      // element centres, m
  Eigen::VectorXd area;      // area of the element's part inside its region, m²
  Eigen::VectorXd P;         // normal force, N (pressure integrated over that part)
  Eigen::VectorXd pressure;  // P / area, Pa
  Eigen::VectorXd friction;  // Coulomb coefficient f_k
  Eigen::VectorXi region;    // index into the regions
  // Rings of the axisymmetric path only (torslip/solvers/axisym.hpp), else empty: inner and
  // outer radius of each ring about the circle's centre (x0, y0), m.
  Eigen::VectorXd r_inner, r_outer;
  int size() const { return static_cast<int>(x.size()); }
  // Region totals, by region index:
  std::vector<double> region_area, region_load;
};

// Elements across a region's smaller side that the refusals below suggest (the stick and slip
// zones of a region under about 10 elements across are not resolved: torslip/run/scene_checks.hpp).
inline constexpr int min_resolved_across = 10;

// Builds the grid: h from grid.h, or (larger extent of the regions' bounding box)/grid.n.
// Throws InputError (naming the region's mark) for overlapping regions or an empty contact, and
// (at grid) for a lattice that would not fit in memory (torslip/common/memory.hpp) and a region
// that owns no element; the scene's grid also for a contact of one element, which carries no
// moment (both with the h that would resolve them).
ContactGrid build_grid(const SceneConfig& scene);
ContactGrid build_grid(const std::vector<RegionConfig>& regions, const GridConfig& grid,
                       double default_friction);
// A Hertz contact (scene.contact.hertz) at normal load P on `grid`, built for a load at least as
// large: each element's area inside the contact circle and its normal force (0 outside), m², N.
void hertz_element_loads(const SceneConfig& scene, const ContactGrid& grid, double P, Eigen::VectorXd& area,
                         Eigen::VectorXd& force);

}  // namespace torslip
