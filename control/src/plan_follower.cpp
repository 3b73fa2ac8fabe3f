#include "mcid/control/plan_follower.hpp"

#include <algorithm>
#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {
/// cos 45°: a contact whose normal is within 45° of the vertical counts as support.
constexpr double kHorizontalNormal = 0.7071067811865476;
}  // namespace

PlanFollower::PlanFollower(ContactPlan plan,
                           CentroidalReference centroidal,
                           const ContactSet& contacts,
                           double ramp_time,
                           const PlanClockSettings& clock,
                           const CentroidalReplanSettings& replan)
    : plan_(std::move(plan)),
      centroidal_(std::move(centroidal)),
      swings_(planSwings(plan_)),
      clock_(plan_, clock),
      replanner_(replan),
      ramp_time_(ramp_time) {
  MCID_THROW_UNLESS(ramp_time > 0.0, InputError, "plan follower: ramp_time must be > 0");
  MCID_THROW_UNLESS(!centroidal_.empty(), InputError, "plan follower: empty centroidal reference");
  for (int c = 0; c < contacts.size(); ++c) {
    const int k = plan_.contactIndex(contacts.description(c).name);
    MCID_THROW_UNLESS(k >= 0, InputError, "plan follower: contact '", contacts.description(c).name,
                      "' is not in plan '", plan_.name, "'");
    plan_index_.push_back(k);
  }
  // The support region of a phase: its horizontal contacts' polygons (normal within 45° of up).
  for (const ContactPhase& ph : plan_.phases) {
    int points = 0;
    for (const PhaseContact& pc : ph.contacts)
      if (pc.R_WS(2, 2) >= kHorizontalNormal)
        points += static_cast<int>(plan_.contacts[pc.contact].vertices.size());
    MCID_THROW_UNLESS(points <= SupportRegion::kCapacity, InputError, "plan follower: plan '",
                      plan_.name, "' has a phase with ", points,
                      " support-polygon vertices (at most ", SupportRegion::kCapacity, ")");
  }
  in_contact_ = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(
      static_cast<Eigen::Index>(plan_.contacts.size()), false);
  reference_.contacts.resize(static_cast<std::size_t>(contacts.size()));
  last_targets_.resize(static_cast<std::size_t>(contacts.size()));
  // Initial holding targets: the first placement of each contact in the plan.
  for (int c = 0; c < contacts.size(); ++c) {
    for (const ContactPhase& ph : plan_.phases) {
      const int i = ph.find(plan_index_[c]);
      if (i < 0) continue;
      last_targets_[c].pose.translation = ph.contacts[i].p_WS;
      last_targets_[c].pose.rotation = ph.contacts[i].R_WS;
      break;
    }
  }
  reset(0.0);
}

void PlanFollower::planApproaches(const std::vector<Transform>& start_poses) {
  MCID_CHECK_SIZE("plan follower: start poses", start_poses.size(), plan_index_.size());
  swings_ = planSwings(plan_);
  for (std::size_t c = 0; c < plan_index_.size(); ++c) {
    const int pc = plan_index_[c];
    if (plan_.phases.front().find(pc) >= 0) continue;
    for (int k = 1; k < static_cast<int>(plan_.phases.size()); ++k) {
      const int i = plan_.phases[k].find(pc);
      if (i < 0) continue;
      const PhaseContact& first = plan_.phases[k].contacts[i];
      SwingParameters reach = plan_.contacts[pc].swing;
      reach.toe_lift_angle = reach.heel_strike_angle = 0.0;
      swings_.emplace_back(pc, start_poses[c].translation, start_poses[c].rotation, first.p_WS,
                           first.R_WS, 0.0, plan_.phaseStart(k), reach, 0.0, 0.0);
      break;
    }
  }
  std::sort(swings_.begin(), swings_.end(), [](const SwingTrajectory& a, const SwingTrajectory& b) {
    return a.startTime() < b.startTime();
  });
  sample();
}

void PlanFollower::reset(double plan_time) {
  clock_.reset(plan_time);
  reference_.plan_time = plan_time;
  reference_.rate = 1.0;
  sample();
  reference_.centroidal = reference_.plan_centroidal;
  replanner_.reset(reference_.plan_centroidal);
}

void PlanFollower::update(double dt, const ContactSet& contacts) {
  in_contact_.setConstant(false);
  for (int c = 0; c < contacts.size(); ++c)
    in_contact_[plan_index_[c]] = contacts.state(c).force_sensor_in_contact;
  reference_.plan_time = clock_.update(dt, in_contact_);
  reference_.rate = clock_.rate();
  sample();
  if (replanner_.settings().enabled)
    replanner_.update(dt, reference_.plan_centroidal, reference_.rate, reference_.centroidal,
                      &reference_.support);
  else
    reference_.centroidal = reference_.plan_centroidal;
}

