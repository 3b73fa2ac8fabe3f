#pragma once
// Shared by the robot configuration's `armature:` section and a scenario's `armature:` overrides.
#include "yaml_node.hpp"

#include "mcid/model/robot_config.hpp"

namespace mcid::config {

/// `armature: {enabled, default, joints: {NAME: Ia, ...}}` over `base` (the fields it sets).
/// Joint names are checked against the model by buildRobotModel (the URDF is not parsed here).
ArmatureConfig readArmature(const YamlNode& n, ArmatureConfig base = {});

}  // namespace mcid::config
