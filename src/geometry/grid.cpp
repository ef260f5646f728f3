// Contact elements from the regions of the scene (docs/THEORY.md, "Contact grid and cut cells"):
// the regions' cut-cell integrals (region_geometry.hpp) on one lattice over all of them, a cell
// shared by touching regions merged into one element.
#include "torslip/geometry/grid.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "region_geometry.hpp"
#include "torslip/common/memory.hpp"
#include "torslip/geometry/hertz.hpp"

namespace torslip {

using Eigen::Vector2d;
using geometry::Box;
using geometry::region_key;
using geometry::RegionGeometry;

std::vector<RegionConfig> contact_regions(const SceneConfig& scene) {
  if (!scene.contact.hertz) return scene.contact.regions;
  const HertzConfig& hz = *scene.contact.hertz;
  if (!(hz.R1 > 0.0) || !(hz.R2 > 0.0))
    throw InputError(hz.mark, "contact.hertz", "the radii R1 and R2 must be positive");
  if (!(hz.P > 0.0)) throw InputError(hz.mark, "contact.hertz", "the load P must be positive");
  if (scene.body1.rigid && scene.body2.rigid)
    throw InputError(scene.body2.mark, "bodies", "both bodies are rigid");
  const HertzSolution s = hertz_spheres(scene.body1, scene.body2, hz.R1, hz.R2, hz.P);
  RegionConfig circle;
  circle.shape = Shape::circle;
  circle.center = Vector2d::Zero();
  circle.radius = s.a;
  circle.pressure.kind = PressureConfig::Kind::hertz;
  circle.pressure.value = s.p0;
  circle.mark = hz.mark;
  return {circle};
}

namespace {

// A cell's part inside one region.
struct Part {
  long long cell;  // iy * nx + ix
  int region;
  double area, force;
};

// One contact element before it is stored: a cell and the region that holds its larger part.
struct Element {
  long long cell;
  int region;
  double area, force;
};

// Do regions i and j share area inside the cell? Their parts adding up to more than the cell
// prove it; otherwise look for a point well inside both on a fine sub-lattice of the cell.
bool overlap_in_cell(const RegionGeometry& gi, const RegionGeometry& gj, const Part& pi, const Part& pj,
                     double xc, double yc, double h) {
  const double tol = 1e-9 * h * h;
  if (pi.area + pj.area > h * h + tol) return true;
  const int m = 64;
  const double margin = 1e-9 * h;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      const Vector2d p(xc + h * ((a + 0.5) / m - 0.5), yc + h * ((b + 0.5) / m - 0.5));
      if (gi.depth(p) > margin && gj.depth(p) > margin) return true;
    }
  return false;
}

Box bounding_box(const std::vector<RegionGeometry>& geo) {
  Box all = geo[0].box();
  for (const RegionGeometry& g : geo) {
    all.xmin = std::min(all.xmin, g.box().xmin);
    all.xmax = std::max(all.xmax, g.box().xmax);
    all.ymin = std::min(all.ymin, g.box().ymin);
    all.ymax = std::max(all.ymax, g.box().ymax);
  }
  return all;
}

// The lattice over the bounding box: g.h, g.nx, g.ny and the centre (g.x0, g.y0) of cell (0, 0).
// Refuses, before anything is allocated, a lattice above 2^26 cells or one whose run would not fit
// in memory.
void place_lattice(const Box& all, const GridConfig& grid, ContactGrid& g) {
  const double width = all.xmax - all.xmin, height = all.ymax - all.ymin;
  const double extent = std::max(width, height);
  // Cells across an extent; the slack keeps an exact fit from gaining a cell through rounding.
  auto cells_across = [](double length, double h) { return std::max(1.0, std::ceil(length / h - 1e-9)); };
  double nx, ny;
  if (grid.h > 0.0) {
    g.h = grid.h;
    nx = cells_across(width, g.h);
    ny = cells_across(height, g.h);
  } else if (grid.n > 0) {
    g.h = extent / grid.n;
    nx = width >= height ? grid.n : cells_across(width, g.h);
    ny = width >= height ? cells_across(height, g.h) : grid.n;
  } else {
    throw InputError(grid.mark, "grid", "give the number of elements n or the element side h");
  }
  const double budget = std::ldexp(1.0, 26);
  if (!(nx * ny <= budget)) {
    std::ostringstream msg;
    msg << "the lattice would have " << nx << " x " << ny << " = " << nx * ny
        << " cells, more than the limit of " << budget << "; choose a larger h or a smaller n";
    throw InputError(grid.mark, "grid", msg.str());
  }
  // A run takes about 1 kB per lattice cell (the grid, the FFT operator and the solver's vectors;
  // docs/PERFORMANCE.md, "The cone solver's cost per load step") plus 80 bytes per cell of the
  // padded (2nx × 2ny) transform lattice.
  const std::string shortfall =
      memory_shortfall({.bytes = nx * ny * 1000.0 + 4.0 * nx * ny * 80.0,
                        .what = "the lattice of " + std::to_string(static_cast<long long>(nx)) + " x " +
                                std::to_string(static_cast<long long>(ny)) + " cells",
                        .detail = "of memory",
                        .advice = "choose a larger h or a smaller n"});
  if (!shortfall.empty()) throw InputError(grid.mark, "grid", shortfall);
  g.nx = static_cast<int>(nx);
  g.ny = static_cast<int>(ny);
  // Centred on the bounding box: a symmetric contact gets a symmetric lattice.
  g.x0 = 0.5 * (all.xmin + all.xmax) - 0.5 * (g.nx - 1) * g.h;
  g.y0 = 0.5 * (all.ymin + all.ymax) - 0.5 * (g.ny - 1) * g.h;
}

// Every lattice cell's part inside each region that carries a force, ordered by cell (and by
// region within a cell).
std::vector<Part> cell_parts(const std::vector<RegionGeometry>& geo, const ContactGrid& g) {
  const double h = g.h;
  // Parts below this are rounding at an edge that runs along a lattice line.
  const double sliver = 1e-12 * h * h;
  std::vector<Part> parts;
  for (std::size_t j = 0; j < geo.size(); ++j) {
    const Box& b = geo[j].box();
    const int i0 = std::clamp(static_cast<int>(std::floor((b.xmin - g.x0) / h + 0.5)), 0, g.nx - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((b.xmax - g.x0) / h + 0.5)), 0, g.nx - 1);
    const int k0 = std::clamp(static_cast<int>(std::floor((b.ymin - g.y0) / h + 0.5)), 0, g.ny - 1);
    const int k1 = std::clamp(static_cast<int>(std::floor((b.ymax - g.y0) / h + 0.5)), 0, g.ny - 1);
    for (int iy = k0; iy <= k1; ++iy) {
      const double yc = g.y0 + iy * h;
      for (int ix = i0; ix <= i1; ++ix) {
        const double xc = g.x0 + ix * h;
        double area, force;
        geo[j].cell(xc - 0.5 * h, xc + 0.5 * h, yc - 0.5 * h, yc + 0.5 * h, area, force);
        if (area > sliver && force > 0.0)
          parts.push_back({static_cast<long long>(iy) * g.nx + ix, static_cast<int>(j), area, force});
      }
    }
  }
  std::stable_sort(parts.begin(), parts.end(), [](const Part& p, const Part& q) { return p.cell < q.cell; });
  return parts;
}