void PlanFollower::sampleSupport() {
  // The contacts that bear load at the clock's time: ramped in (a landing the clock holds for is
  // in the phase at activation 0, its foot still in the air) and horizontal.
  SupportRegion& region = reference_.support;
  region.clear();
  for (std::size_t c = 0; c < reference_.contacts.size(); ++c) {
    const ContactReference& ref = reference_.contacts[c];
    const Eigen::Matrix3d& R = ref.target.pose.rotation;
    if (!ref.enabled || ref.activation <= 0.0 || R(2, 2) < kHorizontalNormal) continue;
    for (const Eigen::Vector2d& v : plan_.contacts[plan_index_[c]].vertices)
      region.add((ref.target.pose.translation + R.leftCols<2>() * v).head<2>());
  }
  region.makeHull();
}

void PlanFollower::sample() {
  const double t = reference_.plan_time;
  const int k = plan_.phaseAt(t);
  const ContactPhase& phase = plan_.phases[k];
  const double t0 = plan_.phaseStart(k), t1 = t0 + phase.duration;
  reference_.phase = k;
  centroidal_.sample(t, reference_.plan_centroidal);
  const double rate = reference_.rate;
  double yaw_x = 0.0, yaw_y = 0.0;
  for (std::size_t c = 0; c < reference_.contacts.size(); ++c) {
    ContactReference& ref = reference_.contacts[c];
    const int pc = plan_index_[c];
    const int i = phase.find(pc);
    ref.enabled = i >= 0;
    ref.swinging = false;
    ref.target.velocity.setZero();
    ref.target.acceleration.setZero();
    if (ref.enabled) {
      const PhaseContact& contact = phase.contacts[i];
      const RatioSample r = ratioAt(plan_, k, i, t);
      ref.ratio = r.value.cwiseMax(0.0).cwiseMin(1.0);
      ref.local_cop = contact.local_cop;
      ref.target.pose.translation = contact.p_WS;
      ref.target.pose.rotation = contact.R_WS;
      if (clock_.holdingContact() == pc && clock_.settings().descent_speed > 0.0) {
        // Late touchdown: the landing is enlarged (section 5.1) by moving on into the surface
        // until the F/T sensor reports the contact or the hold times out.
        const double v = clock_.settings().descent_speed;
        const Eigen::Vector3d normal = contact.R_WS.col(2);
        ref.target.pose.translation -= normal * (v * clock_.heldTime());
        ref.target.velocity.head<3>() = -v * normal;
      }
      // Ramp in after a touchdown at the phase start, out before a release at the phase end.
      const bool touched_down_here = k > 0 && plan_.phases[k - 1].find(pc) < 0;
      const bool released_after =
          k + 1 < static_cast<int>(plan_.phases.size()) && plan_.phases[k + 1].find(pc) < 0;
      double a = 1.0;
      if (touched_down_here) a = std::min(a, (t - t0) / ramp_time_);
      if (released_after) a = std::min(a, (t1 - t) / ramp_time_);
      ref.activation = std::clamp(a, 0.0, 1.0);
      last_targets_[c] = ref.target;
      const double w = ref.ratio.z();
      yaw_x += w * contact.R_WS(0, 0);
      yaw_y += w * contact.R_WS(1, 0);
      continue;
    }
    ref.ratio.setZero();
    ref.activation = 0.0;
    ref.target = last_targets_[c];
    ref.target.velocity.setZero();
    ref.target.acceleration.setZero();
    for (const SwingTrajectory& s : swings_) {
      if (s.contact() != pc || t < s.startTime() || t > s.endTime()) continue;
      SwingState st;
      s.evaluate(t, st);
      ref.swinging = true;
      ref.target.pose.translation = st.position;
      ref.target.pose.rotation = st.rotation;
      // Plan-time derivatives scaled to wall time by the clock rate.
      ref.target.velocity << rate * st.velocity, rate * st.angular_velocity;
      ref.target.acceleration << rate * rate * st.acceleration,
          rate * rate * st.angular_acceleration;
      break;
    }
  }
  if (yaw_x * yaw_x + yaw_y * yaw_y > 1e-12) reference_.base_yaw = std::atan2(yaw_y, yaw_x);
  if (replanner_.settings().enabled && replanner_.settings().support_bound) sampleSupport();
}

}  // namespace mcid
