#include "mcid/model/robot_model.hpp"

namespace mcid {

Eigen::VectorXd armatureFor(const Model& model, const ArmatureConfig& config) {
  Eigen::VectorXd armature = Eigen::VectorXd::Constant(model.jointCount(), config.default_armature);
  for (const auto& [joint, value] : config.joints)
    armature[model.jointIndex(joint, "armature.joints")] = value;  // throws naming the joint
  if (!config.enabled) armature.setZero();
  return armature;
}

Model buildRobotModel(const RobotConfig& robot, const UrdfOptions& options) {
  const Model model = buildModelFromUrdf(robot.urdf_path, options);
  return model.withArmature(armatureFor(model, robot.armature));
}

}  // namespace mcid
