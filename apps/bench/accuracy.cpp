// `torslip bench --accuracy`: time to a given accuracy on CONTACT's torsion scene (a sphere of
// R = 100 mm on a steel flat, a = 1 mm, f = 0.1, 10 twist steps up and 20 down) on the 2-D grid.
// Each grid is run twice by the program itself, as a user runs it (process start to files
// closed): first with an empty FFTW wisdom cache, then with the cache the first run left.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "accuracy.hpp"
#include "tables.hpp"
#include "torslip/history/history.hpp"
#include "torslip/output/run_file.hpp"
#include "torslip/reference/scene_reference.hpp"

extern char** environ;

namespace torslip::bench {
namespace {

namespace fs = std::filesystem;

std::string torsion_scene(int across) {
  return "title: CONTACT's torsion scene, " + std::to_string(across) +
         " elements across 2a\n"
         "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\n"
         "friction: 0.1\n"
         "contact:\n  hertz: {R1: 0.1, P: 1516.4835}\n"
         "grid: {n: " +
         std::to_string(across) +
         "}\n"
         "history:\n  control: twist\n  segments:\n"
         "    - ramp: {to: 1.5e-3, steps: 10}\n"
         "    - ramp: {to: -1.5e-3, steps: 20}\n"
         "solver: {method: cone}\n";
}

// Runs `torslip run SCENE -o H5 --csv CSV --quiet` with the wisdom cache at `wisdom`; returns the
// wall time from the spawn to the exit, or NaN when the run failed.
double whole_run(const fs::path& scene, const fs::path& h5, const fs::path& wisdom) {
  const std::string exe = fs::read_symlink("/proc/self/exe").string();
  const std::string s = scene.string(), o = h5.string(), c = fs::path(h5).replace_extension(".csv").string();
  const char* argv[] = {exe.c_str(), "run",     s.c_str(), "-o",   o.c_str(),
                        "--csv",     c.c_str(), "--quiet", nullptr};
  setenv("TORSLIP_FFTW_WISDOM", wisdom.c_str(), 1);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), nullptr, nullptr, const_cast<char**>(argv), environ);
  int status = 0;
  if (rc == 0) waitpid(pid, &status, 0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  unsetenv("TORSLIP_FFTW_WISDOM");
  return rc == 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0 ? wall : std::nan("");
}

// The largest |M − M_closed form| over the steps of the run's file, N·m.
double moment_error(const RunFile& run, const std::string& yaml) {
  const SceneConfig scene = parse_scene(yaml, "accuracy.yaml");
  std::vector<double> twists;
  for (const Target& t : expand_history(scene.history)) twists.push_back(t.value);
  const ReferencePath exact = reference_path(*contact_reference(scene), Control::twist, twists);
  const std::vector<double>& M = run.series.at("M");
  double e = 0.0;
  for (std::size_t i = 0; i < M.size() && i < exact.M.size(); ++i)
    e = std::max(e, std::abs(M[i] - exact.M[i]));
  return M.size() == exact.M.size() ? e : std::nan("");
}

AccuracyRow measure_grid(int across, const fs::path& dir) {
  AccuracyRow r;
  r.across = across;
  const std::string yaml = torsion_scene(across);
  const fs::path scene = dir / ("torsion_" + std::to_string(across) + ".yaml");
  std::ofstream(scene) << yaml;
  const fs::path wisdom = dir / ("wisdom_" + std::to_string(across));
  fs::remove(wisdom);
  const fs::path h5 = dir / ("torsion_" + std::to_string(across) + ".h5");
  r.run_cold = whole_run(scene, h5, wisdom);
  const RunFile cold = read_run_file(h5.string());
  r.setup_cold = cold.number_attributes.at("setup_time");
  r.run_warm = whole_run(scene, h5, wisdom);
  const RunFile warm = read_run_file(h5.string());
  r.setup_warm = warm.number_attributes.at("setup_time");
  r.elements = static_cast<int>(warm.number_attributes.at("elements"));
  const std::vector<double>& wall = warm.series.at("wall_time");
  r.step_mean = std::accumulate(wall.begin(), wall.end(), 0.0) / static_cast<double>(wall.size());
  r.error = moment_error(warm, yaml);
  return r;
}

}  // namespace

std::vector<AccuracyRow> accuracy_rows(const std::vector<int>& grids) {
  const fs::path dir = fs::temp_directory_path() / ("torslip_bench_accuracy_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::vector<AccuracyRow> rows;
  for (int n : grids) rows.push_back(measure_grid(n, dir));
  fs::remove_all(dir);
  return rows;
}

double torsion_max_moment() {
  const SceneConfig scene = parse_scene(torsion_scene(40), "accuracy.yaml");
  return contact_reference(scene)->max_moment;
}

}  // namespace torslip::bench