// One element per cell from the parts (sorted by cell), adding up g.region_area and
// g.region_load. A cell shared by regions that only touch becomes one element of the region
// holding the larger part; regions that share area are an input error.
std::vector<Element> merge_parts(const std::vector<Part>& parts, const std::vector<RegionGeometry>& geo,
                                 const std::vector<RegionConfig>& regions, ContactGrid& g) {
  const double h = g.h;
  g.region_area.assign(regions.size(), 0.0);
  g.region_load.assign(regions.size(), 0.0);
  std::vector<Element> elements;
  for (std::size_t s = 0; s < parts.size();) {
    std::size_t e = s + 1;
    while (e < parts.size() && parts[e].cell == parts[s].cell) ++e;
    const long long cell = parts[s].cell;
    const double xc = g.x0 + static_cast<double>(cell % g.nx) * h;
    const double yc = g.y0 + static_cast<double>(cell / g.nx) * h;
    Element el{cell, parts[s].region, 0.0, 0.0};
    double largest = 0.0;
    for (std::size_t i = s; i < e; ++i) {
      for (std::size_t k = s; k < i; ++k)
        if (overlap_in_cell(geo[parts[k].region], geo[parts[i].region], parts[k], parts[i], xc, yc, h)) {
          const int jk = parts[k].region, ji = parts[i].region;
          throw InputError(
              regions[ji].mark, region_key(ji),
              "the regions contact.regions[" + std::to_string(jk) + "] and " + region_key(ji) + " overlap");
        }
      el.area += parts[i].area;
      el.force += parts[i].force;
      if (parts[i].area > largest) {
        largest = parts[i].area;
        el.region = parts[i].region;
      }
      g.region_area[parts[i].region] += parts[i].area;
      g.region_load[parts[i].region] += parts[i].force;
    }
    elements.push_back(el);
    s = e;
  }
  return elements;
}

