// The bench's recording table: what one step's append to the HDF5 file costs, flush included
// (the files are flushed after every step so that a stopped run keeps every finished step).
#include <filesystem>
#include <iomanip>

#include "tables.hpp"
#include "torslip/output/recorders.hpp"

namespace torslip::bench {

void recording_table(const BenchOptions& o, std::ostream& out) {
  const ContactGrid g = bench_circle_grid(1000);
  std::vector<Column> cols;
  for (const char* c : {"step", "segment", "M", "twist", "dx", "dy", "xc", "yc", "stick_fraction",
                        "dissipation", "iterations", "residual", "wall_time"})
    cols.push_back({c, false, ""});
  const std::vector<double> row(cols.size(), 1.0);
  const Eigen::VectorXd traction = Eigen::VectorXd::Ones(2 * g.size());
  const Eigen::VectorXi state = Eigen::VectorXi::Zero(g.size());
  const std::string dir = std::filesystem::temp_directory_path().string();
  out << "\n### Recording\n\nTime per step of appending to the HDF5 file (and flushing it), " << g.size()
      << " elements, " << cols.size() << " series, in the system's temporary folder; median of " << o.repeats
      << " batches:\n\n| what is recorded | time per append (ms) |\n|---|---:|\n";
  for (const bool fields : {true, false}) {
    const std::string path = dir + "/torslip_bench_record.h5";
    Hdf5Recorder rec(path, cols, g, {fields, fields}, {{"config", std::string(8192, 'x')}});
    const double t =
        time_per_call([&] { rec.append(row, fields ? &traction : nullptr, fields ? &state : nullptr); },
                      o.repeats, o.min_batch_seconds);
    rec.close();
    std::filesystem::remove(path);
    out << "| " << (fields ? "series, traction and state fields" : "series only") << " | "
        << std::setprecision(3) << 1e3 * t << " |\n";
  }
}

}  // namespace torslip::bench
