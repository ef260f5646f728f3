// The fatigue criteria on synthetic histories whose answers are known in closed form: each index 1
// on its fatigue limit, the circumscribed hypersphere of a non-proportional path, the critical
// plane of a uniaxial history, invariance under a rotation of axes, the plane search's convergence.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "torslip/stress/fatigue.hpp"

namespace torslip {
namespace {

constexpr double pi = std::numbers::pi;
const FatigueLimits steel{4.0e8, 2.6e8};  // σw, τw of a bearing steel, Pa

// Components in the order xx, yy, zz, yz, xz, xy.
enum { xx, yy, zz, yz, xz, xy };

// A cycle of `steps` samples of amplitude·sin(ωt + phase) in one component (the extremes sampled
// when steps is a multiple of 4).
StressHistory sinusoid(int component, double amplitude, double phase = 0.0, int steps = 64) {
  StressHistory h = StressHistory::Zero(steps, 6);
  for (int t = 0; t < steps; ++t) h(t, component) = amplitude * std::sin(2.0 * pi * t / steps + phase);
  return h;
}

// The history in axes rotated by R: σ' = R σ Rᵀ at every step.
StressHistory rotated(const StressHistory& h, const Eigen::Matrix3d& r) {
  StressHistory out(h.rows(), 6);
  for (Eigen::Index t = 0; t < h.rows(); ++t) {
    Eigen::Matrix3d s;
    s << h(t, xx), h(t, xy), h(t, xz), h(t, xy), h(t, yy), h(t, yz), h(t, xz), h(t, yz), h(t, zz);
    const Eigen::Matrix3d q = r * s * r.transpose();
    out.row(t) << q(0, 0), q(1, 1), q(2, 2), q(1, 2), q(0, 2), q(0, 1);
  }
  return out;
}

// A non-proportional history with every component, a mean stress and two frequencies.
StressHistory general_history() {
  const int steps = 48;
  StressHistory h(steps, 6);
  for (int t = 0; t < steps; ++t) {
    const double w = 2.0 * pi * t / steps;
    h.row(t) << 1.0e8 + 2.0e8 * std::sin(w), -5.0e7 + 8.0e7 * std::cos(w), -1.2e8 * std::sin(2.0 * w + 0.3),
        6.0e7 * std::cos(w + 0.7), 3.0e7 * std::sin(w - 0.4), 1.1e8 * std::sin(w + 1.1);
  }
  return h;
}

double criterion(const StressHistory& h, FatigueCriterion c, const PlaneSearch& search = {}) {
  return fatigue_index(h, c, steel, search);
}

// Fully reversed tension at σw and torsion at τw are each on the fatigue limit. The invariant
// criteria are exact but for the enclosing ball's tolerance (1e-10); the plane search's finest
// step of 1e-5 rad leaves an error of order its square.
TEST(Fatigue, EachCriterionIsOneOnItsTensionAndTorsionLimits) {
  for (const FatigueCriterion c :
       {FatigueCriterion::crossland, FatigueCriterion::dang_van, FatigueCriterion::findley}) {
    SCOPED_TRACE(fatigue_criterion_name(c));
    EXPECT_NEAR(criterion(sinusoid(xx, steel.sigma_w), c), 1.0, 1e-8);
    EXPECT_NEAR(criterion(sinusoid(xy, steel.tau_w), c), 1.0, 1e-8);
    EXPECT_NEAR(criterion(sinusoid(zz, 0.5 * steel.sigma_w), c), 0.5,
                1e-8);  // the index scales with the load
  }
  // Smith-Watson-Topper is a tensile criterion of σw alone: in torsion it predicts the limit τ = σw
  // (the principal stress ±τ on the 45° plane), so at τw its index is τw/σw.
  EXPECT_NEAR(criterion(sinusoid(xx, steel.sigma_w), FatigueCriterion::swt), 1.0, 1e-8);
  EXPECT_NEAR(criterion(sinusoid(xy, steel.sigma_w), FatigueCriterion::swt), 1.0, 1e-8);
  EXPECT_NEAR(criterion(sinusoid(xy, steel.tau_w), FatigueCriterion::swt), steel.tau_w / steel.sigma_w, 1e-8);
}

// σxx = σa sin ωt, σxy = τa cos ωt: the deviatoric path is an ellipse of semi-axes σa/√3 and τa,
// whose smallest circumscribed circle has the larger semi-axis as radius.
TEST(Fatigue, OutOfPhaseTensionTorsionHasTheEllipsesCircumscribedRadius) {
  for (const double tau_a : {1.0e8, 2.0e8, 3.0e8}) {
    const double sigma_a = 3.0e8;
    StressHistory h = sinusoid(xx, sigma_a) + sinusoid(xy, tau_a, 0.5 * pi);
    const InvariantIndices inv = invariant_indices(h, steel);
    const double radius = std::max(sigma_a / std::sqrt(3.0), tau_a);
    EXPECT_NEAR(inv.sqrt_j2_amplitude, radius, 1e-9 * radius);
    EXPECT_NEAR(inv.hydrostatic_max, sigma_a / 3.0, 1e-6);
    const double alpha = 3.0 * steel.tau_w / steel.sigma_w - std::sqrt(3.0);
    EXPECT_NEAR(inv.crossland, (radius + alpha * sigma_a / 3.0) / steel.tau_w, 1e-9);
  }
}

// An equilateral triangle of side s in the deviatoric plane: circumscribed radius s/√3, where half
// the longest chord (the path's range) would say s/2.
TEST(Fatigue, TrianglePathIsNotHalfItsLongestChord) {
  const double s = 2.0e8;
  StressHistory h = StressHistory::Zero(3, 6);
  for (int t = 0; t < 3; ++t) {
    h(t, yz) = s / std::sqrt(3.0) * std::cos(2.0 * pi * t / 3.0);
    h(t, xy) = s / std::sqrt(3.0) * std::sin(2.0 * pi * t / 3.0);
  }
  EXPECT_NEAR(invariant_indices(h, steel).sqrt_j2_amplitude, s / std::sqrt(3.0), 1e-9 * s);
}

// Torsion of amplitude τa about a static tension σm: Dang Van's mesoscopic shear is taken about the
// path's centre, so the mean deviator drops out and τ_meso = τa, with p_h = σm/3 throughout.
TEST(Fatigue, DangVanMeasuresShearAboutThePathsCentre) {
  const double tau_a = 1.5e8, sigma_m = 1.2e8;
  StressHistory h = sinusoid(xy, tau_a);
  h.col(xx).setConstant(sigma_m);
  const double a = 3.0 * steel.tau_w / steel.sigma_w - 1.5;
  EXPECT_NEAR(invariant_indices(h, steel).dang_van, (tau_a + a * sigma_m / 3.0) / steel.tau_w, 1e-9);
}

// Uniaxial σxx: Findley's critical normal makes the angle θ with x where tan 2θ = 1/k; SWT's is x.
TEST(Fatigue, PlaneSearchFindsTheKnownPlaneOfAUniaxialHistory) {
  const StressHistory h = sinusoid(xx, 3.0e8);
  const double s = steel.sigma_w, t = steel.tau_w;
  const double k = (2.0 * t - s) / (2.0 * std::sqrt(t * (s - t)));
  const CriticalPlane f = findley(h, steel);
  EXPECT_NEAR(std::acos(std::abs(f.normal.x())), 0.5 * std::atan(1.0 / k), 1e-4);
  EXPECT_NEAR(f.value, 0.75, 1e-8);
  const CriticalPlane w = smith_watson_topper(h, steel);
  EXPECT_NEAR(std::abs(w.normal.x()), 1.0, 1e-8);
  EXPECT_NEAR(w.value, 0.75, 1e-8);
}

// The indices are properties of the tensor history, not of the axes it is written in.
TEST(Fatigue, IndicesAreInvariantUnderARotationOfAxes) {
  const StressHistory h = general_history();
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()) *
                             Eigen::AngleAxisd(2.1, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  const StressHistory g = rotated(h, r);
  for (const FatigueCriterion c : {FatigueCriterion::crossland, FatigueCriterion::dang_van,
                                   FatigueCriterion::findley, FatigueCriterion::swt}) {
    SCOPED_TRACE(fatigue_criterion_name(c));
    const double a = criterion(h, c), b = criterion(g, c);
    EXPECT_GT(a, 0.1);
    EXPECT_NEAR(a, b, 1e-8 * a);
  }
}

// The grid alone is off by an amount that falls as the grid is refined; the climb from the grid's
// best normals reaches the same maximum from 20°, 10° and 5° grids, above every grid value.
TEST(Fatigue, PlaneSearchConvergesAsTheGridIsRefined) {
  const StressHistory h = general_history();
  PlaneSearch fine;
  fine.coarse_step = 1.0 * pi / 180.0;
  const double best = findley(h, steel, fine).value;
  double previous_error = 1.0;
  for (const double degrees : {20.0, 10.0, 5.0}) {
    SCOPED_TRACE(degrees);
    PlaneSearch search;
    search.coarse_step = degrees * pi / 180.0;
    EXPECT_NEAR(findley(h, steel, search).value, best, 1e-9 * best);
    search.refine = false;
    const double error = best - findley(h, steel, search).value;
    EXPECT_GE(error, -1e-12);
    EXPECT_LT(error, previous_error);
    previous_error = error;
  }
}

TEST(Fatigue, EnclosingBallHoldsEveryPointAndIsTight) {
  Eigen::MatrixXd points = Eigen::MatrixXd::Random(5, 200);
  const EnclosingBall ball = minimum_enclosing_ball(points, 1e-12);
  const double outer = (points.colwise() - ball.centre).colwise().norm().maxCoeff();
  EXPECT_LE(outer, ball.radius * (1.0 + 1e-14));
  // Any other centre needs a larger ball.
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd moved = ball.centre + 1e-3 * Eigen::VectorXd::Random(5);
    EXPECT_GT((points.colwise() - moved).colwise().norm().maxCoeff(), ball.radius * (1.0 - 1e-12));
  }
  EXPECT_EQ(minimum_enclosing_ball(Eigen::MatrixXd::Ones(5, 4)).radius, 0.0);
}

// The plane's circle (the shear path's) agrees with the general ball, on scattered points and on
// a path with many points on its circle.
TEST(Fatigue, SmallestCircleAgreesWithTheBall) {
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix2Xd points = Eigen::Matrix2Xd::Random(2, 5 + 7 * trial);
    EXPECT_NEAR(smallest_circle_radius(points), minimum_enclosing_ball(points).radius, 1e-12);
  }
  Eigen::Matrix2Xd ring(2, 40);
  for (int t = 0; t < 40; ++t) ring.col(t) << 3.0 * std::cos(0.3 * t), 3.0 * std::sin(0.3 * t);
  EXPECT_NEAR(smallest_circle_radius(ring), 3.0, 1e-12);
}

