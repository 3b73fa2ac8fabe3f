#pragma once
// Joint-torque limits in the CoM feasible region (jet-leg style): at a fixed posture q the
// statics M·0 + g(q) = τ + Σ_l J_lᵀ F_l (eq. 2 at rest) give the joint torques
//   τ_θ = g_θ(q) − Σ_l J_l,θᵀ F_l,
// linear in the contact wrenches, so |τ_θ| ≤ effort limit becomes WrenchLimits rows. The CoM is
// still free in the region LP while the posture (hence J_l and g) stays fixed: the usual
// approximation of the feasible-region literature, exact only at the posture's own CoM.

#include <vector>

#include <Eigen/Core>

#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"
#include "mcid/planning/feasible_region.hpp"

namespace mcid {

/// The map from the stacked contact wrenches F = [F_1; …; F_L] (each world-aligned about its
/// contact's p_WS) to joint torques: τ_θ = g_θ(q) − (map) F. Needs forwardKinematics(q) on `data`.
/// Throws InputError on a count mismatch or a fixed-base model.
Eigen::MatrixXd contactTorqueMap(const Model& model,
                                 const Data& data,
                                 const std::vector<FrameIndex>& contact_frames,
                                 const std::vector<ContactSurface>& contacts);

/// Rows |τ_j| ≤ effort_fraction · effort limit for every actuated joint with a finite limit, on the
/// stance's wrenches (each about its contact's p_WS). `contact_frames[l]` is the model frame
/// that contact l is attached to. Needs forwardKinematics(q) and computeGravity on `data`.
/// Throws InputError on a count mismatch or a fixed-base model.
WrenchLimits jointTorqueLimits(const Model& model,
                               const Data& data,
                               const std::vector<FrameIndex>& contact_frames,
                               const std::vector<ContactSurface>& contacts,
                               double effort_fraction = 1.0);

struct PostureStanceOptions {
  bool torque_limits = true;     ///< add jointTorqueLimits rows
  double effort_fraction = 1.0;  ///< share of each joint's effort limit available
};

/// The stance of the robot at configuration q: each surface placed at its frame's pose, the
/// model's mass and gravity, and (optionally) the joint-torque rows. Runs forwardKinematics and
/// computeGravity on `data`. Throws ModelError on an unknown frame name.
StaticStance stanceAtPosture(const Model& model,
                             Data& data,
                             const Eigen::VectorXd& q,
                             const std::vector<ContactSurfaceConfig>& surfaces,
                             const PostureStanceOptions& options = {});

}  // namespace mcid
