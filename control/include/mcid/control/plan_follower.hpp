#pragma once
// Samples the offline plan (contact phases, ratios, swings, centroidal reference) every tick at
// the plan time of a PlanClock, which the F/T-based contact detection warps (section 5.1,
// ±0.2 s). It tells, per contact of the ContactSet, whether it is registered to the QP, its
// activation ramp, ratio σ_l, local CoP and target pose (placement or swing). Allocation-free
// per tick.

#include <vector>

#include <Eigen/Core>

#include "mcid/control/contact_set.hpp"
#include "mcid/control/frame_task.hpp"
#include "mcid/model/spatial.hpp"
#include "mcid/planning/centroidal_reference.hpp"
#include "mcid/planning/centroidal_replanner.hpp"
#include "mcid/planning/contact_plan.hpp"
#include "mcid/planning/plan_clock.hpp"
#include "mcid/planning/swing_trajectory.hpp"

namespace mcid {

struct ContactReference {
  bool enabled = false;     ///< active in the current phase
  bool swinging = false;    ///< following a swing trajectory
  double activation = 0.0;  ///< 0..1 ramp in and out of the QP
  Eigen::Vector3d ratio = Eigen::Vector3d::Zero();
  Eigen::Vector2d local_cop = Eigen::Vector2d::Zero();
  FrameTarget target;  ///< desired surface-frame motion
};

struct MotionReference {
  double plan_time = 0.0;
  int phase = 0;
  CentroidalState centroidal;       ///< the reference (re-planned for the clock when enabled)
  CentroidalState plan_centroidal;  ///< the plan sampled at plan time (plan-time derivatives)
  std::vector<ContactReference> contacts;  ///< ContactSet order
  double base_yaw = 0.0;                   ///< desired base yaw (ZYX)
  double rate = 1.0;                       ///< dτ/dt of the plan clock
  /// The support region (the ramped-in horizontal contacts' hull, world xy) when the re-plan bounds
  /// its ZMP by it (CentroidalReplanSettings::support_bound); empty otherwise.
  SupportRegion support;
};

class PlanFollower {
 public:
  /// Every contact of `contacts` must be a contact of the plan (same name); throws InputError.
  PlanFollower(ContactPlan plan,
               CentroidalReference centroidal,
               const ContactSet& contacts,
               double ramp_time,
               const PlanClockSettings& clock,
               const CentroidalReplanSettings& replan = {});

  void reset(double plan_time = 0.0);
  /// Contacts that join the plan only after its first phase (e.g. hands reaching for their
  /// plates) move from `start_poses` (contact-set order, measured at start) to their first
  /// placement during the phases before it, on a swing without toe or heel pitch. Replaces the
  /// approaches of an earlier call. Allocates (call at start, not per tick).
  void planApproaches(const std::vector<Transform>& start_poses);
  /// Advances the clock by dt with the contacts' detected touch (contact-set order) and samples
  /// the plan at the new plan time; with the re-plan enabled, the centroidal reference is the
  /// pendulum of centroidal_replanner.hpp driven by the plan at that time.
  void update(double dt, const ContactSet& contacts);

  const MotionReference& reference() const { return reference_; }
  const ContactPlan& plan() const { return plan_; }
  const CentroidalReference& centroidal() const { return centroidal_; }
  const PlanClock& clock() const { return clock_; }
  const CentroidalReplanner& replanner() const { return replanner_; }
  bool finished() const { return reference_.plan_time >= plan_.duration(); }

 private:
  void sample();
  void sampleSupport();

  ContactPlan plan_;
  CentroidalReference centroidal_;
  std::vector<SwingTrajectory> swings_;
  PlanClock clock_;
  CentroidalReplanner replanner_;
  double ramp_time_;
  std::vector<int> plan_index_;  ///< contact-set index → plan contact index
  Eigen::Array<bool, Eigen::Dynamic, 1> in_contact_;
  MotionReference reference_;
  std::vector<FrameTarget> last_targets_;  ///< where a contact last was (holding between swings)
};

}  // namespace mcid
