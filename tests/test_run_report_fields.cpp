// The fields as an analyst reads them: deflate compression of /fields (on by default at level 4,
// off on request, the same numbers either way; the series never compressed), the scene key
// output.compression, and the fields of the ring path (an explicit solver.method: axisym).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "run_report_support.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/input/solver_choice.hpp"

namespace fs = std::filesystem;
using torslip::testing::H5File;

namespace {

fs::path temp_dir(const std::string& name) { return torslip::testing::temp_dir("run_report_fields", name); }

const std::string kSpheres =
    "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
    "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: {n: 16}\n"
    "history:\n  control: moment\n  segments:\n    - ramp: {to: 0.3, steps: 6}\n    - ramp: {to: -0.2, "
    "steps: 5}\n";

// Runs `scene` quietly into D/NAME.h5; the exit status.
int run(const fs::path& d, const std::string& name, const std::string& scene) {
  const std::string path = torslip::testing::write_file(d / (name + ".yaml"), scene);
  const std::string cmd = std::string(TORSLIP_BINARY) + " run " + path + " -o " +
                          (d / (name + ".h5")).string() + " --csv " + (d / (name + ".csv")).string() +
                          " --quiet 2>&1";
  const torslip::testing::CommandResult r = torslip::testing::capture(cmd);
  // Quiet but for the scene's warnings (16 across leaves the slip annulus at 0.3 N*m under 2 elements).
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);)
    EXPECT_EQ(line.rfind("torslip: warning: ", 0), 0u) << name << ": " << line;
  return r.status;
}

// The deflate level of a dataset's one filter (0: none), -1 for any other pipeline.
int deflate_level(const H5File& f, const char* path) {
  const auto fs = torslip::testing::filters(f, path);
  if (fs.empty()) return 0;
  return fs.size() == 1 && fs[0].first == H5Z_FILTER_DEFLATE ? static_cast<int>(fs[0].second) : -1;
}

torslip::SceneConfig parse(const std::string& output) {
  return torslip::parse_scene(kSpheres + "output: " + output + "\n", "c.yaml");
}

}  // namespace

TEST(Compression, OnByDefaultForTheFieldsOnlyOffWhenAskedSameNumbers) {
  const fs::path d = temp_dir("filters");
  // The dense operator: FFTW may plan its transforms differently from one run to the next, which
  // changes the last bits of the result; the assembled matrix does not.
  const std::string base = kSpheres + "solver: {operator: dense}\n",
                    fields = "output: {fields: [traction, state]";
  ASSERT_EQ(run(d, "default", base + fields + "}\n"), 0);
  ASSERT_EQ(run(d, "off", base + fields + ", compression: false}\n"), 0);
  ASSERT_EQ(run(d, "zero", base + fields + ", compression: 0}\n"), 0);
  ASSERT_EQ(run(d, "nine", base + fields + ", compression: 9}\n"), 0);
  const H5File on((d / "default.h5").string()), off((d / "off.h5").string()), zero((d / "zero.h5").string()),
      nine((d / "nine.h5").string());
  for (const char* p : {"/fields/traction", "/fields/state"}) {
    SCOPED_TRACE(p);
    EXPECT_EQ(deflate_level(on, p), 4);
    EXPECT_EQ(deflate_level(off, p), 0);
    EXPECT_EQ(deflate_level(zero, p), 0);
    EXPECT_EQ(deflate_level(nine, p), 9);
    const std::vector<double> a = torslip::testing::doubles(on, p), b = torslip::testing::doubles(off, p),
                              c = torslip::testing::doubles(nine, p);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(std::memcmp(&a[i], &b[i], sizeof(double)), 0) << i;
      ASSERT_EQ(std::memcmp(&a[i], &c[i], sizeof(double)), 0) << i;
    }
    std::printf("[compression] %s: %llu bytes at level 4, %llu at 9, %llu uncompressed\n", p,
                static_cast<unsigned long long>(torslip::testing::storage_bytes(on, p)),
                static_cast<unsigned long long>(torslip::testing::storage_bytes(nine, p)),
                static_cast<unsigned long long>(torslip::testing::storage_bytes(off, p)));
    EXPECT_LT(torslip::testing::storage_bytes(on, p), torslip::testing::storage_bytes(off, p));
  }
  for (const char* p : {"/series/M", "/series/step", "/grid/x"}) {
    SCOPED_TRACE(p);
    EXPECT_TRUE(torslip::testing::filters(on, p).empty()) << "the series and the grid stay uncompressed";
    EXPECT_EQ(torslip::testing::doubles(on, p), torslip::testing::doubles(off, p));
  }
}

