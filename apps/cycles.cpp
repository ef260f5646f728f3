#include "cycles.hpp"

#include <array>
#include <sstream>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <stdexcept>

#include "torslip/analysis/cycles.hpp"
#include "torslip/analysis/run_cycles.hpp"

namespace torslip {
namespace {

using Table = std::map<std::string, std::vector<double>>;

std::string default_csv_path(const std::string& run_path) {
  std::filesystem::path p(run_path);
  return (p.parent_path() / (p.stem().string() + "_cycles.csv")).string();
}

// The table's columns in the documented order (those the file has), the channel as its name.
void write_table(const Table& table, std::ostream& out) {
  std::vector<std::string> names;
  for (const std::string& n : cycle_columns())
    if (table.count(n)) names.push_back(n);
  const std::size_t rows = names.empty() ? 0 : table.at(names.front()).size();
  for (std::size_t c = 0; c < names.size(); ++c) out << (c ? "," : "") << names[c];
  out << '\n' << std::setprecision(17);
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t c = 0; c < names.size(); ++c) {
      const double v = table.at(names[c])[i];
      out << (c ? "," : "");
      if (names[c] == "channel")
        out << cycle_channel_name(static_cast<int>(v));
      else
        out << v;
    }
    out << '\n';
  }
}

// "12 ranges in torsion (4 full cycles, 8 half cycles, 199 jumped cycles)", per channel.
std::string counts(const Table& table) {
  const std::vector<double>& count = table.at("count");
  const auto column = [&](const char* name) { return table.count(name) ? &table.at(name) : nullptr; };
  const std::vector<double>* channel = column("channel");
  const std::vector<double>* jumped = column("jumped");
  std::map<int, std::array<double, 4>> per;  // ranges, full, half, jumped cycles
  for (std::size_t i = 0; i < count.size(); ++i) {
    auto& n = per[channel ? static_cast<int>((*channel)[i]) : channel_torsion];
    n[0] += 1;
    if (jumped && (*jumped)[i] == 1.0)
      n[3] += count[i];
    else
      n[count[i] == 1.0 ? 1 : 2] += 1;
  }
  std::ostringstream out;
  for (const auto& [c, n] : per)
    out << (out.tellp() > 0 ? "; " : "") << n[0] << " ranges in " << cycle_channel_name(c) << " (" << n[1]
        << " full cycles, " << n[2] << " half cycles"
        << (n[3] > 0 ? ", " + std::to_string(long(n[3])) + " jumped cycles" : "") << ")";
  return per.empty() ? "no ranges" : out.str();
}

}  // namespace

int run_cycles(const CyclesOptions& options, std::ostream& log, std::ostream& err) {
  Table table;
  try {
    table = read_cycles_group(options.run_path);
    if (!table.count("count"))
      throw std::runtime_error(options.run_path +
                               ": no /cycles group (a run writes it when it ends; run the scene again)");
  } catch (const std::exception& e) {
    err << "torslip cycles: " << e.what() << '\n';
    return 1;
  }
  const std::string csv = options.csv_path.empty() ? default_csv_path(options.run_path) : options.csv_path;
  std::ofstream out(csv);
  if (out) write_table(table, out);
  if (!out) {
    err << "torslip cycles: cannot write " << csv << '\n';
    return 1;
  }
  log << "torslip cycles: " << counts(table) << " from " << options.run_path << "; wrote " << csv << '\n';
  return 0;
}

}  // namespace torslip
