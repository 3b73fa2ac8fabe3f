#pragma once
// Cartesian pose task of a model frame (eqs. 17–19): the acceleration objective
//   v̇_ob = Kp (p_d − p) + Kd (v_d − v) + v̇_d,   ω̇_ob = Kp Ω̃ + Kd (ω_d − ω) + ω̇_d,
// Ω̃ = log(R_d Rᵀ)^∨, with A = J and b = [v̇_ob; ω̇_ob] − J̇α. Six rows (x, y, z, roll, pitch,
// yaw in the world frame); the mask selects them (Table 2: the base uses 001111). Used for the
// floating base, the chest orientation, the swing feet and the hands. The frame is
// data.frames[slot] and its target references.frames[slot].

#include <string>

#include <Eigen/Core>

#include "mcid/control/task.hpp"

namespace mcid {

/// Ω̃ = log(R_d Rᵀ)^∨: the rotation vector taking R to R_d, world frame.
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R);

class FrameTask final : public Task {
 public:
  /// `slot`: index of the frame in data.frames (the controller tracks it) and of its target.
  /// `log_accelerations`: also log the frame acceleration the task asks and the one the QP plans
  /// (the swing feet: the diagnosis of issue 12.7 in docs/control.md).
  FrameTask(std::string name,
            const Model& model,
            int slot,
            const FrameTaskParams& params,
            bool log_accelerations = false);

  int slot() const { return slot_; }
  const FrameTaskParams& params() const { return params_; }
  /// [position error; orientation error] of the last update.
  const Vector6d& error() const { return error_; }
  /// Logs the error as `<name>_err_{x,y,z,rx,ry,rz}`; with `log_accelerations`, also
  /// `<name>_acc_des_*` = Kp e + Kd ė + v̇_d (the frame acceleration asked, eqs. 17–18) and
  /// `<name>_acc_qp_*` = J α̇ + J̇α at the QP's solution (what the QP plans for the frame).
  void registerLogSignals(LogRegistry& registry) override;
  void recordResidual(const Eigen::VectorXd* residual) override;

 protected:
  /// A = J and b from the tracked frame's pose, velocity, J and J̇α.
  double compute(const TaskContext& context) override;

 private:
  FrameTaskParams params_;
  int slot_;
  Vector6d error_ = Vector6d::Zero();
  bool log_accelerations_ = false;
  Vector6d acc_desired_ = Vector6d::Zero(), acc_planned_ = Vector6d::Zero();
};

}  // namespace mcid
