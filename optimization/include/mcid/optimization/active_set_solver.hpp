#pragma once
// In-house QP solver: a warm-started dual active-set method (Goldfarb–Idnani) on Eigen.
//
// Per solve: fixed variables (lb = ub) are eliminated, H is factorised once (H_ff = LLᵀ), the
// previous tick's active set is re-imposed and its equality-constrained QP solved in one pass,
// constraints with wrong-signed multipliers are released, then dual steps add the most violated
// constraint until none is violated. The active set is kept as Y = L⁻¹N = Q₁R (Gram–Schmidt with
// re-orthogonalisation, Givens on removal), so each change costs O(n²). Equality rows, two-sided
// rows and bounds are exact; redundant rows are detected and skipped; the dual objective grows
// at every step, so it cannot cycle; iteration and time caps are honoured.
//
// setup() allocates every workspace; solve() allocates nothing.

#include <memory>

#include "mcid/optimization/qp_solver.hpp"

namespace mcid {

class ActiveSetSolver final : public QpSolver {
 public:
  ActiveSetSolver();
  ~ActiveSetSolver() override;
  ActiveSetSolver(ActiveSetSolver&&) noexcept;
  ActiveSetSolver& operator=(ActiveSetSolver&&) noexcept;

  std::string_view name() const override { return "active-set"; }
  QpBackend backend() const override { return QpBackend::kActiveSet; }
  void setup(const QpStructure& structure, const QpSettings& settings) override;
  const QpResult& solve(const DenseQp& qp, WarmStart warm) override;
  void setTimeLimit(double time_limit_us) override;

  /// Variables left after eliminating the fixed ones, in the last solve.
  Eigen::Index lastFreeVariables() const;
  /// Size of the final active set (equality rows included) in the last solve.
  Eigen::Index lastActiveSetSize() const;

 private:
  struct Workspace;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace mcid
