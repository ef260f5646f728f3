// The cross influence of dissimilar bodies: Dundurs' β, the square element's integrals against
// adaptive quadrature of the point-force solutions, the far field, and the dense and FFT products.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "adaptive_quadrature.hpp"
#include "fixtures.hpp"
#include "torslip/coupling/cross_influence.hpp"

namespace torslip {
namespace {

constexpr double kPi = std::numbers::pi;

using torslip::testing::body;
using torslip::testing::rigid;

TEST(Dundurs, BetaOfKnownPairs) {
  // Identical bodies and an incompressible body on a rigid one: no coupling.
  EXPECT_EQ(dundurs_beta(body(210e9, 0.3), body(210e9, 0.3)), 0.0);
  EXPECT_EQ(dundurs_beta(body(1e6, 0.5), rigid()), 0.0);
  // A rigid body on one with ν = 0: |β| = 1/2, the largest; the sign follows the order.
  EXPECT_NEAR(dundurs_beta(rigid(), body(1e9, 0.0)), -0.5, 1e-15);
  EXPECT_NEAR(dundurs_beta(body(1e9, 0.0), rigid()), 0.5, 1e-15);
  // Dundurs' plane-strain form, κ = 3 − 4ν: β = (G2(κ1 − 1) − G1(κ2 − 1)) / (G2(κ1 + 1) + G1(κ2 + 1)).
  const BodyConfig steel = body(210e9, 0.3), glass = body(70e9, 0.22);
  const double G1 = steel.shear_modulus(), G2 = glass.shear_modulus();
  const double k1 = 3 - 4 * 0.3, k2 = 3 - 4 * 0.22;
  const double beta = (G2 * (k1 - 1) - G1 * (k2 - 1)) / (G2 * (k1 + 1) + G1 * (k2 + 1));
  EXPECT_NEAR(dundurs_beta(steel, glass), beta, 1e-15);
}

using testing::Kernel;

// ∫∫ k(X, Y) over the square of side h about (x, y), the singularity at X = Y = 0 cancelled.
double quadrature(const Kernel& k, double x, double y, double h, double tol) {
  return testing::rectangle_quadrature(k, x, y, h, h, tol);
}

// Field points in units of h: the centre, inside, on an edge and a corner, near and far.
const std::vector<std::array<double, 2>> kPoints = {{0, 0},   {0.2, 0.1}, {0.5, 0},  {0.5, 0.5},  {1, 0},
                                                    {0, 1},   {1, 1},     {-2, 1},   {3, -2},     {5, 0.5},
                                                    {-7, -4}, {40, 0},    {-25, 30}, {0.3, -0.45}};

TEST(CrossIntegrals, MatchAdaptiveQuadrature) {
  const double h = 1e-3;
  const Kernel kx = [](double X, double Y) { return X / (X * X + Y * Y); };
  const Kernel ky = [](double X, double Y) { return Y / (X * X + Y * Y); };
  for (const auto& p : kPoints) {
    const double x = p[0] * h, y = p[1] * h;
    const CrossIntegrals I = cross_integrals(x, y, h, h);
    // The integrals are ~ h²/r, at most ~h: a tolerance of 1e-10 h² / h.
    EXPECT_NEAR(I.x, quadrature(kx, x, y, h, 1e-12 * h), 1e-10 * h) << p[0] << ", " << p[1];
    EXPECT_NEAR(I.y, quadrature(ky, x, y, h, 1e-12 * h), 1e-10 * h) << p[0] << ", " << p[1];
  }
  EXPECT_EQ(cross_integrals(0, 0, h, h).x, 0.0);  // odd: no self term
  EXPECT_EQ(cross_integrals(0.3 * h, 0, h, h).y, 0.0);
}

// Boussinesq in Young's modulus (Johnson, Contact Mechanics, eq. 3.19a): a normal point force P
// pressing an elastic half-space moves its surface radially by u_r = −(1 − 2ν)(1 + ν) P/(2π E r),
// towards the force. On a rigid body 1 pressed into an elastic body 2, body 1's surface against
// body 2's therefore moves outwards: +(1 − 2ν)(1 + ν)/(2π E) d/r² per newton.
TEST(CrossBlock, IsTheIntegratedBoussinesqDisplacement) {
  const double h = 2e-4, E = 70e9, nu = 0.22;
  const double D = dundurs_difference(rigid(), body(E, nu));
  ASSERT_LT(D, 0.0);
  const double c = (1 - 2 * nu) * (1 + nu) / (2 * kPi * E);
  const Kernel ux = [&](double X, double Y) { return c * X / (X * X + Y * Y) / (h * h); };
  for (const auto& p : kPoints) {
    const Eigen::Vector2d b = cross_block(D, p[0] * h, p[1] * h, h);
    const double ref = quadrature(ux, p[0] * h, p[1] * h, h, 1e-12 * c / h);
    EXPECT_NEAR(b.x(), ref, 1e-9 * c / h) << p[0] << ", " << p[1];
    if (p[0] > 0.0) {
      EXPECT_GT(b.x(), 0.0);  // outwards
    }
  }
}

// Far from the element, the block is the point force's −D/(4π) d/r², to O((h/r)²).
TEST(CrossBlock, FarFieldIsThePointForce) {
  const double h = 1e-3, D = 1e-11;
  double previous = 1.0;
  for (double r : {10.0, 100.0, 1000.0}) {
    const double dx = 0.6 * r * h, dy = 0.8 * r * h;
    const Eigen::Vector2d b = cross_block(D, dx, dy, h);
    const Eigen::Vector2d point = -D / (4 * kPi) * Eigen::Vector2d(dx, dy) / (r * r * h * h);
    const double deviation = (b - point).norm() / point.norm();
    EXPECT_LT(deviation, 0.1 / (r * r));
    EXPECT_LT(deviation, previous);
    previous = deviation;
  }
}

// The dense and FFT products agree, and each satisfies Betti's reciprocal theorem for the pair
// (pressing forces P and the tangential forces F): Pᵀ Δg(F) = −Fᵀ u_t(P).
TEST(CrossInfluence, DenseAndFftAgreeAndAreReciprocal) {
  WindowLattice L;
  L.nx = 13;
  L.ny = 9;
  L.h = 1e-4;
  L.x0 = -6e-4;
  L.y0 = -4e-4;
  const double D = dundurs_difference(body(210e9, 0.3), body(70e9, 0.22));
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd P(L.cells()), F(2 * L.cells());
  for (auto& v : P) v = U(gen);
  for (auto& v : F) v = U(gen);
  const CrossInfluence dense(L, D, CrossInfluence::Kind::dense), fft(L, D, CrossInfluence::Kind::fft);
  Eigen::VectorXd ud, uf, gd, gf;
  dense.tangential_of_normal(P, ud);
  fft.tangential_of_normal(P, uf);
  dense.gap_of_tangential(F, gd);
  fft.gap_of_tangential(F, gf);
  // Rounding of the transforms: ~1e-15 of the largest entry times log of the lattice.
  EXPECT_LT((ud - uf).lpNorm<Eigen::Infinity>(), 1e-13 * ud.lpNorm<Eigen::Infinity>());
  EXPECT_LT((gd - gf).lpNorm<Eigen::Infinity>(), 1e-13 * gd.lpNorm<Eigen::Infinity>());
  const double scale = P.norm() * F.norm() * ud.lpNorm<Eigen::Infinity>();
  EXPECT_LT(std::abs(P.dot(gf) + F.dot(uf)), 1e-13 * scale);
  EXPECT_LT(std::abs(P.dot(gd) + F.dot(ud)), 1e-13 * scale);
}

}  // namespace
}  // namespace torslip
