// Pair compliance, the rectangle integrals of the surface kernel, influence blocks, the dense
// operator.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "adaptive_quadrature.hpp"
#include "fixtures.hpp"
#include "torslip/elastic/influence.hpp"
#include "torslip/geometry/grid.hpp"

namespace torslip {
namespace {

constexpr double kPi = std::numbers::pi;

using torslip::testing::body;
using torslip::testing::rigid;

TEST(Compliance, SumsOverTheDeformableBodies) {
  const double G = 207.0e9 / 2.6;
  const Compliance same = pair_compliance(body(207.0e9, 0.3), body(207.0e9, 0.3));
  EXPECT_NEAR(same.a, 2.0 * 0.7 / G, 1e-15 * same.a);
  EXPECT_NEAR(same.b, 2.0 * 0.3 / G, 1e-15 * same.b);

  const Compliance flat = pair_compliance(body(207.0e9, 0.3), rigid());
  EXPECT_NEAR(flat.a, 0.7 / G, 1e-15 * flat.a);
  EXPECT_NEAR(flat.b, 0.3 / G, 1e-15 * flat.b);

  const double G2 = 70.0e9 / 2.66;
  const Compliance mixed = pair_compliance(body(207.0e9, 0.3), body(70.0e9, 0.33));
  EXPECT_NEAR(mixed.a, 0.7 / G + 0.67 / G2, 1e-15 * mixed.a);
  EXPECT_NEAR(mixed.b, 0.3 / G + 0.33 / G2, 1e-15 * mixed.b);

  EXPECT_THROW(pair_compliance(rigid(), rigid()), InputError);
}

// ---- rectangle integrals against adaptive quadrature of the point kernel ----

using testing::Kernel;
using testing::rectangle_quadrature;

const Kernel inv_r = [](double X, double Y) { return 1.0 / std::hypot(X, Y); };
const Kernel xx = [](double X, double Y) { return X * X / std::pow(std::hypot(X, Y), 3); };
const Kernel yy = [](double X, double Y) { return Y * Y / std::pow(std::hypot(X, Y), 3); };
const Kernel xy = [](double X, double Y) { return X * Y / std::pow(std::hypot(X, Y), 3); };

struct FieldPoint {
  double x, y, hx, hy;  // in units of h
};

class RectangleIntegralsTest : public ::testing::TestWithParam<FieldPoint> {};

TEST_P(RectangleIntegralsTest, MatchAdaptiveQuadrature) {
  const double h = 1e-3;
  const FieldPoint f = GetParam();
  const double x = f.x * h, y = f.y * h, hx = f.hx * h, hy = f.hy * h;
  const RectangleIntegrals I = rectangle_integrals(x, y, hx, hy);
  const double tiny = 1e-14 * I.inv_r;  // for the entries that vanish by symmetry
  auto check = [&](const Kernel& k, double exact, const char* name) {
    const double tol = 1e-11 * std::max(std::abs(exact), tiny);
    const double numeric = rectangle_quadrature(k, x, y, hx, hy, tol);
    if (std::abs(exact) > tiny)
      EXPECT_NEAR(numeric / exact, 1.0, 1e-8) << name;
    else
      EXPECT_NEAR(numeric, exact, 1e-8 * I.inv_r) << name;
  };
  check(inv_r, I.inv_r, "1/r");
  check(xx, I.xx, "X²/r³");
  check(yy, I.yy, "Y²/r³");
  check(xy, I.xy, "XY/r³");
  EXPECT_NEAR(I.inv_r, I.xx + I.yy, 1e-14 * I.inv_r);  // X²/r³ + Y²/r³ = 1/r
}

INSTANTIATE_TEST_SUITE_P(SelfNearFar, RectangleIntegralsTest,
                         ::testing::Values(FieldPoint{0, 0, 1, 1},       // self term, centre
                                           FieldPoint{0.3, -0.1, 1, 1},  // inside, off centre
                                           FieldPoint{0.5, 0.2, 1, 1},   // on an edge
                                           FieldPoint{1, 0, 1, 1}, FieldPoint{0, 1, 1, 1},
                                           FieldPoint{1, 1, 1, 1}, FieldPoint{2, 0, 1, 1},
                                           FieldPoint{2, 2, 1, 1}, FieldPoint{-2, 3, 1, 1},
                                           FieldPoint{5, 0, 1, 1}, FieldPoint{5, 5, 1, 1},
                                           FieldPoint{-5, -1, 1, 1}, FieldPoint{40, 0, 1, 1},
                                           FieldPoint{0, -40, 1, 1}, FieldPoint{40, 40, 1, 1},
                                           FieldPoint{40, -17, 1, 1}, FieldPoint{0, 0, 2, 0.5},
                                           FieldPoint{1.5, 0.25, 2, 0.5},  // not square
                                           FieldPoint{3, -2, 2, 0.5}));

TEST(RectangleIntegrals, SymmetriesAndSelfTerm) {
  const double h = 2.5e-4;
  const RectangleIntegrals s = rectangle_integrals(0, 0, h, h);
  // Self term of a square: ∫∫ 1/r = 4 h asinh(1) = 4 h ln(1 + √2).
  EXPECT_NEAR(s.inv_r, 4.0 * h * std::asinh(1.0), 1e-15 * s.inv_r);
  EXPECT_NEAR(s.xx, s.yy, 1e-16 * s.inv_r);
  EXPECT_EQ(s.xy, 0.0);
  const RectangleIntegrals a = rectangle_integrals(3 * h, 2 * h, h, h);
  const RectangleIntegrals b = rectangle_integrals(-3 * h, 2 * h, h, h);
  const RectangleIntegrals t = rectangle_integrals(2 * h, 3 * h, h, h);
  // Even in x and y (odd for XY/r³) exactly; transposition swaps xx and yy.
  EXPECT_EQ(a.inv_r, b.inv_r);
  EXPECT_EQ(a.xx, b.xx);
  EXPECT_EQ(a.xy, -b.xy);
  EXPECT_EQ(a.inv_r, rectangle_integrals(3 * h, -2 * h, h, h).inv_r);
  EXPECT_NEAR(a.xx, t.yy, 1e-14 * a.inv_r);
  EXPECT_NEAR(a.xy, t.xy, 1e-14 * a.inv_r);
  EXPECT_EQ(rectangle_integrals(5 * h, 0, h, h).xy, 0.0);
  EXPECT_EQ(rectangle_integrals(0, -7 * h, h, h).xy, 0.0);
}

// ---- influence blocks ----

TEST(InfluenceBlock, IsTheKernelSpreadOverTheSquare) {
  const Compliance c = pair_compliance(body(207.0e9, 0.3), body(207.0e9, 0.3));
  const double h = 1e-4;
  const Eigen::Matrix2d B = influence_block(c, 2 * h, -h, h);
  const RectangleIntegrals I = rectangle_integrals(2 * h, -h, h, h);
  const double k = 1.0 / (2.0 * kPi * h * h);
  EXPECT_DOUBLE_EQ(B(0, 0), k * (c.a * I.inv_r + c.b * I.xx));
  EXPECT_DOUBLE_EQ(B(1, 1), k * (c.a * I.inv_r + c.b * I.yy));
  EXPECT_DOUBLE_EQ(B(0, 1), k * c.b * I.xy);
  EXPECT_EQ(B(0, 1), B(1, 0));
  EXPECT_LT(B(0, 1), 0.0);  // X Y < 0 at (2h, −h)
}

// As the offset grows, the block tends to the point-force value Q/(2π)(a/r + b x²/r³) and the
// leading correction is that of a uniform square: (h²/24) ∇² of the kernel.
TEST(InfluenceBlock, FarFieldIsThePointForce) {
  const Compliance c = pair_compliance(body(207.0e9, 0.3), body(70.0e9, 0.33));
  const double h = 1e-4;
  double last = 1.0;
  for (double d : {10.0, 30.0, 100.0, 300.0, 1000.0}) {
    SCOPED_TRACE(d);
    const double x = 0.6 * d * h, y = 0.8 * d * h, r = d * h;
    const Eigen::Matrix2d B = influence_block(c, x, y, h);
    const double r3 = r * r * r, r5 = r3 * r * r, k = 1.0 / (2.0 * kPi);
    Eigen::Matrix2d point, laplacian;
    point << k * (c.a / r + c.b * x * x / r3), k * c.b * x * y / r3,  //
        k * c.b * x * y / r3, k * (c.a / r + c.b * y * y / r3);
    // ∇²(1/r) = 1/r³, ∇²(x²/r³) = 2/r³ − 3x²/r⁵, ∇²(xy/r³) = −3xy/r⁵ (two dimensions)
    laplacian << k * (c.a / r3 + c.b * (2 / r3 - 3 * x * x / r5)), -k * c.b * 3 * x * y / r5,
        -k * c.b * 3 * x * y / r5, k * (c.a / r3 + c.b * (2 / r3 - 3 * y * y / r5));
    const double deviation = (B - point).norm() / point.norm();
    EXPECT_LT(deviation, 0.1 / (d * d));
    EXPECT_LT(deviation, last);
    last = deviation;
    // Beyond ~100 h the rounding of the corner sums (~ε (r/h)²) hides the correction.
    if (d <= 100.0) {
      const Eigen::Matrix2d correction = (h * h / 24.0) * laplacian;
      EXPECT_LT((B - point - correction).norm() / correction.norm(), 1.0 / (d * d));
    }
  }
}

// ---- the dense operator ----

TEST(DenseInfluence, SymmetricPositiveDefiniteAndBuiltFromBlocks) {
  const Compliance c = pair_compliance(body(207.0e9, 0.3), body(207.0e9, 0.3));
  RegionConfig circle;
  circle.radius = 0.9e-3;
  circle.pressure = {PressureConfig::Kind::hertz, 5e9};
  RegionConfig square;
  square.shape = Shape::rectangle;
  square.center = {2.4e-3, 0.5e-3};
  square.size = {0.8e-3, 0.6e-3};
  square.angle = 0.3;
  square.pressure = {PressureConfig::Kind::uniform, 1e8};
  GridConfig gc;
  gc.h = 0.12e-3;
  const ContactGrid g = build_grid({circle, square}, gc, 0.1);
  const DenseInfluence A(g, c);
  const int N = g.size();
  ASSERT_EQ(A.size(), 2 * N);
  const Eigen::MatrixXd& M = *A.dense();
  EXPECT_LE((M - M.transpose()).norm(), 1e-14 * M.norm());
  Eigen::LLT<Eigen::MatrixXd> llt(M);
  EXPECT_EQ(llt.info(), Eigen::Success);

  const Eigen::Matrix2d self = influence_block(c, 0, 0, g.h);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, N - 1);
  for (int trial = 0; trial < 200; ++trial) {
    const int k = pick(rng), l = pick(rng);
    const Eigen::Matrix2d B = influence_block(c, g.x[k] - g.x[l], g.y[k] - g.y[l], g.h);
    const Eigen::Matrix2d Akl = M.block<2, 2>(2 * k, 2 * l);
    EXPECT_LE((Akl - B).norm(), 1e-13 * self.norm()) << k << " " << l;
  }
  for (int k = 0; k < N; ++k) EXPECT_EQ(A.self_block(k), self);

