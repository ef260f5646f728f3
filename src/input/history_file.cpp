// History files: plain (one number per line) or CSV with a `value` column (history_file.hpp).
#include "history_file.hpp"

#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>

namespace torslip::input {

namespace {

namespace fs = std::filesystem;

// A bad line of the history file, at its own FILE:LINE:COLUMN.
[[noreturn]] void bad_line(const std::string& name, int line, int column, const std::string& what) {
  throw InputError(Mark{name, line, column}, "value", what);
}

std::string_view unquoted(std::string_view field) {
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
    field = field.substr(1, field.size() - 2);
  return field;
}

// The file, checked to be a regular file that opens.
std::ifstream open_history_file(const Reader& r, const Node& path_node, const std::string& key,
                                const fs::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    r.fail(path_node, key,
           fs::exists(file, ec) ? "the history file '" + name + "' is not a regular file"
                                : "the history file '" + name + "' does not exist");
  }
  std::ifstream in(file);
  if (!in) r.fail(path_node, key, "cannot read the history file '" + name + "'");
  return in;
}

// The index of the column named `value` in a CSV header row, if it has one.
std::optional<std::size_t> value_column_of(const std::string& header) {
  std::size_t column = 0, start = 0;
  while (true) {
    const std::size_t comma = header.find(',', start);
    const std::string_view field = unquoted(trim(std::string_view(header).substr(
        start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (field == "value") return column;
    if (comma == std::string::npos) return std::nullopt;
    start = comma + 1;
    ++column;
  }
}

// The number in the `value` field of a CSV row.
double csv_value(const std::string& name, const std::string& line, int lineno, int first_column,
                 std::size_t value_column) {
  std::size_t start = 0;
  for (std::size_t c = 0; c < value_column; ++c) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string::npos) {
      bad_line(name, lineno, first_column,
               "the row has " + std::to_string(c + 1) + " column(s); 'value' is column " +
                   std::to_string(value_column + 1));
    }
    start = comma + 1;
  }
  const std::size_t comma = line.find(',', start);
  const std::string_view raw =
      std::string_view(line).substr(start, comma == std::string::npos ? std::string::npos : comma - start);
  const std::string_view trimmed = trim(raw);
  const int column = static_cast<int>(start + (raw.empty() ? 0 : trimmed.data() - raw.data())) + 1;
  const std::string_view field = unquoted(trimmed);
  const auto v = parse_number(field);
  if (!v) bad_line(name, lineno, column, "expected a number, got '" + std::string(field) + "'");
  return *v;
}

}  // namespace

std::vector<double> read_history_file(const Reader& r, const Node& path_node, const std::string& key,
                                      const std::string& written) {
  fs::path file = written;
  if (file.is_relative()) file = (r.base_dir() / file).lexically_normal();
  const std::string name = file.string();
  std::ifstream in = open_history_file(r, path_node, key, file);

  std::vector<double> values;
  // The first line with content decides: a number makes the file plain, else it is the CSV header.
  enum class Format { unknown, plain, csv } format = Format::unknown;
  std::size_t value_column = 0;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    const int first_column = static_cast<int>(content.data() - line.data()) + 1;
    if (format == Format::unknown && !parse_number(content)) {
      const auto column = value_column_of(line);
      if (!column) {
        bad_line(name, lineno, first_column,
                 "expected a number, or a CSV header with a column named 'value'; got '" +
                     std::string(content) + "'");
      }
      value_column = *column;
      format = Format::csv;
      continue;
    }
    if (format == Format::unknown) format = Format::plain;
    if (format == Format::plain) {
      const auto v = parse_number(content);
      if (!v)
        bad_line(name, lineno, first_column,
                 "expected one number per line, got '" + std::string(content) + "'");
      values.push_back(*v);
    } else {
      values.push_back(csv_value(name, line, lineno, first_column, value_column));
    }
  }
  if (in.bad()) r.fail(path_node, key, "error while reading the history file '" + name + "'");
  if (values.empty()) r.fail(path_node, key, "the history file '" + name + "' holds no values");
  return values;
}

}  // namespace torslip::input
