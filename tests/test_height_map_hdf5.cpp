// height_map from an HDF5 file: a 2-D dataset of heights gives the same contact as the shape it
// samples, and a missing file, dataset or key, or a dataset of the wrong rank, is refused at its key.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <vector>

#include "config_fixture.hpp"
#include "torslip/normal/profile_contact.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

const std::string kProfileScene = fixture_text("profile_every_shape.yaml");
const std::string kBody1 = "{ellipsoid: {Rx: 0.02, Ry: 0.05, angle: 0.3}}";

// Writes `values` as the dataset `name` of shape dims (rank = dims.size()) into a new file.
void write_h5(const fs::path& path, const std::string& name, const std::vector<hsize_t>& dims,
              const std::vector<float>& values) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t links = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(links, 1);  // "/surface/heights" makes /surface
  const hid_t set = H5Dcreate2(file, name.c_str(), H5T_IEEE_F32LE, space, links, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(set, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(set);
  H5Pclose(links);
  H5Sclose(space);
  H5Fclose(file);
}

}  // namespace

TEST_F(Config, HdfHeightMapOfASphereGivesTheSphere) {
  // The sphere R = 0.1 m as heights −r²/(2R), float32, on a grid of a quarter of the lattice's
  // spacing: bilinear interpolation and float32 rounding (relative 6e-8 of heights up to
  // 2e-5 m) move the gap far below the approach a²/R, so the contact is the sphere's to 1e-3.
  const int n = 161;
  const double spacing = 2.5e-5;
  std::vector<float> z;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i - 0.5 * (n - 1)) * spacing, y = (j - 0.5 * (n - 1)) * spacing;
      z.push_back(static_cast<float>(-(x * x + y * y) / 0.2));
    }
  write_h5(dir_ / "sphere.h5", "/surface/heights", {hsize_t(n), hsize_t(n)}, z);
  const std::string base = replaced(replaced(kProfileScene, "[0.004, 0.003]", "[0.003, 0.003]"),
                                    "grid: {n: 40}", "grid: {h: 1.0e-4}");
  const ProfileContact shape = profile_contact(parse(replaced(base, kBody1, "{sphere: {R: 0.1}}")));
  const ProfileContact map = profile_contact(parse(
      replaced(base, kBody1,
               "{flat: {}, height_map: {file: sphere.h5, dataset: /surface/heights, spacing: 2.5e-5}}")));
  EXPECT_EQ(map.grid.size(), shape.grid.size());
  EXPECT_NEAR(map.normal.approach, shape.normal.approach, 1e-3 * shape.normal.approach);
  EXPECT_NEAR(map.normal.pressure.maxCoeff(), shape.normal.pressure.maxCoeff(),
              1e-3 * shape.normal.pressure.maxCoeff());
}

// "scene.yaml:7:C", C the column where `value` starts on line 7 (body1's line in the fixture).
std::string where_on_line_7(const std::string& text, const std::string& value) {
  std::size_t start = 0;
  for (int line = 1; line < 7; ++line) start = text.find('\n', start) + 1;
  return "scene.yaml:7:" + std::to_string(text.find(value, start) - start + 1);
}

TEST_F(Config, HdfHeightMapErrorsNameTheirKey) {
  write_h5(dir_ / "line.h5", "/z", {hsize_t(5)}, {0, 1, 2, 3, 4});
  write("plain.csv", "0 1\n2 3\n");
  const std::string key = "contact.profile.body1.height_map";
  struct Case {
    std::string map, value, key, words;
  };
  const Case cases[] = {
      {"{file: line.h5, dataset: /z, spacing: 1e-5}", "/z", key + ".dataset", "must be two-dimensional"},
      {"{file: line.h5, dataset: /heights, spacing: 1e-5}", "/heights", key + ".dataset",
       "has no dataset '/heights'"},
      {"{file: missing.h5, dataset: /z, spacing: 1e-5}", "missing.h5", key + ".file",
       "cannot open the height map"},
      {"{file: line.h5, spacing: 1e-5}", "{file", key, "needs `dataset`"},
      {"{file: plain.csv, dataset: /z, spacing: 1e-5}", "/z", key + ".dataset", "for an HDF5 file"},
  };
  for (const Case& c : cases) {
    const std::string text = replaced(kProfileScene, kBody1, "{flat: {}, height_map: " + c.map + "}");
    expect_error(text, where_on_line_7(text, c.value), c.key, c.words);
  }
}
