#pragma once
// Parameters of the floating-base estimation (floating_base_estimator.hpp, tilt_observer.hpp).

#include "mcid/core/constants.hpp"
#include "mcid/core/enum_names.hpp"

namespace mcid {

struct TiltObserverParams {
  double alpha1 = 10.0;  ///< 1/s: damping of the velocity error (2 ζ ω_n)
  double alpha2 = 25.0;  ///< 1/s²: stiffness of the velocity error (ω_n²)
  double gamma = 10.0;   ///< 1/s: rate at which x̂2 follows x̂2′ on the sphere
  double gravity = kDefaultGravity;
};

/// Where eq. 13 anchors a contact: the paper's planned position p_l^d, or (horizontally) the
/// position the estimate gave the contact when it touched down (docs/control.md: a foot that
/// lands off its plan, e.g. pushed by an arm hit, then no longer shifts the base estimate).
enum class ContactAnchor { kPlanned, kTouchdown };
MCID_ENUM_NAMES(ContactAnchor,
                {ContactAnchor::kPlanned, "planned"},
                {ContactAnchor::kTouchdown, "touchdown"});

struct FloatingBaseEstimatorParams {
  TiltObserverParams tilt;
  double min_ratio = 1e-3;  ///< a contact counts when its σ exceeds this
  /// Where the base yaw comes from. kPlan: the plan's (section 2.4: the tilt observer sees roll
  /// and pitch only, the desired yaw stands for the rest). kGyro: the plan's at start, then the
  /// IMU's angular velocity about the vertical integrated (a robot whose pelvis yaws against
  /// its planted feet in the weight transfers otherwise turns unseen; a gyro bias b drifts it
  /// by b per second). docs/your_robot.md.
  enum class YawSource { kPlan, kGyro };
  YawSource yaw_source = YawSource::kPlan;
  ContactAnchor anchor = ContactAnchor::kPlanned;
  /// s of standing still after reset() over which the IMU's biases are averaged; 0 = trust the
  /// IMU as it reads (the presets: see floating_base_estimator.hpp).
  double accelerometer_calibration_time = 0.0;
};
MCID_ENUM_NAMES(FloatingBaseEstimatorParams::YawSource,
                {FloatingBaseEstimatorParams::YawSource::kPlan, "plan"},
                {FloatingBaseEstimatorParams::YawSource::kGyro, "gyro"});

}  // namespace mcid
