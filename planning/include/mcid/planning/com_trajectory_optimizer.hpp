#pragma once
// Offline 3-D CoM trajectory realising the plan's desired ZMP under eq. 12,
//
//   p_zmp = c_xy − (c_z − z_v) / (g + c̈_z) · c̈_xy     per axis, z_v the virtual height,
//
// with x, y and z as uniform cubic B-splines (com_trajectory_problem.hpp has the cost and the
// constraints): NLopt's L-BFGS with the analytic gradient first; if that solution leaves the ZMP
// outside the multi-contact support region, the CoM outside its phase's feasible region (when
// asked for) or the pendulum too short, NLopt's augmented Lagrangian (AUGLAG, L-BFGS inside)
// with analytic constraint gradients, on a working set of the violated and nearly active
// constraint samples, grown until every sample holds.

#include <string>

#include "mcid/planning/centroidal_reference.hpp"
#include "mcid/planning/com_trajectory_problem.hpp"
#include "mcid/planning/contact_plan.hpp"

namespace mcid {

struct ComTrajectoryReport {
  bool converged = false;      ///< the optimiser met its tolerance and every constraint holds
  std::string stop_reason;     ///< NLopt's result code(s), in words
  int evaluations = 0;         ///< cost/gradient evaluations, all runs
  int variables = 0;           ///< free B-spline coefficients, all axes
  double max_zmp_error = 0.0;  ///< max |ZMP implied by the CoM − desired ZMP| over the samples (m)
  double rms_zmp_error = 0.0;  ///< m
  int constraints = 0;         ///< constraint samples checked
  int active_constraints = 0;  ///< in the final working set (0: the unconstrained optimum held)
  int constraint_rounds = 0;   ///< constrained solves
  double max_constraint_violation = 0.0;  ///< m, over every constraint sample (≤ 0 if none)
};

/// Validates the plan (validatePlan) and the settings (InputError), then optimises. A
/// non-converged optimisation is reported in `report`, never thrown.
CentroidalReference optimizeComTrajectory(const ContactPlan& plan,
                                          const ComTrajectorySettings& settings = {},
                                          ComTrajectoryReport* report = nullptr);

}  // namespace mcid
