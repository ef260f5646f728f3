// The cycle table's energy against the run's dissipation (torslip/analysis/cycle_balance.hpp).
#include "torslip/analysis/cycle_balance.hpp"

#include <cmath>
#include <stdexcept>

#include "torslip/analysis/run_cycles.hpp"
#include "torslip/output/run_file.hpp"

namespace torslip {

double CycleEnergyBalance::relative_difference() const {
  if (run_dissipation == 0.0) return table_energy == 0.0 ? 0.0 : HUGE_VAL;
  return difference() / std::abs(run_dissipation);
}

CycleEnergyBalance cycle_energy_balance(const std::string& run_path) {
  const auto table = read_cycles_group(run_path);
  const auto count = table.find("count"), per_cycle = table.find("energy_per_cycle");
  if (count == table.end() || per_cycle == table.end())
    throw std::runtime_error(run_path + ": no /cycles group with count and energy_per_cycle");
  CycleEnergyBalance b;
  b.rows = count->second.size();
  for (std::size_t i = 0; i < b.rows; ++i) b.table_energy += count->second[i] * per_cycle->second[i];
  const RunFile run = read_run_file(run_path);
  const auto d = run.series.find("dissipation");
  if (d == run.series.end()) throw std::runtime_error(run_path + ": no /series/dissipation");
  b.run_dissipation = d->second.empty() ? 0.0 : d->second.back();
  return b;
}

CycleEnergyBalance cycle_energy_balance(const std::vector<CycleRow>& rows, const LoopSeries& series) {
  CycleEnergyBalance b;
  b.rows = rows.size();
  for (const CycleRow& r : rows) b.table_energy += r.energy;  // a row's energy is count x per cycle
  b.run_dissipation = series.size() == 0 ? 0.0 : series.dissipation.back() - series.dissipation.front();
  return b;
}

}  // namespace torslip
