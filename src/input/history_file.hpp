// The history file a `file` segment names (docs/SCENE.md, "History files").
#pragma once
#include <string>
#include <vector>

#include "yaml_reader.hpp"

namespace torslip::input {

// The values of a history file: one number per line (blank lines and lines starting with #
// skipped), or a CSV whose header row names a column `value`. `written` is the path as the scene
// gives it; a relative one resolves against the scene's folder. A file that cannot be read is
// refused at `path_node` (key `key`); a bad line at FILE:LINE:COLUMN of the history file itself.
std::vector<double> read_history_file(const Reader& r, const Node& path_node, const std::string& key,
                                      const std::string& written);

}  // namespace torslip::input
