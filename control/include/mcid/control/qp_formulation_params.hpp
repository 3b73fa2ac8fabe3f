#pragma once
// Parameters of the controller's QP (qp_formulation.hpp): regularisation, the solver chain and
// its settings (tolerances, iteration and time budgets).

#include <functional>
#include <memory>
#include <string>

#include "mcid/core/enum_names.hpp"
#include "mcid/optimization/qp_settings.hpp"

namespace mcid {

class QpSolver;

/// How the QP keeps held contacts from accelerating (issue 11.3; the paper has only Table 2's
/// contact tasks). Each adds to the tasks, which stay in the QP.
enum class ContactConsistency {
  kTasks,         ///< Table 2's pose and admittance tasks only (the paper's)
  kBoundedSlack,  ///< also −B ≤ J α̇ + J̇ v ≤ B for every fully active contact (B:
                  ///< contact_acceleration_bound); dropped, with a re-solve, when unsolvable
  kHierarchical,  ///< a prioritised solve: first the held contacts' accelerations as small as
                  ///< the dynamics, torque limits and joint bounds allow, then the whole QP with
                  ///< those accelerations held (contact_consistency_level.hpp)
};
MCID_ENUM_NAMES(ContactConsistency,
                {ContactConsistency::kTasks, "tasks"},
                {ContactConsistency::kBoundedSlack, "bounded_slack"},
                {ContactConsistency::kHierarchical, "hierarchical"});

struct QpFormulationParams {
  double regularization = 1e-6;         ///< γ of eq. 14
  double release_regularization = 1e3;  ///< weight on ρ of a contact at activation 0, ramped
  /// Contact consistency (issue 11.3, not in the paper): so that the QP cannot buy CoM
  /// acceleration with contact motions the closed chain cannot make.
  ContactConsistency contact_consistency = ContactConsistency::kTasks;
  /// kBoundedSlack's B (m/s², rad/s², > 0 there; 0 otherwise): the slack around a rigid contact.
  double contact_acceleration_bound = 0.0;
  /// kHierarchical: how closely the second level holds the first level's contact accelerations
  /// (m/s², rad/s²); a two-sided row of this half-width, so that the first level's own solution
  /// stays feasible within the solvers' tolerances.
  double contact_hold_tolerance = 1e-6;
  /// kBoundedSlack and kHierarchical: when > 0, a contact whose F/T sensor measures it is held
  /// only while the sensor's normal force exceeds this (N), so that a contact ramped in after its
  /// touchdown hold timed out, still in the air, stays free to land. 0 (default): every fully
  /// ramped-in contact is held. Not the default yet: on the shipped 45° quadruple stance the palms'
  /// normal force dips below 10 N, and the held set then changes tick to tick (docs/control.md,
  /// "Issue 11.3").
  double contact_hold_min_force = 0.0;
  std::string solver = "auto";  ///< "active-set", "ipopt" or "auto" (active-set, Ipopt fallback)
  QpSettings settings;
  /// When set, builds the solver chain instead of makeQpSolver(solver): a robot integration's own
  /// backend, or a test's chain with an injected primary failure or a fake clock. Called once, at
  /// construction; the chain is set up with `settings` (the time budget resolved).
  std::function<std::unique_ptr<QpSolver>()> make_solver;
};

}  // namespace mcid
