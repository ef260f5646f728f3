// The file of a height_map (docs/SCENE.md, "contact.profile"): CSV text or a NumPy .npy array.
#pragma once
#include "torslip/input/scene.hpp"
#include "yaml_reader.hpp"

namespace torslip::input {

// Reads hm.path (relative to the scene's folder) into hm.heights, hm.nx, hm.ny: a .npy file (a 2-D
// little-endian float64 or float32 array in C order, rows along y) by its extension, else CSV
// (rows of numbers separated by commas, semicolons, tabs or blanks, every row as long as the
// first, # lines skipped). Refuses at `at` (key `key`) a file that cannot be read, at the file's
// own line a bad number or row; fewer than 2 × 2 heights or a height that is not finite.
void read_height_file(const Reader& r, const Node& at, const std::string& key, HeightMapConfig& hm);

}  // namespace torslip::input
