// How the influence operator is held, and the one rule by which `auto` chooses.
#pragma once

namespace torslip {

// The scene key solver.operator and make_influence's argument; `automatic` resolves by
// automatic_operator below, except that the Simulation gives the seed paper's methods, which read
// the assembled matrix, the dense one at any size (src/run/simulation.cpp).
enum class OperatorKind { automatic, dense, fft };

// Largest contact, in elements, that `auto` holds as a dense matrix. The choice is made per load
// step, not per product: the dense matrix lets the cone solver factorise its Newton matrix, which
// beats FFT products with conjugate gradients on small grids, although one FFT apply alone wins
// from a smaller size (docs/PERFORMANCE.md, "Influence operators" and the "Crossover" table).
inline constexpr int dense_operator_max_elements = 200;

// The operator `auto` gives a grid of `elements` elements.
constexpr OperatorKind automatic_operator(int elements) {
  return elements <= dense_operator_max_elements ? OperatorKind::dense : OperatorKind::fft;
}

}  // namespace torslip
