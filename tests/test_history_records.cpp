// Measured records as they come (docs/SCENE.md, "file"): a history file with any header, its
// column chosen by name or 1-based index, a time column kept as the series' `time`, separators
// found from the first row; the record's own values stored in the HDF5 file under /records.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "config_fixture.hpp"
#include "hdf5_reading.hpp"
#include "torslip/history/history.hpp"
#include "torslip/run/run_scene.hpp"

using namespace torslip;
using namespace torslip::testing;

namespace {

// The Hertz scene's file segment (line 16, column 13 is the `file` map) with `keys` after its path.
std::string with_file_keys(const std::string& file, const std::string& keys) {
  return replaced(kHertzScene, "{path: histories/measured.csv}", "{path: histories/" + file + keys + "}");
}

const SegmentConfig& file_segment(const SceneConfig& s) { return s.history.segments.back(); }

// A rig's record: time, torque and a shear force, with a unit row under a header of any names.
const char* kRig =
    "t_s;torque_Nm;shear_N\n"
    "0.0;0.01;5\n"
    "0.5;0.02;6\n"
    "1.0;-0.03;7\n";

}  // namespace

class HistoryFile : public Config {
 protected:
  static void SetUpTestSuite() {
    Config::SetUpTestSuite();
    write("histories/rig.csv", kRig);
    write("histories/blank.txt", "0.0  0.1  9\n0.5\t0.2  9\n1.0  0.3  9\n");
    write("histories/back.csv", "t,value\n0.0,0.1\n0.5,0.2\n0.4,0.3\n");
  }
};