namespace torslip::bench {
namespace {

// CONTACT's own figures on this scene, measured on a 2-core machine of this kind (not here):
// whole run and the largest moment error over the 30 steps (its moments printed to 4 digits).
struct Published {
  int across;
  double run, error;  // s, N·m
};
constexpr Published kContact[] = {{40, 0.78, 0.05e-3}, {300, 151.0, 0.01e-3}};

void grid_table(const std::vector<AccuracyRow>& rows, double M_max, std::ostream& out) {
  out << "| across 2a | elements | set-up, cold cache (s) | whole run, cold (s) | set-up, warm (s) | whole "
         "run, "
         "warm (s) | set-up share, warm | time per step (s) | largest moment error (N·mm) | of M_max |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const AccuracyRow& r : rows)
    out << "| " << r.across << " | " << r.elements << " | " << sig3(r.setup_cold) << " | " << sig3(r.run_cold)
        << " | " << sig3(r.setup_warm) << " | " << sig3(r.run_warm) << " | "
        << fixed(100.0 * r.setup_warm / r.run_warm, 0) << " % | " << sig3(r.step_mean) << " | "
        << sig3(r.error * 1e3) << " | " << sig3(100.0 * r.error / M_max) << " % |\n";
}

// The cheapest (warm) whole run of a grid within `level` (N·m), or none.
const AccuracyRow* cheapest(const std::vector<AccuracyRow>& rows, double level) {
  const AccuracyRow* best = nullptr;
  for (const AccuracyRow& r : rows)
    if (r.error <= level && (!best || r.run_warm < best->run_warm)) best = &r;
  return best;
}

void level_table(const std::vector<AccuracyRow>& rows, double M_max, std::ostream& out) {
  out << "\n| accuracy (of M_max) | N·mm | torslip: grid, whole run (warm cache) | torslip, cold cache | "
         "CONTACT (measured elsewhere): grid, whole run | torslip / CONTACT (warm) |\n"
         "|---|---|---|---|---|---|\n";
  // Round levels, and CONTACT's own two (0.05 and 0.01 N·mm).
  for (double level : {1e-2, 1e-3, kContact[0].error / M_max, 3e-4, kContact[1].error / M_max, 1e-4}) {
    const double e = level * M_max;
    const AccuracyRow* t = cheapest(rows, e);
    const Published* c = nullptr;
    for (const Published& p : kContact)
      if (p.error <= e && !c) c = &p;
    out << "| " << sig3(100.0 * level) << " % | " << sig3(e * 1e3) << " | ";
    out << (t ? std::to_string(t->across) + " across, " + sig3(t->run_warm) + " s" : "not reached") << " | ";
    out << (t ? sig3(t->run_cold) + " s" : "–") << " | ";
    out << (c ? std::to_string(c->across) + " across, " + sig3(c->run) + " s" : "no figure") << " | ";
    out << (t && c ? sig3(t->run_warm / c->run) : "–") << " |\n";
  }
}

void write_csv(const std::vector<AccuracyRow>& rows, double M_max, const std::string& path) {
  std::ofstream f(path);
  f << "across,elements,setup_cold,run_cold,setup_warm,run_warm,step_mean,error,error_fraction\n";
  f.precision(17);
  for (const AccuracyRow& r : rows)
    f << r.across << ',' << r.elements << ',' << r.setup_cold << ',' << r.run_cold << ',' << r.setup_warm
      << ',' << r.run_warm << ',' << r.step_mean << ',' << r.error << ',' << r.error / M_max << '\n';
  f << "# CONTACT, measured elsewhere: across,run,error\n";
  for (const Published& p : kContact) f << "# " << p.across << ',' << p.run << ',' << p.error << '\n';
}

}  // namespace

void accuracy_section(const std::vector<int>& grids, const std::string& csv, std::ostream& out) {
  const double M_max = torsion_max_moment();
  const std::vector<AccuracyRow> rows = accuracy_rows(grids);
  out << "Time to accuracy on CONTACT's torsion scene: sphere R = 100 mm on a steel flat, P = 1516.4835 N (a "
         "= 1 mm), f = 0.1, twist control: 10 steps "
         "of +1.5e-4 rad, 20 of -1.5e-4 rad; `solver.method: cone`. Each grid runs twice as `torslip run` in "
         "a process of its own (process start to files closed): first with an empty FFTW wisdom cache, "
         "then with the cache the first run left. The error is the largest |M − M_Lubkin/Masing| over the "
         "30 steps; M_max = 3πfPa/16 = "
      << sig3(M_max * 1e3) << " N·mm.\n\n";
  grid_table(rows, M_max, out);
  level_table(rows, M_max, out);
  out << "\nCONTACT's figures were measured on a 2-core machine of this kind, not in this run: 0.78 s at 40 "
         "across (within 0.05 N·mm), 151 s at 300 across (within 0.01 N·mm, the 4 digits it prints).\n";
  if (!csv.empty()) write_csv(rows, M_max, csv);
}

}  // namespace torslip::bench
