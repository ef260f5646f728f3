// The pressure side of the coupled problem: which coupling a scene takes, the widened grid of a
// profile contact, the normal forces at a load and the cross influence on the elements
// (torslip/coupling/coupling.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "torslip/coupling/coupling.hpp"
#include "torslip/errors.hpp"
#include "torslip/normal/profile_contact.hpp"

namespace torslip {

Coupling resolved_coupling(const SceneConfig& scene) {
  const SolverConfig& s = scene.solver;
  const bool profile = scene.contact.profile.has_value();
  const bool dissimilar = dundurs_beta(scene.body1, scene.body2) != 0.0;
  Coupling c = s.coupling;
  // auto couples only where it can: the cone method, without wear.
  const bool can = (s.method == Method::cone || s.method == Method::automatic) && !scene.wear;
  if (c == Coupling::automatic) c = profile && dissimilar && can ? Coupling::full : Coupling::none;
  // Identical bodies (β = 0) have nothing to couple: solved uncoupled (the rings where they apply),
  // and coupling_notice says so.
  if (c == Coupling::none || !dissimilar) return Coupling::none;
  if (c == Coupling::full && !profile)
    throw InputError(s.coupling_mark, "solver.coupling",
                     "full coupling needs the pressure from a normal solve (contact.profile); a prescribed "
                     "pressure can take goodman or none");
  if (s.method != Method::cone && s.method != Method::automatic)
    throw InputError(s.coupling_mark.line ? s.coupling_mark : s.method_mark, "solver.coupling",
                     "the coupling runs with solver.method cone only");
  if (scene.wear)
    throw InputError(s.coupling_mark.line ? s.coupling_mark : s.mark, "solver.coupling",
                     "the coupling is not solved with wear: the worn gap's normal problem is solved again "
                     "at every step without the tractions' normal displacements, so a coupled wear run "
                     "would wear on uncoupled pressures; a scene with `wear` of dissimilar bodies takes "
                     "solver.coupling: none (auto is none there)");
  return c;
}

std::string coupling_left_out(const SceneConfig& scene) {
  const Coupling asked = scene.solver.coupling;
  if (dundurs_beta(scene.body1, scene.body2) != 0.0 || asked == Coupling::none ||
      asked == Coupling::automatic)
    return "";
  return std::string("the coupling (solver.coupling: ") + coupling_words[static_cast<int>(asked)] +
         "): Dundurs' beta = 0 (the bodies' (1 - 2 nu)/G are equal), so the normal and tangential problems "
         "are uncoupled and are solved as such, without a loading stage";
}

std::string coupling_notice(const SceneConfig& scene, Coupling coupling) {
  const double beta = dundurs_beta(scene.body1, scene.body2);
  if (const std::string left = coupling_left_out(scene); !left.empty())
    return "coupling: none (Dundurs' beta = 0: the normal and tangential problems are uncoupled; "
           "solver.coupling: " +
           std::string(coupling_words[static_cast<int>(scene.solver.coupling)]) + " has nothing to couple)";
  if (beta == 0.0 && coupling == Coupling::none) return "";
  std::ostringstream m;
  m.precision(4);
  m << "coupling: " << coupling_words[static_cast<int>(coupling)] << " (Dundurs' beta = " << beta;
  if (scene.solver.coupling == Coupling::automatic)
    m << (coupling == Coupling::full ? "; full by default for a profile contact of dissimilar bodies"
                                     : "; none by default: set solver.coupling: goodman to couple");
  m << ")";
  if (coupling != Coupling::none)
    m << "; the normal load is applied first in " << scene.solver.loading_steps << " steps with friction";
  return m.str();
}

ContactGrid widened_grid(const ContactGrid& g, int margin) {
  std::vector<char> in(static_cast<std::size_t>(g.nx) * g.ny, 0);
  for (int k = 0; k < g.size(); ++k)
    for (int dy = -margin; dy <= margin; ++dy)
      for (int dx = -margin; dx <= margin; ++dx) {
        const int ix = g.ix[k] + dx, iy = g.iy[k] + dy;
        if (ix >= 0 && iy >= 0 && ix < g.nx && iy < g.ny) in[static_cast<std::size_t>(iy) * g.nx + ix] = 1;
      }
  std::vector<double> P(in.size(), 0.0);
  for (int k = 0; k < g.size(); ++k) P[static_cast<std::size_t>(g.iy[k]) * g.nx + g.ix[k]] = g.P[k];
  ContactGrid w = g;
  const int N = static_cast<int>(std::count(in.begin(), in.end(), 1));
  for (Eigen::VectorXi* v : {&w.ix, &w.iy, &w.region}) v->resize(N);
  for (Eigen::VectorXd* v : {&w.x, &w.y, &w.area, &w.P, &w.pressure, &w.friction}) v->resize(N);
  int k = 0;
  for (std::size_t c = 0; c < in.size(); ++c) {
    if (!in[c]) continue;
    w.ix[k] = static_cast<int>(c % g.nx), w.iy[k] = static_cast<int>(c / g.nx);
    w.x[k] = g.x0 + w.ix[k] * g.h, w.y[k] = g.y0 + w.iy[k] * g.h;
    w.area[k] = g.h * g.h, w.P[k] = P[c], w.pressure[k] = P[c] / (g.h * g.h);
    w.friction[k] = g.friction[0], w.region[k] = 0;
    ++k;
  }
  return w;
}

CoupledContact::CoupledContact(const SceneConfig& scene, const ContactGrid& grid,
                               const ProfileContact* profile, Coupling mode)
    : scene_(scene), grid_(grid), profile_(profile), mode_(mode) {
  if (profile) {
    lattice_ = profile->lattice;
    K_ = std::make_unique<NormalOperator>(lattice_, profile->E_star);
    g0_ = initial_gap(*scene.contact.profile, lattice_);
  } else {
    lattice_ = {grid.nx, grid.ny, grid.h, grid.x0, grid.y0};
  }
  cell_.resize(grid.size());
  for (int k = 0; k < grid.size(); ++k)
    cell_[k] = static_cast<long long>(grid.iy[k]) * lattice_.nx + grid.ix[k];
  const auto kind =
      lattice_.cells() <= cross_dense_max_cells ? CrossInfluence::Kind::dense : CrossInfluence::Kind::fft;
  cross_ = std::make_unique<CrossInfluence>(lattice_, dundurs_difference(scene.body1, scene.body2), kind);
}

CoupledContact::~CoupledContact() = default;

Eigen::VectorXd CoupledContact::gap_of(const Eigen::VectorXd& F) const {
  if (mode_ != Coupling::full) return g0_;
  Eigen::VectorXd Fc = Eigen::VectorXd::Zero(2 * lattice_.cells()), dg;
  for (int k = 0; k < grid_.size(); ++k) Fc.segment<2>(2 * cell_[k]) = F.segment<2>(2 * k);
  cross_->gap_of_tangential(Fc, dg);
  return g0_ + dg;  // +infinity beyond a sharp edge stays so
}

Eigen::VectorXd CoupledContact::normal_forces(double P, const Eigen::VectorXd& F) {
  const int n = grid_.size();
  Eigen::VectorXd forces = Eigen::VectorXd::Zero(n);
  if (!profile_) {  // a prescribed pressure: the Hertz pressure at P, or the regions' scaled
    if (scene_.contact.hertz) {
      Eigen::VectorXd area;
      hertz_element_loads(scene_, grid_, P, area, forces);
    } else {
      forces = grid_.P * (P / grid_.P.sum());
    }
    return forces;
  }
  const bool reuse = mode_ != Coupling::full && P == load_ && pressure_.size() == lattice_.cells();
  // At the contact's own load, without tractions in the gap (goodman, or β = 0), the pressure is the
  // profile contact's own solve: the same problem, not solved again.
  // (Where the history changes the load, the profile contact's solve follows it: not this one.)
  const bool own = P == scene_.contact.profile->P && !scene_.history.varying_load &&
                   (mode_ != Coupling::full || cross_->zero());
  if (own) {
    pressure_ = profile_->normal.pressure;
    normal_iterations_ = 0;
    load_ = P;
  } else if (!reuse) {
    NormalOptions options;
    options.tolerance = 0.1 * scene_.solver.tolerance;
    const NormalSolution sol = solve_normal(*K_, gap_of(F), P, options);
    if (!sol.converged)
      throw SolverError("the coupled normal solve at P = " + std::to_string(P) + " N did not converge");
    pressure_ = sol.pressure;
    normal_iterations_ = sol.iterations;
    load_ = P;
  }
  const double h2 = lattice_.h * lattice_.h;
  for (int k = 0; k < n; ++k) forces[k] = pressure_[cell_[k]] * h2;
  load_outside_ = std::max(0.0, pressure_.sum() * h2 - forces.sum());
  return forces;
}

double CoupledContact::normal_residual_with(const Eigen::VectorXd& F) const {
  if (!profile_ || mode_ != Coupling::full) return 0.0;
  return normal_residual(*K_, gap_of(F), load_, pressure_).max();
}

Eigen::VectorXd CoupledContact::pressure_slip(const Eigen::VectorXd& P_old,
                                              const Eigen::VectorXd& P_new) const {
  Eigen::VectorXd dP = Eigen::VectorXd::Zero(lattice_.cells()), u;
  for (int k = 0; k < grid_.size(); ++k) dP[cell_[k]] = P_new[k] - P_old[k];
  cross_->tangential_of_normal(dP, u);
  Eigen::VectorXd s(2 * grid_.size());
  for (int k = 0; k < grid_.size(); ++k) s.segment<2>(2 * k) = u.segment<2>(2 * cell_[k]);
  return s;
}

}  // namespace torslip
