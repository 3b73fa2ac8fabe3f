#include "mcid/planning/plan_clock.hpp"

#include <algorithm>
#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {
// Plan and wall time accumulate rounding; closer than this counts as on time.
constexpr double kTimeEpsilon = 1e-9;
}  // namespace

PlanClock::PlanClock(const ContactPlan& plan, const PlanClockSettings& settings)
    : settings_(settings), contact_count_(static_cast<int>(plan.contacts.size())) {
  MCID_THROW_UNLESS(
      settings.max_shift >= 0.0 && settings.catch_up_time > 0.0 && settings.descent_speed >= 0.0,
      InputError,
      "PlanClock: expected max_shift >= 0, catch_up_time > 0 and descent_speed >= "
      "0, got ",
      settings.max_shift, ", ", settings.catch_up_time, " and ", settings.descent_speed);
  for (int k = 0; k + 1 < static_cast<int>(plan.phases.size()); ++k)
    for (const PhaseContact& pc : plan.phases[k + 1].contacts)
      if (plan.phases[k].find(pc.contact) < 0)
        landings_.push_back({pc.contact, plan.phaseStart(k + 1), false});
  std::sort(landings_.begin(), landings_.end(),
            [](const Landing& a, const Landing& b) { return a.time < b.time; });
  reset(0.0);
}

void PlanClock::reset(double plan_time) {
  plan_time_ = reset_time_ = plan_time;
  wall_time_ = 0.0;
  rate_ = 1.0;
  skip_left_ = skip_rate_ = 0.0;
  holding_ = -1;
  held_ = 0.0;
  last_event_ = ClockEvent::none;
  for (Landing& l : landings_) l.done = l.time <= plan_time;
}

double PlanClock::update(
    double dt, const Eigen::Ref<const Eigen::Array<bool, Eigen::Dynamic, 1>>& in_contact) {
  MCID_CHECK_SIZE("PlanClock::update: in_contact", in_contact.size(), contact_count_);
  last_event_ = ClockEvent::none;
  wall_time_ += dt;
  const double before = plan_time_;
  if (holding_ >= 0) {
    Landing& l = landings_[holding_];
    held_ += dt;
    if (in_contact[l.contact] || held_ >= settings_.max_shift - 1e-12) {
      last_event_ = in_contact[l.contact] ? ClockEvent::touchdown : ClockEvent::hold_timeout;
      l.done = true;
      holding_ = -1;
    } else {
      last_event_ = ClockEvent::hold_for_touchdown;
    }
    rate_ = 0.0;
    return plan_time_;
  }
  // Where plan time would be at the end of this tick, when `in_contact` was measured.
  double next = plan_time_ + dt;
  if (skip_left_ > 0.0) {
    const double extra = std::min(skip_left_, skip_rate_ * dt);
    skip_left_ -= extra;
    next += extra;
  }
  for (int i = 0; i < static_cast<int>(landings_.size()); ++i) {
    Landing& l = landings_[i];
    if (l.done || l.time - next > settings_.max_shift) continue;
    if (in_contact[l.contact]) {
      l.done = true;
      if (next < l.time - kTimeEpsilon) {  // early: catch up the rest of the swing
        skip_left_ += l.time - next;
        skip_rate_ = skip_left_ / settings_.catch_up_time;
        last_event_ = ClockEvent::early_touchdown;
      }
    } else if (l.time <= next + kTimeEpsilon) {  // due but not detected: hold at the landing
      next = std::max(plan_time_, l.time);
      if (settings_.max_shift > 0.0) {
        holding_ = i;
        held_ = 0.0;
        last_event_ = ClockEvent::hold_for_touchdown;
      } else {
        l.done = true;
      }
      break;
    }
  }
  plan_time_ = next;
  rate_ = dt > 0.0 ? (plan_time_ - before) / dt : 1.0;
  return plan_time_;
}

}  // namespace mcid
