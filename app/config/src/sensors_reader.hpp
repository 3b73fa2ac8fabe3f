#pragma once
// The `sensors:` section: the robot configuration's realistic defaults and a scenario's
// overrides over them (or `sensors: ideal`). Format: docs/bullet_sim.md, "Sensors".
#include "yaml_node.hpp"

#include "mcid/bullet_sim/scenario.hpp"

namespace mcid::config {

/// Overwrites the sensing fields of `s` (sensor_noise, noise_scale, joint_velocity,
/// ft_weight_compensation, ideal_sensors) that `sensors` sets; `ideal` clears them all. F/T sensor
/// names are checked against `robot`.
void readSensors(const YamlNode& sensors, const RobotConfig& robot, Scenario& s);

}  // namespace mcid::config
