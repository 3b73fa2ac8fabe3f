#include "mcid/control/measurement_check.hpp"

#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

MeasurementCheck::MeasurementCheck(const MeasurementCheckParams& params,
                                   const Eigen::VectorXd& lower,
                                   const Eigen::VectorXd& upper,
                                   const Eigen::VectorXd& velocity_limit,
                                   int force_sensor_count)
    : params_(params),
      lower_(lower),
      upper_(upper),
      velocity_limit_(velocity_limit),
      force_sensor_count_(force_sensor_count) {
  MCID_THROW_UNLESS(lower.size() == upper.size() && lower.size() == velocity_limit.size(),
                    InputError, "measurement check: limit vectors differ in size");
}

MeasurementFault MeasurementCheck::check(const RobotMeasurements& m) {
  culprit_ = -1;
  const auto n = lower_.size();
  // Wrong sizes first: nothing below may index past a short vector. culprit(): 0 the joint
  // positions, 1 the joint velocities, 2 the wrenches.
  culprit_ = m.joint_position.size() != n                                 ? 0
             : m.joint_velocity.size() != n                               ? 1
             : static_cast<int>(m.wrenches.size()) != force_sensor_count_ ? 2
                                                                          : -1;
  if (culprit_ >= 0) return MeasurementFault::kWrongSize;
  if (!std::isfinite(m.time)) return MeasurementFault::kNonFinite;
  for (Eigen::Index i = 0; i < n; ++i) {
    culprit_ = static_cast<int>(i);
    if (!std::isfinite(m.joint_position[i]) || !std::isfinite(m.joint_velocity[i]))
      return MeasurementFault::kNonFinite;
    if (m.joint_position[i] < lower_[i] - params_.position_margin ||
        m.joint_position[i] > upper_[i] + params_.position_margin)
      return MeasurementFault::kJointPositionOutOfRange;
    if (std::abs(m.joint_velocity[i]) > params_.velocity_factor * velocity_limit_[i])
      return MeasurementFault::kJointVelocityOutOfRange;
  }
  for (int s = 0; s < force_sensor_count_; ++s) {
    culprit_ = s;
    const auto& w = m.wrenches[static_cast<std::size_t>(s)];
    if (!w.force.allFinite() || !w.torque.allFinite()) return MeasurementFault::kNonFinite;
    if (w.force.norm() > params_.max_force || w.torque.norm() > params_.max_torque)
      return MeasurementFault::kWrenchOutOfRange;
  }
  culprit_ = -1;
  const auto& imu = m.imu;
  if (!imu.orientation.coeffs().allFinite() || !imu.angular_velocity.allFinite() ||
      !imu.linear_acceleration.allFinite())
    return MeasurementFault::kNonFinite;
  if (std::abs(imu.orientation.norm() - 1.0) > 1e-3 ||
      imu.angular_velocity.norm() > params_.max_angular_velocity ||
      imu.linear_acceleration.norm() > params_.max_acceleration)
    return MeasurementFault::kImuInvalid;
  if (has_previous_time_) {
    const double dt = m.time - previous_time_;
    if (!(dt > 0.0) || dt > params_.max_time_step) return MeasurementFault::kStale;
  }
  has_previous_time_ = true;
  previous_time_ = m.time;
  return MeasurementFault::kNone;
}

}  // namespace mcid
