#include "mcid/control/frame_task.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mcid/control/log_registry.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R_desired * R.transpose());
  return aa.angle() * aa.axis();
}

FrameTask::FrameTask(std::string name,
                     const Model& model,
                     int slot,
                     const FrameTaskParams& params,
                     bool log_accelerations)
    : Task(std::move(name), TaskSpace::kAcceleration, 6, model.nv(), params.weight, params.mask),
      params_(params),
      slot_(slot),
      log_accelerations_(log_accelerations) {
  MCID_THROW_UNLESS(slot >= 0, InputError, "frame task '", this->name(), "': bad frame slot");
}

double FrameTask::compute(const TaskContext& c) {
  const FrameKinematics& fk = c.data.frames[static_cast<std::size_t>(slot_)];
  const FrameTarget& target = c.references.frames[static_cast<std::size_t>(slot_)];
  error_.head<3>() = target.pose.translation - fk.pose.translation;
  error_.tail<3>() = orientationError(target.pose.rotation, fk.pose.rotation);
  A() = fk.J;  // eq. 19
  acc_desired_ = params_.gains.kp * error_ + params_.gains.kd * (target.velocity - fk.velocity) +
                 target.acceleration;  // eqs. 17–18
  b() = acc_desired_ - fk.Jdot_v;
  return std::clamp(target.activity, 0.0, 1.0);
}

void FrameTask::registerLogSignals(LogRegistry& registry) {
  const std::vector<std::string> axes{"x", "y", "z", "rx", "ry", "rz"};
  registry.addVector(name() + "_err", error_.data(), 6, axes);
  if (!log_accelerations_) return;
  registry.addVector(name() + "_acc_des", acc_desired_.data(), 6, axes);
  registry.addVector(name() + "_acc_qp", acc_planned_.data(), 6, axes);
}

void FrameTask::recordResidual(const Eigen::VectorXd* residual) {
  if (!log_accelerations_) return;
  if (residual == nullptr)
    acc_planned_.setZero();
  else
    acc_planned_ = residual->head<6>() + acc_desired_;  // J α̇ + J̇α = (A x − b) + (b + J̇α)
}

}  // namespace mcid
