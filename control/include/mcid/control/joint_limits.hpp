#pragma once
// Joint range and speed limits as bounds on the joint accelerations (section 3.3.3, "as in [22]"):
// a velocity damper for the range — within velocity_horizon the speed towards a limit comes down
// to the distance left over position_horizon, so a joint approaches its limit without overshoot —
// and the speed limit reached over velocity_horizon.

#include <Eigen/Core>

#include "mcid/control/constraint_params.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

class JointLimits {
 public:
  JointLimits(const Model& model, const JointLimitParams& params);

  /// Acceleration bounds for joint positions q and velocities q̇ (model joint order). When the
  /// state already violates a limit the bounds still satisfy lower ≤ upper (they then brake).
  void compute(const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& qd,
               Eigen::Ref<Eigen::VectorXd> lower,
               Eigen::Ref<Eigen::VectorXd> upper) const;

 private:
  JointLimitParams params_;
  Eigen::VectorXd q_lo_, q_hi_, v_max_;
};

}  // namespace mcid
