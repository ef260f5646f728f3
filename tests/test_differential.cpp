// Differential and invariant tests over every scene of configs/ and tests/fixtures/ (issue 26,
// points 16 and 17): the program, Simulation::run and the Simulation::step loop give the same
// series bit for bit (the same solver on the same steps, the same summation order), and the run
// holds the invariants of tests/invariants.hpp. One test per scene file; each prints a line
// "[differential] scene | steps | status | ... " for the table of tests/COMBINATIONS.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "combinations.hpp"
#include "differential_runner.hpp"

namespace torslip::testing {
namespace {

namespace fs = std::filesystem;

// What is special about a scene file: a stop it documents, a refusal at set-up, a shortened
// history (text replaced in the file, the same file then given to every entry point), a known
// discrepancy.
struct Special {
  RunStatus status = RunStatus::done;
  std::vector<std::pair<std::string, std::string>> shorten;  // (text, replacement) in the file
  std::string why;                                           // of the shortening, stop or refusal
  std::string refused;  // set-up refuses the scene with a message holding this; the program exits `exit`
  int exit = 0;
  bool skip = false;  // not run here (why says where it is)
};

Special stop(RunStatus status, std::string why) {
  Special s;  // member by member: a partial brace list warns under -Wextra (missing initializers)
  s.status = status, s.why = std::move(why);
  return s;
}
Special shortened(std::vector<std::pair<std::string, std::string>> shorten, std::string why) {
  Special s;
  s.shorten = std::move(shorten), s.why = std::move(why);
  return s;
}
Special refused(std::string message, int exit, std::string why) {
  Special s;
  s.refused = std::move(message), s.exit = exit, s.why = std::move(why);
  return s;
}
Special skipped(std::string why) {
  Special s;
  s.skip = true, s.why = std::move(why);
  return s;
}

const std::map<std::string, Special>& specials() {
  static const std::map<std::string, Special> s = {
      {"configs/sweeps/fretting_map.yaml",
       skipped("a sweep file, not a scene (python/torslip's sweep reads it)")},
      {"configs/extreme/largest_grid.yaml",
       skipped("13 million elements: allocated and solved for over 8 minutes on 24 GiB (killed); its refusal "
               "under a 4 GB address-space cap is tests/test_extreme_program.cpp's")},
      {"configs/extreme/long_history_1e4.yaml",
       shortened({{"cycles: 250", "cycles: 10"}}, "250 cycles take 14 s; 10 cycles are the same loop")},
      {"configs/validation/contact_torsion_profile_300.yaml",
       skipped(
           "configs/validation/contact_torsion_profile.yaml on a 300-across lattice: its set-up alone takes "
           "about 10 s per entry point (32 s for a 4-step history)")},
      {"configs/validation/steel_glass_torsion.yaml",
       shortened({{"loading_steps: 10", "loading_steps: 3"},
                  {"grid: {h: 7.5e-6}", "grid: {h: 1.5e-5}"},
                  {"steps: 7}", "steps: 2}"},
                  {"steps: 7}", "steps: 2}"}},
                 "the only scene with full coupling: 16 s for 10 loading steps and 14 steps on 2704 cells; "
                 "here 3 loading steps and 4 steps on a lattice of twice the cell size")},
      {"configs/extreme/nonfinite_compliance.yaml",
       stop(RunStatus::solver_failed, "E = 1e-308 Pa: no step can be finite")},
      {"configs/extreme/overflowing_load.yaml",
       refused("not finite numbers", 2, "the load overflows double precision")},
      {"tests/fixtures/ball_in_gpa.yaml", stop(RunStatus::gross_slip, "its last ramp goes beyond M_max")},
      {"tests/fixtures/config_every_key.yaml",
       refused("does not exist", 1, "a parser fixture: its history file is not beside it")},
      {"tests/fixtures/config_every_shape.yaml",
       refused("would need about", 1, "a parser fixture: the dense operator for 31097 elements")},
      {"tests/fixtures/two_circles.yaml",
       refused("no element of its own", 1, "the scene-check fixture: its small region has no element")},
  };
  return s;
}

std::vector<std::string> scene_files() {
  std::vector<std::string> out;
  const fs::path root(TORSLIP_SOURCE_DIR);
  for (const char* dir : {"configs", "tests/fixtures"})
    for (const auto& e : fs::recursive_directory_iterator(root / dir))
      if (e.is_regular_file() && e.path().extension() == ".yaml")
        out.push_back(fs::relative(e.path(), root).string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param.substr(0, info.param.size() - 5);
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

// The scene file every entry point runs: the file itself, or its shortened copy in `dir`.
std::string scene_file(const std::string& rel, const Special& sp, const fs::path& dir) {
  const std::string path = std::string(TORSLIP_SOURCE_DIR) + "/" + rel;
  if (sp.shorten.empty()) return path;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  for (const auto& [from, to] : sp.shorten) {
    const std::size_t at = t.find(from);
    if (at == std::string::npos)
      ADD_FAILURE() << rel << ": the shortening text '" << from << "' is gone";
    else
      t.replace(at, from.size(), to);
  }
  return write_file(dir / fs::path(rel).filename(), t);
}

// Where D lies in each closed cycle's bracket: (D − W_T) / (W_R − W_T), smallest and largest.
std::string bracket_positions(const SceneConfig& scene, const RunSeries& s) {
  const auto cycles = closed_cycles(scene, s);
  if (cycles.empty()) return "no closed cycle";
  double lo = 1e300, hi = -1e300, rel = 0.0;
  for (const auto& [i, j] : cycles) {
    const CycleWork w = cycle_work(s, i, j);
    const double e = (w.dissipation + w.dU - w.trapezoid) / (w.right - w.trapezoid);
    lo = std::min(lo, e), hi = std::max(hi, e);
    rel = std::max(rel, (w.right - w.trapezoid) / std::abs(w.right));
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "%zu closed cycles, D + dU at %.3g..%.3g of [W_T, W_R], gap %.2g of W_R",
                cycles.size(), lo, hi, rel);
  return buf;
}

// Invariant violations expected until others' fixes land (a line holding the text; the test fails
// once it is gone, so that the mark is removed).
const std::map<std::string, std::vector<std::string>>& known_violations() {
  // None at present. Mark a scene here with the text of its violation and who is fixing it, e.g.
  // {"configs/x.yaml", {"the cycle table's energy"}} while a fix is on its way.
  static const std::map<std::string, std::vector<std::string>> k = {};
  return k;
}

class EveryScene : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryScene, EntryPointsAgreeAndInvariantsHold) {
  const std::string rel = GetParam();
  const auto it = specials().find(rel);
  const Special sp = it == specials().end() ? Special{} : it->second;
  if (sp.skip) GTEST_SKIP() << sp.why;
  const fs::path dir = temp_dir("differential", test_name({rel, 0}));
  const std::string file = scene_file(rel, sp, dir);
  const auto t0 = std::chrono::steady_clock::now();
  if (!sp.refused.empty()) {
    std::string what = "(accepted)";
    try {
      Simulation refused_sim(load_scene(file));
    } catch (const std::exception& e) {
      what = e.what();
    }
    EXPECT_NE(what.find(sp.refused), std::string::npos) << rel << ": " << what;
    const CommandResult r =
        capture(std::string(TORSLIP_BINARY) + " run " + file + " -o " + (dir / "run.h5").string() +
                " --csv " + (dir / "run.csv").string() + " --quiet 2>&1");
    EXPECT_EQ(r.status, sp.exit) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << rel << ": the program says\n"
                                                      << r.output << "the library says\n"
                                                      << what;
    std::printf("[differential] %-48s | refused at set-up, the same message | %s\n", rel.c_str(),
                sp.why.c_str());
    return;
  }
  const SceneConfig scene = load_scene(file);
  Simulation sim(scene);
  const RunSeries run = run_series(sim);
  EXPECT_EQ(run.status, sp.status) << rel << ": " << run.message;
  std::string log;
  const RunSeries program = program_series(file, dir, log);
  const std::vector<std::string> to_program = series_differences(run, program);
  for (const std::string& d : to_program)
    ADD_FAILURE() << rel << ": Simulation::run against the program: " << d;
  std::vector<std::string> to_step;
  if (!scene.wear) {  // step() solves the targets as given; run() steps a wear scene's cycles and jumps
    Simulation driven(scene);
    to_step = series_differences(run, step_series(driven));
    for (const std::string& d : to_step)
      ADD_FAILURE() << rel << ": Simulation::run against Simulation::step: " << d;
  }
  InvariantOptions opt;
  const auto kn = known_violations().find(rel);
  const std::vector<std::string> known_lines =
      kn == known_violations().end() ? std::vector<std::string>{} : kn->second;
  int reported = 0;
  for (const std::string& line : invariant_violations(scene, run, sim.targets().size(), opt)) {
    const bool known = std::any_of(known_lines.begin(), known_lines.end(),
                                   [&](const std::string& k) { return line.find(k) != std::string::npos; });
    if (!known && ++reported <= 8) ADD_FAILURE() << rel << ": invariant broken: " << line;
  }
  if (reported > 8) ADD_FAILURE() << rel << ": and " << reported - 8 << " more broken invariants";
  for (const std::string& k : known_lines) {
    const auto lines = invariant_violations(scene, run, sim.targets().size(), opt);
    if (std::none_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return l.find(k) != std::string::npos; }))
      ADD_FAILURE() << rel << ": the known violation '" << k << "' is gone: remove its mark";
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[differential] %-48s | %6zu steps | %-13s | program %s | step %s | %s | %.2f s\n", rel.c_str(),
              run.size(), status_name(run.status), to_program.empty() ? "same" : "DIFFERS",
              scene.wear        ? "n/a "
              : to_step.empty() ? "same"
                                : "DIFFERS",
              bracket_positions(scene, run).c_str(), seconds);
  std::string features;
  for (const std::string& f : scene_features(sim)) features += (features.empty() ? "" : "; ") + f;
  std::printf("[features] %s | %s\n", rel.c_str(), features.c_str());
  std::fflush(stdout);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Scenes, EveryScene, ::testing::ValuesIn(scene_files()), test_name);

}  // namespace
}  // namespace torslip::testing