TEST_F(HistoryFile, ColumnByNameWithItsTime) {
  const SceneConfig s = parse(with_file_keys("rig.csv", ", column: torque_Nm, time: t_s"));
  const SegmentConfig& f = file_segment(s);
  EXPECT_EQ(f.values, (std::vector<double>{0.01, 0.02, -0.03}));
  EXPECT_EQ(f.record_times, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(f.value_column, "torque_Nm");
  EXPECT_EQ(f.time_column, "t_s");
  // The expanded history carries the times on the file's steps and NaN elsewhere.
  const std::vector<Target> t = expand_history(s.history);
  ASSERT_GE(t.size(), 4u);
  EXPECT_TRUE(std::isnan(t.front().time));
  EXPECT_EQ(t.back().time, 1.0);
  EXPECT_EQ(t.back().value, -0.03);
  EXPECT_TRUE(history_has_times(s.history));
}

TEST_F(HistoryFile, ColumnByIndexWithoutHeader) {
  const SceneConfig s = parse(with_file_keys("blank.txt", ", column: 2, time: 1"));
  EXPECT_EQ(file_segment(s).values, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(file_segment(s).record_times, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(file_segment(s).value_column, "");
}

TEST_F(HistoryFile, TheOldFormsStillRead) {
  // One number per line (the fixture's measured.csv), no time: no time column.
  const SceneConfig s = parse(kHertzScene);
  EXPECT_EQ(file_segment(s).values, (std::vector<double>{0.05, -0.02, 0.15}));
  EXPECT_FALSE(history_has_times(s.history));
  write("histories/value.csv", "time,value\n0.0,0.1\n0.5, 0.2\n");
  EXPECT_EQ(file_segment(parse(with_file_keys("value.csv", ""))).values, (std::vector<double>{0.1, 0.2}));
}

TEST_F(HistoryFile, AColumnThatIsNotThereIsRefusedAtItsKey) {
  const std::string key = "history.segments[4].file.column";
  expect_error(with_file_keys("rig.csv", ", column: torqe_Nm"), "scene.yaml:16:47", key,
               "did you mean 'torque_Nm'?");
  expect_error(with_file_keys("rig.csv", ", column: 4"), "scene.yaml:16:47", key, "has 3 column(s)");
  expect_error(with_file_keys("blank.txt", ", column: torque"), "scene.yaml:16:49", key, "no header row");
  expect_error(with_file_keys("rig.csv", ", column: 0"), "scene.yaml:16:47", key);
  // Without `column`, a header without `value` and more than one column names the way out.
  const InputError e = error_of(with_file_keys("rig.csv", ""));
  EXPECT_EQ(e.mark().line, 1);
  EXPECT_NE(std::string(e.what()).find("choose one with the file segment's `column:` key"),
            std::string::npos);
}

TEST_F(HistoryFile, TimeThatGoesBackIsABadLine) {
  const InputError e = error_of(with_file_keys("back.csv", ", time: t"));
  EXPECT_EQ(e.mark().line, 4);
  EXPECT_EQ(e.mark().column, 1);
  EXPECT_EQ(e.key(), "time");
  EXPECT_NE(std::string(e.what()).find("the time goes back"), std::string::npos);
}

// A run of a record: the series' `time` column is the record's time, and /records/0 holds the
// record as read, beside the series.
TEST_F(HistoryFile, RunKeepsTheTimeAndTheRecord) {
  const std::string history =
      "  control: moment\n  segments:\n    - ramp: {to: 0.01, steps: 2}\n"
      "    - file: {path: " +
      (dir_ / "histories" / "rig.csv").string() + ", column: torque_Nm, time: t_s}\n";
  SceneConfig s = parse_scene(spheres_text(8, history), "rig.yaml", dir_.string());
  const fs::path d = temp_dir("records", "run");
  RunOptions opt;
  opt.hdf5_path = (d / "r.h5").string();
  opt.csv_path = (d / "r.csv").string();
  opt.quiet = true;
  std::ostringstream log, err;
  ASSERT_EQ(run_scene(s, opt, log, err), RunStatus::done) << err.str();
  File f(opt.hdf5_path);
  const std::vector<double> time = read_f64(f.id, "/series/time");
  ASSERT_EQ(time.size(), 5u);
  EXPECT_TRUE(std::isnan(time[0]) && std::isnan(time[1]));
  EXPECT_EQ((std::vector<double>(time.begin() + 2, time.end())), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(read_f64(f.id, "/records/0/value"), (std::vector<double>{0.01, 0.02, -0.03}));
  EXPECT_EQ(read_f64(f.id, "/records/0/time"), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(string_attribute(f.id, "/records/0", "value_column"), "torque_Nm");
  // The reached moment follows the record under moment control.
  const std::vector<double> M = read_f64(f.id, "/series/M");
  EXPECT_NEAR(M.back(), -0.03, 1e-9);  // the solver tolerance 1e-10 of Σ g_k |x_k|, about 1 N·m
}

// A `columns:` file keeps every column the history reads under /records/0: the torsion column as
// `value`, each side channel under its word, with the header's names as attributes.
TEST_F(HistoryFile, RunKeepsEveryColumnOfAColumnsFile) {
  write("histories/channels.csv", "t,torque,shear,load\n0,0.01,20,9600\n1,0.02,-30,9400\n2,-0.01,10,9500\n");
  const auto run_records = [&](const std::string& columns, const std::string& name) {
    const std::string history = "  control: {torsion: moment, x: force}\n  segments:\n    - file: {path: " +
                                (dir_ / "histories" / "channels.csv").string() + ", columns: " + columns +
                                "}\n";
    SceneConfig s = parse_scene(spheres_text(8, history), name + ".yaml", dir_.string());
    const fs::path d = temp_dir("records", name);
    RunOptions opt;
    opt.hdf5_path = (d / "r.h5").string();
    opt.csv_path = (d / "r.csv").string();
    opt.quiet = true;
    std::ostringstream log, err;
    EXPECT_EQ(run_scene(s, opt, log, err), RunStatus::done) << err.str();
    return opt.hdf5_path;
  };
  {
    File f(run_records("{M: torque, Fx: shear, P: load}", "all"));
    EXPECT_EQ(read_f64(f.id, "/records/0/value"), (std::vector<double>{0.01, 0.02, -0.01}));
    EXPECT_EQ(read_f64(f.id, "/records/0/Fx"), (std::vector<double>{20.0, -30.0, 10.0}));
    EXPECT_EQ(read_f64(f.id, "/records/0/P"), (std::vector<double>{9600.0, 9400.0, 9500.0}));
    EXPECT_EQ(string_attribute(f.id, "/records/0", "value_column"), "torque");
    EXPECT_EQ(string_attribute(f.id, "/records/0", "Fx_column"), "shear");
    EXPECT_EQ(string_attribute(f.id, "/records/0", "P_column"), "load");
  }
  File f(run_records("{Fx: shear}", "fx"));  // no torsion column: no `value` of NaNs
  EXPECT_EQ(read_f64(f.id, "/records/0/Fx"), (std::vector<double>{20.0, -30.0, 10.0}));
  EXPECT_EQ(H5Lexists(f.id, "/records/0/value", H5P_DEFAULT), 0);
  EXPECT_EQ(string_attribute(f.id, "/records/0", "value_column"), "");
}
