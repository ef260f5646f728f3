// The axisymmetric ring path through the program: the choice of path (`auto`), `torslip study
// --solvers axisym`, the files it writes and its exit statuses.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "axisym_scenes.hpp"
#include "cli_runner.hpp"
#include "study.hpp"
#include "torslip/input/solver_choice.hpp"
#include "torslip/run/simulation.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace fs = std::filesystem;

// ---- the choice of path, the files and the exit statuses --------------------------------------

TEST(AxisymChoice, AutoTakesTheRingsOnlyWhereTheSceneQualifies) {
  const std::string base = spheres(moment_ramp(0.1, 1), 0, "auto");
  EXPECT_EQ(resolved_method(parse_scene(base, "t.yaml")), Method::axisym);
  EXPECT_EQ(resolved_method(parse_scene(base + "output: {fields: [state]}\n", "t.yaml")), Method::cone);
  std::string op = base;
  op.replace(op.find("method: auto"), 12, "method: auto, operator: fft");
  EXPECT_EQ(resolved_method(parse_scene(op, "t.yaml")), Method::cone);
  EXPECT_EQ(resolved_method(load_scene(std::string(TORSLIP_SOURCE_DIR) + "/configs/lubkin.yaml")),
            Method::cone)
      << "lubkin.yaml asks for fields: it stays on the 2D grid";
  const std::string two =
      "bodies: [{E: 207.0e9, nu: 0.3}, rigid]\nfriction: 0.1\ncontact:\n  regions:\n"
      "    - {shape: circle, radius: 1.0e-3, pressure: {uniform: 1.0e8}}\n"
      "    - {shape: circle, radius: 1.0e-3, center: [5.0e-3, 0.0], pressure: {uniform: 1.0e8}}\n"
      "grid: {n: 8}\nhistory:\n" +
      moment_ramp(0.01, 1);
  EXPECT_EQ(resolved_method(parse_scene(two, "t.yaml")), Method::cone);
  const std::string ellipse =
      "bodies: [{E: 207.0e9, nu: 0.3}, rigid]\nfriction: 0.1\ncontact:\n  regions:\n"
      "    - {shape: ellipse, semi_axes: [1.0e-3, 1.0e-3], pressure: {uniform: 1.0e8}}\n"
      "grid: {n: 8}\nhistory:\n" +
      moment_ramp(0.01, 1);
  EXPECT_EQ(resolved_method(parse_scene(ellipse, "t.yaml")), Method::cone) << "only the shape circle";

  // The keys themselves.
  const SceneConfig forced = parse_scene(spheres(moment_ramp(0.1, 1), 50), "t.yaml");
  EXPECT_EQ(forced.solver.method, Method::axisym);
  EXPECT_EQ(forced.solver.rings, 50);
  for (const char* bad : {"rings: 1", "rings: 5000", "rings: 2.5"}) {
    std::string yaml = spheres(moment_ramp(0.1, 1));
    yaml.replace(yaml.find("tolerance: 1.0e-10"), 18, bad);
    try {
      parse_scene(yaml, "t.yaml");
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "solver.rings") << bad;
      EXPECT_EQ(e.mark().line, 12) << bad;
    }
  }
}

// `torslip study --solvers axisym`: the grid values are ring counts, the rows join the table.
TEST(AxisymChoice, StudyTakesAxisymAsASolver) {
  const fs::path d = fs::temp_directory_path() / ("torslip_axisym_study_" + std::to_string(::getpid()));
  fs::create_directories(d);
  StudyOptions opt;
  opt.grids = {25, 50};
  opt.solvers = {"axisym"};
  opt.csv = (d / "s.csv").string();
  std::ostringstream log, err;
  // lubkin.yaml asks for fields: the study drops them for axisym (it records none).
  const SceneConfig scene = load_scene(std::string(TORSLIP_SOURCE_DIR) + "/configs/lubkin.yaml");
  ASSERT_EQ(run_study(scene, opt, log, err), exit_done) << err.str();
  std::ifstream in(opt.csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].rfind("axisym,25,25,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("axisym,50,50,", 0), 0u) << rows[1];
  EXPECT_NE(log.str().find("25 rings"), std::string::npos) << log.str();
  fs::remove_all(d);
}

namespace {

using Cli = torslip::testing::CommandResult;
using torslip::testing::write_file;

Cli cli(const std::string& args) {
  return torslip::testing::capture(std::string(TORSLIP_BINARY) + " " + args + " 2>&1");
}

fs::path temp_dir(const std::string& name) { return torslip::testing::temp_dir("axisym", name); }

std::string header(const std::string& csv) {
  std::ifstream in(csv);
  std::string h;
  std::getline(in, h);
  return h;
}

std::string attribute(const std::string& file, const char* name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  std::string value;
  if (f >= 0 && H5Aexists(f, name) > 0) {
    const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
    const hid_t t = H5Aget_type(a);
    char* s = nullptr;
    if (H5Aread(a, t, &s) >= 0 && s) value = s;
    H5free_memory(s);
    H5Tclose(t);
    H5Aclose(a);
  }
  if (f >= 0) H5Fclose(f);
  return value;
}

bool exists(const std::string& file, const char* path) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const bool ok = f >= 0 && H5Lexists(f, path, H5P_DEFAULT) > 0;
  if (f >= 0) H5Fclose(f);
  return ok;
}

}  // namespace