TEST(Fatigue, RuizIsTheProductOfTensionTractionAndSlip) {
  Eigen::VectorXd sigma(3), q(3), slip(3);
  sigma << 3.0e8, -1.0e8, 2.0e8;
  q << 1.0e8, 1.0e8, -5.0e7;
  slip << 2.0e-6, 2.0e-6, 1.0e-6;
  const Eigen::VectorXd k = ruiz_parameter(sigma, q, slip, 1.0e10);
  EXPECT_DOUBLE_EQ(k(0), 3.0e8 * 1.0e8 * 2.0e-6 / 1.0e10);
  EXPECT_EQ(k(1), 0.0);  // compression opens no crack
  EXPECT_DOUBLE_EQ(k(2), 2.0e8 * 5.0e7 * 1.0e-6 / 1.0e10);
  EXPECT_THROW(ruiz_parameter(sigma, q, Eigen::VectorXd(2)), std::invalid_argument);
}

// A box of 2 depths × 3 points whose point (d, i) carries fully reversed tension of amplitude
// (1 + i + 3d)·50 MPa: each index is its amplitude over σw, the largest at the last point.
TEST(Fatigue, MapJudgesEachPointOfTheBoxAlone) {
  const StressHistory unit = sinusoid(xx, 1.0, 0.0, 16);
  std::vector<StressBox> boxes(16, StressBox(2, Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, 3)));
  for (int s = 0; s < 16; ++s)
    for (int d = 0; d < 2; ++d)
      for (int i = 0; i < 3; ++i) boxes[s][d].col(i) = (1 + i + 3 * d) * 5.0e7 * unit.row(s).transpose();
  for (const FatigueCriterion c : {FatigueCriterion::crossland, FatigueCriterion::findley}) {
    const FatigueMap map = fatigue_map(boxes, c, steel);
    for (int d = 0; d < 2; ++d)
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(map.index(d, i), (1 + i + 3 * d) * 5.0e7 / steel.sigma_w, 1e-8);
    EXPECT_EQ(map.max_depth, 1);
    EXPECT_EQ(map.max_point, 2);
    EXPECT_NEAR(map.max, 0.75, 1e-8);
  }
  boxes[3].pop_back();
  EXPECT_THROW(fatigue_map(boxes, FatigueCriterion::crossland, steel), std::invalid_argument);
}

TEST(Fatigue, BadLimitsAndNamesAreRefused) {
  const StressHistory h = sinusoid(xx, 1.0e8);
  EXPECT_THROW(parse_fatigue_criterion("crosland"), std::invalid_argument);
  EXPECT_EQ(parse_fatigue_criterion("dang_van"), FatigueCriterion::dang_van);
  EXPECT_THROW(fatigue_index(h, FatigueCriterion::ruiz, steel), std::invalid_argument);
  EXPECT_THROW(fatigue_index(h, FatigueCriterion::findley, {4.0e8, 1.9e8}), std::invalid_argument);
  EXPECT_THROW(fatigue_index(h, FatigueCriterion::crossland, {4.0e8, 0.0}), std::invalid_argument);
  EXPECT_THROW(fatigue_index(StressHistory(0, 6), FatigueCriterion::crossland, steel), std::invalid_argument);
}

}  // namespace
}  // namespace torslip
