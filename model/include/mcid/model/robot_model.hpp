#pragma once
// The model of a configured robot: its URDF plus what the robot config adds to the dynamics (the
// drives' reflected rotor inertia, `armature:`). What the controller and the plant both build.

#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid {

/// buildModelFromUrdf(robot.urdf_path, options) with every joint's armature set from
/// robot.armature. Throws ModelError naming a joint `armature.joints` lists that the model lacks,
/// or a negative or non-finite armature.
Model buildRobotModel(const RobotConfig& robot, const UrdfOptions& options = {});

/// The per-joint armature (model joint order) that `config` gives `model`'s joints (all 0 unless
/// config.enabled); throws as buildRobotModel.
Eigen::VectorXd armatureFor(const Model& model, const ArmatureConfig& config);

}  // namespace mcid
