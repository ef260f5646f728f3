// The /reference group (docs/OUTPUT.md, "The /reference group"): the closed form of the scene's
// contact, written into the run's file once the run has ended, along the steps the file holds.
// The sample points of the curves are those scripts/plot.py draws.
#include "torslip/output/reference_group.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "torslip/reference/scene_reference.hpp"

namespace torslip {
namespace {

// The moment-twist curve: 8 points per step, fewer (down to 1) beyond 1000 steps, where the
// closed form's cost (tens of microseconds a point) would grow past that of the run itself.
constexpr int curve_points_per_step = 8;
constexpr std::size_t curve_points_max = 8000;
constexpr int traction_radii = 600;  // r from 0 to a
constexpr int cycle_points = 200;    // per half of the dissipation curve

// One HDF5 identifier, closed with its H5?close when it goes out of scope.
struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  Id(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() {
    if (id >= 0) close(id);
  }
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  H5Eclear2(H5E_DEFAULT);
  throw std::runtime_error("cannot write " + path + ": " + what + " of /reference");
}

hid_t check(hid_t id, const std::string& path, const std::string& what) {
  if (id < 0) fail(path, what);
  return id;
}

void write_scalar(hid_t obj, const std::string& name, hid_t type, const void* value,
                  const std::string& path) {
  const Id space(check(H5Screate(H5S_SCALAR), path, name), H5Sclose);
  const Id attr(check(H5Acreate2(obj, name.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT), path, name),
                H5Aclose);
  if (H5Awrite(attr.id, type, value) < 0) fail(path, name);
}

void write_number(hid_t obj, const std::string& name, double value, const std::string& path) {
  write_scalar(obj, name, H5T_NATIVE_DOUBLE, &value, path);
}

void write_flag(hid_t obj, const std::string& name, bool value, const std::string& path) {
  const int v = value ? 1 : 0;
  write_scalar(obj, name, H5T_NATIVE_INT, &v, path);
}

void write_text(hid_t obj, const std::string& name, const std::string& value, const std::string& path) {
  const Id type(check(H5Tcopy(H5T_C_S1), path, name), H5Tclose);
  H5Tset_size(type.id, H5T_VARIABLE);
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  const char* text = value.c_str();
  write_scalar(obj, name, type.id, &text, path);
}

// A 1-D float64 dataset with its `units` string attribute.
void write_series(hid_t group, const std::string& name, const std::vector<double>& v, const char* units,
                  const std::string& path) {
  const hsize_t n = v.size();
  const Id space(check(H5Screate_simple(1, &n, nullptr), path, name), H5Sclose);
  const Id set(
      check(H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            path, name),
      H5Dclose);
  if (n > 0 && H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(path, name);
  write_text(set.id, "units", units, path);
}

// Steps the file holds: the length of /series/step (0 without it).
std::size_t recorded_steps(hid_t file) {
  if (H5Lexists(file, "/series", H5P_DEFAULT) <= 0 || H5Lexists(file, "/series/step", H5P_DEFAULT) <= 0)
    return 0;
  const Id set(H5Dopen2(file, "/series/step", H5P_DEFAULT), H5Dclose);
  if (set.id < 0) return 0;
  const Id space(H5Dget_space(set.id), H5Sclose);
  hsize_t dims[1] = {0};
  if (space.id < 0 || H5Sget_simple_extent_ndims(space.id) != 1) return 0;
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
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
  write_text(g, "name", ref.name, path);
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
  const Id cg(check(H5Gcreate2(g, "curve", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path, "curve"), H5Gclose);
  write_series(cg.id, "M", curve.M, "N*m", path);
  write_series(cg.id, "twist", curve.twist, "rad", path);
}

void write_cycle(hid_t g, const SceneReference& ref, const std::string& path) {
  const std::vector<double> c = cycle_stick_radii(ref.a);
  std::vector<double> amplitude, energy;
  for (double ci : c)
    amplitude.push_back(ref.moment_at_stick_radius(ci)), energy.push_back(ref.cycle_dissipation(ci));
  const Id yg(check(H5Gcreate2(g, "cycle", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path, "cycle"), H5Gclose);
  write_series(yg.id, "stick_radius", c, "m", path);
  write_series(yg.id, "amplitude", amplitude, "N*m", path);
  write_series(yg.id, "dissipation", energy, "J", path);
}

void write_traction(hid_t g, const SceneReference& ref, Control control, const std::vector<double>& values,
                    const std::string& path) {
  const std::vector<double> r = linspace(0.0, ref.a, traction_radii);
  std::vector<double> bound;
  for (double ri : r) bound.push_back(ref.f * ref.pressure(ri));
  const Id tg(check(H5Gcreate2(g, "traction", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path, "traction"),
              H5Gclose);
  write_series(tg.id, "r", r, "m", path);
  write_series(tg.id, "tau", reference_traction(ref, control, values, r), "Pa", path);
  write_series(tg.id, "friction_bound", bound, "Pa", path);
}

}  // namespace

void write_reference_group(const std::string& path, const SceneConfig& scene,
                           const std::vector<Target>& targets) {
  const std::optional<SceneReference> ref = contact_reference(scene);
  if (!ref || !usable(*ref)) return;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Id file(check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), path, "opening the file"), H5Fclose);
  const std::size_t n = std::min(recorded_steps(file.id), targets.size());
  std::vector<double> values;
  for (std::size_t i = 0; i < n; ++i) values.push_back(targets[i].value);
  const Control control = scene.history.control;
  const ReferencePath steps = reference_path(*ref, control, values);
  const Id g(
      check(H5Gcreate2(file.id, "/reference", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path, "the group"),
      H5Gclose);
  write_attributes(g.id, *ref, steps, path);
  write_series(g.id, "M", steps.M, "N*m", path);
  write_series(g.id, "twist", steps.twist, "rad", path);
  write_series(g.id, "stick_radius", steps.stick_radius, "m", path);
  write_curve(g.id, *ref, control, values, path);
  // Each costs tens of milliseconds: only where the run has cycles or a traction field to set it beside.
  if (steps.reversed) write_cycle(g.id, *ref, path);
  if (scene.output.traction && !values.empty()) write_traction(g.id, *ref, control, values, path);
}

}  // namespace torslip
