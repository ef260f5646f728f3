// Element loads of a Hertz contact at another normal load, on a grid built for the largest one
// (torslip/geometry/grid.hpp, hertz_element_loads).
#include "region_geometry.hpp"
#include "torslip/geometry/grid.hpp"

namespace torslip {

void hertz_element_loads(const SceneConfig& scene, const ContactGrid& grid, double P, Eigen::VectorXd& area,
                         Eigen::VectorXd& force) {
  SceneConfig at = scene;
  at.contact.hertz->P = P;
  // RegionGeometry refers to its region: the regions must outlive it.
  const std::vector<RegionConfig> regions = contact_regions(at);
  const geometry::RegionGeometry geo(regions.front(), 0);
  const int n = grid.size();
  area.resize(n);
  force.resize(n);
  const double h = grid.h;
  for (int k = 0; k < n; ++k) {
    double a = 0.0, f = 0.0;
    geo.cell(grid.x[k] - 0.5 * h, grid.x[k] + 0.5 * h, grid.y[k] - 0.5 * h, grid.y[k] + 0.5 * h, a, f);
    // Parts below this are rounding at an edge that runs along a lattice line (as build_grid).
    const bool inside = a > 1e-12 * h * h && f > 0.0;
    area[k] = inside ? a : 0.0;
    force[k] = inside ? f : 0.0;
  }
}

}  // namespace torslip
