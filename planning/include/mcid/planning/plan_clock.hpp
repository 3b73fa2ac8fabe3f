#pragma once
// Contact-detection-based adjustment of the support phases (section 5.1: ±0.2 s), as a time warp
// from wall time to plan time that the controller advances every tick:
//  - early touchdown: a swinging contact reported in contact during the last `max_shift` of its
//    swing ends the swing early; the plan catches up the remaining swing time by running faster
//    (rate 1 + skip / catch_up_time) for catch_up_time;
//  - late touchdown: at the planned landing time without contact, plan time holds (rate 0) until
//    contact is reported or `max_shift` has passed.
// Plan time is continuous, so every plan-derived reference (swing poses, ratios, CoM, ZMP) stays
// continuous; their time derivatives scale with rate(). The CoM reference is sampled at plan
// time, or re-planned for the clock's timing by CentroidalReplanner (issue 10.5).

#include <vector>

#include <Eigen/Core>

#include "mcid/planning/contact_plan.hpp"

namespace mcid {

struct PlanClockSettings {
  double max_shift = 0.2;      ///< s: largest advance or delay of one landing
  double catch_up_time = 0.1;  ///< s of wall time over which an early landing is caught up
  /// m/s: while plan time holds for a late touchdown, the swinging contact's target keeps moving
  /// along its surface normal into the surface at this speed (the swing phase enlarged until
  /// contact is detected, section 5.1), so that a foot that trails its swing reaches the ground
  /// instead of hovering at the landing pose; 0 holds the target at the landing pose. Applied
  /// by PlanFollower.
  double descent_speed = 0.0;
};

enum class ClockEvent { none, early_touchdown, hold_for_touchdown, touchdown, hold_timeout };

class PlanClock {
 public:
  /// Finds the landings (a contact inactive in a phase and active in the next). Allocates.
  explicit PlanClock(const ContactPlan& plan, const PlanClockSettings& settings = {});

  /// Back to plan time `plan_time` with no pending adjustment.
  void reset(double plan_time = 0.0);

  /// Advances by `dt` s of wall time. `in_contact[l]`: plan contact l is detected in contact (F/T
  /// normal force over a threshold, decided by the caller); size = plan contacts. Allocation-free.
  /// Returns the new plan time.
  double update(double dt,
                const Eigen::Ref<const Eigen::Array<bool, Eigen::Dynamic, 1>>& in_contact);

  double planTime() const { return plan_time_; }
  /// dτ/dt over the last update (1 nominal, 0 holding, > 1 catching up).
  double rate() const { return rate_; }
  /// Plan time minus elapsed wall time since reset (> 0: ahead of schedule).
  double shift() const { return plan_time_ - reset_time_ - wall_time_; }
  /// Plan contact whose late touchdown plan time is holding for (-1: none).
  int holdingContact() const { return holding_ >= 0 ? landings_[holding_].contact : -1; }
  /// Wall time spent holding for it so far (s).
  double heldTime() const { return holding_ >= 0 ? held_ : 0.0; }
  const PlanClockSettings& settings() const { return settings_; }
  /// What the last update did.
  ClockEvent lastEvent() const { return last_event_; }

 private:
  struct Landing {
    int contact;
    double time;  // plan time of the planned touchdown
    bool done;
  };
  PlanClockSettings settings_;
  std::vector<Landing> landings_;
  int contact_count_ = 0;
  double plan_time_ = 0.0, reset_time_ = 0.0, wall_time_ = 0.0, rate_ = 1.0;
  double skip_left_ = 0.0, skip_rate_ = 0.0;  // pending catch-up and its extra rate
  int holding_ = -1;                          // landing being waited for
  double held_ = 0.0;                         // wall time spent holding it
  ClockEvent last_event_ = ClockEvent::none;
};

}  // namespace mcid
