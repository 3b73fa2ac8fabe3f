#pragma once
// Parameters of the controller's QP (qp_formulation.hpp): regularisation, the solver chain and
// its settings (tolerances, iteration and time budgets).

#include <functional>
#include <memory>
#include <string>

#include "mcid/optimization/qp_settings.hpp"

namespace mcid {

class QpSolver;

struct QpFormulationParams {
  double regularization = 1e-6;         ///< γ of eq. 14
  double release_regularization = 1e3;  ///< weight on ρ of a contact at activation 0, ramped
  /// Contact consistency (issue 11.3, not in the paper): 0 keeps the contacts as Table 2's tasks
  /// only; > 0 also constrains every fully active contact's spatial acceleration J α̇ + J̇ v to
  /// [−bound, bound] (m/s², rad/s²), so that the QP cannot buy CoM acceleration with contact
  /// motions the closed chain cannot make (bounded slack around a rigid contact).
  double contact_acceleration_bound = 0.0;
  std::string solver = "auto";  ///< "active-set", "ipopt" or "auto" (active-set, Ipopt fallback)
  QpSettings settings;
  /// When set, builds the solver chain instead of makeQpSolver(solver): a robot integration's own
  /// backend, or a test's chain with an injected primary failure or a fake clock. Called once, at
  /// construction; the chain is set up with `settings` (the time budget resolved).
  std::function<std::unique_ptr<QpSolver>()> make_solver;
};

}  // namespace mcid
