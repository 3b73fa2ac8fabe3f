#pragma once
// The interface between a controller and whatever runs it (the Bullet harness, a real robot's
// control loop). A controller reads RobotMeasurements and writes joint torques; nothing else.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/log_registry.hpp"
#include "mcid/control/robot_measurements.hpp"

namespace mcid {

class Controller {
 public:
  virtual ~Controller() = default;

  /// Short identifier used in logs and summaries.
  virtual std::string_view name() const = 0;

  /// Called once, before the first update(), with the first measurements. May allocate.
  virtual void start(const RobotMeasurements& measurements) = 0;

  /// One control tick: measurements -> joint torques (model joint order, N·m or N).
  /// Must not allocate and must always write finite torques within the joint effort limits.
  virtual void update(const RobotMeasurements& measurements,
                      Eigen::Ref<Eigen::VectorXd> joint_torques) = 0;

  /// Registers the controller's signals for logging. Called once, after start().
  virtual void registerLogSignals(LogRegistry& /*registry*/) {}

  /// Figures about the run so far for the summary (e.g. tracking errors, safety events).
  virtual void appendMetrics(std::vector<std::pair<std::string, double>>& /*metrics*/) const {}

  /// Where the controller wants the centre of mass now (world frame), if it has such a goal:
  /// the harness compares it with the true one.
  virtual bool desiredCenterOfMass(Eigen::Vector3d& /*com*/) const { return false; }
};

}  // namespace mcid
