#pragma once
// What a controller may read each tick: encoders, force/torque sensors and an IMU. Never joint
// torques: mcid targets robots without joint torque sensors.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mcid {

/// A wrench measured by a 6-axis F/T sensor, expressed in the sensor frame, about its origin.
struct WrenchMeasurement {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

/// IMU reading, expressed in the IMU frame.
struct ImuMeasurement {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< R_world_imu
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< gyro, IMU frame
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();    ///< specific force, IMU frame
};

/// One tick of sensor data. Sizes are fixed at construction; filling it never allocates.
struct RobotMeasurements {
  double time = 0.0;                        ///< s
  Eigen::VectorXd joint_position;           ///< rad or m, model joint order
  Eigen::VectorXd joint_velocity;           ///< rad/s or m/s, model joint order
  std::vector<WrenchMeasurement> wrenches;  ///< one per RobotConfig::force_sensors entry
  ImuMeasurement imu;

  RobotMeasurements() = default;
  RobotMeasurements(int joint_count, int force_sensor_count)
      : joint_position(Eigen::VectorXd::Zero(joint_count)),
        joint_velocity(Eigen::VectorXd::Zero(joint_count)),
        wrenches(static_cast<std::size_t>(force_sensor_count)) {}
};

}  // namespace mcid
