// The seed paper's method (paper-lp, paper-nlp; docs/THEORY.md, "The seed paper's method"):
// the fixed-centre linear program with its direction pre-processor, shared by both solvers,
// and the effort counters they leave behind.
//
// At a centre of rotation c each element k has r_k = |x_k − c|, the circumferential unit vector
// θ̂_k = ẑ × (x_k − c)/r_k and a force direction φ̂_k; its force is F_k φ̂_k with the scalar F_k >= 0.
// The program of the paper's Section 3.2 (for M > 0; M < 0 is its mirror image):
//   S F + Y1 = r γ,   F + Y2 = g,   Σ (θ̂_k·φ̂_k) r_k F_k = M,   Y1_k Y2_k = 0,   all >= 0
// with S_kl = θ̂_kᵀ A_kl φ̂_l (circumferential displacement of k per unit force of l), γ the rigid
// rotation, Y1 the circumferential slip and Y2 the unused friction (g_k = f_k P_k).
#pragma once
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "torslip/solvers/factories.hpp"
#include "torslip/solvers/problem.hpp"
#include "torslip/solvers/simplex.hpp"

namespace torslip {

struct FixedCentreResult {
  bool ok = false;  // LP optimal at every direction iteration
  bool directions_converged = false;
  std::string why;                                   // when !ok or !directions_converged
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // c, m
  Eigen::VectorXd F;                                 // 2N force vectors F_k φ̂_k, N
  Eigen::VectorXd Y1;                                // N circumferential slip, m
  Eigen::VectorXi slip;                              // N: 1 where Y1_k > 0
  double gamma = 0.0;                                // rigid rotation about c, rad
  Eigen::Vector2d force = Eigen::Vector2d::Zero();   // Σ F_k, N (the centre iteration drives it to 0)
  int direction_iterations = 0;                      // LP solves in the direction loop
  int pivots = 0;                                    // simplex pivots over those solves
  int warm_solves = 0;            // solves where the previous basis was still optimal (no pivot)
  double direction_change = 0.0;  // last max_k |Δφ̂_k| |F_k| / ḡ
};

// Solves the fixed-centre program and iterates the force directions φ̂_k to their fixed point
// φ̂_k ∥ F_k φ̂_k + ρ s_k (s_k = γ r_k θ̂_k − (A F)_k the full slip vector). For a sticking element
// the LP already makes the circumferential part of s_k vanish, so the update turns the force until
// the radial part vanishes too: its displacement becomes circumferential about c. For a slipping
// element it turns the force onto its slip (Coulomb). Directions are kept between calls as angles
// from θ̂_k, and the last optimal basis is tried first: both are warm starts only.
class FixedCentreLp {
 public:
  FixedCentreLp(const ContactProblem& problem, double direction_tolerance, int max_direction_iterations);
  FixedCentreResult solve(const Eigen::Vector2d& centre, double M);
  void forget();  // drop the warm starts (directions back to θ̂, no basis)

 private:
  const ContactProblem& p_;
  const Eigen::MatrixXd* A_;  // dense influence matrix (assembled here when the operator has none)
  Eigen::MatrixXd own_;
  double tol_;
  int max_it_;
  Eigen::VectorXd psi_;  // angle of φ̂_k from θ̂_k, rad
  std::vector<int> basis_;
};

// Effort and outcome of a paper solver's last solve().
struct PaperDiagnostics {
  Eigen::Vector2d centre = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double gamma = 0.0;            // rigid rotation about the centre, rad
  double force_residual = 0.0;   // |Σ F| / Σ g at exit
  double force_tolerance = 0.0;  // the centre iteration's bound on it
  int centre_iterations = 0;     // centres at which the fixed-centre LP was solved (all of them)
  int direction_iterations = 0;  // LP solves over all centres
  int pivots = 0;                // simplex pivots over all LP solves
  int warm_solves = 0;
  int newton_iterations = 0;  // paper-nlp: KINSOL's nonlinear iterations
  std::string details;        // one line for logs
};

// nullptr unless `solver` was made by make_paper_lp_solver or make_paper_nlp_solver.
const PaperDiagnostics* paper_diagnostics(const StepSolver& solver);

}  // namespace torslip
