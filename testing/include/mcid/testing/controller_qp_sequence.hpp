#pragma once
// A seeded sequence of QPs with the real controller's shape (eq. 14 for TALOS, nv = 36, 16
// friction-pyramid generators per contact): posture, base, chest, feet, hands, ZMP-based CoM
// (weight 1e10), null-space admittance, angular momentum, ZMP, force distribution and local CoP
// tasks with Table 2's weights, γ = 1e-6, 6 under-actuation equalities (eq. 26), 30 two-sided
// torque rows (eq. 21), joint acceleration bounds and ρ ≥ 0. The data drift by ≈ `drift` per
// tick (mean-reverting random walk), and stay feasible. Shared by tests, benchmarks and
// `mcid qp bench`.

#include <memory>

#include "mcid/core/enum_names.hpp"
#include "mcid/optimization/dense_qp.hpp"
#include "mcid/optimization/qp_problem.hpp"

namespace mcid {

/// Which tasks the QPs have.
enum class ControllerQpTasks {
  kTable2,        ///< the controller's task set with Table 2's weights (every joint postured)
  kRandomSparse,  ///< issue 10.1's ill-conditioned class, see below
};
MCID_ENUM_NAMES(ControllerQpTasks,
                {ControllerQpTasks::kTable2, "table2"},
                {ControllerQpTasks::kRandomSparse, "random_sparse"});

/// `random_sparse`: the CoM task's 2–3 rows at 1e10 over every α̇ column, the posture task on a
/// random subset of the joints only, and random sparse task blocks (1–6 rows over 2–12 random
/// columns of α̇ or of ρ, weights drawn from Table 2's 10 … 1e4, now and then another 1e10 row).
/// The task rows span fewer than n directions: the unpostured joints' directions beyond the
/// heavy rows, and most ρ directions, are held only by γ = 1e-6 (and ρ ≥ 0), so cond(H) of the
/// formed Hessian is 1e16–1e17. Seeded; the same constraints as `table2`.
struct ControllerQpOptions {
  int contacts = 2;          ///< 2: feet (n = 68); 4: feet and hands (n = 100)
  bool hands_fixed = false;  ///< contacts = 4 only: hand generators fixed out (lb = ub = 0)
  double drift = 0.01;       ///< relative change of every datum per tick
  unsigned seed = 1;
  ControllerQpTasks tasks = ControllerQpTasks::kTable2;
  /// Tasks whose weight reaches this are factored (TaskForm::kFactored: rows of DenseQp::A_ls),
  /// the others summed into H. The default factors the 1e10 rows only; +infinity forms the whole
  /// Hessian, 0 factors every task (H = γI): the three routes of docs/optimization.md.
  double factored_weight = 1e6;
};

class ControllerQpSequence {
 public:
  static constexpr Eigen::Index kNv = 36;
  static constexpr Eigen::Index kGeneratorsPerContact = 16;

  explicit ControllerQpSequence(const ControllerQpOptions& options = {});
  ~ControllerQpSequence();
  ControllerQpSequence(ControllerQpSequence&&) noexcept;
  ControllerQpSequence& operator=(ControllerQpSequence&&) noexcept;

  /// The QP of the current tick.
  const DenseQp& qp() const;
  const QpProblem& problem() const;
  /// Structure for the solvers' setup().
  QpStructure structure() const;
  /// Moves to the next tick: every datum drifts, the QP is re-formed.
  void advance();
  long tick() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcid
