// The /reference group (docs/OUTPUT.md, "The /reference group"): the closed form of the scene's
// contact, written into the run's file once the run has ended, along the steps the file holds.
// The numbers come from torslip/reference/reference_curves.hpp; this file only writes them.
#include "torslip/output/reference_group.hpp"

#include <hdf5.h>

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "output/hdf5_io.hpp"
#include "torslip/reference/reference_curves.hpp"

namespace torslip {
namespace {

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

void write_group(hid_t g, const std::string& name, const std::string& path,
                 const std::vector<std::pair<const char*, const std::vector<double>*>>& columns,
                 const std::vector<const char*>& units) {
  const Handle sub = make_group(g, name.c_str(), path);
  for (std::size_t i = 0; i < columns.size(); ++i)
    write_series(sub.get(), "/reference/" + name, columns[i].first, *columns[i].second, units[i], path);
}

}  // namespace

void write_reference_group(const std::string& path, const SceneConfig& scene,
                           const std::vector<Target>& targets) {
  const std::optional<SceneReference> ref = usable_reference(scene);
  if (!ref) return;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Handle file =
      check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, path, "opening the file");
  const std::size_t n = std::min(recorded_steps(file.get()), targets.size());
  std::vector<double> values;
  for (std::size_t i = 0; i < n; ++i) values.push_back(targets[i].value);
  const ReferenceCurves r = reference_curves(*ref, scene.history.control, values, scene.output.traction);
  const Handle g = check(H5Gcreate2(file.get(), "/reference", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         H5Gclose, path, "group /reference");
  write_attributes(g.get(), *ref, r.steps, path);
  write_series(g.get(), "/reference", "M", r.steps.M, "N*m", path);
  write_series(g.get(), "/reference", "twist", r.steps.twist, "rad", path);
  write_series(g.get(), "/reference", "stick_radius", r.steps.stick_radius, "m", path);
  write_group(g.get(), "curve", path, {{"M", &r.curve.M}, {"twist", &r.curve.twist}}, {"N*m", "rad"});
  if (!r.cycle_stick_radius.empty())
    write_group(g.get(), "cycle", path,
                {{"stick_radius", &r.cycle_stick_radius},
                 {"amplitude", &r.cycle_amplitude},
                 {"dissipation", &r.cycle_dissipation}},
                {"m", "N*m", "J"});
  if (!r.traction_r.empty())
    write_group(g.get(), "traction", path,
                {{"r", &r.traction_r}, {"tau", &r.traction_tau}, {"friction_bound", &r.friction_bound}},
                {"m", "Pa", "Pa"});
}

}  // namespace torslip
