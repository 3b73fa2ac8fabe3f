#pragma once
// The first level of the prioritised solve (issue 11.3, qp.contact_consistency: hierarchical).
// Table 2 weighs the contact tasks 1e4 against the CoM task's 1e10, so the weighted QP of eq. 14
// may buy CoM acceleration with contact accelerations that a closed chain of held contacts cannot
// make; the plant then turns them into internal forces the QP did not plan. A strict priority
// removes the trade. This level solves the support contacts' own tasks — Table 2's pose task
// (the PD that keeps a contact on its placement) and admittance (eqs. 40–45) of every contact
// that fully bears load, with their weights — under the QP's own constraints: the
// under-actuation rows (eq. 26), the torque rows (eq. 21), the joint bounds, the self-collision
// rows and ρ ≥ 0,
//   min ½ Σ_{t ∈ support tasks} ‖W_t (A_t α̇ − b_t)‖² + ½ γ' ‖x‖²   over x = [α̇; ρ].
// The second level (QpFormulation) is then the whole QP of eq. 14 with the supports' spatial
// accelerations J α̇ held at this optimum, so that the CoM and every other task are solved in what
// the contacts leave. Both levels share the constraints, so the first level's solution is
// feasible for the second: the second level never fails for want of a feasible point.
// Setup allocates; write() and solve() do not.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/contact_set.hpp"
#include "mcid/control/task.hpp"
#include "mcid/optimization/dense_qp.hpp"
#include "mcid/optimization/qp_problem.hpp"
#include "mcid/optimization/qp_settings.hpp"
#include "mcid/optimization/qp_solver.hpp"

namespace mcid {

/// Where the second level's constraint rows are in its QpProblem (its block ids; −1: none).
struct ContactLevelSource {
  Eigen::Index underactuation = -1, torque = -1, self_collision = -1;
};

/// A task of the first level: an acceleration-space task of one contact (its pose or
/// admittance task); it counts while its contact fully bears load.
struct ContactLevelTask {
  const Task* task = nullptr;
  int contact = -1;
};

class ContactConsistencyLevel {
 public:
  /// For `contacts` (6 rows each) of a robot with nv velocities and nj joints, nrho generators
  /// and `self_collision_rows` rows over α̇, with the contacts' `tasks` (not owned; at least
  /// one per contact). γ: the second level's (the first uses a thousandth of it). The in-house
  /// active-set solver answers (allocation-free), with `settings`.
  ContactConsistencyLevel(int nv,
                          int nrho,
                          int nj,
                          int contacts,
                          int self_collision_rows,
                          std::vector<ContactLevelTask> tasks,
                          double regularization,
                          const QpSettings& settings);
  ~ContactConsistencyLevel();

  /// Copies the second level's constraint rows and bounds and the contacts' tasks (their last
  /// update): those of contacts that bear load (ContactSet::bearsLoad at `hold_min_force`)
  /// count, the others not.
  void write(QpProblem& second_level,
             const ContactLevelSource& source,
             const ContactSet& contacts,
             double hold_min_force);
  /// Solves (warm-started after a solved solve), within `time_limit_us` (0: none). True when
  /// solved; heldAcceleration() is then J α̇ of the optimum, 6 rows per contact.
  bool solve(double time_limit_us);
  const Eigen::VectorXd& heldAcceleration() const { return held_; }
  /// Whether contact c's rows are held (fully active at the last write()).
  bool held(int c) const { return held_mask_[c] != 0; }
  const QpResult* lastResult() const { return result_; }
  /// The first level's QP as last solved, and its structure (for tests against a second solver).
  const DenseQp& denseQp() const { return qp_; }
  QpStructure structure() const { return problem_.pattern().structure(); }

 private:
  int nv_;
  std::vector<ContactLevelTask> tasks_;
  std::vector<Eigen::Index> task_ids_;
  Eigen::Index eq_ = -1, torque_ = -1, collision_ = -1;
  QpProblem problem_;
  Eigen::MatrixXd J_;  // 6 rows per contact: the accelerations held
  DenseQp qp_;
  std::unique_ptr<QpSolver> solver_;
  const QpResult* result_ = nullptr;
  bool warm_ = false;
  Eigen::VectorXd held_;
  Eigen::VectorXi held_mask_;
};

}  // namespace mcid
