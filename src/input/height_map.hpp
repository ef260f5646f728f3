// The file of a height_map (docs/SCENE.md, "contact.profile"): CSV text, a NumPy .npy array or a
// 2-D dataset of an HDF5 file.
#pragma once
#include "torslip/input/scene.hpp"
#include "yaml_reader.hpp"

namespace torslip::input {

// A path that names an HDF5 file, by its extension (.h5, .hdf5).
bool is_hdf5_path(const std::string& path);

// Reads hm.path (relative to the scene's folder) into hm.heights, hm.nx, hm.ny: a .npy file (a 2-D
// little-endian float64 or float32 array z[iy, ix] in C or Fortran order) by its extension, else CSV
// (rows of numbers separated by commas, semicolons, tabs or blanks, every row as long as the
// first, # lines skipped). Refuses at `at` (key `key`) a file that cannot be read, at the file's
// own line and 1-based column a bad number or row; fewer than 2 × 2 heights or a height that is not finite.
void read_height_file(const Reader& r, const Node& at, const std::string& key, HeightMapConfig& hm);

// The dataset hm.dataset of the HDF5 file hm.path (2-D, rows along y, any numeric type): a file
// that cannot be opened is refused at `file_at` (key `file_key`), a dataset that is missing, not
// 2-D or not of numbers at `set_at` (`set_key`); then the checks of read_height_file.
void read_hdf5_height_file(const Reader& r, const Node& file_at, const std::string& file_key,
                           const Node& set_at, const std::string& set_key, HeightMapConfig& hm);

}  // namespace torslip::input