namespace torslip::testing {
namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// All the text of the files under `dir` with the extension `ext`.
std::string all_text(const std::string& dir, const std::string& ext) {
  std::string text;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(TORSLIP_SOURCE_DIR) / dir))
    if (e.is_regular_file() && e.path().extension() == ext) text += read_text(e.path());
  return text;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// Is the cover cited one that exists: a scene file, a C++ test, a Python test, a message in src/?
std::string missing_cover(const std::string& c, const std::string& cpp, const std::string& src) {
  const fs::path root(TORSLIP_SOURCE_DIR);
  if (c.rfind("scene ", 0) == 0) return fs::exists(root / c.substr(6)) ? "" : "no scene file " + c.substr(6);
  if (c.rfind("refused: \"", 0) == 0) {
    const std::string text = c.substr(10, c.size() - 11);
    return src.find(text) != std::string::npos ? "" : "no message in src/ holds \"" + text + "\"";
  }
  if (const auto at = c.find(".py::"); at != std::string::npos) {
    const std::string file = c.substr(0, at + 3), name = c.substr(at + 5, c.find('[') - at - 5);
    return read_text(root / file).find("def " + name + "(") != std::string::npos ? "" : "no Python test " + c;
  }
  if (const auto dot = c.find('.'); dot != std::string::npos && c.find(' ') == std::string::npos) {
    const std::string suite = c.substr(0, dot), name = c.substr(dot + 1);
    for (const char* macro : {"TEST(", "TEST_F(", "TEST_P("})
      if (cpp.find(macro + suite + ", " + name + ")") != std::string::npos) return "";
    return "no test " + c + " in tests/";
  }
  return "a cover that names nothing: " + c;
}