TEST(Compression, SceneKey) {
  EXPECT_EQ(torslip::parse_scene(kSpheres, "c.yaml").output.compression, 4) << "on by default";
  EXPECT_EQ(torslip::default_compression, 4);
  EXPECT_EQ(parse("{compression: true}").output.compression, 4);
  EXPECT_EQ(parse("{compression: false}").output.compression, 0);
  EXPECT_EQ(parse("{compression: 0}").output.compression, 0);
  EXPECT_EQ(parse("{compression: 1}").output.compression, 1);
  EXPECT_EQ(parse("{compression: 9}").output.compression, 9);
  struct Bad {
    const char* value;
    const char* says;
  } bad[] = {{"10", "must be between 0 and 9, got 10"},
             {"-1", "must be between 0 and 9, got -1"},
             {"2.5", "expected a whole number"},
             {"yes", "expected true, false or a deflate level 0 to 9, got 'yes'"},
             {"[4]", "expected true, false or a deflate level 0 to 9, got a list"},
             {"\"4\"", "expected a number, got the text '4'"}};
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.value);
    try {
      parse(std::string("{compression: ") + b.value + "}");
      ADD_FAILURE() << "accepted";
    } catch (const torslip::InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.key(), "output.compression");
      EXPECT_EQ(e.mark().line, 13);
      EXPECT_EQ(e.mark().column, 23);
      EXPECT_NE(what.find(b.says), std::string::npos) << what;
    }
  }
}

// An explicit method axisym records the fields per ring: /fields/traction holds (0, τ_i), the
// ring's circumferential traction at its place on the +x axis, /fields/state its stick or slip,
// and /grid/r_inner, /grid/r_outer the ring radii. `auto` with fields still takes the 2D grid.
TEST(RingFields, ExplicitAxisymWritesTractionAndStatePerRing) {
  const fs::path d = temp_dir("rings");
  const std::string scene =
      kSpheres + "solver: {method: axisym, rings: 40}\noutput: {fields: [traction, state]}\n";
  EXPECT_EQ(torslip::resolved_method(torslip::parse_scene(scene, "r.yaml")), torslip::Method::axisym);
  EXPECT_EQ(
      torslip::resolved_method(torslip::parse_scene(kSpheres + "output: {fields: [state]}\n", "a.yaml")),
      torslip::Method::cone)
      << "auto keeps the 2D grid when fields are asked for";
  ASSERT_EQ(run(d, "rings", scene), 0);
  const H5File f((d / "rings.h5").string());
  EXPECT_EQ(torslip::testing::shape(f, "/fields/traction"), (std::vector<hsize_t>{11, 40, 2}));
  EXPECT_EQ(torslip::testing::shape(f, "/fields/state"), (std::vector<hsize_t>{11, 40}));
  const std::vector<double> lo = torslip::testing::doubles(f, "/grid/r_inner"),
                            hi = torslip::testing::doubles(f, "/grid/r_outer");
  const std::vector<double> x = torslip::testing::doubles(f, "/grid/x"),
                            area = torslip::testing::doubles(f, "/grid/area");
  const std::vector<double> pressure = torslip::testing::doubles(f, "/grid/pressure");
  const std::vector<double> tr = torslip::testing::doubles(f, "/fields/traction");
  const std::vector<double> st = torslip::testing::doubles(f, "/fields/state");
  const std::vector<double> M = torslip::testing::doubles(f, "/series/M");
  const std::vector<double> stick = torslip::testing::doubles(f, "/series/stick_fraction");
  ASSERT_EQ(lo.size(), 40u);
  ASSERT_EQ(hi.size(), 40u);
  EXPECT_EQ(lo[0], 0.0);
  for (int i = 0; i + 1 < 40; ++i) EXPECT_EQ(hi[i], lo[i + 1]) << i;
  const double a = hi[39], pi = std::acos(-1.0);
  for (int k = 0; k < 11; ++k) {
    double moment = 0.0, stick_area = 0.0;
    for (int i = 0; i < 40; ++i) {
      const double tx = tr[(k * 40 + i) * 2], ty = tr[(k * 40 + i) * 2 + 1];
      EXPECT_EQ(tx, 0.0) << "circumferential only";
      EXPECT_LE(std::abs(ty), 0.1 * pressure[i] * (1.0 + 1e-9)) << "within the friction bound f p";
      // Σ τ_i m_i with m_i = 2π (hi³ − lo³)/3, the annulus moment of a unit traction.
      moment += ty * 2.0 * pi / 3.0 * (hi[i] * hi[i] * hi[i] - lo[i] * lo[i] * lo[i]);
      if (st[k * 40 + i] == 0.0) stick_area += area[i];
    }
    EXPECT_NEAR(moment, M[k], 1e-9 * std::abs(M[k]) + 1e-15) << "step " << k;
    EXPECT_NEAR(stick_area / (pi * a * a), stick[k], 1e-12) << "step " << k;
  }
  const H5File g((d / "rings.h5").string());
  EXPECT_EQ(torslip::testing::number_attribute(g, "rings").value_or(0), 40.0);
  EXPECT_NEAR(x[0] - 0.0, 2.0 / 3.0 * hi[0], 1e-15 * hi[0])
      << "the first ring, a disc, at (2/3) of its radius";
  std::printf("[ring fields] 40 rings, 11 steps: Σ τ m = M at every step; final stick fraction %.4f\n",
              stick[10]);
}

