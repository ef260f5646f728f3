// One scene through the three C++-side entry points (issue 26, point 16): the program (`torslip
// run`, the binary the build made, its HDF5 series read back), Simulation::run, and a fresh
// Simulation stepped by Simulation::step over its targets; their series compared bit for bit and
// each checked against the invariants of tests/invariants.hpp.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "invariants.hpp"
#include "torslip/output/run_file.hpp"

namespace torslip::testing {

// The series of Simulation::run.
inline RunSeries run_series(Simulation& sim) {
  RunSeries s;
  s.status = sim.run([&](const StepData& d) { add_step(s, d, sim); }, nullptr, s.message);
  return s;
}

// The series of the caller's loop: Simulation::step over the targets, until one does not finish.
inline RunSeries step_series(Simulation& sim) {
  RunSeries s;
  for (const Target& t : sim.targets()) {
    const DrivenStep r = sim.step(t);
    if (r.status != RunStatus::done) {
      s.status = r.status;
      s.message = r.message;
      break;
    }
    add_step(s, r.data, sim);
  }
  return s;
}

// The program's series from its run file; the status from its `status` attribute.
inline RunSeries program_series(const std::string& scene_file, const std::filesystem::path& dir,
                                std::string& log) {
  const std::string h5 = (dir / "run.h5").string();
  const CommandResult r = capture(std::string(TORSLIP_BINARY) + " run " + scene_file + " -o " + h5 +
                                  " --csv " + (dir / "run.csv").string() + " --quiet 2>&1");
  log = r.output;
  RunSeries s;
  const RunFile f = read_run_file(h5);
  auto col = [&](const char* name) {
    const auto it = f.series.find(name);
    return it == f.series.end() ? std::vector<double>{} : it->second;
  };
  for (double v : col("segment")) s.segment.push_back(static_cast<int>(v));
  s.M = col("M"), s.twist = col("twist"), s.dx = col("dx"), s.dy = col("dy");
  s.Fx = col("Fx"), s.Fy = col("Fy"), s.P = col("P");
  s.stick_fraction = col("stick_fraction"), s.dissipation = col("dissipation"), s.residual = col("residual");
  s.iterations = col("iterations"), s.substeps = col("substeps");
  for (double v : col("cycle")) s.cycle.push_back(static_cast<long long>(v));
  for (double v : col("jump")) s.jump.push_back(static_cast<long long>(v));
  s.rounding_scale.assign(s.M.size(), std::nan(""));
  s.stick_noise = s.energy = s.energy_terms = s.bound_work = s.rounding_scale;
  const std::string status = f.text_attributes.count("status") ? f.text_attributes.at("status") : "";
  s.message = f.text_attributes.count("message") ? f.text_attributes.at("message") : "";
  for (RunStatus st :
       {RunStatus::done, RunStatus::gross_slip, RunStatus::solver_failed, RunStatus::interrupted})
    if (status == status_name(st)) s.status = st;
  return s;
}

inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

// Every column of b against a's, bit for bit: one line per column that differs (its first
// differing step and the largest difference relative to the column's largest magnitude).
inline std::vector<std::string> series_differences(const RunSeries& a, const RunSeries& b) {
  std::vector<std::string> out;
  auto compare = [&](const char* name, const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() != y.size()) {
      out.push_back(std::string(name) + ": " + std::to_string(x.size()) + " against " +
                    std::to_string(y.size()) + " steps");
      return;
    }
    double scale = 0.0, worst = 0.0;
    std::size_t first = x.size();
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (std::isfinite(x[i])) scale = std::max(scale, std::abs(x[i]));
      if (same_bits(x[i], y[i])) continue;
      if (first == x.size()) first = i;
      worst = std::max(worst, std::abs(x[i] - y[i]));
    }
    if (first == x.size()) return;
    std::ostringstream m;
    m.precision(17);
    m << name << ": first differs at step " << first << " (" << x[first] << " against " << y[first]
      << "), largest difference " << std::setprecision(3) << (scale > 0 ? worst / scale : worst)
      << " of the column's largest magnitude";
    out.push_back(m.str());
  };
  auto as_double = [](const auto& v) { return std::vector<double>(v.begin(), v.end()); };
  compare("segment", as_double(a.segment), as_double(b.segment));
  compare("M", a.M, b.M);
  compare("twist", a.twist, b.twist);
  compare("dx", a.dx, b.dx);
  compare("dy", a.dy, b.dy);
  compare("Fx", a.Fx, b.Fx);
  compare("Fy", a.Fy, b.Fy);
  compare("P", a.P, b.P);
  compare("stick_fraction", a.stick_fraction, b.stick_fraction);
  compare("dissipation", a.dissipation, b.dissipation);
  compare("residual", a.residual, b.residual);
  compare("iterations", a.iterations, b.iterations);
  compare("substeps", a.substeps, b.substeps);
  compare("cycle", as_double(a.cycle), as_double(b.cycle));
  compare("jump", as_double(a.jump), as_double(b.jump));
  if (a.status != b.status)
    out.push_back(std::string("status ") + status_name(a.status) + " against " + status_name(b.status) +
                  " (" + a.message + " | " + b.message + ")");
  return out;
}

}  // namespace torslip::testing
