// The study's command-line values, checked before anything runs: every error names the option.
#include <algorithm>
#include <cctype>
#include <sstream>

#include "common.hpp"

namespace torslip {

namespace {

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!trimmed(item).empty()) out.push_back(trimmed(item));
  return out;
}

// A whole number written in decimal digits only, if `s` is one that fits in an int.
std::optional<int> whole_number(const std::string& s) {
  if (s.empty() || s.size() > 9 ||
      !std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }))
    return std::nullopt;
  return std::stoi(s);
}

void check_grid(int n, const std::string& text) {
  if (n < 2)
    throw StudyOptionError("option --grids: '" + text +
                           "' is not a grid size (a whole number of at least 2)");
  if (n > max_grid_n)
    throw StudyOptionError("option --grids: '" + text + "' is not a grid size (at most " +
                           std::to_string(max_grid_n) + " elements or rings across)");
}

template <typename T>
void check_unique(const std::vector<T>& values, const std::string& option) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::find(values.begin(), values.begin() + i, values[i]) != values.begin() + i) {
      std::ostringstream m;
      m << "option " << option << ": " << values[i] << " is given twice";
      throw StudyOptionError(m.str());
    }
}

}  // namespace

std::vector<int> parse_study_grids(const std::string& text) {
  std::vector<int> grids;
  for (const std::string& item : split(text)) {
    const std::optional<int> n = whole_number(item);
    if (!n)
      throw StudyOptionError("option --grids: '" + item +
                             "' is not a grid size (a whole number of at least 2)");
    check_grid(*n, item);
    grids.push_back(*n);
  }
  if (grids.empty()) throw StudyOptionError("option --grids: no grid size given ('" + text + "')");
  check_unique(grids, "--grids");
  return grids;
}

std::vector<std::string> parse_study_solvers(const std::string& text) {
  std::vector<std::string> solvers = split(text);
  if (solvers.empty()) throw StudyOptionError("option --solvers: no solver given ('" + text + "')");
  for (const std::string& s : solvers) study::method_of(s);
  check_unique(solvers, "--solvers");
  return solvers;
}

int parse_study_repeat(const std::string& text) {
  const std::optional<int> n = whole_number(trimmed(text));
  if (!n || *n < 1)
    throw StudyOptionError("option --repeat: '" + text +
                           "' is not a number of runs (a whole number of at least 1)");
  return *n;
}

void check_study_options(const StudyOptions& opt) {
  if (opt.grids.empty()) throw StudyOptionError("option --grids: no grid size given");
  for (int n : opt.grids) check_grid(n, std::to_string(n));
  check_unique(opt.grids, "--grids");
  if (opt.solvers.empty()) throw StudyOptionError("option --solvers: no solver given");
  for (const std::string& s : opt.solvers) study::method_of(s);
  check_unique(opt.solvers, "--solvers");
  if (opt.repeat < 1)
    throw StudyOptionError("option --repeat: '" + std::to_string(opt.repeat) +
                           "' is not a number of runs (a whole number of at least 1)");
}

}  // namespace torslip
