#pragma once
#include <Eigen/Core>

#include "mcid/bullet_sim/scenario.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"

namespace mcid {

/// q of the start: the robot's default posture with the scenario's overrides, the base frame at
/// (x, y, height) rotated by yaw; then, if the scenario gives surface poses, the posture the stance
/// IK finds to reach them with the soles held in place. Throws ModelError naming an unknown joint
/// or surface, InputError when the poses are out of reach.
Eigen::VectorXd initialConfiguration(const Model& model,
                                     const RobotConfig& robot,
                                     const InitialState& initial);

}  // namespace mcid
