// The coupling of the normal and tangential problems of dissimilar bodies (docs/THEORY.md,
// "Coupling of the normal and tangential problems"):
//
//   goodman  the tangential problem sees the tangential displacements a change of pressure causes
//            (an imposed slip B ΔP on every element); the pressure ignores the tractions
//   full     also the normal displacements of the tractions open the gap, g0 + C F; each step
//            alternates a normal and a tangential solve until both hold to their tolerances
//
// and the normal loading stage: the load applied from zero in steps, with friction, whose final
// tractions are the history's start.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "torslip/coupling/cross_influence.hpp"
#include "torslip/geometry/grid.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/normal/normal.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip {

struct ProfileContact;

// solver.coupling as it applies to the scene: automatic is full for a profile contact of
// dissimilar bodies (β ≠ 0) on the cone method without wear, none otherwise; any setting is none
// for identical bodies (β = 0), whose problems are uncoupled. Throws InputError at
// solver.coupling (dissimilar bodies) for full on a prescribed pressure, and for a coupling with a solver or
// history that cannot carry it.
Coupling resolved_coupling(const SceneConfig& scene);
// What the log says about the coupling ("" for identical bodies left at none or auto).
std::string coupling_notice(const SceneConfig& scene, Coupling coupling);
// The run's `left_out` entry for a coupling asked of identical bodies (β = 0: nothing to couple,
// solved uncoupled); "" otherwise.
std::string coupling_left_out(const SceneConfig& scene);

// A profile contact's grid for the coupled problem: the cells with pressure and a ring of `margin`
// cells round them (normal force 0 there), where the coupled contact may grow.
ContactGrid widened_grid(const ContactGrid& grid, int margin);

// The pressure side of the coupled problem on a grid: the elements' normal forces at a load (a
// normal solve on a profile contact's window, the prescribed pressure scaled otherwise) and the
// slips and gaps of the cross influence.
class CoupledContact {
 public:
  CoupledContact(const SceneConfig& scene, const ContactGrid& grid, const ProfileContact* profile,
                 Coupling mode);
  ~CoupledContact();
  Coupling mode() const { return mode_; }
  // The elements' normal forces at load P, N; under full coupling with the tractions F (2N) in the
  // gap. Throws SolverError when a normal solve does not converge.
  Eigen::VectorXd normal_forces(double P, const Eigen::VectorXd& F);
  // The normal residual of the last normal forces against the gap of the tractions F (0 for a
  // prescribed pressure or goodman).
  double normal_residual_with(const Eigen::VectorXd& F) const;
  // The slip of body 1 against body 2 on the elements that the change P_old -> P_new causes, m.
  Eigen::VectorXd pressure_slip(const Eigen::VectorXd& P_old, const Eigen::VectorXd& P_new) const;
  // Load outside the grid's elements in the last normal solve, N (the tangential problem cannot carry it).
  double load_outside() const { return load_outside_; }
  int normal_iterations() const { return normal_iterations_; }

 private:
  const SceneConfig& scene_;
  const ContactGrid& grid_;
  const ProfileContact* profile_;
  Coupling mode_;
  WindowLattice lattice_;
  std::vector<long long> cell_;  // element k's cell on the lattice
  std::unique_ptr<CrossInfluence> cross_;
  std::unique_ptr<NormalOperator> K_;  // profile contacts: the window's normal operator
  Eigen::VectorXd g0_;                 // and its initial gap per cell, m
  Eigen::VectorXd pressure_;           // the last normal solve's pressure per cell (profile), Pa
  double load_ = 0.0, load_outside_ = 0.0;
  int normal_iterations_ = 0;
  Eigen::VectorXd gap_of(const Eigen::VectorXd& F) const;  // g0 + C F per cell
};

// A step solver that carries the coupling: it sets the problem's friction bounds and imposed slip
// from the normal forces at its load and, under full coupling, alternates normal and tangential
// solves until the normal residual of the pressure against the tractions' gap is within the
// tolerance (the tangential one is the inner solver's at every pass). ContactState::P carries the
// normal forces from step to step.
class CoupledStepSolver final : public StepSolver {
 public:
  CoupledStepSolver(ContactProblem& problem, std::unique_ptr<StepSolver> inner, CoupledContact& contact,
                    double load, double tolerance);
  std::string name() const override { return inner_->name(); }
  bool incremental() const override { return true; }
  StepReport solve(const ContactState& previous, const StepTarget& target, ContactState& next) override;
  void set_load(double P) { load_ = P; }
  int passes() const { return passes_; }  // normal-tangential passes of the last solve
  double load_outside() const { return contact_.load_outside(); }

 private:
  ContactProblem& problem_;
  std::unique_ptr<StepSolver> inner_;
  CoupledContact& contact_;
  double load_, tolerance_;
  int passes_ = 0;
  // The normal and tangential solves alternated (full) or the one tangential solve (goodman).
  StepReport solve_passes(const ContactState& previous, const StepTarget& target, ContactState& next);
  // A moment-controlled step whose Newton iteration failed, solved as twist-controlled steps from the
  // same start: a bracket and regula falsi on the twist until the moment is met (docs/THEORY.md).
  StepReport solve_moment_by_twist(const ContactState& previous, const StepTarget& target,
                                   const StepReport& failed, ContactState& next);
};

// One step of the normal loading stage.
struct LoadingStep {
  double P = 0.0;             // N
  int iterations = 0;         // tangential solver iterations, over the passes
  int passes = 0;             // normal-tangential passes (1 for goodman)
  double residual = 0.0;      // tangential
  double stick_ratio = 0.0;   // sqrt(stick area / contact area): c/a of a circular contact
  double load_outside = 0.0;  // N the elements cannot carry (full coupling's contact beyond the grid)
};

struct LoadingStage {
  std::vector<LoadingStep> steps;
  ContactState state;  // the tractions and normal forces at the full load
};

// The normal load from zero to P in `steps` equal steps at no tangential load (twist or moment 0,
// the x and y channels at 0 as the history drives them). Throws SolverError when a step fails.
LoadingStage normal_loading(CoupledStepSolver& solver, const ContactGrid& grid, const HistoryConfig& history,
                            double P, int steps);

// The grid a profile contact's coupled problem runs on: under full coupling of dissimilar bodies
// widened_grid with a ring of a tenth of the contact's radius in cells, at least 2 (the coupling
// moves the contact's edge by a few per cent of its radius); else the grid itself.
ContactGrid coupled_grid(const SceneConfig& scene, Coupling coupling, const ContactGrid& grid);

// The scene's step solver wrapped in a CoupledStepSolver on `contact` (solver is replaced), and
// the normal loading stage run with it: its steps and the state the history starts from.
LoadingStage couple_solver(const SceneConfig& scene, ContactProblem& problem, CoupledContact& contact,
                           std::unique_ptr<StepSolver>& solver);

// Each element's area where it carries normal force in the state (0 elsewhere: the ring of a
// widened grid the pressure has not reached), m².
Eigen::VectorXd loaded_area(const ContactGrid& grid, const ContactState& state);

// sqrt of the area of the elements with load that stuck in the state's last step over the area of
// the elements with load.
double stick_ratio(const ContactGrid& grid, const ContactState& state);

}  // namespace torslip