// The per-element arrays of the grid.
void store_elements(const std::vector<Element>& elements, const std::vector<RegionConfig>& regions,
                    double default_friction, ContactGrid& g) {
  const int N = static_cast<int>(elements.size());
  g.ix.resize(N);
  g.iy.resize(N);
  g.x.resize(N);
  g.y.resize(N);
  g.area.resize(N);
  g.P.resize(N);
  g.pressure.resize(N);
  g.friction.resize(N);
  g.region.resize(N);
  for (int k = 0; k < N; ++k) {
    const Element& el = elements[k];
    g.ix[k] = static_cast<int>(el.cell % g.nx);
    g.iy[k] = static_cast<int>(el.cell / g.nx);
    g.x[k] = g.x0 + g.ix[k] * g.h;
    g.y[k] = g.y0 + g.iy[k] * g.h;
    g.area[k] = el.area;
    g.P[k] = el.force;
    g.pressure[k] = el.force / el.area;
    g.friction[k] = regions[el.region].friction.value_or(default_friction);
    g.region[k] = el.region;
  }
}

// The element side that puts min_resolved_across elements across the box's smaller side.
double resolving_h(const Box& b) {
  return std::min(b.xmax - b.xmin, b.ymax - b.ymin) / static_cast<double>(min_resolved_across);
}

std::string grid_in_words(const GridConfig& grid, double h) {
  std::ostringstream w;
  w << std::setprecision(3);
  if (grid.h > 0.0)
    w << "grid.h = " << h << " m";
  else
    w << "grid.n = " << grid.n << " (h = " << h << " m)";
  return w.str();
}

// A region that owns no element is refused: its load and friction would go to a neighbour's
// element.
void check_own_elements(const std::vector<RegionGeometry>& geo, const GridConfig& grid,
                        const ContactGrid& g) {
  std::vector<int> owned(geo.size(), 0);
  for (int k = 0; k < g.size(); ++k) ++owned[g.region[k]];
  for (std::size_t j = 0; j < geo.size(); ++j) {
    if (owned[j] > 0) continue;
    std::ostringstream m;
    m << std::setprecision(3) << grid_in_words(grid, g.h) << " gives " << region_key(j)
      << " no element of its own (its load and friction would be merged into a neighbour's element); h <= "
      << resolving_h(geo[j].box()) << " m resolves it with " << min_resolved_across << " elements across";
    throw InputError(grid.mark, "grid", m.str());
  }
}

// A scene whose contact is one element is refused: it carries no moment.
void check_several_elements(const std::vector<RegionConfig>& regions, const GridConfig& grid,
                            const ContactGrid& g) {
  if (g.size() > 1) return;
  std::vector<RegionGeometry> geo;
  for (std::size_t j = 0; j < regions.size(); ++j) geo.emplace_back(regions[j], j);
  const Box all = bounding_box(geo);
  std::ostringstream m;
  m << std::setprecision(3) << grid_in_words(grid, g.h) << " puts the whole contact ("
    << std::max(all.xmax - all.xmin, all.ymax - all.ymin)
    << " m across) into 1 element, which carries no moment; h <= " << resolving_h(all) << " m gives it "
    << min_resolved_across << " elements across";
  throw InputError(grid.mark, "grid", m.str());
}

}  // namespace

ContactGrid build_grid(const std::vector<RegionConfig>& regions, const GridConfig& grid,
                       double default_friction) {
  if (regions.empty()) throw InputError(Mark{}, "contact", "there are no contact regions");
  std::vector<RegionGeometry> geo;
  geo.reserve(regions.size());
  for (std::size_t j = 0; j < regions.size(); ++j) geo.emplace_back(regions[j], j);
  ContactGrid g;
  place_lattice(bounding_box(geo), grid, g);
  const std::vector<Element> elements = merge_parts(cell_parts(geo, g), geo, regions, g);
  if (elements.empty())
    throw InputError(regions[0].mark, "contact", "no lattice cell carries a normal force");
  store_elements(elements, regions, default_friction, g);
  // Regions that share a cell keep only their larger part's element: refused if one keeps none
  // (one element for all is refused by the scene's build_grid, with the h the contact needs).
  if (regions.size() > 1 && g.size() > 1) check_own_elements(geo, grid, g);
  return g;
}

ContactGrid build_grid(const SceneConfig& scene) {
  const std::vector<RegionConfig> regions = contact_regions(scene);
  ContactGrid g = build_grid(regions, scene.grid, scene.friction.value_or(0.0));
  check_several_elements(regions, scene.grid, g);
  return g;
}

}  // namespace torslip
