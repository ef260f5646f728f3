// The /reference group (docs/OUTPUT.md, "The /reference group"): the closed form of the scene's
// contact, written into the run's file once the run has ended, along the steps the file holds.
// The sample points of the curves are those scripts/plot.py draws.
#include "torslip/output/reference_group.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "output/hdf5_io.hpp"
#include "torslip/reference/scene_reference.hpp"

namespace torslip {
namespace {

// The moment-twist curve: 8 points per step, fewer (down to 1) beyond 1000 steps, where the
// closed form's cost (tens of microseconds a point) would grow past that of the run itself.
constexpr int curve_points_per_step = 8;
constexpr std::size_t curve_points_max = 8000;
constexpr int traction_radii = 600;  // r from 0 to a
constexpr int cycle_points = 200;    // per half of the dissipation curve

using h5::check;
using h5::Handle;

void write_number(hid_t obj, const std::string& name, double value, const std::string& path) {
  h5::write_scalar_attribute(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value, path);
}

void write_flag(hid_t obj, const std::string& name, bool value, const std::string& path) {
  h5::write_scalar_attribute(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, value ? 1 : 0, path);
}

// A 1-D float64 dataset of the group at group_path, with its `units` string attribute.
void write_series(hid_t group, const std::string& group_path, const std::string& name,
                  const std::vector<double>& v, const char* units, const std::string& path) {
  h5::write_vector_at(group, group_path, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), v.size(), units,
                      path);
}

Handle make_group(hid_t parent, const char* name, const std::string& path) {
  return check(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, path,
               std::string("group ") + name + " of /reference");
}

// Steps the file holds: the length of /series/step (0 without it).
std::size_t recorded_steps(hid_t file) {
  if (H5Lexists(file, "/series", H5P_DEFAULT) <= 0 || H5Lexists(file, "/series/step", H5P_DEFAULT) <= 0)
    return 0;
  const Handle set(H5Dopen2(file, "/series/step", H5P_DEFAULT), H5Dclose);
  if (set.get() < 0) return 0;
  const Handle space(H5Dget_space(set.get()), H5Sclose);
  hsize_t dims[1] = {0};
  if (space.get() < 0 || H5Sget_simple_extent_ndims(space.get()) != 1) return 0;
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  return static_cast<std::size_t>(dims[0]);
}

// n points from lo to hi, the last exactly hi (numpy.linspace).
std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v(n);
  const double step = (hi - lo) / (n - 1);
  for (int i = 0; i < n; ++i) v[i] = i * step + lo;
  v[n - 1] = hi;
  return v;
}

// The history from the unloaded state with each step cut in equal pieces.
std::vector<double> refined(const std::vector<double>& values) {
  const int pieces = static_cast<int>(std::clamp<std::size_t>(
      curve_points_max / std::max<std::size_t>(values.size(), 1), 1, curve_points_per_step));
  std::vector<double> out = {0.0};
  double last = 0.0;
  for (double x : values) {
    for (int k = 1; k <= pieces; ++k)
      out.push_back(k == pieces ? x : last + (x - last) * (double(k) / pieces));
    last = x;
  }
  return out;
}

// Stick radii over a: geometric towards c = a (small amplitudes, log axes), then even to 0.
std::vector<double> cycle_stick_radii(double a) {
  std::vector<double> c;
  const double l0 = std::log10(1e-6), l1 = std::log10(0.5);
  const std::vector<double> e = linspace(l0, l1, cycle_points);
  for (int i = 0; i < cycle_points; ++i)
    c.push_back(a * (1.0 - (i == 0 ? 1e-6 : i == cycle_points - 1 ? 0.5 : std::pow(10.0, e[i]))));
  const std::vector<double> even = linspace(0.5, 0.0, cycle_points);
  for (int i = 1; i < cycle_points; ++i) c.push_back(a * even[i]);
  return c;
}

bool usable(const SceneReference& r) {
  for (double v : {r.a, r.P, r.f, r.p0, r.E_star, r.G_pair, r.max_moment, r.f * r.p0 / r.G_pair})
    if (!std::isfinite(v) || !(v > 0.0)) return false;
  return true;
}

