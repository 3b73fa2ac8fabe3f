#pragma once
// The QP of eq. 14 over x = [α̇; ρ] for the controller: maps every task block into the QP's
// fixed pattern and writes the constraints — the under-actuation rows with the integral term
// (eq. 26), the two-sided torque rows (eq. 21, with the integral term so that the sent torque is
// within limits), contact unilaterality ρ ≥ 0 (section 3.3.2; generators of a disabled contact
// are fixed to 0), the joint limits as bounds on α̇ and the self-collision rows. A contact
// leaving the QP first gets a growing regularisation on its generators, so its force ramps to
// zero instead of stepping. Setup allocates; every per-tick call is allocation-free.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/contact_consistency_level.hpp"
#include "mcid/control/contact_set.hpp"
#include "mcid/control/qp_formulation_params.hpp"
#include "mcid/control/task.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"
#include "mcid/optimization/qp_problem.hpp"
#include "mcid/optimization/qp_solver.hpp"

namespace mcid {

class QpFormulation {
 public:
  /// `tasks` are not owned and must outlive the formulation; `self_collision_rows` rows of
  /// inequalities over α̇ are reserved. `contact_tasks` (among `tasks`: each contact's pose and
  /// admittance tasks) are the first level of the prioritised solve, required when
  /// params.contact_consistency is hierarchical, unused otherwise.
  QpFormulation(const Model& model,
                const ContactSet& contacts,
                std::vector<const Task*> tasks,
                int self_collision_rows,
                const QpFormulationParams& params,
                std::vector<ContactLevelTask> contact_tasks = {});
  ~QpFormulation();

  int nv() const { return nv_; }
  int numVariables() const { return nv_ + nrho_; }

  /// Copies every task's block (A, b and row weights of its last update) into the QP.
  void writeTasks();
  /// D = Σ J_lᵀ W_l and the dynamics rows (eqs. 21, 26) from M, h (data) and u_c (integral term).
  void writeDynamics(const Data& data,
                     const ContactSet& contacts,
                     const Eigen::Ref<const Eigen::VectorXd>& integral_term,
                     const Eigen::Ref<const Eigen::VectorXd>& torque_lower,
                     const Eigen::Ref<const Eigen::VectorXd>& torque_upper);
  /// Bounds: joint accelerations within [lower, upper], ρ ≥ 0 (= 0 for disabled contacts), and
  /// the release regularisation of contacts whose activation is below 1.
  void writeBounds(const ContactSet& contacts,
                   const Eigen::Ref<const Eigen::VectorXd>& joint_acc_lower,
                   const Eigen::Ref<const Eigen::VectorXd>& joint_acc_upper);
  /// Contact-consistency rows (params.contact_consistency, issue 11.3): bounded slack holds
  /// each fully active contact's J α̇ + J̇ v within ±bound; the prioritised solve writes its
  /// first level from the constraints written so far (call this last) and holds J α̇ at that
  /// level's optimum in solve(). Free for contacts disabled or ramping.
  void writeContactConsistency(const ContactSet& contacts);
  /// Self-collision rows: A (rows × nv) α̇ ≥ lower.
  Eigen::Ref<Eigen::MatrixXd> selfCollisionMatrix();
  Eigen::Ref<Eigen::VectorXd> selfCollisionLower();

  /// Forms and solves the QP, warm-started from the previous tick after the first solve. With
  /// contact-consistency rows, the QP with them goes to the solver chain's primary only (the
  /// in-house active-set solver, warm then cold: no fallback that allocates is started for an
  /// option), and a QP they make unsolvable is solved again without them by the whole chain.
  /// Every solve of one call shares the chain's time budget (settings.time_limit_us).
  const QpResult& solve();
  /// Whether the last solve() had to drop the contact-consistency rows.
  bool contactRowsReleased() const { return contact_rows_released_; }
  void resetWarmStart() { warm_ = false; }
  /// The prioritised solve's first level, or nullptr when contact_consistency is not hierarchical.
  const ContactConsistencyLevel* firstLevel() const { return first_level_.get(); }
  /// The last solve's result, or nullptr before the first solve.
  const QpResult* lastResult() const { return result_; }

  /// The solution's parts (valid after a solved solve()).
  Eigen::Ref<const Eigen::VectorXd> acceleration() const;
  Eigen::Ref<const Eigen::VectorXd> generators() const;
  /// D (nv × nρ) of the last writeDynamics, and D ρ of the last solution.
  const Eigen::MatrixXd& contactMap() const { return D_; }
  const Eigen::VectorXd& contactGeneralizedForce() const { return D_rho_; }

  QpProblem& problem() { return problem_; }
  const DenseQp& denseQp() const { return qp_; }

 private:
  const QpResult& solveWithContactRows(WarmStart warm, double start_us);
  double remainingBudget(double start_us) const;

  int nv_, nrho_, nj_;
  std::vector<const Task*> tasks_;
  std::vector<Eigen::Index> task_ids_;
  Eigen::Index release_task_ = -1, eq_id_ = -1, torque_id_ = -1, collision_id_ = -1,
               contact_id_ = -1;
  QpFormulationParams params_;
  QpProblem problem_;
  DenseQp qp_;
  std::unique_ptr<QpSolver> solver_;
  QpSolver* rows_solver_ = nullptr;  // the chain's primary (solver_ itself if it is no chain)
  std::unique_ptr<ContactConsistencyLevel> first_level_;  // hierarchical only
  const QpResult* result_ = nullptr;
  bool warm_ = false;
  bool contact_rows_released_ = false;
  Eigen::MatrixXd D_;
  Eigen::VectorXd D_rho_, x_;
};

}  // namespace mcid
