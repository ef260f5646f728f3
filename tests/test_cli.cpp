// The program end to end: `torslip run` on scene files, its exit status, messages and files.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "exit_status.hpp"
#include "fixtures.hpp"
#include "hdf5_reading.hpp"

namespace fs = std::filesystem;

namespace {

using Result = torslip::testing::CommandResult;
using torslip::testing::replaced;
using torslip::testing::write_file;

// Runs the built program with a shell command line, capturing stdout and stderr together.
Result run(const std::string& args) {
  return torslip::testing::capture(std::string(TORSLIP_BINARY) + " " + args + " 2>&1");
}

fs::path temp_dir(const std::string& name) { return torslip::testing::temp_dir("cli", name); }

// The seed paper's sphere pair (tests/fixtures/spheres.yaml) without its history section.
const std::string kSpheres = [] {
  const std::string s = torslip::testing::fixture_text("spheres.yaml");
  return s.substr(0, s.find("history:"));
}();

long series_length(const std::string& file, const std::string& name) {
  return torslip::testing::first_dimension(file, name);
}

bool has_attribute(const std::string& file, const std::string& name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const bool ok = H5Aexists(f, name.c_str()) > 0;
  H5Fclose(f);
  return ok;
}

}  // namespace

TEST(Cli, DefaultSceneWritesEveryNameOfTheInterface) {
  const fs::path d = temp_dir("default");
  const std::string h5 = (d / "lubkin.h5").string(), csv = (d / "lubkin.csv").string();
  const Result r =
      run("run " + std::string(TORSLIP_SOURCE_DIR) + "/configs/lubkin.yaml -o " + h5 + " --csv " + csv);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("exact"), std::string::npos) << r.output;
  for (const char* name : {"step", "segment", "M", "twist", "dx", "dy", "xc", "yc", "stick_fraction",
                           "dissipation", "iterations", "residual", "wall_time"})
    EXPECT_EQ(series_length(h5, std::string("/series/") + name), 30) << name;
  for (const char* name : {"x", "y", "area", "pressure", "friction", "region"})
    EXPECT_GT(series_length(h5, std::string("/grid/") + name), 400) << name;
  EXPECT_EQ(series_length(h5, "/fields/traction"), 30);
  EXPECT_EQ(series_length(h5, "/fields/state"), 30);
  for (const char* a : {"config", "version", "solver", "units"}) EXPECT_TRUE(has_attribute(h5, a)) << a;

  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  for (const char* name : {"step", "segment", "M", "twist", "dx", "dy", "xc", "yc", "stick_fraction",
                           "dissipation", "iterations", "residual", "wall_time"})
    EXPECT_NE(("," + header + ",").find(std::string(",") + name + ","), std::string::npos) << name;
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 30);
}

TEST(Cli, FieldsOnlyWhereAsked) {
  const fs::path d = temp_dir("fields");
  const std::string scene = write_file(
      d / "s.yaml", kSpheres +
                        "history:\n  control: moment\n  segments:\n    - ramp: {to: 0.1, steps: 2}\n"
                        "output: {file: " +
                        (d / "s.h5").string() + ", csv: " + (d / "s.csv").string() + ", fields: []}\n");
  const Result r = run("run " + scene + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(r.output.empty()) << r.output;
  EXPECT_EQ(series_length((d / "s.h5").string(), "/series/M"), 2);
  EXPECT_EQ(series_length((d / "s.h5").string(), "/fields/traction"), -2);  // no such dataset
  EXPECT_EQ(series_length((d / "s.h5").string(), "/fields/state"), -2);
}

TEST(Cli, BadScenesExitOneNamingFileLineColumnAndKey) {
  const fs::path d = temp_dir("bad");
  const std::string history = "history:\n  control: moment\n  segments:\n    - ramp: {to: 0.1, steps: 2}\n";
  struct Case {
    std::string name, text, key;
    int line;
  };
  const std::string s = kSpheres;
  const Case cases[] = {
      {"misspelt", replaced(s, "friction: 0.1", "frction: 0.1") + history, "frction", 4},
      {"negative_modulus", replaced(s, "{E: 207.0e9", "{E: -207.0e9") + history, "bodies[0].E", 2},
      {"missing_section", s, "history", 1},
  };
  for (const Case& c : cases) {
    const std::string path = write_file(d / (c.name + ".yaml"), c.text);
    const Result r = run("run " + path + " -o " + (d / "x.h5").string() + " --csv " + (d / "x.csv").string());
    EXPECT_EQ(r.status, 1) << c.name << ": " << r.output;
    const std::regex where(std::regex_replace(path, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") + ":" +
                           std::to_string(c.line) + ":[0-9]+:");
    EXPECT_TRUE(std::regex_search(r.output, where)) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.key), std::string::npos) << c.name << ": " << r.output;
  }
}

