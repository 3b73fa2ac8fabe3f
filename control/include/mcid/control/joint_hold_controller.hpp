#pragma once
// The simplest controller mcid ships: joint PD towards a fixed posture plus gravity compensation
// that is consistent with the feet carrying the robot (floating base). Used by the stand_hold
// scenario and as the plant's reference load.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/controller.hpp"
#include "mcid/core/enum_names.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"

namespace mcid {

struct JointHoldParams {
  /// PD gains per joint relative to its effort limit: tau = effort * (kp (q* - q) - kd qdot),
  /// so every joint saturates at the same error (1/kp rad) whatever its size.
  double kp_per_effort = 10.0;  ///< 1/rad
  double kd_per_effort = 0.5;   ///< s/rad
  /// Absolute gains for named joints (N·m/rad, N·m·s/rad), replacing the relative ones.
  std::vector<std::pair<std::string, std::pair<double, double>>> gain_overrides;
  /// Add tau_g = g_theta - J_theta^T f with contact wrenches f that balance the base gravity
  /// rows on `support_surfaces` (needs model dynamics).
  bool gravity_compensation = true;
  /// Surfaces of the robot config; empty: every foot surface (RobotConfig::footSurfaces).
  std::vector<std::string> support_surfaces;
  /// The posture held: the joint positions measured at start(), or the robot's default posture;
  /// `posture` overrides named joints on top of either.
  enum class Target { kStart, kDefault };
  Target target = Target::kStart;
  std::vector<std::pair<std::string, double>> posture;
};
MCID_ENUM_NAMES(JointHoldParams::Target,
                {JointHoldParams::Target::kStart, "start"},
                {JointHoldParams::Target::kDefault, "default"});

class JointHoldController final : public Controller {
 public:
  /// Throws ModelError naming an unknown joint, frame or surface, or a joint without an effort
  /// limit and without gain override.
  JointHoldController(const Model& model, const RobotConfig& robot, const JointHoldParams& params);

  std::string_view name() const override { return "hold"; }
  void start(const RobotMeasurements& measurements) override;
  /// tau = kp (q* - q) - kd qdot + tau_g, clamped to the effort limits. The base orientation for
  /// tau_g comes from the IMU. Allocation-free. Measurements of the wrong size give zero torques
  /// (status kMeasurementRejected, fault kWrongSize).
  TickStatus update(const RobotMeasurements& measurements,
                    ControllerOutput& output) noexcept override;
  void registerLogSignals(LogRegistry& registry) override;

  const Eigen::VectorXd& target() const { return target_; }
  const Eigen::VectorXd& gravityTorque() const { return tau_gravity_; }

 private:
  void computeGravityCompensation(const RobotMeasurements& measurements);

  const Model& model_;
  Data data_;
  bool gravity_compensation_;
  JointHoldParams::Target target_kind_;
  std::vector<std::pair<JointIndex, double>> posture_overrides_;
  FrameIndex imu_frame_ = 0;
  std::vector<FrameIndex> support_frames_;
  Eigen::VectorXd target_, kp_, kd_, effort_;
  Eigen::VectorXd q_;            // model configuration rebuilt from the measurements
  Eigen::MatrixXd J_support_;    // stacked support-frame Jacobians, 6k x nv
  Eigen::VectorXd f_support_;    // their balancing wrenches, 6k
  Eigen::VectorXd tau_gravity_;  // joint torques of the gravity compensation
};

}  // namespace mcid
