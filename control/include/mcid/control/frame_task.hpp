#pragma once
// Cartesian pose task of a model frame (eqs. 17–19): the acceleration objective
//   v̇_ob = Kp (p_d − p) + Kd (v_d − v) + v̇_d,   ω̇_ob = Kp Ω̃ + Kd (ω_d − ω) + ω̇_d,
// Ω̃ = log(R_d Rᵀ)^∨, with A = J and b = [v̇_ob; ω̇_ob] − J̇α. Six rows (x, y, z, roll, pitch,
// yaw in the world frame); the mask selects them (Table 2: the base uses 001111). Used for the
// floating base, the chest orientation, the swing feet and the hands.

#include <string>

#include <Eigen/Core>

#include "mcid/control/task.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

struct FrameTaskParams {
  PdGains gains{500.0, 50.0};
  double weight = 3000.0;
  Vector6d mask = Vector6d::Ones();  ///< x y z roll pitch yaw
};

/// Desired motion of a frame, world frame.
struct FrameTarget {
  Transform pose;
  Vector6d velocity = Vector6d::Zero();      ///< [v; ω]
  Vector6d acceleration = Vector6d::Zero();  ///< [v̇; ω̇]
};

/// Ω̃ = log(R_d Rᵀ)^∨: the rotation vector taking R to R_d, world frame.
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R);

class FrameTask : public Task {
 public:
  /// `slot`: index of the frame in data.frames (the controller tracks it).
  FrameTask(std::string name, const Model& model, int slot, const FrameTaskParams& params);

  void setTarget(const FrameTarget& target) { target_ = target; }
  const FrameTarget& target() const { return target_; }
  /// Writes A = J and b from the tracked frame's pose, velocity, J and J̇α in data.
  void update(const Data& data);

  int slot() const { return slot_; }
  const FrameTaskParams& params() const { return params_; }
  /// [position error; orientation error] of the last update (for logs).
  const Vector6d& error() const { return error_; }

 private:
  FrameTaskParams params_;
  int slot_;
  FrameTarget target_;
  Vector6d error_ = Vector6d::Zero();
};

}  // namespace mcid