  Eigen::VectorXd q = Eigen::VectorXd::Random(2 * N), u(2 * N);
  A.apply(q, u);
  EXPECT_LE((u - M * q).norm(), 1e-14 * (M * q).norm());
  Eigen::VectorXd wrong(2 * N + 2);
  EXPECT_THROW(A.apply(q, wrong), std::invalid_argument);

  // A rigid counter-body halves the compliance of identical bodies.
  const DenseInfluence half(g, pair_compliance(body(207.0e9, 0.3), rigid()));
  EXPECT_LE((2.0 * *half.dense() - M).norm(), 1e-14 * M.norm());
}

TEST(InfluenceBlock, SelfBlockHasTheClosedForm) {
  // The self block: Ixx = Iyy = I1/2 by symmetry, and I1 = 4 h asinh(1), so the diagonal is
  // (a + b/2) 4 asinh(1) / (2π h).
  const Compliance c = pair_compliance(body(207.0e9, 0.3), rigid());
  const double h = 1e-4;
  const Eigen::Matrix2d s = influence_block(c, 0, 0, h);
  EXPECT_NEAR(s(0, 0), (c.a + 0.5 * c.b) * 4.0 * std::asinh(1.0) / (2.0 * kPi * h), 1e-12 * s(0, 0));
  EXPECT_DOUBLE_EQ(s(0, 0), s(1, 1));
  EXPECT_EQ(s(0, 1), 0.0);
}

}  // namespace
}  // namespace torslip
