#pragma once
// Floating-base estimation (paper section 2.4) from encoders and the IMU only:
// - roll and pitch from the tilt observer (tilt_observer.hpp) fed with the IMU and the IMU's
//   velocity that leg kinematics give under the contacts that carry weight;
// - yaw from the desired one (not observable);
// - position by eq. 13: p̂_B = Σ_l σ_l (p_l^d − R̂_B ᴮp̂_l), the contact links' desired positions
//   minus their kinematic offsets, weighted by the distribution ratios (Σ_l σ_l = I);
// - velocity likewise from the contacts' kinematic velocities, ω_B from the gyro;
// - the accelerometer's bias, calibrated while the robot stands still at the start: the tilt
//   observer cannot tell a bias b from a tilt (it converges to a tilt error of |b_xy| / g), but
//   the start stance can: with the weight-bearing contact at its planned orientation, the leg
//   kinematics give the IMU's orientation, hence the specific force it should read. The mean
//   difference over the first `accelerometer_calibration_time` seconds is the bias, removed from
//   every reading after; likewise the gyro's, against the angular velocity the kinematics give
//   with that contact still. Off in the shipped presets: on compliant soles the planned-flat sole
//   is pitched by about as much as the bias tilts (docs/bullet_sim.md, "What realistic sensing
//   does to the shipped scenarios").

#include <vector>

#include <Eigen/Core>

#include "mcid/control/estimator_params.hpp"
#include "mcid/control/robot_measurements.hpp"
#include "mcid/control/tilt_observer.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

/// Per contact, what the estimator needs from the plan: its ratio and desired anchor position.
struct EstimatorContact {
  FrameIndex frame = 0;
  Eigen::Vector3d ratio = Eigen::Vector3d::Zero();                 ///< σ_l (per axis)
  Eigen::Vector3d desired_position = Eigen::Vector3d::Zero();      ///< p_l^d, world
  Eigen::Matrix3d desired_rotation = Eigen::Matrix3d::Identity();  ///< R_l^d, world
};

class FloatingBaseEstimator {
 public:
  FloatingBaseEstimator(const Model& model,
                        FrameIndex imu_frame,
                        const FloatingBaseEstimatorParams& params = {});

  /// Starts from the accelerometer's vertical and the given contacts.
  void reset(const RobotMeasurements& m,
             const std::vector<EstimatorContact>& contacts,
             double desired_yaw);
  /// One tick. Writes q̂ (nq) and α̂ (nv). Allocation-free.
  void update(const RobotMeasurements& m,
              const std::vector<EstimatorContact>& contacts,
              double desired_yaw,
              double dt);

  const Eigen::VectorXd& configuration() const { return q_; }  ///< q̂
  const Eigen::VectorXd& velocity() const { return v_; }       ///< α̂
  const Eigen::Matrix3d& baseRotation() const { return R_; }
  const TiltObserver& tiltObserver() const { return tilt_; }
  /// The accelerometer and gyro biases removed from their readings (IMU frame; zero until
  /// calibrated).
  const Eigen::Vector3d& accelerometerBias() const { return accelerometer_bias_; }
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }

 private:
  void relativeKinematics(const RobotMeasurements& m);
  void estimateTranslation(const std::vector<EstimatorContact>& contacts);
  /// One sample of the start-up calibration: the reading minus what the kinematics predict.
  void calibrateImu(const RobotMeasurements& m,
                    const std::vector<EstimatorContact>& contacts,
                    double dt);

  const Model& model_;
  FrameIndex imu_frame_;
  FloatingBaseEstimatorParams params_;
  Data data_;  ///< kinematics with the base at the origin: quantities in the base frame
  Eigen::VectorXd q_rel_, v_rel_, q_, v_;
  TiltObserver tilt_;
  Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
  double yaw_ = 0.0;  ///< the base yaw used (the plan's, or integrated from the gyro)
  Eigen::Vector3d omega_base_ = Eigen::Vector3d::Zero();  ///< ω_B in the base frame
  Transform X_BI_;                                        ///< IMU in the base frame
  Vector6d imu_velocity_rel_ = Vector6d::Zero();          ///< IMU velocity in the base frame
  Eigen::Vector3d accelerometer_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d bias_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_sum_ = Eigen::Vector3d::Zero();
  int bias_samples_ = 0;
  double calibration_left_ = 0.0;  ///< s
};

}  // namespace mcid
