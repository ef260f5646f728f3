// The history file a `file` segment names (docs/SCENE.md, "History files").
#pragma once
#include <string>
#include <vector>

#include "torslip/input/scene.hpp"
#include "yaml_reader.hpp"

namespace torslip::input {

// A column of a history file, as the scene chooses it: by its header's name, or by its 1-based
// index; neither given means the default (below).
struct ColumnChoice {
  std::string name;
  int index = 0;    // 1-based; 0 when chosen by name or not chosen
  Node node;        // where the choice is written, for messages
  std::string key;  // its key path
  bool given() const { return index > 0 || !name.empty(); }
};

// What a history file holds for the run: the chosen column's values (one step each) and, where a
// time column is chosen, its times (s), with the header's names of both ("" without a header).
struct HistoryRecord {
  std::vector<double> values, times;
  std::string value_column, time_column;
};

// Reads a history file: one number per line, or a table of columns separated by commas,
// semicolons, tabs or blanks, with or without a header row (a first row that is not all numbers).
// Blank lines and lines starting with # are skipped. The value column is `value`'s choice, else
// the header's column named `value`, else the only column. `written` is the path as the scene
// gives it; a relative one resolves against the scene's folder. A file that cannot be read is
// refused at `path_node` (key `key`), a column that is not there at its choice, a bad line at
// FILE:LINE:COLUMN of the history file itself; times must not decrease.
HistoryRecord read_history_file(const Reader& r, const Node& path_node, const std::string& key,
                                const std::string& written, const ColumnChoice& value,
                                const ColumnChoice& time);

// The body of a `file` segment ({path, column, time}) at key path `bp` into `s`: its values, times
// and the names of their columns.
void read_file_segment(const Reader& r, const Node& body, const std::string& bp, SegmentConfig& s);

}  // namespace torslip::input
