// The normal problem of a profile contact solved again during a history: at every step where the
// normal load or the gap (worn depth) changes, warm-started from the last pressure, mapped onto
// the tangential grid's elements.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "torslip/geometry/grid.hpp"
#include "torslip/normal/normal.hpp"
#include "torslip/normal/profile_contact.hpp"

namespace torslip {

// The grid of every window cell a contact can reach (finite initial gap), the normal forces of
// `normal` on them: for a contact that wears, whose area may grow anywhere in the window.
ContactGrid window_grid(const WindowLattice& lattice, const Eigen::VectorXd& g0, const NormalSolution& normal,
                        double friction);

class ProfileNormal {
 public:
  ProfileNormal(const ProfileContact& contact, const ProfileConfig& profile, const ContactGrid& grid);
  // Solves at load P (N) with the worn depth per grid element (m) added to the gap, from the last
  // pressure. Throws SolverError when the solve does not converge, or when pressure falls on a
  // cell outside the grid (the contact grew beyond the cells the history was given).
  void solve(double P, const Eigen::VectorXd& worn);
  const NormalSolution& solution() const { return solution_; }
  const Eigen::VectorXd& force() const { return force_; }  // per element, N
  const Eigen::VectorXd& area() const { return area_; }    // per element inside the contact, m²
  int solves() const { return solves_; }
  // Takes `s` as the last solve's solution, as solve() leaves it, and `solves` as the count so far:
  // a run resumed from a checkpoint starts its next solve from the pressure the run had.
  void restore(NormalSolution s, int solves);

 private:
  NormalOperator K_;
  Eigen::VectorXd g0_;           // per cell, m
  std::vector<long long> cell_;  // the lattice cell of each grid element
  std::vector<char> on_grid_;    // per cell
  NormalSolution solution_;
  Eigen::VectorXd force_, area_;
  void take(NormalSolution s);  // the solution, and each element's force and area from it
  int solves_ = 0;
};

}  // namespace torslip
