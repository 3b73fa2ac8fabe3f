#pragma once
// Input checks shared by the LpSolver backends, so that every engine rejects the same bad input
// with the same message (InputError naming the row or column).

#include "mcid/optimization/lp_solver.hpp"

namespace mcid::detail {

/// Throws unless lower ≤ upper, neither is NaN, and neither is an infinity on the wrong side.
void checkLpBounds(double lower, double upper, const char* what, int index);
/// Sizes, finiteness of A and c, and every row and column bound.
void checkLpProblem(const LpProblem& problem);

}  // namespace mcid::detail
