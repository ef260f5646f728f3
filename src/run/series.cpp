// The series' columns and the row of a finished step (docs/OUTPUT.md, "The series").
#include "torslip/run/series.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "run_report.hpp"
#include "torslip/geometry/hertz.hpp"
#include "torslip/normal/profile_contact.hpp"
#include "torslip/wear/wear.hpp"

namespace torslip {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Centre of rotation: where the rigid motion's displacement vanishes; undefined (NaN) when the
// rotation is zero against the largest twist seen so far, or so small that the centre lies more
// than 1e9 contact sizes away (a translation under a tangential load, rounding in its twist).
void rotation_centre(const RigidMotion& m, double max_twist, double size, double& xc, double& yc) {
  if (std::abs(m.twist) > 1e-12 * max_twist && m.twist != 0.0 &&
      std::abs(m.twist) * size > 1e-9 * std::hypot(m.dx, m.dy)) {
    xc = 0.0 - m.dy / m.twist;  // 0.0 − : an exact zero prints as 0, not −0
    yc = m.dx / m.twist;
  } else {
    xc = yc = nan;
  }
}

}  // namespace

std::vector<Column> series_columns(const Simulation& sim) {
  const SceneConfig& scene = sim.scene();
  std::vector<Column> columns = {{"step", true, "1"},
                                 {"segment", true, "1"},
                                 {"M", false, "N*m"},
                                 {"twist", false, "rad"},
                                 {"dx", false, "m"},
                                 {"dy", false, "m"},
                                 {"xc", false, "m"},
                                 {"yc", false, "m"},
                                 {"xc_step", false, "m"},
                                 {"yc_step", false, "m"},
                                 {"stick_fraction", false, "1"}};
  const auto n_regions = static_cast<int>(sim.grid().region_area.size());
  for (int r = 0; r < n_regions; ++r) columns.push_back({"stick_fraction_" + std::to_string(r), false, "1"});
  columns.push_back({"dissipation", false, "J"});
  columns.push_back({"iterations", true, "1"});
  columns.push_back({"substeps", true, "1"});
  columns.push_back({"residual", false, "1"});
  columns.push_back({"wall_time", false, "s"});
  if (history_has_times(scene.history)) columns.push_back({"time", false, "s"});
  if (scene.history.control == Control::twist) columns.push_back({"gross_slip", true, "1"});
  columns.push_back({"Fx", false, "N"});
  columns.push_back({"Fy", false, "N"});
  columns.push_back({"P", false, "N"});
  if (scene.contact.hertz) columns.push_back({"contact_radius", false, "m"});
  if (sim.profile())
    columns.insert(columns.end(), {{"approach", false, "m"}, {"contact_area", false, "m^2"}});
  if (scene.wear)
    columns.insert(columns.end(), {{"cycle", true, "1"},
                                   {"jump", true, "1"},
                                   {"wear_volume", false, "m^3"},
                                   {"wear_depth_max", false, "m"}});
  // The stress field's largest von Mises stress (NaN at steps it is not computed for) and its depth.
  if (scene.stress)
    columns.insert(columns.end(), {{"von_mises_max", false, "Pa"}, {"von_mises_max_depth", false, "m"}});
  return columns;
}

std::size_t column_index(const std::vector<Column>& columns, const std::string& name) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == name) return i;
  throw std::out_of_range("no series column '" + name + "'");
}

SeriesRow::SeriesRow(const Simulation& sim)
    : sim_(sim),
      times_(history_has_times(sim.scene().history)),
      n_regions_(static_cast<int>(sim.grid().region_area.size())),
      total_area_(sim.grid().area.sum()),
      size_(std::sqrt(total_area_)) {}

std::vector<double> SeriesRow::operator()(const StepData& d) {
  std::vector<double> row = {double(d.index), double(d.target.segment)};
  append_motion(d, row);
  append_stick(d, row);
  row.insert(row.end(), {d.dissipation, double(d.iterations), double(d.substeps), d.residual, d.wall_time});
  if (times_) row.push_back(d.target.time);
  if (sim_.scene().history.control == Control::twist)
    row.push_back(every_element_slips(*d.state) ? 1.0 : 0.0);
  append_channels(d, row);
  if (const ProfileContact* pc = sim_.profile())
    row.insert(row.end(), {pc->normal.approach, pc->normal.contact_area});
  if (d.wear) row.insert(row.end(), {double(d.cycle), double(d.jump), d.wear->volume(), d.wear->max_depth()});
  // Filled in by the run where it computes the step's stress field (run_scene).
  if (sim_.scene().stress) row.insert(row.end(), 2, std::numeric_limits<double>::quiet_NaN());
  return row;
}

// M, twist, dx, dy and the centres of rotation of the state and of the step's increment.
void SeriesRow::append_motion(const StepData& d, std::vector<double>& row) {
  const ContactState& state = *d.state;
  max_twist_ = std::max(max_twist_, std::abs(state.motion.twist));
  double xc, yc, xs, ys;
  rotation_centre(state.motion, max_twist_, size_, xc, yc);
  rotation_centre(d.increment, max_twist_, size_, xs, ys);
  row.insert(row.end(), {state.M, state.motion.twist, state.motion.dx, state.motion.dy, xc, yc, xs, ys});
}

// The stick fraction of the contact and of each region: under a normal load that changes, over
// the contact at the step's load.
void SeriesRow::append_stick(const StepData& d, std::vector<double>& row) const {
  const ContactGrid& grid = sim_.grid();
  std::vector<double> stick_area(n_regions_, 0.0), region_area = grid.region_area;
  double stick_total = 0.0, total_area = total_area_;
  const Eigen::VectorXd& area = d.contact_area ? *d.contact_area : grid.area;
  if (d.contact_area) {
    total_area = area.sum();
    std::fill(region_area.begin(), region_area.end(), 0.0);
    for (int k = 0; k < grid.size(); ++k) region_area[grid.region[k]] += area[k];
  }
  for (int k = 0; k < grid.size(); ++k)
    if (!d.state->slip[k]) {
      stick_area[grid.region[k]] += area[k];
      stick_total += area[k];
    }
  row.push_back(stick_total / total_area);
  for (int r = 0; r < n_regions_; ++r) row.push_back(stick_area[r] / region_area[r]);
}

// Fx, Fy, P and (Hertz) the contact radius at the end of the step.
void SeriesRow::append_channels(const StepData& d, std::vector<double>& row) const {
  const SceneConfig& scene = sim_.scene();
  const auto& hertz = scene.contact.hertz;
  const double P = hertz || scene.history.varying_load ? d.target.side[side_normal] : sim_.grid().P.sum();
  row.insert(row.end(), {d.state->Fx, d.state->Fy, P});
  if (hertz) row.push_back(hertz_spheres(scene.body1, scene.body2, hertz->R1, hertz->R2, P).a);
}

}  // namespace torslip
