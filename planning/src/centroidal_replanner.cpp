#include "mcid/planning/centroidal_replanner.hpp"

#include <algorithm>
#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

CentroidalReplanner::CentroidalReplanner(const CentroidalReplanSettings& settings)
    : settings_(settings) {
  MCID_THROW_UNLESS(settings.dcm_time_constant > 0.0, InputError,
                    "centroidal re-plan: dcm_time_constant must be > 0 s, got ",
                    settings.dcm_time_constant);
  MCID_THROW_UNLESS(settings.max_zmp_shift >= 0.0, InputError,
                    "centroidal re-plan: max_zmp_shift must be >= 0 m, got ",
                    settings.max_zmp_shift);
  MCID_THROW_UNLESS(settings.zmp_smoothing_time > 0.0, InputError,
                    "centroidal re-plan: zmp_smoothing_time must be > 0 s, got ",
                    settings.zmp_smoothing_time);
  MCID_THROW_UNLESS(settings.height_bandwidth > 0.0, InputError,
                    "centroidal re-plan: height_bandwidth must be > 0 1/s, got ",
                    settings.height_bandwidth);
  MCID_THROW_UNLESS(settings.support_margin >= 0.0, InputError,
                    "centroidal re-plan: support_margin must be >= 0 m, got ",
                    settings.support_margin);
}

void CentroidalReplanner::reset(const CentroidalState& plan) {
  dcm_ = plan.dcm;
  com_ = plan.com.head<2>();
  zmp_shift_.setZero();
  omega_ = plan.omega;
  height_ << plan.com.z(), plan.com_velocity.z(), plan.com_acceleration.z();
}

void CentroidalReplanner::update(double dt,
                                 const CentroidalState& plan,
                                 double rate,
                                 CentroidalState& out,
                                 const SupportRegion* support) {
  out = plan;
  const double smoothing = 1.0 - std::exp(-dt / settings_.zmp_smoothing_time);
  const double shift_limit = settings_.max_zmp_shift;
  // The ZMP that makes the plan an exact pendulum (ξ̇ = ω (ξ − p)), and δ's target: steer the
  // DCM to the plan's at the clock's time.
  const Eigen::Vector2d plan_zmp = plan.dcm - plan.dcm_velocity.cwiseQuotient(plan.omega);
  Eigen::Vector2d shift_target;
  for (int a = 0; a < 2; ++a) {
    const double gain = 1.0 + 1.0 / (plan.omega[a] * settings_.dcm_time_constant);
    // With the DCM following the clock, the ZMP that moves ξ_plan(τ(t)) at r ξ̇_plan: p plus
    // (1 − r) ξ̇_plan/ω (r ≤ 1: a catch-up keeps the plan's ZMP).
    const double lag = settings_.dcm_follows_clock
                           ? (1.0 - std::min(rate, 1.0)) * plan.dcm_velocity[a] / plan.omega[a]
                           : 0.0;
    shift_target[a] = std::clamp(gain * (dcm_[a] - plan.dcm[a]) + lag, -shift_limit, shift_limit);
  }
  // Within the support: cut δ back along its direction (p itself stays where the plan puts it).
  if (settings_.support_bound && support != nullptr)
    shift_target *= support->reach(plan_zmp, shift_target, settings_.support_margin);
  for (int a = 0; a < 2; ++a) {
    const double w = plan.omega[a];
    zmp_shift_[a] += smoothing * (shift_target[a] - zmp_shift_[a]);
    const double zmp = plan_zmp[a] + zmp_shift_[a];
    // Exact step with the ZMP held over the tick: ξ − p grows as e^{ωt}, c follows ξ.
    const double e = std::exp(w * dt);
    const double dcm0 = dcm_[a] - zmp, com0 = com_[a] - zmp;
    dcm_[a] = zmp + dcm0 * e;
    com_[a] = zmp + com0 / e + 0.5 * dcm0 * (e - 1.0 / e);
    const double com_velocity = w * (dcm_[a] - com_[a]);
    const double dcm_velocity = w * (dcm_[a] - zmp);
    const double omega_rate = dt > 0.0 ? (w - omega_[a]) / dt : 0.0;
    omega_[a] = w;
    out.com[a] = com_[a];
    out.com_velocity[a] = com_velocity;
    out.com_acceleration[a] = omega_rate * (dcm_[a] - com_[a]) + w * (dcm_velocity - com_velocity);
    out.dcm[a] = dcm_[a];
    out.dcm_velocity[a] = dcm_velocity;
    out.zmp[a] = zmp;
  }
  // Height: a critically damped third-order filter on the time-warped plan (triple pole −λ).
  const double l = settings_.height_bandwidth;
  const Eigen::Vector3d target(plan.com.z(), rate * plan.com_velocity.z(),
                               rate * rate * plan.com_acceleration.z());
  const Eigen::Vector3d error = target - height_;
  const double jerk = l * l * l * error[0] + 3.0 * l * l * error[1] + 3.0 * l * error[2];
  height_[2] += jerk * dt;
  height_[1] += height_[2] * dt;
  height_[0] += height_[1] * dt;
  out.com.z() = height_[0];
  out.com_velocity.z() = height_[1];
  out.com_acceleration.z() = height_[2];
}

}  // namespace mcid
