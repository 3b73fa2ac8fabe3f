#include "qp_phase_one.hpp"

#include <algorithm>
#include <cmath>

#include "mcid/optimization/glpk_lp_solver.hpp"

namespace mcid::detail {

using Eigen::Index;

bool minimumViolation(const DenseQp& qp, PhaseOne& out) {
  out = PhaseOne{};
  const Index n = qp.numVariables(), me = qp.numEqualities(), mi = qp.numInequalities();
  const Index m = me + mi;
  if (m == 0) return true;  // bounds alone always hold (lb ≤ ub is checked on input)
  // Columns [x; v], one violation v_i ≥ 0 per row; each row a_i x ∈ [lo_i, hi_i] becomes
  // a_i x + v_i ≥ lo_i and a_i x − v_i ≤ hi_i, scaled by 1 / max|a_i| so that v is comparable
  // across rows. min Σ v.
  auto rowOf = [&](Index i) { return i < me ? qp.A_eq.row(i) : qp.A.row(i - me); };
  auto lowerOf = [&](Index i) { return i < me ? qp.b_eq[i] : qp.lb_A[i - me]; };
  auto upperOf = [&](Index i) { return i < me ? qp.b_eq[i] : qp.ub_A[i - me]; };
  Index lp_rows = 0;
  for (Index i = 0; i < m; ++i) lp_rows += std::isfinite(lowerOf(i)) + std::isfinite(upperOf(i));
  LpProblem p;
  p.A = Eigen::MatrixXd::Zero(lp_rows, n + m);
  p.row_lower = Eigen::VectorXd::Constant(lp_rows, -kLpInfinity);
  p.row_upper = Eigen::VectorXd::Constant(lp_rows, kLpInfinity);
  Eigen::VectorXd scale(m);
  Index row = 0;
  for (Index i = 0; i < m; ++i) {
    const double s = rowOf(i).cwiseAbs().maxCoeff();
    scale[i] = s > 0.0 ? s : 1.0;
    if (std::isfinite(lowerOf(i))) {
      p.A.row(row).head(n) = rowOf(i) / scale[i];
      p.A(row, n + i) = 1.0;
      p.row_lower[row++] = lowerOf(i) / scale[i];
    }
    if (std::isfinite(upperOf(i))) {
      p.A.row(row).head(n) = rowOf(i) / scale[i];
      p.A(row, n + i) = -1.0;
      p.row_upper[row++] = upperOf(i) / scale[i];
    }
  }
  p.col_lower.resize(n + m);
  p.col_upper.resize(n + m);
  p.col_lower << qp.lb, Eigen::VectorXd::Zero(m);
  p.col_upper << qp.ub, Eigen::VectorXd::Constant(m, kLpInfinity);
  p.objective.resize(n + m);
  p.objective << Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(m);
  GlpkLpSolver lp;
  lp.setup(p);
  const LpResult& r = lp.solve();
  if (r.status != LpStatus::kOptimal) return false;
  const Eigen::VectorXd x = r.x.head(n);
  for (Index i = 0; i < m; ++i) {
    const double v = r.x[n + i];
    // The row's rounding level at x: its bound and its terms, relative to max|a_i|.
    const double lo = lowerOf(i), hi = upperOf(i);
    const double level = std::max({1.0, std::isfinite(lo) ? std::abs(lo) / scale[i] : 0.0,
                                   std::isfinite(hi) ? std::abs(hi) / scale[i] : 0.0,
                                   rowOf(i).cwiseAbs().dot(x.cwiseAbs()) / scale[i]});
    if (v > out.violation) {
      out.violation = v;
      out.worst_row = i < me ? i : i - me;
      out.worst_is_equality = i < me;
    }
    // GLPK's feasibility tolerance is ~1e-7 relative: demand clearly more than that.
    if (v > 1e-6 * level) out.infeasible = true;
  }
  return true;
}

}  // namespace mcid::detail
