// The CSV recorder: header and rows at full precision, its errors, and a writer killed mid-run.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "hdf5_reading.hpp"
#include "recorder_fixture.hpp"
#include "torslip/output/recorders.hpp"

namespace fs = std::filesystem;
using torslip::Column;
using torslip::ContactGrid;
using torslip::CsvRecorder;
using torslip::FieldsRequest;
using torslip::Hdf5Recorder;
using namespace torslip::testing;

namespace {

// ---- CSV ----

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

TEST_F(Csv, HeaderAndRowsRoundTripAtFullPrecision) {
  const fs::path path = dir_ / "sub" / "run.csv";
  {
    CsvRecorder rec(path.string(), columns());
    for (int k = 0; k < 3; ++k) rec.append(row(k));
    rec.close();
    EXPECT_NO_THROW(rec.close());
    EXPECT_THROW(rec.append(row(0)), std::runtime_error);
  }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "step,segment,M,twist,xc,residual,iterations");
  const auto cols = columns();
  for (int k = 0; k < 3; ++k) {
    const auto cells = split(lines[k + 1]);
    ASSERT_EQ(cells.size(), cols.size()) << lines[k + 1];
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const double expected = row(k)[c];
      if (cols[c].integer) {
        EXPECT_EQ(cells[c].find_first_not_of("-0123456789"), std::string::npos) << cells[c];
        EXPECT_EQ(std::stoll(cells[c]), static_cast<long long>(expected));
      } else {
        if (std::isnan(expected)) {
          EXPECT_EQ(cells[c], "nan");
        }
        EXPECT_TRUE(same(std::strtod(cells[c].c_str(), nullptr), expected))
            << cols[c].name << " row " << k << ": " << cells[c];
      }
    }
  }
  EXPECT_EQ(split(lines[3])[6], "1000000000002");
}

TEST_F(Csv, BadRowThrows) {
  CsvRecorder rec((dir_ / "bad.csv").string(), columns());
  EXPECT_THROW(rec.append({1.0, 2.0}), std::runtime_error);
  auto bad = row(0);
  bad[6] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(rec.append(bad), std::runtime_error);
}

TEST_F(Csv, UnwritablePathThrowsNamingThePath) {
  for (const std::string& path : {std::string("/proc/nonexistent/x.csv"), dir_.string()}) {
    try {
      CsvRecorder rec(path, columns());
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("cannot write " + path + ": ", 0), 0u) << e.what();
    }
  }
}

TEST_F(Csv, KilledWriterLeavesEveryFinishedLine) {
  const fs::path path = dir_ / "killed.csv";
  const int status = in_child([&] {
    auto* rec = new CsvRecorder(path.string(), columns());
    for (int k = 0; k < 2; ++k) rec->append(row(k));
    raise(SIGKILL);
  });
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(split(lines[2]).size(), columns().size());
}

}  // namespace
