// The step solvers, each a way of solving the one problem of include/torslip/solvers/problem.hpp.
#pragma once
#include <memory>

#include "torslip/elastic/influence.hpp"
#include "torslip/input/scene.hpp"
#include "torslip/solvers/problem.hpp"

namespace torslip {

// The exact incremental solver (semismooth Newton on the stick/slip active set, docs/THEORY.md).
// With the half-spaces' compliance and an FFT operator on a large grid, each step starts from the
// same step solved on a grid twice as coarse (recursively: the nested start, docs/THEORY.md).
std::unique_ptr<StepSolver> make_cone_solver(const ContactProblem& problem, const SolverConfig& config,
                                             const Compliance* compliance = nullptr);

// The axisymmetric ring path (include/torslip/solvers/axisym.hpp): the same incremental problem for one
// circle in rings, by a primal–dual active set method; state.F holds (0, τ_i area_i) per ring.
struct RingProblem;
std::unique_ptr<StepSolver> make_axisym_solver(const RingProblem& problem, const SolverConfig& config);

// The seed paper's procedure: force directions fixed by a pre-processor, the modified linear
// program (restricted-basis simplex) and the centre-of-rotation iteration; total, moment control
// only (include/torslip/solvers/paper.hpp, docs/THEORY.md).
std::unique_ptr<StepSolver> make_paper_lp_solver(const ContactProblem& problem, const SolverConfig& config);
// The seed paper's nonlinear program (its Section 4), solved by KINSOL from paper-lp's solution
// at the centroid; says so when it does not converge.
std::unique_ptr<StepSolver> make_paper_nlp_solver(const ContactProblem& problem, const SolverConfig& config);

}  // namespace torslip
