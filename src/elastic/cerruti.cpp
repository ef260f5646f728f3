// Tangential influence coefficients of two half-spaces (docs/THEORY.md, "Influence coefficients").
#include "torslip/elastic/influence.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace torslip {

Compliance pair_compliance(const BodyConfig& body1, const BodyConfig& body2) {
  Compliance c;
  for (const BodyConfig* b : {&body1, &body2}) {
    if (b->rigid) continue;  // a rigid body does not deform
    const double G = b->shear_modulus();
    if (!(G > 0.0) || !std::isfinite(G))
      throw InputError(b->mark, "bodies", "the shear modulus E/(2(1+nu)) must be positive");
    c.a += (1.0 - b->nu) / G;
    c.b += b->nu / G;
  }
  if (!(c.a > 0.0)) throw InputError(body2.mark, "bodies", "both bodies are rigid");
  return c;
}

namespace {

// A fresh 2N × 2N matrix runs to hundreds of MB; faulting it in 4 KiB pages can cost more than
// filling it, so ask for transparent huge pages where the system offers them on request.
void prefer_huge_pages(double* data, std::size_t count) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::uintptr_t page = 4096;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) & ~(page - 1);
  const auto end = reinterpret_cast<std::uintptr_t>(data + count) & ~(page - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)count;
#endif
}

// u asinh(v/|u|), continued by 0 at u = 0. The asinh form keeps its digits where the log form
// u ln(v + r) cancels (far from the element, v < 0).
double u_asinh(double u, double v) { return u == 0.0 ? 0.0 : u * std::asinh(v / std::abs(u)); }

}  // namespace

RectangleIntegrals rectangle_integrals(double x, double y, double hx, double hy) {
  // The rectangle is symmetric: evaluate at (|x|, |y|) so that the symmetries hold to the bit
  // (what keeps the assembled operator exactly symmetric), and give XY/r³ its sign at the end.
  const double sign = ((x < 0.0) != (y < 0.0)) ? -1.0 : 1.0;
  x = std::abs(x);
  y = std::abs(y);
  // With X = x − ξ, Y = y − η the rectangle maps to [X1, X2] × [Y1, Y2]; dξ dη = dX dY (two sign
  // flips of the bounds cancel), so each integral is Φ(X2,Y2) − Φ(X1,Y2) − Φ(X2,Y1) + Φ(X1,Y1)
  // for a primitive with ∂²Φ/∂X∂Y = integrand.
  const double X[2] = {x - 0.5 * hx, x + 0.5 * hx};
  const double Y[2] = {y - 0.5 * hy, y + 0.5 * hy};
  // Grouped as a difference of differences, so a field point on an axis of symmetry gives
  // exactly zero where the integral is odd.
  auto corners = [&X, &Y](auto&& phi) {
    return (phi(X[1], Y[1]) - phi(X[0], Y[1])) - (phi(X[1], Y[0]) - phi(X[0], Y[0]));
  };
  // X asinh(Y/|X|): primitive of Y²/r³; Y asinh(X/|Y|): primitive of X²/r³; −r: of XY/r³.
  const double A = corners([](double u, double v) { return u_asinh(u, v); });
  const double B = corners([](double u, double v) { return u_asinh(v, u); });
  const double R = corners([](double u, double v) { return std::hypot(u, v); });
  RectangleIntegrals I;
  I.inv_r = A + B;
  I.xx = B;
  I.yy = A;
  I.xy = -sign * R;
  return I;
}

Eigen::Matrix2d influence_block(const Compliance& c, double dx, double dy, double h) {
  const RectangleIntegrals I = rectangle_integrals(dx, dy, h, h);
  const double k = 1.0 / (2.0 * std::numbers::pi * h * h);
  Eigen::Matrix2d B;
  B(0, 0) = k * (c.a * I.inv_r + c.b * I.xx);
  B(1, 1) = k * (c.a * I.inv_r + c.b * I.yy);
  B(0, 1) = B(1, 0) = k * c.b * I.xy;
  return B;
}

DenseInfluence::DenseInfluence(const ContactGrid& grid, const Compliance& c) {
  const int N = grid.size();
  A_.resize(2 * N, 2 * N);
  if (N == 0) return;
  prefer_huge_pages(A_.data(), static_cast<std::size_t>(A_.size()));
  // One block per lattice offset |Δix|, |Δiy|: the diagonal entries are even in each offset,
  // the off-diagonal one odd in each.
  const int sx = grid.ix.maxCoeff() - grid.ix.minCoeff() + 1;
  const int sy = grid.iy.maxCoeff() - grid.iy.minCoeff() + 1;
  std::vector<double> txx(static_cast<std::size_t>(sx) * sy), tyy(txx.size()), txy(txx.size());
  for (int j = 0; j < sy; ++j)
    for (int i = 0; i < sx; ++i) {
      const Eigen::Matrix2d B = influence_block(c, i * grid.h, j * grid.h, grid.h);
      const std::size_t t = static_cast<std::size_t>(j) * sx + i;
      txx[t] = B(0, 0);
      tyy[t] = B(1, 1);
      txy[t] = B(0, 1);
    }
  for (int l = 0; l < N; ++l) {
    double* col_x = A_.col(2 * l).data();
    double* col_y = A_.col(2 * l + 1).data();
    const int ixl = grid.ix[l], iyl = grid.iy[l];
    for (int k = 0; k < N; ++k) {
      const int di = grid.ix[k] - ixl, dj = grid.iy[k] - iyl;
      const std::size_t t = static_cast<std::size_t>(std::abs(dj)) * sx + std::abs(di);
      const double xy = ((di < 0) != (dj < 0)) ? -txy[t] : txy[t];
      col_x[2 * k] = txx[t];
      col_x[2 * k + 1] = xy;
      col_y[2 * k] = xy;
      col_y[2 * k + 1] = tyy[t];
    }
  }
}

void DenseInfluence::apply(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> u) const {
  if (q.size() != A_.cols() || u.size() != A_.rows())
    throw std::invalid_argument("DenseInfluence::apply: vector sizes do not match the operator");
  u.noalias() = A_ * q;
}

}  // namespace torslip
