#pragma once
// The centroidal reference re-planned every tick for the plan clock's timing (issue 10.5). The
// plan clock (plan_clock.hpp) holds a phase for a late touchdown (rate 0) and catches up after
// an early one (rate > 1). Sampling the offline CoM at plan time then gives a reference that is
// not a pendulum trajectory: held, the CoM stops while its velocity keeps the plan's value
// (ξ_d = c_d + ċ_d/ω sits ċ/ω ahead of a CoM that does not move); warped (ċ_d = r dc/dτ), it
// asks a single-support pendulum to stop, which no ZMP in the foot can do.
//
// Here the reference is a linear inverted pendulum (eqs. 30-31) driven by the plan's ZMP at the
// clock's plan time, so the ZMP follows the clock (its support polygons do) and the CoM obeys
// the pendulum whatever the rate:
//   ξ̇ = ω (ξ − u),   ċ = ω (ξ − c),   u = p(τ) + δ,   p = ξ_plan − ξ̇_plan / ω,
// p being the ZMP that makes the plan an exact pendulum (the optimiser keeps it, the ZMP of
// eq. 12 implied by the CoM, in the support region; it departs from the desired ZMP by the fit's
// residual), so that on time (r = 1, δ = 0) the pendulum reproduces the plan. δ steers the
// reference's DCM back to the plan's DCM at the clock's time, ξ_plan(τ): δ → clamp(k (ξ −
// ξ_plan(τ)), ±max_zmp_shift) with k = 1 + 1/(ω T) (the DCM error then decays as e^{−t/T}),
// low-passed so that the ZMP, and with it c̈ = ω (ξ̇ − ċ), stays continuous. While the clock holds, δ
// relaxes to 0: the ZMP stays where the plan holds it and the CoM moves on as the pendulum does
// (what the robot, its foot not yet down, can do); after the touchdown δ brings the reference back
// to the plan, shifted by the hold. The pendulum is stepped exactly (constant u over a tick), so c,
// ċ, c̈, ξ and ξ̇ are continuous and consistent with each other for any rate. The height, which no
// pendulum constrains, follows the time-warped plan (c_z(τ), r ċ_z, r² c̈_z) through a critically
// damped third-order filter: position, velocity and acceleration continuous across rate steps.
// With `dcm_follows_clock`, δ's target also carries the feedforward (1 − min(r, 1)) ξ̇_plan/ω:
// since ξ_plan − p = ξ̇_plan/ω, u = ξ_plan − r ξ̇_plan/ω + k e makes ė = −e/T for the DCM error
// e = ξ − ξ_plan(τ) whatever r ≤ 1, so a hold stops the reference's DCM where the plan's stops
// (ξ̇ = 0: u = ξ) and the CoM moves on towards it (ċ = ω (ξ − c)), still an exact pendulum.
// With `support_bound`, δ's target is also cut back along its direction until u lies in the
// support region at the clock's time (shrunk by `support_margin`): the stance sole in single
// support, the hull of the soles in double support. A constant bound alone lets u leave the sole
// after a hold (docs/control.md, "The entrance walk: δ at its bound after every hold").
// Fixed-size state, allocation-free, a few exponentials per tick.

#include <Eigen/Core>

#include "mcid/planning/centroidal_reference.hpp"
#include "mcid/planning/support_region.hpp"

namespace mcid {

struct CentroidalReplanSettings {
  /// Off: the reference is the plan sampled at plan time (velocity and acceleration unscaled).
  bool enabled = false;
  double dcm_time_constant = 0.3;    ///< s: T above, the decay of the DCM error to the plan
  double max_zmp_shift = 0.10;       ///< m: bound on each component of δ
  double zmp_smoothing_time = 0.02;  ///< s: first-order filter of δ (keeps c̈ continuous)
  double height_bandwidth = 30.0;    ///< 1/s: triple pole of the height filter
  /// Keep u = p + δ's target inside the support region given to update() (shrunk by the margin).
  bool support_bound = false;
  double support_margin = 0.01;  ///< m: inward margin of the support bound
  /// The DCM follows the clock: δ's target gets the feedforward (1 − min(r, 1)) ξ̇_plan / ω, so
  /// that the reference's DCM is the plan's at the clock's time, ξ_plan(τ(t)), at rate r ≤ 1 too:
  /// while the clock holds (r = 0) the ZMP goes to the DCM (ξ̇ = 0) and the CoM moves on towards
  /// it, as the plan-time reference's DCM stops (docs/control.md, "The hold: the DCM waits").
  /// Off: while the clock holds, the ZMP stays where the plan holds it and the DCM runs on.
  bool dcm_follows_clock = false;
};

class CentroidalReplanner {
 public:
  /// Validates the settings (InputError naming the setting).
  explicit CentroidalReplanner(const CentroidalReplanSettings& settings = {});

  /// Back on the plan: the reference equals `plan` (the plan sampled at the clock's time).
  void reset(const CentroidalState& plan);
  /// One tick of dt s of wall time: `plan` is the plan sampled at the clock's new plan time
  /// (plan-time derivatives), `rate` the clock's dτ/dt over the tick. Writes the re-planned
  /// reference (wall-time derivatives) into `out`. With `support_bound`, `support` (the support
  /// region at the clock's plan time; null or empty: none) bounds the ZMP. Allocation-free.
  void update(double dt,
              const CentroidalState& plan,
              double rate,
              CentroidalState& out,
              const SupportRegion* support = nullptr);

  const CentroidalReplanSettings& settings() const { return settings_; }
  /// δ, the current ZMP shift that steers the reference to the plan (m).
  const Eigen::Vector2d& zmpShift() const { return zmp_shift_; }

 private:
  CentroidalReplanSettings settings_;
  Eigen::Vector2d dcm_ = Eigen::Vector2d::Zero(), com_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmp_shift_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d omega_ = Eigen::Vector2d::Zero();   ///< ω of the last tick (for ω̇)
  Eigen::Vector3d height_ = Eigen::Vector3d::Zero();  ///< z, ż, z̈
};

}  // namespace mcid
