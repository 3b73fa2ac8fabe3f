#include <cmath>

#include "lp_input_check.hpp"

#include "mcid/core/errors.hpp"
#include "mcid/optimization/dense_simplex_lp_solver.hpp"
#include "mcid/optimization/glpk_lp_solver.hpp"

namespace mcid {

std::unique_ptr<LpSolver> makeLpSolver(LpBackend backend, const LpSettings& settings) {
  switch (backend) {
    case LpBackend::kGlpk:
      return std::make_unique<GlpkLpSolver>(settings);
    case LpBackend::kDenseSimplex:
      return std::make_unique<DenseSimplexLpSolver>(settings);
  }
  throw InputError("unknown LP backend");
}

namespace detail {

void checkLpBounds(double lower, double upper, const char* what, int index) {
  MCID_THROW_UNLESS(!std::isnan(lower) && !std::isnan(upper), InputError, "LP ", what, " ", index,
                    ": bounds must not be NaN");
  MCID_THROW_UNLESS(lower <= upper && lower != kLpInfinity && upper != -kLpInfinity, InputError,
                    "LP ", what, " ", index, ": expected lower <= upper, got [", lower, ", ", upper,
                    "]");
}

void checkLpProblem(const LpProblem& p) {
  const Eigen::Index m = p.A.rows();
  const Eigen::Index n = p.A.cols();
  MCID_THROW_UNLESS(n > 0, InputError, "LP: expected at least one column, got 0");
  MCID_CHECK_SIZE("LP row_lower", p.row_lower.size(), m);
  MCID_CHECK_SIZE("LP row_upper", p.row_upper.size(), m);
  MCID_CHECK_SIZE("LP col_lower", p.col_lower.size(), n);
  MCID_CHECK_SIZE("LP col_upper", p.col_upper.size(), n);
  MCID_CHECK_SIZE("LP objective", p.objective.size(), n);
  MCID_THROW_UNLESS(p.A.allFinite() && p.objective.allFinite(), InputError,
                    "LP: matrix and objective must be finite");
  for (Eigen::Index i = 0; i < m; ++i)
    checkLpBounds(p.row_lower[i], p.row_upper[i], "row", static_cast<int>(i));
  for (Eigen::Index j = 0; j < n; ++j)
    checkLpBounds(p.col_lower[j], p.col_upper[j], "column", static_cast<int>(j));
}

}  // namespace detail
}  // namespace mcid
