#pragma once
#include <string>

#include "mcid/planning/feasible_region.hpp"

namespace mcid::config {

/// Reads a stance for `mcid cfr` (config/stances/*.yaml):
///   {mass, gravity, contacts: [{name, position: [x,y,z], rpy: [r,p,y], vertices: [[x,y],…],
///    friction, max_normal_force}]}   (rpy, gravity, max_normal_force optional)
/// or, for a robot at a posture,
///   {robot: ROBOT.yaml (relative to the stance file), contacts: [{surface, position, rpy,
///    friction, max_normal_force}], torque_limits: true, effort_fraction: 1.0}
/// where each contact is one of the robot's surfaces, placed where the default standing posture
/// has it or, if some contacts give a pose, where the stance IK (solveStancePosture) puts them;
/// torque_limits adds the joint-torque rows of that posture (jointTorqueLimits).
/// Validates the result (validateStance). Throws ConfigError naming the file and the key path.
StaticStance loadStance(const std::string& yaml_path);

}  // namespace mcid::config
