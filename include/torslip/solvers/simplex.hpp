// A small dense-tableau simplex with restricted basis entry (Conry and Seireg 1971):
//
//   min cᵀx  subject to  A x = b,  x >= 0,  and for every complementary pair (i, j) of the list
//   never both x_i and x_j in the basis, so that x_i x_j = 0 holds at every vertex visited.
//
// Phase 1 puts one artificial variable z_r on every row (b made non-negative by row signs) and
// minimises Σ z; an entering column is refused while its complement is basic, unless the ratio
// test makes that complement the leaving variable (the pair then swaps in one pivot). Phase 2
// (only when c is given) minimises cᵀx from the feasible basis under the same rule.
//
// Pivoting: Dantzig's largest reduced cost; after `bland_after` degenerate pivots in a row it
// switches to Bland's smallest-index rule (entering and leaving), which cannot cycle, and back
// after the next non-degenerate pivot. Ratio-test ties go to the largest pivot element.
// The problem should be scaled so that its entries are of order one: the tolerances are absolute.
#pragma once
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace torslip {

struct LinearProgram {
  Eigen::MatrixXd A;                             // m × n
  Eigen::VectorXd b;                             // m
  Eigen::VectorXd c;                             // n, or empty: a feasibility problem (phase 1 alone)
  std::vector<std::pair<int, int>> complements;  // column pairs never basic together
};

struct SimplexOptions {
  bool restricted = true;          // false: the plain simplex, pairs ignored (for comparison)
  double pivot_tol = 1e-10;        // smallest tableau entry accepted as a pivot
  double feasibility_tol = 1e-10;  // Σ z accepted as zero, relative to max(1, Σ|b|)
  double optimality_tol = 1e-11;   // a reduced cost above −this counts as non-negative
  int max_pivots = 0;              // 0: 20 (m + n)
  int bland_after = 30;            // degenerate pivots in a row before Bland's rule
};

enum class SimplexStatus {
  optimal,     // phase 1 reached Σ z = 0 (and phase 2, if asked, an optimum)
  infeasible,  // no column improves Σ z > 0: A x = b, x >= 0 has no solution
  blocked,     // Σ z > 0 and only columns refused by the restricted entry would improve it
  unbounded,   // phase 2: cᵀx has no lower bound
  pivot_limit,
  singular  // a warm basis was singular (never returned: the solve starts cold instead)
};
std::string to_string(SimplexStatus s);

struct SimplexResult {
  SimplexStatus status = SimplexStatus::infeasible;
  Eigen::VectorXd x;           // n
  double objective = 0.0;      // cᵀx (0 without c)
  double infeasibility = 0.0;  // Σ z at the end of phase 1
  int pivots = 0;              // all pivots, both phases and the clean-up of zero artificials
  int bland_pivots = 0;        // of which under Bland's rule
  bool warm = false;           // a structural start was accepted as it stood (no pivot)
  std::vector<int> basis;      // basic column of each row; n + r stands for the artificial of row r
  bool basic(int j) const;
};

// Solves the program. `starts` are bases (m columns each; an entry n + r stands for the
// artificial of row r) tried in order: a structural basis whose basic solution is feasible and
// (with c) optimal is returned after one LU solve, with no pivot; otherwise the first start that
// is non-singular, feasible and respects the pairs is the basis phase 1 starts from. When none
// is usable, phase 1 starts from the all-artificial basis.
SimplexResult solve_simplex(const LinearProgram& lp, const SimplexOptions& options = {},
                            const std::vector<std::vector<int>>& starts = {});

}  // namespace torslip
