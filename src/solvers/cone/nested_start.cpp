// The cone solver's nested start (docs/THEORY.md, "Nested start"): each step on a large FFT grid
// starts from the same step solved on a grid twice as coarse (coarse_grid.hpp), recursively.
#include <algorithm>
#include <cmath>

#include "cone_solver.hpp"

namespace torslip::cone {

void ConeSolver::build_coarse(const Compliance& compliance) {
  auto c = std::make_unique<Coarse>();
  c->grid = coarsen(p_.grid);
  const ContactGrid& g = c->grid.grid;
  c->A = make_influence(g, compliance, OperatorKind::fft);
  c->problem = std::make_unique<ContactProblem>(g, *c->A);
  SolverConfig cc = cfg_;
  cc.tolerance = std::max(cfg_.tolerance, kCoarseTolerance);
  cc.max_iterations = std::min(cfg_.max_iterations, kCoarseMaxIterations);
  c->solver = std::make_unique<ConeSolver>(*c->problem, cc, &compliance);
  coarse_ = std::move(c);
}

bool ConeSolver::nested_start(const ContactState& prev, const StepTarget& target, Eigen::VectorXd& F,
                              Eigen::Vector3d& w) {
  const Coarse& c = *coarse_;
  // A target the coarse contact cannot carry (its largest moment differs from this one's by the
  // discretisation) would only cost the coarse solver its iteration limit.
  if (target.control == Control::moment && std::abs(target.value) >= c.problem->max_moment) return false;
  const int m = c.problem->size();
  ContactState prev_c = ContactState::unloaded(m), next_c;
  for (int k = 0; k < n_; ++k) prev_c.F.segment<2>(2 * c.grid.parent[k]) += prev.F.segment<2>(2 * k);
  prev_c.motion = prev.motion;
  const StepReport rc = c.solver->solve(prev_c, target, next_c);
  if (!rc.converged) return false;
  // The coarse increment of the utilisation F/g, per coarse element.
  Eigen::VectorXd dtau = next_c.F - prev_c.F;
  for (int j = 0; j < m; ++j) {
    const double gj = c.problem->g[j];
    dtau.segment<2>(2 * j) *= gj > 0.0 ? 1.0 / gj : 0.0;
  }
  // Fine cell i lies at coarse lattice coordinate (i − 1/2)/2: bilinear weights over the four
  // nearest coarse centres, renormalised over those that hold an element.
  const ContactGrid& fg = p_.grid;
  F = prev.F;
  for (int k = 0; k < n_; ++k) {
    const double xi = 0.5 * (fg.ix[k] - 0.5), eta = 0.5 * (fg.iy[k] - 0.5);
    const int bx = static_cast<int>(std::floor(xi)), by = static_cast<int>(std::floor(eta));
    const double fx = xi - bx, fy = eta - by;
    Eigen::Vector2d d = Eigen::Vector2d::Zero();
    double wsum = 0.0;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const int j = c.grid.element_at(bx + a, by + b);
        if (j < 0) continue;
        const double wt = (a ? fx : 1.0 - fx) * (b ? fy : 1.0 - fy);
        d += wt * dtau.segment<2>(2 * j);
        wsum += wt;
      }
    if (wsum > 0.0) d /= wsum;
    Eigen::Vector2d Fk = F.segment<2>(2 * k) + p_.g[k] * d;
    const double fn = std::hypot(Fk.x(), Fk.y());
    if (fn > p_.g[k]) Fk *= p_.g[k] / fn;
    F.segment<2>(2 * k) = Fk;
  }
  // The coarse rigid motion, from the origin to this grid's reference point.
  const RigidMotion& r = rc.increment;
  w = Eigen::Vector3d(r.dx - r.twist * ref_.y(), r.dy + r.twist * ref_.x(), L_ * r.twist);
  return true;
}

}  // namespace torslip::cone
