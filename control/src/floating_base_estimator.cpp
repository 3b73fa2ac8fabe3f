#include "mcid/control/floating_base_estimator.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"

namespace mcid {

FloatingBaseEstimator::FloatingBaseEstimator(const Model& model,
                                             FrameIndex imu_frame,
                                             const FloatingBaseEstimatorParams& params)
    : model_(model),
      imu_frame_(imu_frame),
      params_(params),
      data_(model),
      q_rel_(Eigen::VectorXd::Zero(model.nq())),
      v_rel_(Eigen::VectorXd::Zero(model.nv())),
      q_(Eigen::VectorXd::Zero(model.nq())),
      v_(Eigen::VectorXd::Zero(model.nv())),
      tilt_(params.tilt) {
  MCID_THROW_UNLESS(model.hasFloatingBase(), InputError,
                    "floating-base estimator: the model has no floating base");
  q_rel_[6] = 1.0;  // identity quaternion (x, y, z, w)
  q_[6] = 1.0;
}

void FloatingBaseEstimator::relativeKinematics(const RobotMeasurements& m) {
  const int nj = model_.jointCount();
  q_rel_.tail(nj) = m.joint_position;
  v_rel_.tail(nj) = m.joint_velocity;
  forwardKinematics(model_, data_, q_rel_, v_rel_);
  X_BI_ = framePose(model_, data_, imu_frame_);
  imu_velocity_rel_ = frameVelocity(model_, data_, imu_frame_);
  // The gyro measures the IMU's angular velocity: ω_B = R_BI ω_I − ω_I/B (joint-induced part).
  omega_base_ =
      X_BI_.rotation * (m.imu.angular_velocity - gyro_bias_) - imu_velocity_rel_.tail<3>();
}

void FloatingBaseEstimator::estimateTranslation(const std::vector<EstimatorContact>& contacts) {
  // Eq. 13 and its time derivative, per axis weighted by σ_l (normalised where Σσ ≠ 1).
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(),
                  weight = Eigen::Vector3d::Zero();
  const Eigen::Vector3d w_world = R_ * omega_base_;
  for (const auto& c : contacts) {
    if (c.ratio.maxCoeff() <= params_.min_ratio) continue;
    const Transform X_BL = framePose(model_, data_, c.frame);
    const Vector6d V_BL = frameVelocity(model_, data_, c.frame);
    const Eigen::Vector3d r = R_ * X_BL.translation;  // R̂_B ᴮp̂_l
    p += c.ratio.cwiseProduct(c.desired_position - r);
    // ṗ_l = 0 ⇒ v_B = −ω × r − R ᴮṗ_l.
    v += c.ratio.cwiseProduct(-w_world.cross(r) - R_ * V_BL.head<3>());
    weight += c.ratio;
  }
  for (int k = 0; k < 3; ++k) {
    if (weight[k] > params_.min_ratio) {
      q_[k] = p[k] / weight[k];
      v_[k] = v[k] / weight[k];
    }
  }
  v_.segment<3>(3) = w_world;
}

void FloatingBaseEstimator::calibrateImu(const RobotMeasurements& m,
                                         const std::vector<EstimatorContact>& contacts,
                                         double dt) {
  if (calibration_left_ <= 0.0) return;
  calibration_left_ -= dt;
  // The contact carrying the most weight, at its planned orientation: R_WB = R_Wl R_Blᵀ.
  const EstimatorContact* support = nullptr;
  for (const auto& c : contacts)
    if (c.ratio.z() > params_.min_ratio && (support == nullptr || c.ratio.z() > support->ratio.z()))
      support = &c;
  if (support == nullptr) return;
  const Eigen::Matrix3d R_WB =
      support->desired_rotation * framePose(model_, data_, support->frame).rotation.transpose();
  const Eigen::Matrix3d R_WI = R_WB * X_BI_.rotation;
  const Eigen::Vector3d expected =
      R_WI.transpose() * Eigen::Vector3d(0.0, 0.0, params_.tilt.gravity);
  bias_sum_ += m.imu.linear_acceleration - expected;
  // The support does not turn in the world, so the base turns at −ω_l/B and the IMU at that plus
  // its own ω_I/B: what an unbiased gyro reads while the legs still move (settling on the soles).
  const Eigen::Vector3d omega_support_base = frameVelocity(model_, data_, support->frame).tail<3>();
  const Eigen::Vector3d expected_gyro =
      X_BI_.rotation.transpose() * (imu_velocity_rel_.tail<3>() - omega_support_base);
  gyro_sum_ += m.imu.angular_velocity - expected_gyro;
  ++bias_samples_;
  accelerometer_bias_ = bias_sum_ / bias_samples_;
  gyro_bias_ = gyro_sum_ / bias_samples_;
}

void FloatingBaseEstimator::reset(const RobotMeasurements& m,
                                  const std::vector<EstimatorContact>& contacts,
                                  double yaw) {
  relativeKinematics(m);
  accelerometer_bias_.setZero();
  gyro_bias_.setZero();
  bias_sum_.setZero();
  gyro_sum_.setZero();
  bias_samples_ = 0;
  calibration_left_ = params_.accelerometer_calibration_time;
  calibrateImu(m, contacts, 0.0);
  // At rest the accelerometer reads the vertical (specific force +g e_z).
  tilt_.reset(m.imu.linear_acceleration - accelerometer_bias_);
  yaw_ = yaw;
  R_ = rotationFromTiltAndYaw(X_BI_.rotation * tilt_.tilt(), yaw_);
  q_.tail(model_.jointCount()) = m.joint_position;
  v_.setZero();
  v_.tail(model_.jointCount()) = m.joint_velocity;
  estimateTranslation(contacts);
  q_.segment<4>(3) = Eigen::Quaterniond(R_).coeffs();
}

void FloatingBaseEstimator::update(const RobotMeasurements& m,
                                   const std::vector<EstimatorContact>& contacts,
                                   double yaw,
                                   double dt) {
  relativeKinematics(m);
  calibrateImu(m, contacts, dt);
  const Eigen::Vector3d accelerometer = m.imu.linear_acceleration - accelerometer_bias_;
  const Eigen::Vector3d gyro = m.imu.angular_velocity - gyro_bias_;
  // Kinematic velocity of the IMU (base frame) from the weight-bearing contacts, σ_z-weighted:
  // ṗ_I − ṗ_l = R_B (ω_B × (ᴮp_I − ᴮp_l) + ᴮṗ_I − ᴮṗ_l) with ṗ_l = 0.
  Eigen::Vector3d v_imu_base = Eigen::Vector3d::Zero();
  double weight = 0.0;
  for (const auto& c : contacts) {
    const double s = c.ratio.z();
    if (s <= params_.min_ratio) continue;
    const Transform X_BL = framePose(model_, data_, c.frame);
    const Vector6d V_BL = frameVelocity(model_, data_, c.frame);
    v_imu_base += s * (omega_base_.cross(X_BI_.translation - X_BL.translation) +
                       imu_velocity_rel_.head<3>() - V_BL.head<3>());
    weight += s;
  }
  if (weight > params_.min_ratio) {
    const Eigen::Vector3d x1 = X_BI_.rotation.transpose() * (v_imu_base / weight);
    tilt_.update(gyro, accelerometer, x1, dt);
  } else {
    // No contact carries weight (e.g. a flight phase): propagate with the observer's own velocity.
    tilt_.update(gyro, accelerometer, tilt_.velocity(), dt);
  }
  R_ = rotationFromTiltAndYaw(X_BI_.rotation * tilt_.tilt(), yaw_);
  if (params_.yaw_source == FloatingBaseEstimatorParams::YawSource::kGyro) {
    // R = Rz(ψ) Ry(θ) Rx(φ): ψ̇ = (ω_y sin φ + ω_z cos φ) / cos θ, ω in the base frame.
    const double roll = std::atan2(R_(2, 1), R_(2, 2));
    const double pitch = std::asin(std::clamp(-R_(2, 0), -1.0, 1.0));
    yaw_ += (omega_base_.y() * std::sin(roll) + omega_base_.z() * std::cos(roll)) /
            std::cos(pitch) * dt;
  } else {
    yaw_ = yaw;
  }
  R_ = rotationFromTiltAndYaw(X_BI_.rotation * tilt_.tilt(), yaw_);
  q_.tail(model_.jointCount()) = m.joint_position;
  v_.tail(model_.jointCount()) = m.joint_velocity;
  estimateTranslation(contacts);
  q_.segment<4>(3) = Eigen::Quaterniond(R_).coeffs();
}

}  // namespace mcid
