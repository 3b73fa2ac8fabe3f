#pragma once
// The paper's whole-body controller (sections 2–4) as a mcid::Controller: it reads encoders, F/T
// sensors and an IMU — never joint torques — and each tick runs
//   measurement checks → plan sampling (contact-detection time warp) → floating-base estimation
//   (eq. 13, tilt observer) → model update → contacts (W_l, D) → DCM balance (eqs. 30–34) →
//   integral term with anti-windup (eqs. 23–29) → tasks (16–19, 35–49) → QP (eqs. 14, 20–26)
//   → torque law (eq. 22).
// It only orchestrates: every step is its own component. Allocation-free per tick; on a failed
// QP or rejected sensor data it sends the safe command and logs the reason.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/controller.hpp"
#include "mcid/control/controller_params.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"
#include "mcid/planning/centroidal_reference.hpp"
#include "mcid/planning/contact_plan.hpp"

namespace mcid {

/// Why the last tick did not send the controller's own torques (0: it did).
enum class SafetyReason {
  kNone = 0,
  kMeasurementRejected = 1,
  kQpFailed = 2,
  kNonFiniteTorque = 3,
};
const char* safetyReasonName(SafetyReason reason);

/// Per-stage wall time of the last tick, µs (for `mcid bench tick`): checks, plan sampling and
/// floating-base estimation; model update and contacts; integral term, tasks and constraints
/// written into the QP; the QP solve; torque law, safety and logging.
struct TickTiming {
  double estimation = 0, model = 0, tasks = 0, qp = 0, torque = 0, total = 0;
};

class WholeBodyController final : public Controller {
 public:
  /// `plan` and `centroidal` are the offline references (planning/); the plan's contacts name
  /// surfaces of `robot`. Throws InputError / ModelError naming the culprit on bad configuration.
  WholeBodyController(const Model& model,
                      const RobotConfig& robot,
                      ContactPlan plan,
                      CentroidalReference centroidal,
                      const ControllerParams& params);
  ~WholeBodyController() override;

  std::string_view name() const override { return "wbc"; }
  void start(const RobotMeasurements& measurements) override;
  void update(const RobotMeasurements& measurements,
              Eigen::Ref<Eigen::VectorXd> joint_torques) override;
  void registerLogSignals(LogRegistry& registry) override;
  /// ratio_error_steady_max (the worst |σ_z measured − σ_z desired| averaged over the last 0.5 s
  /// of each phase that holds its ratios), safety counters, the largest ZMP modification.
  void appendMetrics(std::vector<std::pair<std::string, double>>& metrics) const override;
  /// The plan's CoM at the current plan time.
  bool desiredCenterOfMass(Eigen::Vector3d& com) const override;

  SafetyReason lastSafetyReason() const;
  MeasurementFault lastMeasurementFault() const;
  const QpResult& lastQpResult() const;
  const TickTiming& lastTiming() const;
  double planTime() const;
  bool planFinished() const;
  /// Estimated configuration and velocity of the last tick.
  const Eigen::VectorXd& estimatedConfiguration() const;
  const Eigen::VectorXd& estimatedVelocity() const;
  const ControllerParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcid
