// The step problem of the ring path (include/torslip/solvers/axisym.hpp; docs/THEORY.md, "The
// step problem on rings"), the ring counterpart of src/solvers/problem.cpp: the ring influence
// matrix, the friction bounds and scales, and the residual of a candidate state.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "torslip/solvers/axisym.hpp"

namespace torslip {

RingProblem::RingProblem(const Rings& r, double c) : rings(r), compliance(c), C(ring_influence(r, c)) {
  const int n = r.size();
  rho.resize(n);
  double self = 0.0;
  for (int i = 0; i < n; ++i) {
    rho[i] = r.area[i] / C(i, i);
    self += C(i, i) / r.area[i];
  }
  rho_mean = n / self;
  set_ring_forces(r.P);
}

void RingProblem::set_ring_forces(const Eigen::VectorXd& P) {
  g = rings.friction.cwiseProduct(P);
  bound = g.cwiseQuotient(rings.area);
  radius = std::sqrt(g.dot(rings.r.cwiseProduct(rings.r)) / g.sum());
  lever = g.dot(rings.r);
  max_moment = bound.dot(rings.moment);  // = Σ g_i r_i: r_i is the moment radius m_i / area_i
}

Residual ring_residual(const RingProblem& p, const Eigen::VectorXd& tau_old, const Eigen::VectorXd& tau,
                       double dtheta, Control control, double target, double twist_old,
                       Eigen::VectorXd* slip_out) {
  const int n = p.size();
  Eigen::VectorXd s = dtheta * p.rings.r - p.C * (tau - tau_old);
  Residual res;
  const double g_mean = p.g.mean();
  for (int i = 0; i < n; ++i) {
    const double t = p.bound[i];
    // A ring outside the contact (t = 0) must carry no traction at all.
    const double over = std::max(std::abs(tau[i]) - t, 0.0);
    res.cone =
        std::max(res.cone, t > 0.0 ? over / t : (over > 0.0 ? std::numeric_limits<double>::infinity() : 0.0));
    const double z = std::clamp(tau[i] + s[i] / p.C(i, i), -t, t);
    res.complementarity = std::max(res.complementarity, p.rings.area[i] * std::abs(tau[i] - z) / g_mean);
  }
  res.force = 0.0;  // a circumferential traction on rings has no resultant force
  if (control == Control::moment)
    res.moment = std::abs(tau.dot(p.rings.moment) - target) / p.lever;
  else
    res.moment = std::abs(twist_old + dtheta - target) * p.radius * p.rho_mean / g_mean;
  if (!std::isfinite(res.cone + res.complementarity + res.moment))
    res.cone = std::numeric_limits<double>::infinity();
  if (slip_out) *slip_out = std::move(s);
  return res;
}

}  // namespace torslip