// tests/COMBINATIONS.md holds every pair of the features list once, with what covers it (or
// UNTESTED, said), and each test, scene and message it cites exists.
TEST(Combinations, EveryPairIsListedWithWhatCoversIt) {
  const std::string table = read_text(fs::path(TORSLIP_SOURCE_DIR) / "tests/COMBINATIONS.md");
  ASSERT_FALSE(table.empty()) << "no tests/COMBINATIONS.md: run scripts/combinations.py";
  std::map<std::pair<std::string, std::string>, std::string> rows;
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| ", 0) != 0 || line.rfind("| feature", 0) == 0 || line.rfind("| ---", 0) == 0) continue;
    std::vector<std::string> cells;
    std::istringstream in(line.substr(2));
    for (std::string cell; std::getline(in, cell, '|');) cells.push_back(trim(cell));
    ASSERT_GE(cells.size(), 3u) << line;
    EXPECT_TRUE(rows.emplace(std::make_pair(cells[0], cells[1]), cells[2]).second)
        << "listed twice: " << line;
  }
  const auto& f = feature_list();
  const std::string cpp = all_text("tests", ".cpp"), src = all_text("src", ".cpp");
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = i + 1; j < f.size(); ++j) {
      if (f[i].group == f[j].group && f[i].exclusive) continue;
      ++pairs;
      const auto it = rows.find({f[i].name, f[j].name});
      if (it == rows.end()) {
        ADD_FAILURE() << "tests/COMBINATIONS.md lacks " << f[i].name << " × " << f[j].name
                      << ": run scripts/combinations.py";
        continue;
      }
      if (it->second == "UNTESTED") continue;
      std::istringstream covers(it->second);
      for (std::string c; std::getline(covers, c, ';');) {
        c = trim(c);
        if (c.rfind("and ", 0) == 0) continue;  // "and N more scenes"
        const std::string why = missing_cover(c, cpp, src);
        EXPECT_EQ(why, "") << f[i].name << " × " << f[j].name;
      }
    }
  EXPECT_EQ(rows.size(), pairs) << "tests/COMBINATIONS.md lists pairs the features list does not make";
}

}  // namespace
}  // namespace torslip::testing
