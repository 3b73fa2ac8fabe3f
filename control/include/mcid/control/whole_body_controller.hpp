#pragma once
// The paper's whole-body controller (sections 2–4) as a mcid::Controller: it reads encoders, F/T
// sensors and an IMU — never joint torques — and each tick runs
//   measurement checks → plan sampling (contact-detection time warp) → floating-base estimation
//   (eq. 13, tilt observer) → model update → contacts (W_l, D) → DCM balance (eqs. 30–34) →
//   integral term with anti-windup (eqs. 23–29) → task references → tasks (16–19, 35–49) →
//   QP (eqs. 14, 20–26) → torque law (eq. 22).
// It only orchestrates: every step is its own component, the tasks one list (task.hpp).
// Allocation-free per tick; on rejected sensor data, a failed or over-budget QP or a non-finite
// torque it sends the safe command and says why in the returned TickStatus.
//
// This header declares only the controller; the parameters are in controller_params.hpp, the
// model, robot and plan types in their modules' headers.

#include <memory>
#include <string_view>

#include <Eigen/Core>

#include "mcid/control/controller.hpp"

namespace mcid {

struct DenseQp;
class TaskShares;

class Model;
struct RobotConfig;
struct ContactPlan;
class CentroidalReference;
struct ControllerParams;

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
  TickStatus update(const RobotMeasurements& measurements,
                    ControllerOutput& output) noexcept override;
  /// Plan time and phase (and the time left in both), the plan clock's rate, ZMPs, CoM and DCM
  /// desired and estimated, per contact its registration, activation, ratios and wrenches, per
  /// end effector its desired and estimated position, every task's own signals, the integral
  /// term and the anti-windup, the QP's status, backend and time, the safety reason.
  void registerLogSignals(LogRegistry& registry) override;

  /// The status of the last update().
  const TickStatus& lastStatus() const;
  /// The last tick's split of the QP's reference torque (params.task_share_joints), or nullptr.
  const TaskShares* taskShares() const;
  /// The QP result of the last tick that ran the QP (for diagnostics: its message).
  const QpResult& lastQpResult() const;
  const TickTiming& lastTiming() const;
  /// Number of QP variables (nv + generators).
  int qpVariables() const;
  /// Whether the last QP had to drop the contact-consistency rows (qp.contact_acceleration_bound).
  bool qpContactRowsReleased() const;
  /// The QP of the last tick that formed one (eq. 14), as the solver got it: for diagnostics and
  /// for the dense floor of `mcid bench tick` (one LLT of its Hessian).
  const DenseQp& lastQp() const;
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
