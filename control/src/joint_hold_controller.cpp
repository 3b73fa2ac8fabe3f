#include "mcid/control/joint_hold_controller.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "mcid/core/errors.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"

namespace mcid {

JointHoldController::JointHoldController(const Model& model,
                                         const RobotConfig& robot,
                                         const JointHoldParams& params)
    : model_(model),
      data_(model),
      gravity_compensation_(params.gravity_compensation),
      target_kind_(params.target) {
  const int nj = model.jointCount();
  effort_ = model.effortLimits();
  kp_ = params.kp_per_effort * effort_;
  kd_ = params.kd_per_effort * effort_;
  for (const auto& [joint, gains] : params.gain_overrides) {
    const JointIndex j = model.jointIndex(joint, "hold controller gains");
    kp_[j] = gains.first;
    kd_[j] = gains.second;
  }
  for (int j = 0; j < nj; ++j)
    MCID_THROW_UNLESS(std::isfinite(kp_[j]) && std::isfinite(kd_[j]), ModelError,
                      "hold controller: joint '", model.joint(j).name,
                      "' has no effort limit: give it gains [kp, kd]");
  target_.setZero(nj);
  for (const auto& [joint, angle] : robot.default_posture)
    target_[model.jointIndex(joint, "robot default_posture")] = angle;
  for (const auto& [joint, angle] : params.posture) {
    posture_overrides_.emplace_back(model.jointIndex(joint, "hold controller posture"), angle);
    target_[posture_overrides_.back().first] = angle;
  }
  imu_frame_ = model.frameIndex(robot.imu.frame, "imu");
  const std::vector<std::string> support =
      params.support_surfaces.empty() ? robot.footSurfaces() : params.support_surfaces;
  for (const auto& surface : support) {
    const int s = robot.surfaceIndex(surface);
    MCID_THROW_UNLESS(s >= 0, ModelError, "hold controller support_surfaces: unknown surface '",
                      surface, "'");
    support_frames_.push_back(model.frameIndex(robot.surfaces[static_cast<std::size_t>(s)].frame,
                                               "surface '" + surface + "'"));
  }
  q_ = Eigen::VectorXd::Zero(model.nq());
  if (model.hasFloatingBase()) q_[6] = 1.0;
  J_support_.setZero(6 * static_cast<Eigen::Index>(support_frames_.size()), model.nv());
  f_support_.setZero(J_support_.rows());
  tau_gravity_.setZero(nj);
}

void JointHoldController::start(const RobotMeasurements& measurements) {
  MCID_CHECK_SIZE("hold controller: joint_position", measurements.joint_position.size(),
                  model_.jointCount());
  if (target_kind_ == JointHoldParams::Target::kStart) {
    target_ = measurements.joint_position;
    for (const auto& [joint, angle] : posture_overrides_) target_[joint] = angle;
  }
}

void JointHoldController::computeGravityCompensation(const RobotMeasurements& m) {
  const int nj = model_.jointCount();
  const bool floating = model_.hasFloatingBase();
  const int base_q = floating ? 7 : 0;
  q_.segment(base_q, nj) = m.joint_position;
  if (floating) {
    // The IMU gives R_WI, so R_WB = R_WI R_BIᵀ; R_BI is the IMU frame's placement when it sits on
    // the base body, else it comes from the kinematics with the base at identity.
    Eigen::Matrix3d R_BI = model_.frame(imu_frame_).placement.rotation;
    if (model_.frame(imu_frame_).body != 0) {
      q_.segment<4>(3) << 0.0, 0.0, 0.0, 1.0;
      forwardKinematics(model_, data_, q_);
      R_BI = framePose(model_, data_, imu_frame_).rotation;
    }
    const Eigen::Quaterniond R_WB(m.imu.orientation.toRotationMatrix() * R_BI.transpose());
    q_.segment<4>(3) << R_WB.x(), R_WB.y(), R_WB.z(), R_WB.w();
  }
  forwardKinematics(model_, data_, q_);
  computeGravity(model_, data_);
  tau_gravity_ = data_.g.tail(nj);
  if (!floating || support_frames_.empty()) return;
  // Static balance g = Jᵀ f + [0; τ]: the minimum-norm support wrenches f with J_bᵀ f = g_b carry
  // the base rows, and the joints supply τ = g_θ − J_θᵀ f.
  for (std::size_t i = 0; i < support_frames_.size(); ++i)
    frameJacobian(model_, data_, support_frames_[i],
                  J_support_.middleRows(6 * static_cast<Eigen::Index>(i), 6));
  Matrix6d A;
  A.noalias() = J_support_.leftCols<6>().transpose() * J_support_.leftCols<6>();
  const Vector6d x = A.ldlt().solve(data_.g.head<6>());
  f_support_.noalias() = J_support_.leftCols<6>() * x;
  tau_gravity_.noalias() -= J_support_.rightCols(nj).transpose() * f_support_;
}

TickStatus JointHoldController::update(const RobotMeasurements& m,
                                       ControllerOutput& output) noexcept {
  TickStatus status;
  Eigen::VectorXd& tau = output.joint_torques;
  const Eigen::Index nj = model_.jointCount();
  if (tau.size() != nj) {
    status.safety = SafetyReason::kOutputWrongSize;
    return status;
  }
  if (m.joint_position.size() != nj || m.joint_velocity.size() != nj) {
    status.safety = SafetyReason::kMeasurementRejected;
    status.fault = MeasurementFault::kWrongSize;
    status.fault_index = m.joint_position.size() != nj ? 0 : 1;
    tau.setZero();
    return status;
  }
  if (gravity_compensation_) computeGravityCompensation(m);
  for (Eigen::Index j = 0; j < tau.size(); ++j) {
    const double t = kp_[j] * (target_[j] - m.joint_position[j]) - kd_[j] * m.joint_velocity[j] +
                     (gravity_compensation_ ? tau_gravity_[j] : 0.0);
    tau[j] = std::isfinite(t) ? std::clamp(t, -effort_[j], effort_[j]) : 0.0;
  }
  return status;
}

void JointHoldController::registerLogSignals(LogRegistry& registry) {
  if (gravity_compensation_)
    registry.addVector("hold_tau_gravity", tau_gravity_, model_.jointNames());
}

}  // namespace mcid