// The ring path writes exactly the names the 2D path writes (docs/OUTPUT.md), plus its own
// attributes, and says in its log which path it took.
TEST(AxisymCli, WritesTheSameSeriesAndSaysWhichPathItTook) {
  const fs::path d = temp_dir("files");
  const std::string history = "  control: moment\n  segments:\n    - ramp: {to: 0.3, steps: 5}\n";
  const Cli rings =
      cli("run " + write_file(d / "r.yaml", spheres(history, 0, "auto") + "output: {fields: []}\n") + " -o " +
          (d / "r.h5").string() + " --csv " + (d / "r.csv").string());
  ASSERT_EQ(rings.status, 0) << rings.output;
  EXPECT_NE(rings.output.find("axisymmetric path: 100 rings across the radius"), std::string::npos)
      << rings.output;
  EXPECT_NE(rings.output.find("grid key is not used"), std::string::npos) << rings.output;
  EXPECT_NE(rings.output.find("ring widths"), std::string::npos) << rings.output;
  const Cli grid = cli("run " + write_file(d / "g.yaml", spheres(history, 0, "cone")) + " -o " +
                       (d / "g.h5").string() + " --csv " + (d / "g.csv").string() + " --quiet");
  ASSERT_EQ(grid.status, 0) << grid.output;
  EXPECT_EQ(header((d / "r.csv").string()), header((d / "g.csv").string()));
  const std::string h5 = (d / "r.h5").string();
  EXPECT_EQ(attribute(h5, "solver"), "axisym");
  EXPECT_EQ(attribute(h5, "operator"), "none (rings)");
  EXPECT_NE(attribute(h5, "geometry").find("axisymmetric rings"), std::string::npos);
  EXPECT_NE(attribute((d / "g.h5").string(), "geometry").find("square elements"), std::string::npos);
  for (const char* p : {"/series/M", "/series/twist", "/series/xc", "/series/stick_fraction_0", "/grid/x",
                        "/grid/area", "/grid/r_inner", "/grid/r_outer"})
    EXPECT_TRUE(exists(h5, p)) << p;
  EXPECT_FALSE(exists(h5, "/fields"));
  EXPECT_FALSE(exists(h5, "/grid/ix"));
}

// Bad input: axisym on a scene that cannot be axisymmetric, or with an operator;
// rings on the 2D path. Exit 1 before anything is written, naming file:line:column and the key.
TEST(AxisymCli, BadInputNamesTheKey) {
  const fs::path d = temp_dir("bad");
  const std::string squares =
      "bodies: [{E: 207.0e9, nu: 0.3}, rigid]\nfriction: 0.1\ncontact:\n  regions:\n"
      "    - {shape: rectangle, center: [-0.0225, 0.0], size: [0.015, 0.015], pressure: {uniform: 1.4e8}}\n"
      "    - {shape: rectangle, center: [0.0225, 0.0], size: [0.015, 0.015], pressure: {uniform: 7.0e7}}\n"
      "grid: {n: 8}\nhistory:\n" +
      moment_ramp(1.0, 2);
  const std::string sph = spheres(moment_ramp(0.1, 2), 0, "auto");
  struct Case {
    const char* name;
    std::string text, where, key, says;
  } cases[] = {
      {"two_rectangles", squares + "solver: {method: axisym}\n", ":12:18:", "solver.method",
       "the contact has 2 regions"},
      {"operator", replace_all(sph, "method: auto", "method: axisym, operator: dense"),
       ":12:36:", "solver.operator", "no influence operator"},
      {"rings_on_the_grid", replace_all(sph, "method: auto", "method: cone, rings: 50"),
       ":12:31:", "solver.rings", "does not take"},
      {"rings_with_fields",
       replace_all(sph, "method: auto", "method: auto, rings: 50") + "output: {fields: [state]}\n",
       ":12:31:", "solver.rings", "fields"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write_file(d / (std::string(c.name) + ".yaml"), c.text);
    const Cli r =
        cli("run " + path + " -o " + (d / "out.h5").string() + " --csv " + (d / "out.csv").string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(path + c.where), std::string::npos)
        << "expected " << c.where << " in: " << r.output;
    EXPECT_NE(r.output.find("key '" + c.key + "'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.csv")) << r.output;
    std::printf("[axisym] bad input %-18s exit %d: %s", c.name, r.status, r.output.c_str());
  }
}

// Exit statuses through the program: gross slip under moment control exits 3 with every finished
// step in the files; a compliance that overflows (E = 1e-308 Pa) exits 2 before step 0 without
// printing a non-finite number.
TEST(AxisymCli, ExitStatuses) {
  const fs::path d = temp_dir("exit");
  const Cli gross = cli("run " + write_file(d / "g.yaml", spheres(moment_ramp(0.6, 10))) + " -o " +
                        (d / "g.h5").string() + " --csv " + (d / "g.csv").string());
  EXPECT_EQ(gross.status, 3) << gross.output;
  std::ifstream in(d / "g.csv");
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 1 + 8);
  std::string tiny = spheres(moment_ramp(0.1, 2));
  tiny = replace_all(tiny, "E: 207.0e9", "E: 1.0e-308");
  const Cli nonfinite = cli("run " + write_file(d / "n.yaml", tiny) + " -o " + (d / "n.h5").string() +
                            " --csv " + (d / "n.csv").string());
  EXPECT_EQ(nonfinite.status, 2) << nonfinite.output;
  for (const char* w : {"nan", "inf "})
    EXPECT_EQ(nonfinite.output.find(w), std::string::npos) << nonfinite.output;
}
