#pragma once
// Which QP rows ask for a joint's torque (a diagnosis tool; issue 16.4, docs/your_robot.md, the
// collision walks). At a solution of eq. 14, x = [α̇; ρ] is linear in the tasks'
// targets and in the constraints' right-hand sides once the active set is fixed:
//   x = Σ_t x_t + x_c,  K [x_t; ·] = [A_tᵀ W_t b_t; 0],  K [x_c; ·] = [0; d_active],
// with K the KKT matrix of the full Hessian and the tick's active constraints (the equalities of
// eq. 26, the torque and self-collision rows at a bound, the variables at a bound). The QP's
// reference torque at joint j, τ_j = (M α̇ − D ρ)_j + h_j, then splits into one share per task,
// one for the constraints and h_j. The split is exact up to the KKT solve (long double LU): the
// residual |Σ x_t + x_c − x| is reported with it. It allocates and costs a dense (n + m)² LU per
// tick, so it runs only when `diagnostics.task_shares` names joints, never in the default tick.
// Under qp.contact_consistency: hierarchical it splits the second level, whose held contact
// accelerations (the first level's optimum) are among its active constraints: their share is in
// "constraints" (WbcTaskShares.SumToTheTorqueTheControllerSends/hierarchical).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/task.hpp"
#include "mcid/model/model.hpp"
#include "mcid/optimization/dense_qp.hpp"
#include "mcid/optimization/qp_result.hpp"

namespace mcid {

class TaskShares {
 public:
  /// `joints`: joint names (throws ModelError for an unknown one); `task_names` in QP order.
  TaskShares(const Model& model,
             const std::vector<std::string>& joints,
             std::vector<std::string> task_names);

  /// The column labels of one joint's row: every task, then "constraints", "h", "tau_ref" and
  /// "residual" (|Σ x_t + x_c − x|, the split's own error).
  const std::vector<std::string>& labels() const { return labels_; }
  const std::vector<std::string>& joints() const { return joints_; }
  /// labels().size() values per joint, joint after joint (stable storage for the log).
  const Eigen::VectorXd& values() const { return values_; }

  /// Splits the solved QP `qp`, `result` (x = [α̇; ρ], nv acceleration columns) at the tick's
  /// blocks; M, D (nv × nρ, the contacts' map) and h as the formulation used them. NaN for all
  /// when the QP was not solved.
  void compute(const DenseQp& qp,
               const QpResult& result,
               const std::vector<const TaskBlock*>& blocks,
               const std::vector<TaskSpace>& spaces,
               const Eigen::MatrixXd& M,
               const Eigen::MatrixXd& D,
               const Eigen::VectorXd& h);
  /// Every value NaN (a tick without a split).
  void invalidate();

 private:
  std::vector<std::string> joints_, labels_;
  std::vector<int> v_index_;
  int task_count_;
  Eigen::VectorXd values_;
};

}  // namespace mcid
