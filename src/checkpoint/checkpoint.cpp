// The /checkpoint group of a run file (torslip/checkpoint/checkpoint.hpp).
#include "torslip/checkpoint/checkpoint.hpp"

#include <hdf5.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "../output/hdf5_io.hpp"

namespace torslip {

namespace {

constexpr const char* kGroup = "checkpoint";
constexpr const char* kNew = "checkpoint_new";

// The scalars of a checkpoint, as attributes of its group.
void write_scalars(hid_t g, const Checkpoint& c, const std::string& path) {
  const auto u64 = [&](const char* name, std::size_t v) {
    h5::write_scalar_attribute<unsigned long long>(g, name, H5T_STD_U64LE, H5T_NATIVE_ULLONG, v, path);
  };
  const auto f64 = [&](const char* name, double v) {
    h5::write_scalar_attribute<double>(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, path);
  };
  u64("target", c.target);
  u64("step", c.step);
  u64("reached", c.reached);
  u64("has_normal", c.has_normal ? 1 : 0);
  u64("normal_solves", static_cast<std::size_t>(c.normal_solves));
  u64("last_jump", static_cast<std::size_t>(c.last_jump));
  u64("cycles_done", static_cast<std::size_t>(c.cycles_done));
  u64("cycles_stepped", static_cast<std::size_t>(c.cycles_stepped));
  u64("cycle_cut", c.cycle_cut ? 1 : 0);
  f64("load", c.load);
  f64("normal_approach", c.normal.approach);
  f64("normal_contact_area", c.normal.contact_area);
  f64("cycle_start_dissipation", c.cycle_start_dissipation);
  f64("dissipation", c.dissipation);
  f64("M", c.state.M);
  f64("Fx", c.state.Fx);
  f64("Fy", c.state.Fy);
  f64("twist", c.state.motion.twist);
  f64("dx", c.state.motion.dx);
  f64("dy", c.state.motion.dy);
}

void write_group(hid_t file, const Checkpoint& c, const std::string& path) {
  h5::Handle g = h5::check(H5Gcreate2(file, kNew, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, path,
                           "/checkpoint_new");
  const std::string at = std::string("/") + kNew;
  const ContactState& s = c.state;
  h5::write_vector_at(g.get(), at, "F", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.F.data(), s.F.size(), "N", path);
  h5::write_vector_at(g.get(), at, "s", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.s.data(), s.s.size(), "m", path);
  h5::write_vector_at(g.get(), at, "slip", H5T_STD_I32LE, H5T_NATIVE_INT, s.slip.data(), s.slip.size(), "",
                      path);
  h5::write_vector_at(g.get(), at, "P", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.P.data(), s.P.size(), "N", path);
  const auto vec = [&](const char* name, const Eigen::VectorXd& v, const char* units) {
    h5::write_vector_at(g.get(), at, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), v.size(), units,
                        path);
  };
  vec("normal_pressure", c.normal.pressure, "Pa");
  vec("normal_gap", c.normal.gap, "m");
  vec("wear_depth", c.wear_depth, "m");
  vec("wear_pending", c.wear_pending, "m");
  vec("wear_last_rate", c.wear_last_rate, "m");
  write_scalars(g.get(), c, path);
}

std::vector<double> read_doubles(hid_t g, const char* name, const std::string& path) {
  h5::Handle ds =
      h5::check(H5Dopen2(g, name, H5P_DEFAULT), H5Dclose, path, std::string("/checkpoint/") + name);
  h5::Handle space = h5::check(H5Dget_space(ds.get()), H5Sclose, path, name);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
  if (!v.empty())
    h5::check(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), path, name);
  return v;
}

template <typename T>
T read_attribute(hid_t g, const char* name, hid_t mem_type, const std::string& path) {
  h5::Handle a = h5::check(H5Aopen(g, name, H5P_DEFAULT), H5Aclose, path, std::string("/checkpoint@") + name);
  T v{};
  h5::check(H5Aread(a.get(), mem_type, &v), path, name);
  return v;
}

Eigen::VectorXd vector_of(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Checkpoint read_group(hid_t file, const char* name, const std::string& path) {
  h5::Handle g = h5::check(H5Gopen2(file, name, H5P_DEFAULT), H5Gclose, path, std::string("/") + name);
  Checkpoint c;
  c.target = read_attribute<unsigned long long>(g.get(), "target", H5T_NATIVE_ULLONG, path);
  c.step = read_attribute<unsigned long long>(g.get(), "step", H5T_NATIVE_ULLONG, path);
  c.dissipation = read_attribute<double>(g.get(), "dissipation", H5T_NATIVE_DOUBLE, path);
  const auto u64 = [&](const char* name) {
    return read_attribute<unsigned long long>(g.get(), name, H5T_NATIVE_ULLONG, path);
  };
  const auto f64 = [&](const char* name) {
    return read_attribute<double>(g.get(), name, H5T_NATIVE_DOUBLE, path);
  };
  c.reached = u64("reached");
  c.has_normal = u64("has_normal") != 0;
  c.normal_solves = static_cast<int>(u64("normal_solves"));
  c.last_jump = static_cast<long long>(u64("last_jump"));
  c.cycles_done = static_cast<long long>(u64("cycles_done"));
  c.cycles_stepped = static_cast<long long>(u64("cycles_stepped"));
  c.cycle_cut = u64("cycle_cut") != 0;
  c.load = f64("load");
  c.normal.approach = f64("normal_approach");
  c.normal.contact_area = f64("normal_contact_area");
  c.normal.converged = true;
  c.cycle_start_dissipation = f64("cycle_start_dissipation");
  c.normal.pressure = vector_of(read_doubles(g.get(), "normal_pressure", path));
  c.normal.gap = vector_of(read_doubles(g.get(), "normal_gap", path));
  c.wear_depth = vector_of(read_doubles(g.get(), "wear_depth", path));
  c.wear_pending = vector_of(read_doubles(g.get(), "wear_pending", path));
  c.wear_last_rate = vector_of(read_doubles(g.get(), "wear_last_rate", path));
  ContactState& s = c.state;
  s.M = read_attribute<double>(g.get(), "M", H5T_NATIVE_DOUBLE, path);
  s.Fx = read_attribute<double>(g.get(), "Fx", H5T_NATIVE_DOUBLE, path);
  s.Fy = read_attribute<double>(g.get(), "Fy", H5T_NATIVE_DOUBLE, path);
  s.motion.twist = read_attribute<double>(g.get(), "twist", H5T_NATIVE_DOUBLE, path);
  s.motion.dx = read_attribute<double>(g.get(), "dx", H5T_NATIVE_DOUBLE, path);
  s.motion.dy = read_attribute<double>(g.get(), "dy", H5T_NATIVE_DOUBLE, path);
  s.F = vector_of(read_doubles(g.get(), "F", path));
  s.s = vector_of(read_doubles(g.get(), "s", path));
  s.P = vector_of(read_doubles(g.get(), "P", path));
  const std::vector<double> slip = read_doubles(g.get(), "slip", path);
  s.slip.resize(static_cast<Eigen::Index>(slip.size()));
  for (std::size_t k = 0; k < slip.size(); ++k)
    s.slip[static_cast<Eigen::Index>(k)] = static_cast<int>(slip[k]);
  return c;
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  h5::Handle file = std::filesystem::exists(path)
                        ? h5::check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, path, "open")
                        : h5::check(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                                    path, "create");
  // A /checkpoint_new left by a write that was cut off is not a checkpoint: written again.
  if (H5Lexists(file.get(), kNew, H5P_DEFAULT) > 0)
    h5::check(H5Ldelete(file.get(), kNew, H5P_DEFAULT), path, kNew);
  write_group(file.get(), c, path);
  h5::check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "flush");
  // The switch: the old group unlinked and the new one renamed, two link operations on the
  // flushed file.
  if (H5Lexists(file.get(), kGroup, H5P_DEFAULT) > 0)
    h5::check(H5Ldelete(file.get(), kGroup, H5P_DEFAULT), path, kGroup);
  h5::check(H5Lmove(file.get(), kNew, file.get(), kGroup, H5P_DEFAULT, H5P_DEFAULT), path, "rename");
  h5::check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "flush");
  if (!file.reset()) h5::fail(path, "close");
}

std::optional<Checkpoint> read_checkpoint(const std::string& path) {
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw std::runtime_error("cannot read " + path + ": " + h5::error_text());
  h5::Handle file(id, H5Fclose);
  if (H5Lexists(file.get(), kGroup, H5P_DEFAULT) > 0) return read_group(file.get(), kGroup, path);
  // Killed between unlinking the old checkpoint and renaming the new one: the new one is whole (it
  // was flushed before the old one went). Killed while writing the first one: there is none.
  if (H5Lexists(file.get(), kNew, H5P_DEFAULT) <= 0) return std::nullopt;
  try {
    return read_group(file.get(), kNew, path);
  } catch (const std::runtime_error&) {
    return std::nullopt;
  }
}

}  // namespace torslip
