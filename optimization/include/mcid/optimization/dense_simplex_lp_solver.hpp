#pragma once
// mcid's own LP engine behind LpSolver: a bounded primal simplex on a dense tableau, made for
// families of small LPs that share their constraints and differ in the objective, such as the
// support queries of one CoM feasible region (planning/feasible_region.hpp). The basis and its
// tableau are kept between solves, so after setObjective the previous optimal vertex is a primal
// feasible start and the next optimum is a few pivots away; GLPK instead rebuilds its working
// copy of the problem on every glp_simplex call, which dominates these small solves.
//
// Method (Dantzig pricing, Harris ratio test, Bland's rule after a run of degenerate pivots):
//   rows are variables too, r = A x with row_lower ≤ r ≤ row_upper, so every constraint is a
//   bound; each row of A is scaled to unit max-norm (x is unchanged). Phase 1 minimises the sum
//   of the basic variables' bound violations, restoring each variable's true bounds as soon as it
//   reaches them; it ends feasible, or optimal with violations left (then the LP is infeasible).
//   After every solve the basic values are refined against the original rows, and the tableau is
//   rebuilt from a fresh LU of the basis every few dozen pivots, so errors do not accumulate.
// Dense storage: fine up to a few hundred rows and columns; larger LPs belong to GLPK.

#include <memory>

#include "mcid/optimization/lp_solver.hpp"

namespace mcid {

class DenseSimplexLpSolver final : public LpSolver {
 public:
  explicit DenseSimplexLpSolver(const LpSettings& settings = {});
  ~DenseSimplexLpSolver() override;
  DenseSimplexLpSolver(const DenseSimplexLpSolver&) = delete;
  DenseSimplexLpSolver& operator=(const DenseSimplexLpSolver&) = delete;

  std::string_view name() const override { return "dense-simplex"; }
  /// Allocates; the other calls and solve() do not.
  void setup(const LpProblem& problem) override;
  void setObjective(const Eigen::Ref<const Eigen::VectorXd>& c, LpSense sense) override;
  void setColumnBounds(int col, double lower, double upper) override;
  void setRowBounds(int row, double lower, double upper) override;
  const LpResult& solve() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcid
