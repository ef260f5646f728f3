// The axisymmetric ring path: a contact that is one circle with an axisymmetric pressure, twisted
// about its centre, has a purely circumferential traction τ(r) and slip; it is solved in rings
// 0 <= r <= a instead of square elements (docs/THEORY.md, "The axisymmetric ring path").
//
//   u_θ(r) = (c/2π) ∫_0^a τ(s) W(r, s) s ds,   c = 1/G1 + 1/G2 (a rigid body adds nothing),
//   W(r, s) = ∫_0^{2π} cos φ dφ / |(r, 0) − s (cos φ, sin φ)| = 4[(2 − m)K(m) − 2E(m)] / ((r + s) m),
//   m = 4rs/(r + s)² the parameter. Poisson's ratio cancels: torsion depends on G alone.
#pragma once
#include <Eigen/Core>
#include <string>

#include "torslip/geometry/grid.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip {

// Rings i = 0..n−1 on 0 <= r <= a: edges r_i^- = lo_i, r_i^+ = hi_i, graded towards the edge
// (ring_grading below; docs/THEORY.md says why), and their loads.
struct Rings {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // centre of the circle, m
  double a = 0.0;                                    // contact radius, m
  double load = 0.0;                                 // normal load of the whole circle, N
  Eigen::VectorXd lo, hi;                            // inner and outer radius of each ring, m
  Eigen::VectorXd r;       // collocation radius r_i = m_i / area_i (the ring's moment radius), m
  Eigen::VectorXd area;    // π (hi² − lo²), m²
  Eigen::VectorXd moment;  // m_i = 2π (hi³ − lo³)/3: moment of a unit uniform traction on the ring, m³
  Eigen::VectorXd P;       // normal force on the ring (the pressure integrated exactly), N
  Eigen::VectorXd friction;  // Coulomb coefficient
  int size() const { return static_cast<int>(r.size()); }
};

// Grading exponent g of the ring edges r_k = a [1 − (1 − k/n)^g]: 1 is uniform; 3/2 resolves the
// rim, where the stuck traction is singular and the Hertz pressure has a square root, at no loss
// in the middle (tests/test_axisym.cpp, Axisym.GradedRingsBeatUniformOnes, measures both).
inline constexpr double ring_grading = 1.5;

// The rings of an axisymmetric scene (Hertz contact, or one circle region with uniform or Hertz
// pressure); `n` rings across the radius. Throws InputError when the scene is not axisymmetric.
Rings build_rings(const SceneConfig& scene, int n, double grading = ring_grading);

// A Hertz pressure p0 (1 − r²/a²)^{1/2} of radius a on fixed rings (those of the largest contact of a
// history whose normal load changes): each ring's normal force (N, zero beyond a) and its area
// inside the circle r <= a (m²).
void hertz_ring_loads(const Rings& rings, double a, double p0, Eigen::VectorXd& force, Eigen::VectorXd& area);

// The rings as the driver's and the recorders' elements: element i sits at the ring's moment
// radius on the +x axis from the centre, (x, y) = (x_c + r_i, y_c), so that its (x, y) force
// components are the (radial, circumferential) ones and Σ (x − x_c) F_y is the exact annulus moment
// Σ τ_i m_i (a ring's force stands for a traction all round it, whose resultant is zero).
// h = a/n (the mean ring width); the lattice indices ix, iy are left empty.
ContactGrid ring_grid(const Rings& rings);

// W(r, s) (1/m), evaluated from r > 0 and the offset d = s − r (s = r + d >= 0), so that the
// logarithmic singularity at s = r keeps full precision next to it. The hypergeometric series
// W = π α F(1/2, 3/2; 2; α²)/max(r, s), α = min/max, where (2 − m)K − 2E would cancel (α <= 1/2);
// the complete elliptic integrals by the arithmetic–geometric mean of (1, k'), k' = |d|/(r + s),
// elsewhere (k' exact where std::comp_ellint_1(sqrt(m)) would round 1 − m away).
double ring_kernel_offset(double r, double d);
inline double ring_kernel(double r, double s) { return ring_kernel_offset(r, s - r); }

// ∫_lo^hi W(r, s) s ds (m): Gauss–Legendre on pieces graded geometrically towards s = r where
// the ring holds r or lies within a width of it, so every piece is at least its own length from
// the singularity (relative error near 1e-15; tests/test_axisym.cpp checks it).
double ring_integral(double r, double lo, double hi);

// C_ij = (c/2π) ∫_{ring j} W(r_i, s) s ds: circumferential displacement at r_i per unit
// traction (1 Pa) on ring j, m/Pa; `compliance` is c = 1/G1 + 1/G2 (1/Pa).
Eigen::MatrixXd ring_influence(const Rings& rings, double compliance);

// What every step of the ring path needs: the rings, their influence matrix and bounds, and the
// scales of the residual (the ring counterparts of ContactProblem's).
struct RingProblem {
  RingProblem(const Rings& rings, double compliance);
  // New normal forces on the rings (N; zero on a ring outside the contact, whose traction is then
  // held at zero): the friction bounds and the scales that follow from them.
  void set_ring_forces(const Eigen::VectorXd& P);
  const Rings& rings;
  double compliance = 0.0;  // c = 1/G1 + 1/G2, 1/Pa
  Eigen::MatrixXd C;        // m/Pa
  Eigen::VectorXd bound;    // friction bound on the traction, f_i P_i / area_i, Pa
  Eigen::VectorXd g;        // friction bound on the ring force, f_i P_i, N
  Eigen::VectorXd rho;      // ring stiffness area_i / C_ii, N/m (turns a slip into a force)
  double rho_mean = 0.0;    // 1 / mean of C_ii/area_i, N/m
  double radius = 0.0;      // RMS radius of the g_i, m
  double lever = 0.0;       // Σ g_i r_i, N·m (scales the moment residual)
  double max_moment = 0.0;  // Σ bound_i m_i: every ring slipping, N·m
  int size() const { return rings.size(); }
};

// The residual of a candidate end-of-step state of the rings, with the same four relative
// measures as contact_residual (docs/THEORY.md): cone, complementarity (force units over the mean
// g_i, each ring with its own stiffness), force (0: a circumferential traction has no resultant)
// and moment (or twist). tau, tau_old: ring tractions, Pa; dtheta: the step's twist.
// slip_out (when given) receives s_i = dθ r_i − Σ_j C_ij (τ_j − τ_old,j), m.
Residual ring_residual(const RingProblem& p, const Eigen::VectorXd& tau_old, const Eigen::VectorXd& tau,
                       double dtheta, Control control, double target, double twist_old,
                       Eigen::VectorXd* slip_out = nullptr);

}  // namespace torslip