// Where the normal load changes, /fields/pressure is a field of every step (steps × elements):
// each element's force over its area at that step's load. The cells' integrals of the Hertz
// pressure are exact, so Σ p_k A_k is the load to rounding; the central element's mean pressure is
// p0 (1 − h²/(12 a²) + …) with p0 = 3P/(2πa²), a ∝ P^(1/3).
TEST(PressureField, EveryStepWhereTheLoadChanges) {
  const fs::path d = temp_dir("pressure");
  const std::string scene =
      "bodies:\n  - {E: 207.0e9, nu: 0.3}\n  - {E: 207.0e9, nu: 0.3}\nfriction: 0.1\n"
      "contact:\n  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}\ngrid: {n: 31}\n"
      "history:\n  control: {x: force}\n  segments:\n    - ramp: {to: {P: 19200.0, Fx: 300.0}, steps: 4}\n"
      "    - ramp: {to: {P: 4800.0}, steps: 3}\noutput: {fields: [pressure]}\n";
  ASSERT_EQ(run(d, "pressure", scene), 0);
  const H5File f((d / "pressure.h5").string());
  const std::vector<double> area = torslip::testing::doubles(f, "/grid/area"),
                            x = torslip::testing::doubles(f, "/grid/x"),
                            y = torslip::testing::doubles(f, "/grid/y");
  const std::size_t n = area.size();
  ASSERT_EQ(torslip::testing::shape(f, "/fields/pressure"), (std::vector<hsize_t>{7, n}));
  const std::vector<double> p = torslip::testing::doubles(f, "/fields/pressure");
  const std::vector<double> P = torslip::testing::doubles(f, "/series/P");
  const std::vector<double> a = torslip::testing::doubles(f, "/series/contact_radius");
  std::size_t centre = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (std::hypot(x[k], y[k]) < std::hypot(x[centre], y[centre])) centre = k;
  const double h = std::sqrt(area[centre]), pi = std::acos(-1.0);
  for (std::size_t s = 0; s < 7; ++s) {
    double load = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_GE(p[s * n + k], 0.0);
      load += p[s * n + k] * area[k];
    }
    const double ratio = h / a[s];
    EXPECT_NEAR(load / P[s], 1.0, 1e-12) << "step " << s;
    const double p0 = 3.0 * P[s] / (2.0 * pi * a[s] * a[s]);
    EXPECT_NEAR(p[s * n + centre] / p0, 1.0, ratio * ratio / 6.0) << "step " << s;
  }
  EXPECT_LT(p[6 * n + centre], p[3 * n + centre]) << "the load fell from step 3 to 6";
}

// `left_out` names the fields output.fields leaves out: with the pressure stored it does not say
// that no field was computed or stored.
TEST(LeftOut, NamesTheFieldsNotAskedFor) {
  const fs::path d = temp_dir("left_out");
  const auto left_out = [&](const std::string& name, const std::string& output) {
    EXPECT_EQ(run(d, name, kSpheres + "solver: {method: cone}\n" + output), 0) << name;
    return torslip::testing::text_attribute(H5File((d / (name + ".h5")).string()), "left_out").value_or("");
  };
  EXPECT_EQ(left_out("none", ""),
            "the per-element fields (output.fields asks for none): neither computed nor stored");
  EXPECT_EQ(
      left_out("pressure", "output: {fields: [pressure]}\n"),
      "the fields traction, state, slip, slip_accumulated, dissipation_density (not in output.fields): not "
      "stored");
  EXPECT_EQ(left_out("all_but_state",
                     "output: {fields: [traction, slip, slip_accumulated, dissipation_density, pressure]}\n"),
            "the field state (not in output.fields): not stored");
  EXPECT_EQ(left_out("all",
                     "output: {fields: [traction, state, slip, slip_accumulated, dissipation_density, "
                     "pressure]}\n"),
            "nothing");
}
