#pragma once
// How the plant's sensors differ from the truth: encoder quantisation, seeded Gaussian noise and
// fixed biases, and how the joint velocities are obtained. Everything is exact by default (the
// C++ API); the robot configuration ships realistic figures (config/robots/<robot>.yaml,
// `sensors:`, sources in docs/bullet_sim.md) and scenarios use them unless they say
// `sensors: ideal`.

#include <string>
#include <utility>
#include <vector>

namespace mcid {

/// One F/T sensor: per-axis noise and the range of its fixed bias (drawn once per run).
struct ForceTorqueNoise {
  double force_std = 0.0;    ///< N, each force axis
  double torque_std = 0.0;   ///< N·m, each torque axis
  double force_bias = 0.0;   ///< N, drawn once per force axis in [-b, b]
  double torque_bias = 0.0;  ///< N·m, drawn once per torque axis in [-b, b]
  bool any() const { return force_std > 0 || torque_std > 0 || force_bias > 0 || torque_bias > 0; }
};

struct SensorNoiseConfig {
  /// rad (or m) per encoder count: positions are read as whole counts; 0 = exact.
  double encoder_resolution = 0.0;
  double joint_position_std = 0.0;  ///< rad, Gaussian noise before quantisation
  double joint_velocity_std = 0.0;  ///< rad/s, added to the velocity the encoders give
  ForceTorqueNoise force_torque;    ///< every F/T sensor...
  /// ...unless named here (RobotConfig::force_sensors names).
  std::vector<std::pair<std::string, ForceTorqueNoise>> force_torque_overrides;
  double gyro_std = 0.0;            ///< rad/s
  double accelerometer_std = 0.0;   ///< m/s²
  double orientation_std = 0.0;     ///< rad, small rotation about a random axis
  double gyro_bias = 0.0;           ///< rad/s, drawn once per axis in [-b, b]
  double accelerometer_bias = 0.0;  ///< m/s², drawn once per axis in [-b, b]

  /// The figures of the F/T sensor `name` (its override, else the default).
  const ForceTorqueNoise& forceTorqueFor(const std::string& name) const {
    for (const auto& [sensor, noise] : force_torque_overrides)
      if (sensor == name) return noise;
    return force_torque;
  }
  /// Every std and bias multiplied by `factor` (the encoder resolution is kept).
  SensorNoiseConfig scaled(double factor) const {
    SensorNoiseConfig s = *this;
    auto scale = [factor](ForceTorqueNoise& n) {
      n.force_std *= factor, n.torque_std *= factor, n.force_bias *= factor,
          n.torque_bias *= factor;
    };
    s.joint_position_std *= factor, s.joint_velocity_std *= factor;
    scale(s.force_torque);
    for (auto& o : s.force_torque_overrides) scale(o.second);
    s.gyro_std *= factor, s.accelerometer_std *= factor, s.orientation_std *= factor;
    s.gyro_bias *= factor, s.accelerometer_bias *= factor;
    return s;
  }
};

/// Where the measured joint velocities come from.
struct JointVelocitySensing {
  /// false: the simulator's exact joint velocities (plus joint_velocity_std). true: what a robot's
  /// joint driver computes, a backward difference of consecutive encoder readings (every plant
  /// step) through a first-order low-pass filter.
  bool from_encoders = false;
  double cutoff_hz = 0.0;  ///< of the low-pass; 0 = the raw difference
};

}  // namespace mcid
