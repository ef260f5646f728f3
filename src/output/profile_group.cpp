// The /profile group of a run's file (torslip/output/profile_group.hpp).
#include "torslip/output/profile_group.hpp"

#include <hdf5.h>

#include <utility>

#include "output/hdf5_io.hpp"

namespace torslip {
namespace {

using h5::check;
using h5::Handle;

// /profile/bodyN/roughness: ny × nx (row iy, column ix), m, with the lattice and the spectrum asked.
void write_roughness(hid_t profile, const BodyShapeConfig& body, int number, const WindowLattice& L,
                     const std::string& path) {
  const std::string name = "body" + std::to_string(number), what = "/profile/" + name + "/roughness";
  const Eigen::VectorXd z = body_roughness(body, L);
  const Handle g = check(H5Gcreate2(profile, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                         path, "group /profile/" + name);
  const hsize_t dims[2] = {static_cast<hsize_t>(L.ny), static_cast<hsize_t>(L.nx)};
  const Handle space = check(H5Screate_simple(2, dims, nullptr), H5Sclose, path, what);
  const Handle set = check(
      H5Dcreate2(g.get(), "roughness", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, path, what);
  check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, z.data()), path, what);
  h5::write_string_attribute(set.get(), "units", "m", path);
  const RoughSurfaceSpec& s = *body.rough;
  const std::pair<const char*, double> numbers[] = {{"h", L.h},
                                                    {"x0", L.x0},
                                                    {"y0", L.y0},
                                                    {"rms", s.rms},
                                                    {"hurst", s.hurst},
                                                    {"long_wavelength", s.long_wavelength},
                                                    {"short_wavelength", s.short_wavelength}};
  for (const auto& [key, value] : numbers)
    h5::write_scalar_attribute(set.get(), key, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value, path);
  h5::write_scalar_attribute(set.get(), "seed", H5T_STD_U64LE, H5T_NATIVE_UINT64, s.seed, path);
  h5::write_scalar_attribute(set.get(), "rolloff", H5T_STD_I64LE, H5T_NATIVE_LLONG,
                             static_cast<long long>(s.rolloff), path);
}

}  // namespace

void write_profile_group(const std::string& path, const ProfileConfig& profile,
                         const WindowLattice& lattice) {
  if (!profile.body1.rough && !profile.body2.rough) return;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Handle file =
      check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, path, "opening the file");
  if (H5Lexists(file.get(), "/profile", H5P_DEFAULT) > 0)
    check(H5Ldelete(file.get(), "/profile", H5P_DEFAULT), path, "replacing /profile");
  const Handle g = check(H5Gcreate2(file.get(), "/profile", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                         path, "group /profile");
  if (profile.body1.rough) write_roughness(g.get(), profile.body1, 1, lattice, path);
  if (profile.body2.rough) write_roughness(g.get(), profile.body2, 2, lattice, path);
}

}  // namespace torslip