void write_attributes(hid_t g, const SceneReference& ref, const ReferencePath& steps,
                      const std::string& path) {
  h5::write_string_attribute(g, "name", ref.name, path);
  write_flag(g, "hertz", ref.hertz, path);
  write_number(g, "a", ref.a, path);
  write_number(g, "p0", ref.p0, path);
  write_number(g, "P", ref.P, path);
  write_number(g, "f", ref.f, path);
  write_number(g, "E_star", ref.E_star, path);
  write_number(g, "G_pair", ref.G_pair, path);
  write_number(g, "max_moment", ref.max_moment, path);
  write_number(g, "x0", ref.centre.x(), path);
  write_number(g, "y0", ref.centre.y(), path);
  write_flag(g, "reversed", steps.reversed, path);
}

void write_curve(hid_t g, const SceneReference& ref, Control control, const std::vector<double>& values,
                 const std::string& path) {
  const ReferencePath curve = reference_path(ref, control, refined(values));
  const Handle cg = make_group(g, "curve", path);
  write_series(cg.get(), "/reference/curve", "M", curve.M, "N*m", path);
  write_series(cg.get(), "/reference/curve", "twist", curve.twist, "rad", path);
}

void write_cycle(hid_t g, const SceneReference& ref, const std::string& path) {
  const std::vector<double> c = cycle_stick_radii(ref.a);
  std::vector<double> amplitude, energy;
  for (double ci : c)
    amplitude.push_back(ref.moment_at_stick_radius(ci)), energy.push_back(ref.cycle_dissipation(ci));
  const Handle yg = make_group(g, "cycle", path);
  write_series(yg.get(), "/reference/cycle", "stick_radius", c, "m", path);
  write_series(yg.get(), "/reference/cycle", "amplitude", amplitude, "N*m", path);
  write_series(yg.get(), "/reference/cycle", "dissipation", energy, "J", path);
}

void write_traction(hid_t g, const SceneReference& ref, Control control, const std::vector<double>& values,
                    const std::string& path) {
  const std::vector<double> r = linspace(0.0, ref.a, traction_radii);
  std::vector<double> bound;
  for (double ri : r) bound.push_back(ref.f * ref.pressure(ri));
  const Handle tg = make_group(g, "traction", path);
  write_series(tg.get(), "/reference/traction", "r", r, "m", path);
  write_series(tg.get(), "/reference/traction", "tau", reference_traction(ref, control, values, r), "Pa",
               path);
  write_series(tg.get(), "/reference/traction", "friction_bound", bound, "Pa", path);
}

}  // namespace

void write_reference_group(const std::string& path, const SceneConfig& scene,
                           const std::vector<Target>& targets) {
  const std::optional<SceneReference> ref = contact_reference(scene);
  if (!ref || !usable(*ref)) return;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Handle file =
      check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, path, "opening the file");
  const std::size_t n = std::min(recorded_steps(file.get()), targets.size());
  std::vector<double> values;
  for (std::size_t i = 0; i < n; ++i) values.push_back(targets[i].value);
  const Control control = scene.history.control;
  const ReferencePath steps = reference_path(*ref, control, values);
  const Handle g = check(H5Gcreate2(file.get(), "/reference", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         H5Gclose, path, "group /reference");
  write_attributes(g.get(), *ref, steps, path);
  write_series(g.get(), "/reference", "M", steps.M, "N*m", path);
  write_series(g.get(), "/reference", "twist", steps.twist, "rad", path);
  write_series(g.get(), "/reference", "stick_radius", steps.stick_radius, "m", path);
  write_curve(g.get(), *ref, control, values, path);
  // Each costs tens of milliseconds: only where the run has cycles or a traction field to set it beside.
  if (steps.reversed) write_cycle(g.get(), *ref, path);
  if (scene.output.traction && !values.empty()) write_traction(g.get(), *ref, control, values, path);
}

}  // namespace torslip
