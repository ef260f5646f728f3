// Multiaxial fatigue indices of a stress history at one material point (docs/THEORY.md,
// "Fatigue criteria"). Pure functions of the history: they know nothing of the solvers, of the
// stress field that produced the history or of the scene.
//
//   a history is a (steps × 6) matrix, one row per step, the components in the order
//   xx, yy, zz, yz, xz, xy (Pa, tension positive), the cycle judged and nothing else
//
// Every index is calibrated by the fully reversed tension-compression and torsion fatigue limits
// σw and τw so that it is 1 on the fatigue limit and scales with the load amplitude (Crossland,
// Dang Van, Findley: 1 at σw in tension and at τw in torsion; Smith-Watson-Topper: a tensile
// criterion of σw alone). Bad limits or an unknown criterion throw std::invalid_argument.
#pragma once
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "torslip/stress/stress.hpp"

namespace torslip {

enum class FatigueCriterion { crossland, dang_van, findley, swt, ruiz };

// "crossland" | "dang_van" | "findley" | "swt" | "ruiz"; anything else throws, naming the choices.
FatigueCriterion parse_fatigue_criterion(std::string_view name);
std::string fatigue_criterion_name(FatigueCriterion criterion);

// Fully reversed fatigue limits, Pa: tension-compression σw and torsion τw.
struct FatigueLimits {
  double sigma_w = 0.0;
  double tau_w = 0.0;
};

// A history's matrix: one row per step, the six components in the order above.
using StressHistory = Eigen::Matrix<double, Eigen::Dynamic, 6>;

// The smallest ball enclosing the columns of `points` (dimension × count): Welzl's algorithm with
// Gärtner's move-to-front heuristic, exact but for rounding. A point counts as outside a trial
// ball when its squared distance exceeds the squared radius by more than `tolerance` times
// (r² + the squared diagonal of the points' box); the radius returned is the largest distance
// from the centre found, so every point is inside the ball. `iterations`: the support pushes made.
struct EnclosingBall {
  Eigen::VectorXd centre;
  double radius = 0.0;
  int iterations = 0;
};
EnclosingBall minimum_enclosing_ball(const Eigen::MatrixXd& points, double tolerance = 1e-12);

// The same in the plane (the shear path on a plane), by Welzl's incremental algorithm: the radius.
double smallest_circle_radius(const Eigen::Matrix2Xd& points);

// The deviatoric path in the five-dimensional space where the Euclidean norm is √J2
// (5 × steps): ((2σxx − σyy − σzz)/(2√3), (σyy − σzz)/2, σyz, σxz, σxy).
Eigen::MatrixXd deviatoric_path(const StressHistory& history);

// The invariant criteria's ingredients: the amplitude of √J2 (the radius of the deviatoric path's
// minimum circumscribed hypersphere), the largest hydrostatic stress over the cycle, and Dang
// Van's largest τ_meso + a p_h (τ_meso the Tresca shear of the deviator minus the sphere's centre).
struct InvariantIndices {
  double sqrt_j2_amplitude = 0.0;  // Pa
  double hydrostatic_max = 0.0;    // Pa
  double crossland = 0.0;          // (√J2,a + α p_max) / τw, α = 3 τw/σw − √3
  double dang_van = 0.0;           // max_t (τ_meso + a p_h) / τw, a = 3 τw/σw − 3/2
  int dang_van_step = 0;           // the step of Dang Van's maximum
};
InvariantIndices invariant_indices(const StressHistory& history, const FatigueLimits& limits);

// The plane search of the critical-plane criteria: a near-uniform grid of normals over the
// hemisphere at `coarse_step` (rad), then a pattern search on the tangent plane from each of the
// `candidates` highest local maxima of the grid (no higher grid normal within 1.05 steps), halving its step
// until it is below `finest_step` (rad).
struct PlaneSearch {
  double coarse_step = 5.0 * 3.14159265358979323846 / 180.0;
  int candidates = 8;
  double finest_step = 1e-5;
  bool refine = true;  // false: the grid's best normal only (to measure the grid's own error)
};

// The critical plane found: the largest value of the criterion over normals, the normal (unit,
// either sign) and the number of planes evaluated.
struct CriticalPlane {
  double value = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double shear_amplitude = 0.0;   // Pa, radius of the circle circumscribing the shear path
  double normal_max = 0.0;        // Pa, the largest normal stress on the plane
  double normal_amplitude = 0.0;  // Pa, half the range of the normal stress on the plane
  int planes = 0;
};

// Findley: max over normals of τa + k σn,max, k = (2τw − σw) / (2 √(τw (σw − τw))) (needs
// σw/2 < τw < σw); `value` is the index, (τa + k σn,max) / (τw √(1 + k²)).
CriticalPlane findley(const StressHistory& history, const FatigueLimits& limits,
                      const PlaneSearch& search = {});
// Smith-Watson-Topper in its stress form: max over normals of √(σn,max σn,a) / σw (0 on a plane
// whose normal stress never reaches tension); `value` is the index.
CriticalPlane smith_watson_topper(const StressHistory& history, const FatigueLimits& limits,
                                  const PlaneSearch& search = {});

// Ruiz's fretting damage parameter at each surface point: κ = max(σt, 0) · |q| · δ, from the
// largest tangential surface stress σt over the cycle (Pa), the traction magnitude (Pa) and the
// slip amplitude δ (m), one value per point; κ in Pa²·m divided by `reference` (Pa²·m; 1 gives κ
// itself). The vectors must have one size.
Eigen::VectorXd ruiz_parameter(const Eigen::VectorXd& tangential_stress, const Eigen::VectorXd& traction,
                               const Eigen::VectorXd& slip_amplitude, double reference = 1.0);

// The index of one history by the named criterion (Ruiz, which needs slip, is refused).
double fatigue_index(const StressHistory& history, FatigueCriterion criterion, const FatigueLimits& limits,
                     const PlaneSearch& search = {});

// Throws std::invalid_argument unless the limits suit the criterion (both positive; Findley:
// σw/2 < τw < σw).
void check_fatigue_limits(FatigueCriterion criterion, const FatigueLimits& limits);

// The index at every point of a stress box over a cycle: boxes[s][d] is the (6 × points) stress
// of step s at depth d (StressField's layout, every step the same depths and points). `index` is
// (depths × points); the largest and where it is (depth and point indices; the caller maps them to
// x, y, z). Each point's history is judged alone, as fatigue_index does.
struct FatigueMap {
  Eigen::MatrixXd index;
  double max = 0.0;
  int max_depth = 0;
  int max_point = 0;
};
FatigueMap fatigue_map(const std::vector<StressBox>& boxes, FatigueCriterion criterion,
                       const FatigueLimits& limits, const PlaneSearch& search = {});

}  // namespace torslip
