// torslip: the command line. Wires the scene file, the driver and the exit status together.
#include <CLI/CLI.hpp>
#include <malloc.h>

#include <csignal>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "torslip/input/scene.hpp"
#include "torslip/run/simulation.hpp"
#include "study.hpp"
#include "bench.hpp"
#include "torslip/solvers/problem.hpp"
#include <chrono>
#include <fstream>

namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  // A step on a large grid allocates and frees vectors of tens of MiB every Newton iteration.
  // glibc would map each one afresh (and return freed heap to the system), so every iteration
  // paid its page faults again: on 10⁶ elements a third of the step's wall time. Take every
  // block from the heap and keep the heap's top in the process.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"torslip: frictional contact of two elastic bodies under a twisting moment"};
  app.set_version_flag("--version", std::string("torslip ") + TORSLIP_VERSION);
  app.require_subcommand(1);

  auto* run = app.add_subcommand("run", "run a scene file: the load history, step by step");
  std::string config;
  torslip::RunOptions opt;
  run->add_option("CONFIG", config, "scene file (YAML)")->required();
  run->add_option("-o,--output", opt.hdf5_path, "HDF5 output (default: the scene's output.file)");
  run->add_option("--csv", opt.csv_path, "CSV output (default: the scene's output.csv)");
  run->add_flag("--quiet,-q", opt.quiet, "print errors only");

  auto* study = app.add_subcommand("study", "error against run time: the scene on several grids and solvers");
  std::string study_config, grids = "8,12,16,24,32,48,64,96", solvers = "cone";
  torslip::StudyOptions sopt;
  study->add_option("CONFIG", study_config, "scene file (YAML) with a closed-form reference")->required();
  study->add_option("--grids", grids, "elements across (axisym: rings across the radius), comma-separated")->capture_default_str();
  study->add_option("--solvers", solvers, "solvers, comma-separated (cone, auto, paper-lp, paper-nlp, axisym)")->capture_default_str();
  study->add_option("--repeat", sopt.repeat, "runs per row; the median wall time is kept")->capture_default_str();
  study->add_option("-o,--output", sopt.csv, "CSV table (default outputs/<scene>_study.csv)");
  study->add_flag("--richardson", sopt.richardson, "add the Richardson-extrapolated final twist error");
  study->add_option("--plot-dir", sopt.plot_dir, "folder for the error-against-time plot (default: beside the CSV)");
  bool no_plot = false;
  study->add_flag("--no-plot", no_plot, "write the table only");

  auto* bench = app.add_subcommand("bench", "time and memory of the influence operators and of a load step");
  std::string bench_out;
  int step_max = 1000000;
  bool no_cycle = false;
  bench->add_option("-o,--output", bench_out, "Markdown report (default: standard output)");
  bench->add_option("--step-max", step_max, "largest grid (elements) of the per-step rows")->capture_default_str();
  bench->add_flag("--no-cycle", no_cycle, "leave out the 100-step cycle on the 256-across grid");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : torslip::exit_bad_input;
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  opt.interrupted = [] { return g_stop != 0; };
  try {
    if (bench->parsed()) {
      torslip::BenchOptions bo;
      std::erase_if(bo.step_sizes, [&](int n) { return n > step_max; });
      if (no_cycle) bo.cycle_n = 0;
      if (bench_out.empty()) return torslip::run_bench(bo, std::cout);
      std::ofstream f(bench_out);
      if (!f) {
        std::cerr << "torslip bench: cannot write " << bench_out << "\n";
        return torslip::exit_bad_input;
      }
      return torslip::run_bench(bo, f);
    }
    if (study->parsed()) {
      auto split = [](const std::string& s) {
        std::vector<std::string> out;
        std::stringstream ss(s);
        for (std::string item; std::getline(ss, item, ',');)
          if (!item.empty()) out.push_back(item);
        return out;
      };
      sopt.grids.clear();
      for (const std::string& g : split(grids)) {
        try {
          sopt.grids.push_back(std::stoi(g));
        } catch (const std::exception&) {
          std::cerr << "torslip study: --grids: '" << g << "' is not an integer\n";
          return torslip::exit_bad_input;
        }
        if (sopt.grids.back() < 2) {
          std::cerr << "torslip study: --grids: " << g << " is below 2 elements across\n";
          return torslip::exit_bad_input;
        }
      }
      sopt.solvers = split(solvers);
      if (!no_plot) sopt.plot_script = std::string(TORSLIP_SOURCE_DIR) + "/scripts/plot.py";
      const torslip::SceneConfig scene = torslip::load_scene(study_config);
      return torslip::run_study(scene, sopt, std::cout, std::cerr);
    }
    const torslip::SceneConfig scene = torslip::load_scene(config);
    return torslip::run_scene(scene, opt, std::cout, std::cerr);
  } catch (const torslip::InputError& e) {
    std::cerr << "torslip: " << e.what() << "\n";
    return torslip::exit_bad_input;
  } catch (const torslip::SolverError& e) {
    std::cerr << "torslip: " << e.what() << "\n";
    return torslip::exit_solver_failed;
  } catch (const std::exception& e) {
    // Output paths that cannot be written and similar faults of the run's surroundings.
    std::cerr << "torslip: " << e.what() << "\n";
    return torslip::exit_bad_input;
  }
}
