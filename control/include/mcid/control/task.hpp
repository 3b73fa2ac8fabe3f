#pragma once
// A QP task (paper section 3.2): rows A_ob,t x ≈ b_ob,t with a weight and a per-row mask, over
// either the acceleration part α̇ (nv columns) or the generator part ρ of x = [α̇; ρ] (eq. 14).
//
// Every task has one interface: update(const TaskContext&) → const TaskBlock&. The context holds
// the model data, the references of the tick and the contact set (task_context.hpp); the task
// computes its (A, b) into storage it owns, and says how active it is this tick (0: off, e.g. a
// contact's task while the contact is not registered; a ramp in between). The formulation
// (qp_formulation.hpp) maps the blocks into the QP; tasks never see the solver.
//
// Weighting: the task contributes ½ Σ_i w_i (A_i x − b_i)² to the cost, with the block's row
// weights w_i = activity · weight · m_i (Table 2's weight, m the mask); i.e. 𝒲_t = diag(√w).

#include <string>

#include <Eigen/Core>

#include "mcid/control/task_context.hpp"
#include "mcid/control/task_params.hpp"
#include "mcid/core/enum_names.hpp"

namespace mcid {

class LogRegistry;

enum class TaskSpace {
  kAcceleration,  ///< columns of α̇ (nv)
  kWrench,        ///< columns of ρ (every contact generator)
};
MCID_ENUM_NAMES(TaskSpace,
                {TaskSpace::kAcceleration, "acceleration"},
                {TaskSpace::kWrench, "wrench"});

/// What a task hands to the formulation each tick.
struct TaskBlock {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::VectorXd weights;  ///< per row: activity · weight · mask (all 0 while inactive)
};

class Task {
 public:
  Task(std::string name,
       TaskSpace space,
       int rows,
       int cols,
       double weight,
       const Eigen::VectorXd& mask);
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  const std::string& name() const { return name_; }
  TaskSpace space() const { return space_; }
  int rows() const { return static_cast<int>(block_.A.rows()); }
  int cols() const { return static_cast<int>(block_.A.cols()); }
  double weight() const { return weight_; }  ///< Table 2's weight (before the activity)
  const Eigen::VectorXd& mask() const { return mask_; }

  /// Computes the block from the context. Allocation-free.
  const TaskBlock& update(const TaskContext& context);
  /// The block of the last update (zero weights before the first).
  const TaskBlock& block() const { return block_; }
  /// The activity of the last update: 0 (off) … 1.
  double activity() const { return activity_; }
  bool active() const { return activity_ > 0.0; }

  /// Forgets the task's internal state (filters, previous values): at the controller's start.
  virtual void reset() {}
  /// Registers the task's own signals (e.g. its error) for the log, once.
  virtual void registerLogSignals(LogRegistry& /*registry*/) {}
  /// After every tick: A x − b of this task's rows at the solution (the first rows() entries), or
  /// nullptr while the task is inactive or the QP unsolved; for tasks that log what the QP made
  /// of their reference.
  virtual void recordResidual(const Eigen::VectorXd* /*residual*/) {}

 protected:
  /// Writes A() and b() from the context; returns the activity in [0, 1].
  virtual double compute(const TaskContext& context) = 0;
  Eigen::MatrixXd& A() { return block_.A; }
  Eigen::VectorXd& b() { return block_.b; }

 private:
  std::string name_;
  TaskSpace space_;
  double weight_;
  Eigen::VectorXd mask_;
  TaskBlock block_;
  double activity_ = 0.0;
};

}  // namespace mcid
