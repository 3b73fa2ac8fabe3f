#pragma once
// A small linear-programming interface, so that the feasible-region code does not depend on a
// particular LP engine (GLPK, or mcid's dense bounded simplex; CLP or HiGHS could be swapped in):
//
//   optimise  cᵀx   subject to  row_lower ≤ A x ≤ row_upper,  col_lower ≤ x ≤ col_upper.
//
// Lifecycle: setup() loads the problem (the only step that allocates in the interface; the
// engine itself may allocate while solving), then any number of objective / bound changes and
// solve() calls, each warm-started from the previous basis.

#include <limits>
#include <memory>
#include <string_view>

#include <Eigen/Core>

#include "mcid/core/enum_names.hpp"

namespace mcid {

enum class LpSense { kMinimize, kMaximize };
MCID_ENUM_NAMES(LpSense, {LpSense::kMinimize, "minimize"}, {LpSense::kMaximize, "maximize"});

/// Outcome of one solve. Only `optimal` carries a meaningful solution.
enum class LpStatus {
  kOptimal,
  kInfeasible,
  kUnbounded,
  kIterationLimit,
  kNumericalError,
  kNotSetUp
};
MCID_ENUM_NAMES(LpStatus,
                {LpStatus::kOptimal, "optimal"},
                {LpStatus::kInfeasible, "infeasible"},
                {LpStatus::kUnbounded, "unbounded"},
                {LpStatus::kIterationLimit, "iteration_limit"},
                {LpStatus::kNumericalError, "numerical_error"},
                {LpStatus::kNotSetUp, "not_set_up"});

inline constexpr double kLpInfinity = std::numeric_limits<double>::infinity();

/// The LP data. Use ±kLpInfinity for a free side, row_lower == row_upper for an equality.
struct LpProblem {
  Eigen::MatrixXd A;  ///< rows × cols, dense; zeros are not passed to the engine
  Eigen::VectorXd row_lower, row_upper;
  Eigen::VectorXd col_lower, col_upper;
  Eigen::VectorXd objective;
  LpSense sense = LpSense::kMinimize;
};

struct LpSettings {
  bool presolve = false;  ///< off: presolve discards the warm-start basis
  int iteration_limit = 100000;
};

struct LpResult {
  LpStatus status = LpStatus::kNotSetUp;
  double objective_value = 0.0;
  Eigen::VectorXd x;   ///< primal solution (cols entries)
  int iterations = 0;  ///< simplex iterations of this solve
};

/// The LP engines behind LpSolver. Callers name theirs explicitly (see FeasibleRegionSettings).
enum class LpBackend {
  kGlpk,          ///< GLPK's primal simplex (GlpkLpSolver): any size, sparse
  kDenseSimplex,  ///< mcid's dense bounded simplex (DenseSimplexLpSolver): small LPs, fast warm
                  ///< starts
};
MCID_ENUM_NAMES(LpBackend, {LpBackend::kGlpk, "glpk"}, {LpBackend::kDenseSimplex, "dense-simplex"});

class LpSolver {
 public:
  virtual ~LpSolver() = default;
  virtual std::string_view name() const = 0;

  /// Loads the problem. Throws InputError on inconsistent sizes, NaN or crossed bounds.
  virtual void setup(const LpProblem& problem) = 0;
  /// Replaces the objective; the basis is kept (warm start).
  virtual void setObjective(const Eigen::Ref<const Eigen::VectorXd>& c, LpSense sense) = 0;
  virtual void setColumnBounds(int col, double lower, double upper) = 0;
  virtual void setRowBounds(int row, double lower, double upper) = 0;
  /// Solves from the current basis. Never throws for numerical outcomes: see the status.
  virtual const LpResult& solve() = 0;
};

std::unique_ptr<LpSolver> makeLpSolver(LpBackend backend, const LpSettings& settings = {});

}  // namespace mcid