TEST(Cli, GrossSlipUnderMomentControlExitsThreeAndKeepsEveryFinishedStep) {
  // M_max is about 0.524 N*m on this grid (0.523 N*m in rings): the ramp passes it at its ninth
  // step. Both paths share the driver's check.
  for (const char* method : {"cone", "axisym"}) {
    SCOPED_TRACE(method);
    const fs::path d = temp_dir(std::string("gross_") + method);
    const std::string h5 = (d / "g.h5").string(), csv = (d / "g.csv").string();
    const std::string scene = write_file(
        d / "g.yaml", kSpheres +
                          "history:\n  control: moment\n  segments:\n    - ramp: {to: 0.6, steps: 10}\n"
                          "solver: {method: " +
                          method + "}\n");
    const Result r = run("run " + scene + " -o " + h5 + " --csv " + csv);
    EXPECT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("largest moment"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("moment reached"), std::string::npos) << r.output;
    EXPECT_EQ(series_length(h5, "/series/M"), 8);
    std::ifstream in(csv);
    int lines = 0;
    for (std::string line; std::getline(in, line);) ++lines;
    EXPECT_EQ(lines, 1 + 8);
  }
}

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(run("--version").status, 0);
  const Result h = run("--help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.output.find("run"), std::string::npos);
}

// `torslip run --help` lists every exit code, every TORSLIP_* variable the program's sources read
// (found by scanning src/ and apps/ for getenv, so a new one cannot go unlisted) and documentation
// files that exist.
TEST(Cli, RunHelpListsExitCodesEnvironmentAndDocs) {
  const Result h = run("run --help");
  ASSERT_EQ(h.status, 0) << h.output;
  for (int code : {torslip::exit_done, torslip::exit_bad_input, torslip::exit_solver_failed,
                   torslip::exit_gross_slip, torslip::exit_interrupted})
    EXPECT_TRUE(std::regex_search(h.output, std::regex("\n  " + std::to_string(code) + " +[a-z]")))
        << "exit code " << code << " not listed:\n"
        << h.output;
  const std::regex getenv_call(R"re(getenv\("(TORSLIP_[A-Z_]+)"\))re");
  int variables = 0;
  for (const char* dir : {"src", "apps"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(TORSLIP_SOURCE_DIR) / dir)) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path());
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      for (std::sregex_iterator m(text.begin(), text.end(), getenv_call), end; m != end; ++m, ++variables)
        EXPECT_NE(h.output.find((*m)[1].str() + "="), std::string::npos)
            << (*m)[1] << " (read in " << e.path() << ") is not in `torslip run --help`";
    }
  EXPECT_GE(variables, 3);  // TORSLIP_THREADS, TORSLIP_FFTW_WISDOM, TORSLIP_PROGRESS_INTERVAL
  const std::regex doc_path("(/\\S*/docs/[A-Z]+\\.md)");
  int docs = 0;
  for (std::sregex_iterator m(h.output.begin(), h.output.end(), doc_path), end; m != end; ++m, ++docs)
    EXPECT_TRUE(fs::exists((*m)[1].str())) << (*m)[1];
  EXPECT_GE(docs, 3);
}
