// The contact as the solvers see it: one regular grid of square elements over all regions,
// each element with its normal force P_k, friction coefficient f_k and region index.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "torslip/input/scene.hpp"

namespace torslip {

// Hertz theory for two spheres (R2 = inf: sphere on a flat).
struct HertzSolution {
  double R = 0.0;      // effective radius 1/R = 1/R1 + 1/R2, m
  double Estar = 0.0;  // contact modulus 1/E* = (1-ν1²)/E1 + (1-ν2²)/E2, Pa
  double a = 0.0;      // contact radius, m
  double p0 = 0.0;     // peak pressure 3P/(2πa²), Pa
  double P = 0.0;      // normal load, N
};
HertzSolution hertz_spheres(const BodyConfig& b1, const BodyConfig& b2, double R1, double R2,
                            double P);

// The regions of the scene; a Hertz contact becomes one circle of radius a with Hertz pressure.
std::vector<RegionConfig> contact_regions(const SceneConfig& scene);

struct ContactGrid {
  double h = 0.0;             // element side, m
  int nx = 0, ny = 0;         // lattice size (cells of the bounding lattice)
  double x0 = 0.0, y0 = 0.0;  // centre of lattice cell (0, 0), m
  // One entry per contact element (lattice cells with a positive normal force):
  Eigen::VectorXi ix, iy;       // lattice indices: x_k = x0 + ix*h, y_k = y0 + iy*h
  Eigen::VectorXd x, y;         // element centres, m
  Eigen::VectorXd area;         // area of the element's part inside its region, m²
  Eigen::VectorXd P;            // normal force, N (pressure integrated over that part)
  Eigen::VectorXd pressure;     // P / area, Pa
  Eigen::VectorXd friction;     // Coulomb coefficient f_k
  Eigen::VectorXi region;       // index into the regions
  // Rings of the axisymmetric path only (include/torslip/axisym.hpp), else empty: inner and
  // outer radius of each ring about the circle's centre (x0, y0), m.
  Eigen::VectorXd r_inner, r_outer;
  int size() const { return static_cast<int>(x.size()); }
  // Region totals, by region index:
  std::vector<double> region_area, region_load;
};

// Builds the grid: h from grid.h, or (larger extent of the regions' bounding box)/grid.n.
// Throws InputError (naming the region's mark) for overlapping regions or an empty contact.
ContactGrid build_grid(const SceneConfig& scene);
ContactGrid build_grid(const std::vector<RegionConfig>& regions, const GridConfig& grid,
                       double default_friction);

}  // namespace torslip
