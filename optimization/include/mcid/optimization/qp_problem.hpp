#pragma once
// Values of the QP of eq. 14 on a fixed QpPattern:
//   min ½ Σ_t ‖W_t (A_ob,t x − b_ob,t)‖² + ½ γ ‖x‖²   s.t. equality rows, two-sided rows, bounds,
// with W_t² = diag(weights_t): a task's "weight" (Table 2, times its mask) multiplies its squared
// residual. Every accessor is a view into storage sized once; form() writes the dense QP
// H = Σ AᵀW²A + γI, g = −Σ AᵀW²b over the summed tasks, the rows W A, W b of the factored ones
// (DenseQp::A_ls, b_ls; see TaskForm) and the constraint rows, without allocating.
//
// Cost (issue 15.5): H is symmetric, so each task adds only its lower triangle (a symmetric
// rank-k update, half a GEMM) and H's upper triangle is copied once at the end. A task whose
// matrix selects columns (every row a single 1, the rest 0: the posture's [0 I], identity
// regularisation rows) is recognised at each form() and adds its weights to H's diagonal, with
// no product: the same sums, exactly.

#include <vector>

#include <Eigen/Core>

#include "mcid/optimization/dense_qp.hpp"
#include "mcid/optimization/qp_pattern.hpp"

namespace mcid {

class QpProblem {
 public:
  explicit QpProblem(QpPattern pattern);

  const QpPattern& pattern() const { return pattern_; }

  /// rows × columns.size() block of A_ob over the task's columns (in pattern order).
  Eigen::Ref<Eigen::MatrixXd> taskMatrix(Eigen::Index task);
  Eigen::Ref<Eigen::VectorXd> taskTarget(Eigen::Index task);
  /// Per-row weights (weight × mask, ≥ 0); a zero weight switches a row off.
  Eigen::Ref<Eigen::VectorXd> taskWeights(Eigen::Index task);
  void setTaskWeight(Eigen::Index task, double weight);

  Eigen::Ref<Eigen::MatrixXd> equalityMatrix(Eigen::Index block);
  Eigen::Ref<Eigen::VectorXd> equalityTarget(Eigen::Index block);
  Eigen::Ref<Eigen::MatrixXd> inequalityMatrix(Eigen::Index block);
  Eigen::Ref<Eigen::VectorXd> inequalityLower(Eigen::Index block);
  Eigen::Ref<Eigen::VectorXd> inequalityUpper(Eigen::Index block);
  Eigen::Ref<Eigen::VectorXd> lowerBounds() { return lb_; }
  Eigen::Ref<Eigen::VectorXd> upperBounds() { return ub_; }

  double regularization() const { return gamma_; }
  void setRegularization(double gamma) { gamma_ = gamma; }

  /// A dense QP sized for this pattern (allocates; call once).
  DenseQp makeDenseQp() const;
  /// Writes the current values into `qp` (sized by makeDenseQp()). Allocation-free.
  void form(DenseQp& qp);
  /// ½ Σ_t ‖W_t b_t‖² over the summed tasks: the objective of eq. 14 is qp.objective(x) + this.
  double objectiveConstant() const;

 private:
  QpPattern pattern_;
  std::vector<Eigen::MatrixXd> task_A_, eq_A_, in_A_;
  std::vector<Eigen::VectorXd> task_b_, task_w_, eq_b_, in_lo_, in_hi_;
  std::vector<Eigen::MatrixXd> scratch_WA_, scratch_H_;
  std::vector<Eigen::VectorXd> scratch_Wb_;
  std::vector<std::vector<Eigen::Index>> scratch_selected_;  // per task row: its selected column
  Eigen::VectorXd lb_, ub_;
  double gamma_ = 1e-6;
};

}  // namespace mcid
