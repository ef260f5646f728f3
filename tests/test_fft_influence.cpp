// The FFT influence operator against the dense matrix, and make_influence's choice.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "torslip/elastic/influence.hpp"
#include "torslip/elastic/lattice_inverse.hpp"
#include "torslip/geometry/grid.hpp"

namespace torslip {
namespace {

constexpr double kPi = std::numbers::pi;

using testing::steel;

Compliance steel_pair() { return pair_compliance(steel(), steel()); }

RegionConfig circle(double cx, double cy, double r) {
  RegionConfig g;
  g.shape = Shape::circle;
  g.center = {cx, cy};
  g.radius = r;
  g.pressure = {PressureConfig::Kind::hertz, 1e9};
  return g;
}

RegionConfig ellipse(double a, double b, double angle) {
  RegionConfig g;
  g.shape = Shape::ellipse;
  g.semi_axes = {a, b};
  g.angle = angle;
  g.pressure = {PressureConfig::Kind::hertz, 1e9};
  return g;
}

RegionConfig rectangle(double cx, double cy, double sx, double sy) {
  RegionConfig g;
  g.shape = Shape::rectangle;
  g.center = {cx, cy};
  g.size = {sx, sy};
  g.pressure = {PressureConfig::Kind::uniform, 1e8};
  return g;
}

GridConfig across(int n) {
  GridConfig g;
  g.n = n;
  return g;
}

GridConfig side(double h) {
  GridConfig g;
  g.h = h;
  return g;
}

struct Case {
  std::string name;
  ContactGrid grid;
};

std::vector<Case> cases() {
  return {
      {"circle", build_grid({circle(0, 0, 1e-3)}, across(37), 0.1)},
      // Two rectangles with a gap: empty lattice rows and columns between the elements.
      {"two rectangles",
       build_grid({rectangle(-1.5e-3, 0.2e-3, 1.0e-3, 0.6e-3), rectangle(1.2e-3, -0.4e-3, 0.7e-3, 1.1e-3)},
                  side(0.08e-3), 0.1)},
      // Long, thin and at an angle: a sparse diagonal band across a wide lattice.
      {"thin rotated ellipse", build_grid({ellipse(2e-3, 0.15e-3, 0.6)}, across(60), 0.1)},
      {"single element", build_grid({circle(0.3e-3, -0.2e-3, 0.1e-3)}, side(0.4e-3), 0.1)},
  };
}

double max_norm(const Eigen::VectorXd& v) { return v.lpNorm<Eigen::Infinity>(); }

TEST(FftInfluence, AgreesWithTheDenseOperator) {
  const Compliance c = steel_pair();
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  for (const Case& cs : cases()) {
    SCOPED_TRACE(cs.name);
    const int N = cs.grid.size();
    ASSERT_GT(N, 0);
    if (cs.name == "single element") {
      ASSERT_EQ(N, 1);
    } else {
      ASSERT_GT(N, 100);
    }
    const DenseInfluence D(cs.grid, c);
    const FftInfluence F(cs.grid, c);
    ASSERT_EQ(F.size(), 2 * N);
    EXPECT_EQ(F.dense(), nullptr);
    EXPECT_GE(F.fft_nx(), 2 * (cs.grid.ix.maxCoeff() - cs.grid.ix.minCoeff() + 1) - 1);
    EXPECT_GE(F.fft_ny(), 2 * (cs.grid.iy.maxCoeff() - cs.grid.iy.minCoeff() + 1) - 1);

    // Random forces, a uniform traction, and a torsion-like field.
    std::vector<Eigen::VectorXd> loads(3, Eigen::VectorXd(2 * N));
    for (int k = 0; k < N; ++k) {
      loads[0][2 * k] = normal(rng), loads[0][2 * k + 1] = normal(rng);
      loads[1][2 * k] = 1.0, loads[1][2 * k + 1] = 0.0;
      loads[2][2 * k] = -cs.grid.y[k], loads[2][2 * k + 1] = cs.grid.x[k];
    }
    for (const Eigen::VectorXd& q : loads) {
      Eigen::VectorXd ud(2 * N), uf(2 * N);
      D.apply(q, ud);
      F.apply(q, uf);
      ASSERT_GT(max_norm(ud), 0.0);
      EXPECT_LE(max_norm(uf - ud) / max_norm(ud), 1e-12);
      // A second apply reuses the buffers and gives the same result.
      Eigen::VectorXd again(2 * N);
      F.apply(q, again);
      EXPECT_EQ(again, uf);
    }

    for (int k = 0; k < N; k += std::max(1, N / 17)) EXPECT_EQ(F.self_block(k), D.self_block(k));
    EXPECT_EQ(F.self_block(N - 1), D.self_block(N - 1));
    EXPECT_THROW(F.self_block(N), std::out_of_range);

    Eigen::VectorXd wrong(2 * N + 2), u(2 * N);
    EXPECT_THROW(F.apply(wrong, u), std::invalid_argument);
    EXPECT_THROW(F.apply(loads[0], wrong), std::invalid_argument);
  }
}

TEST(FftInfluence, IsSymmetric) {
  const Compliance c = steel_pair();
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (const Case& cs : cases()) {
    SCOPED_TRACE(cs.name);
    const int N = cs.grid.size();
    const FftInfluence F(cs.grid, c);
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd x(2 * N), y(2 * N), Ax(2 * N), Ay(2 * N);
      for (int i = 0; i < 2 * N; ++i) x[i] = normal(rng), y[i] = normal(rng);
      F.apply(x, Ax);
      F.apply(y, Ay);
      const double xAy = x.dot(Ay), yAx = y.dot(Ax);
      EXPECT_LE(std::abs(xAy - yAx), 1e-12 * std::abs(xAy)) << xAy << " " << yAx;
    }
  }
}

TEST(LatticeInverse, IsSymmetricAndPositiveDefinite) {
  // What conjugate gradients need of a preconditioner: the inverse of a real, even and positive
  // symbol is a symmetric positive definite convolution, and so is its restriction.
  const Compliance c = steel_pair();
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (const Case& cs : cases()) {
    SCOPED_TRACE(cs.name);
    const int N = cs.grid.size();
    const LatticeInverse L(cs.grid, c);
    EXPECT_GE(L.fft_nx(), cs.grid.ix.maxCoeff() - cs.grid.ix.minCoeff() + 1 + lattice_inverse_margin);
    for (int trial = 0; trial < 3; ++trial) {
      Eigen::VectorXd x(2 * N), y(2 * N), Lx(2 * N), Ly(2 * N);
      for (int i = 0; i < 2 * N; ++i) x[i] = normal(rng), y[i] = normal(rng);
      L.apply(x, Lx);
      L.apply(y, Ly);
      const double xLy = x.dot(Ly), yLx = y.dot(Lx);
      EXPECT_LE(std::abs(xLy - yLx), 1e-12 * std::sqrt(x.dot(Lx) * y.dot(Ly))) << xLy << " " << yLx;
      EXPECT_GT(x.dot(Lx), 0.0);
    }
  }
}

TEST(FftInfluence, SelfBlockIsTheOffsetZeroBlock) {
  const Compliance c = steel_pair();
  const ContactGrid g = build_grid({circle(0, 0, 1e-3)}, across(12), 0.1);
  const FftInfluence F(g, c);
  const Eigen::Matrix2d B = influence_block(c, 0.0, 0.0, g.h);
  for (int k = 0; k < g.size(); ++k) EXPECT_EQ(F.self_block(k), B);
  // Square element: the self block is isotropic, (a + b/2) 4 asinh(1) / (2π h).
  const double diag = (c.a + 0.5 * c.b) * 4.0 * std::asinh(1.0) / (2.0 * kPi * g.h);
  EXPECT_NEAR(B(0, 0), diag, 1e-14 * diag);
  EXPECT_EQ(B(0, 1), 0.0);
}

TEST(FftInfluence, SeparateOperatorsDoNotShareBuffers) {
  const Compliance c = steel_pair();
  const ContactGrid g = build_grid({circle(0, 0, 1e-3)}, across(20), 0.1);
  const FftInfluence F1(g, c), F2(g, c);
  const int N = g.size();
  Eigen::VectorXd q1 = Eigen::VectorXd::Ones(2 * N), q2 = Eigen::VectorXd::Zero(2 * N);
  q2[0] = 1.0;
  Eigen::VectorXd u1(2 * N), u2(2 * N), u1b(2 * N);
  F1.apply(q1, u1);
  F2.apply(q2, u2);
  F1.apply(q1, u1b);
  EXPECT_EQ(u1, u1b);
}

TEST(MakeInfluence, BuildsTheRequestedKind) {
  const Compliance c = steel_pair();
  const ContactGrid small = build_grid({circle(0, 0, 1e-3)}, across(10), 0.1);
  ASSERT_LE(small.size(), dense_operator_max_elements);
  EXPECT_NE(make_influence(small, c, OperatorKind::dense)->dense(), nullptr);
  EXPECT_EQ(make_influence(small, c, OperatorKind::fft)->dense(), nullptr);
  EXPECT_NE(make_influence(small, c, OperatorKind::automatic)->dense(), nullptr);

  // Just above the crossover: automatic takes the FFT.
  int n = 10;
  ContactGrid large;
  do large = build_grid({circle(0, 0, 1e-3)}, across(n += 2), 0.1);
  while (large.size() <= dense_operator_max_elements);
  const auto A = make_influence(large, c, OperatorKind::automatic);
  EXPECT_EQ(A->dense(), nullptr);
  EXPECT_EQ(A->size(), 2 * large.size());
}

TEST(MakeInfluence, RefusesADenseMatrixAbove16GiB) {
  // 200 elements across a circle: about 31 400 elements, 32 N² = 29 GiB.
  const ContactGrid g = build_grid({circle(0, 0, 1e-3)}, across(200), 0.1);
  ASSERT_GT(32.0 * g.size() * g.size(), max_dense_bytes);
  try {
    make_influence(g, steel_pair(), OperatorKind::dense);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("GiB"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace torslip
