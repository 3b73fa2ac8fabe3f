#pragma once
// What one control tick did, returned by Controller::update: whether the controller's own torques
// went out or its safe command did, and why (the measurement fault, the QP's status and the
// backend that answered, the time budget). A real robot's loop reads it instead of asking the
// controller afterwards; the simulation harness counts it into the run summary.

#include "mcid/core/enum_names.hpp"
#include "mcid/optimization/qp_result.hpp"

namespace mcid {

/// Why a tick did not send the controller's own torques (kNone: it did).
enum class SafetyReason {
  kNone = 0,
  kMeasurementRejected = 1,  ///< a MeasurementFault (see TickStatus::fault)
  kQpFailed = 2,             ///< no backend solved the QP (infeasible, numerical, iterations)
  kNonFiniteTorque = 3,      ///< the torque law produced a non-finite torque
  kQpTimeLimit = 4,          ///< the QP chain ran out of its time budget (qp.time_limit_us)
  kNotStarted = 5,           ///< update() before start()
  kOutputWrongSize = 6,      ///< ControllerOutput not sized for the robot: nothing was written
};
MCID_ENUM_NAMES(SafetyReason,
                {SafetyReason::kNone, "none"},
                {SafetyReason::kMeasurementRejected, "measurement_rejected"},
                {SafetyReason::kQpFailed, "qp_failed"},
                {SafetyReason::kNonFiniteTorque, "non_finite_torque"},
                {SafetyReason::kQpTimeLimit, "qp_time_limit"},
                {SafetyReason::kNotStarted, "not_started"},
                {SafetyReason::kOutputWrongSize, "output_wrong_size"});

/// Why sensor data was rejected (MeasurementCheck).
enum class MeasurementFault {
  kNone = 0,
  kWrongSize,
  kNonFinite,
  kJointPositionOutOfRange,
  kJointVelocityOutOfRange,
  kWrenchOutOfRange,
  kImuInvalid,
  kStale,
};
/// Short static names for logs ("non_finite", ...): toString(fault).
MCID_ENUM_NAMES(MeasurementFault,
                {MeasurementFault::kNone, "none"},
                {MeasurementFault::kWrongSize, "wrong_size"},
                {MeasurementFault::kNonFinite, "non_finite"},
                {MeasurementFault::kJointPositionOutOfRange, "joint_position_out_of_range"},
                {MeasurementFault::kJointVelocityOutOfRange, "joint_velocity_out_of_range"},
                {MeasurementFault::kWrenchOutOfRange, "wrench_out_of_range"},
                {MeasurementFault::kImuInvalid, "imu_invalid"},
                {MeasurementFault::kStale, "stale"});

struct TickStatus {
  SafetyReason safety = SafetyReason::kNone;
  MeasurementFault fault = MeasurementFault::kNone;
  int fault_index = -1;       ///< the offending joint or sensor of `fault`, -1 if none applies
  bool qp_attempted = false;  ///< the QP ran this tick (the fields below apply)
  QpStatus qp_status = QpStatus::kSolved;   ///< the chain's final status
  QpBackend qp_backend = QpBackend::kNone;  ///< who answered (none when nobody solved it)
  bool qp_fallback = false;                 ///< the primary failed and the fallback was asked
  double qp_solve_us = 0.0;                 ///< wall time of the whole QP chain
  /// The QP chain ran out of its budget, or the whole tick took longer than the control period
  /// (ControllerParams::control_period; wall clock, so preemption counts).
  bool deadline_miss = false;
  double tick_us = 0.0;  ///< wall time of the tick

  /// The controller's own torques were sent.
  bool ok() const { return safety == SafetyReason::kNone; }
};

}  // namespace mcid
