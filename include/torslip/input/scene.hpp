// The scene file, parsed and validated once into typed structs (SI units throughout).
// Every key of the scene file is read here and nowhere else; an unknown key is an error.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "torslip/errors.hpp"

namespace torslip {

struct BodyConfig {
  bool rigid = false;  // the word `rigid` in the scene (only the second body may be rigid)
  double E = 0.0;      // Young's modulus, Pa
  double nu = 0.0;     // Poisson's ratio
  double shear_modulus() const { return E / (2.0 * (1.0 + nu)); }
  Mark mark;
};

// Two spheres (R2 = infinity: a sphere on a flat), Hertz theory gives the contact circle.
struct HertzConfig {
  double R1 = 0.0;  // m
  double R2 = 0.0;  // m; std::numeric_limits<double>::infinity() when left out
  double P = 0.0;   // normal load, N
  Mark mark;
};

enum class Shape { circle, ellipse, rectangle, polygon };

struct PressureConfig {
  enum class Kind { uniform, hertz } kind = Kind::uniform;
  double value = 0.0;  // uniform: the pressure, Pa; hertz: the peak pressure p0, Pa
};

struct RegionConfig {
  Shape shape = Shape::circle;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();     // m (circle, ellipse, rectangle)
  double radius = 0.0;                                  // circle, m
  Eigen::Vector2d semi_axes = Eigen::Vector2d::Zero();  // ellipse, m
  Eigen::Vector2d size = Eigen::Vector2d::Zero();       // rectangle: full side lengths, m
  double angle = 0.0;                                   // ellipse, rectangle: rad, CCW from x
  std::vector<Eigen::Vector2d> vertices;                // polygon, m, either orientation
  PressureConfig pressure;
  std::optional<double> friction;  // overrides the scene's friction
  Mark mark;                       // where the region's entry starts
};

struct ContactConfig {
  std::optional<HertzConfig> hertz;  // exactly one of hertz | regions
  std::vector<RegionConfig> regions;
};

// Largest accepted grid.n (up to n² = 16.8 million elements already).
inline constexpr int max_grid_n = 4096;

struct GridConfig {
  int n = 0;       // elements across the contact's larger extent (>= 2), or 0
  double h = 0.0;  // element side, m (> 0), or 0
  Mark mark;
};

enum class Control { moment, twist };

struct SegmentConfig {
  enum class Kind { ramp, hold, cycle, table, file, repeat } kind = Kind::ramp;
  // ramp
  double to = 0.0;
  int steps = 0;  // ramp, hold
  // cycle
  double amplitude = 0.0;
  double mean = 0.0;
  int cycles = 0;
  int steps_per_cycle = 0;
  enum class Wave { sine, triangle } shape = Wave::sine;
  double growth = 1.0;  // cycle: amplitude factor from one cycle to the next (1: constant)
  // table, file: the values, one step each (file: read at parse time)
  std::vector<double> values;
  std::string path;  // file, as written in the scene (resolved against the scene's folder)
  // repeat
  int times = 0;
  std::vector<SegmentConfig> segments;
  Mark mark;
};

// Largest accepted number of steps in an expanded history (a guard against runaway `repeat`s).
inline constexpr long long max_history_steps = 10'000'000;

struct HistoryConfig {
  Control control = Control::moment;
  std::vector<SegmentConfig> segments;
  Mark mark;
};

enum class Method { automatic, cone, paper_lp, paper_nlp, axisym };
// How the influence operator is held: auto picks by size (docs/PERFORMANCE.md).
enum class OperatorChoice { automatic, dense, fft };

// Rings across the radius on the axisymmetric path when `solver.rings` is left out: the twist of
// configs/lubkin_axisym.yaml is then 0.0014 % from Lubkin's at 0.3 N·m and within 0.03 % of it at
// every step of the ramp (Axisym.LubkinRampWithTheDefaultRings, docs/VALIDATION.md), and the
// set-up and the 30 steps take about 0.02 s (docs/VALIDATION.md).
inline constexpr int default_rings = 100;
// Largest accepted solver.rings (the influence matrix is n² doubles: 134 MB at 4096).
inline constexpr int max_rings = 4096;

struct SolverConfig {
  Method method = Method::automatic;
  OperatorChoice operator_kind = OperatorChoice::automatic;  // key `operator`
  double tolerance = 1.0e-10;  // largest relative violation of the contact conditions accepted
  int max_iterations = 100;    // per (sub-)step
  int max_bisections = 10;     // a failing step is split at most this many times (2^10 sub-steps)
  int rings = 0;               // rings across the radius on the axisymmetric path; 0: default_rings
  bool lattice_preconditioner = true;  // key preconditioner (auto | diagonal): cone's CG with FFT products
  bool nested_start = true;    // key nested_start (auto | off): cone starts large FFT steps from a coarser grid
  Mark mark;
  Mark method_mark, operator_mark, rings_mark;  // where those keys' values are (line 0 when left out)
};

// Deflate level of the /fields datasets when output.compression is left out or true: the fields of
// configs/deresiewicz.yaml take 1.23 MB instead of 2.05, for 0.17 ms an append instead of 0.07
// (levels 1 and 9 differ from it by under 1 % in size; docs/OUTPUT.md, "Compression").
inline constexpr int default_compression = 4;

struct OutputConfig {
  std::string file;  // HDF5, may be empty (no HDF5 output)
  std::string csv;   // may be empty (no CSV output)
  bool traction = false;  // /fields/traction
  bool state = false;     // /fields/state
  int compression = default_compression;  // deflate level 1-9 of the /fields datasets; 0: none
  Mark file_mark, csv_mark, fields_mark;  // where `file`, `csv` and `fields` are written in the scene
};

struct SceneConfig {
  std::string path;    // the scene file as given (for messages and to resolve relative paths)
  std::string text;    // the whole file, stored in the output's `config` attribute
  std::string title;
  BodyConfig body1, body2;
  std::optional<double> friction;  // global Coulomb coefficient
  ContactConfig contact;
  GridConfig grid;
  HistoryConfig history;
  SolverConfig solver;
  OutputConfig output;
};

// Why the contact cannot be solved in rings (empty when it can): it must be one circle with an
// axisymmetric pressure, that is contact.hertz or a single circle region (uniform or Hertz pressure).
std::string axisymmetric_contact_obstacle(const SceneConfig& scene);

// The step solver the scene runs with: `auto` becomes `axisym` when the contact can be solved in
// rings, no per-element field is asked for (output.fields: traction and state maps need the 2D
// grid) and solver.operator is left at auto (an explicit operator asks for the 2D grid), and `cone`
// otherwise (an explicit `axisym` records the fields per ring). Throws InputError for a choice that
// cannot hold: `axisym` on a scene that is not axisymmetric (key solver.method) or with an explicit
// operator (solver.operator); `solver.rings` on a scene that runs on the 2D grid (solver.rings).
Method resolved_method(const SceneConfig& scene);

// Reads and validates a scene file. Throws InputError naming file:line:column and the key.
SceneConfig load_scene(const std::string& path);
// Same, from text; `name` stands for the file in messages and relative paths resolve against
// `base_dir`.
SceneConfig parse_scene(const std::string& text, const std::string& name,
                        const std::string& base_dir = ".");

}  // namespace torslip
