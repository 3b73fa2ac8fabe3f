#include "mcid/planning/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {
Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}
Eigen::Vector3d logSo3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}
}  // namespace

SwingTrajectory::SwingTrajectory(int contact,
                                 const Eigen::Vector3d& p_start,
                                 const Eigen::Matrix3d& R_start,
                                 const Eigen::Vector3d& p_end,
                                 const Eigen::Matrix3d& R_end,
                                 double start_time,
                                 double duration,
                                 const SwingParameters& parameters,
                                 double toe_x,
                                 double heel_x)
    : contact_(contact),
      p_start_(p_start),
      delta_(p_end - p_start),
      lift_direction_((R_start.col(2) + R_end.col(2)).normalized()),
      R_start_(R_start),
      rotation_vector_(logSo3(R_start.transpose() * R_end)),
      start_time_(start_time),
      duration_(duration),
      parameters_(parameters),
      toe_x_(toe_x),
      heel_x_(heel_x) {
  MCID_THROW_UNLESS(duration > 0.0 && std::isfinite(duration), InputError,
                    "SwingTrajectory: duration must be > 0, got ", duration);
  MCID_THROW_UNLESS(lift_direction_.allFinite(), InputError,
                    "SwingTrajectory: start and end normals must not be opposite");
}

void SwingTrajectory::evaluate(double t, SwingState& out) const {
  const double tc = std::clamp(t, start_time_, start_time_ + duration_);
  const double tau = (tc - start_time_) / duration_;
  // Advance (smoothstep over the middle part) and lift (bump over the whole swing).
  const double advance_time = (1.0 - 2.0 * lift_fraction) * duration_;
  const Profile s =
      profileInTime(smoothStep, tc, start_time_ + lift_fraction * duration_, advance_time);
  const Profile b = profileInTime(bump, tc, start_time_, duration_);
  // Pitch: toe-lift bump over the first half, heel-strike bump over the second.
  const bool first_half = tau < 0.5;
  const Profile pitch_bump =
      first_half ? profileInTime(bump, tc, start_time_, 0.5 * duration_)
                 : profileInTime(bump, tc, start_time_ + 0.5 * duration_, 0.5 * duration_);
  const double amplitude = first_half ? parameters_.toe_lift_angle : -parameters_.heel_strike_angle;
  const double th = amplitude * pitch_bump.value;
  const double thd = amplitude * pitch_bump.first;
  const double thdd = amplitude * pitch_bump.second;
  const double pivot = first_half ? toe_x_ : heel_x_;

  // M = R_start · exp(s φ) rotates about the fixed world axis R_start φ.
  const Eigen::Matrix3d M = R_start_ * expSo3(s.value * rotation_vector_);
  const Eigen::Vector3d axis_W = R_start_ * rotation_vector_;
  const Eigen::Vector3d wM = s.first * axis_W;
  const Eigen::Vector3d aM = s.second * axis_W;
  const double c = std::cos(th), sn = std::sin(th);
  const Eigen::Matrix3d P = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitY()).toRotationMatrix();
  out.rotation = M * P;
  const Eigen::Vector3d y_W = M.col(1);
  out.angular_velocity = wM + thd * y_W;
  out.angular_acceleration = aM + thdd * y_W + thd * wM.cross(y_W);

  // Pivoting about an edge at x = pivot keeps that edge in place: the frame origin moves by
  // q = r − R_y(θ) r with r = (pivot, 0, 0), expressed through M.
  const Eigen::Vector3d q(pivot * (1.0 - c), 0.0, pivot * sn);
  const Eigen::Vector3d qd(pivot * sn * thd, 0.0, pivot * c * thd);
  const Eigen::Vector3d qdd(pivot * (c * thd * thd + sn * thdd), 0.0,
                            pivot * (-sn * thd * thd + c * thdd));
  const Eigen::Vector3d Mq = M * q, Mqd = M * qd;
  out.position =
      p_start_ + s.value * delta_ + parameters_.apex_height * b.value * lift_direction_ + Mq;
  out.velocity =
      s.first * delta_ + parameters_.apex_height * b.first * lift_direction_ + wM.cross(Mq) + Mqd;
  out.acceleration = s.second * delta_ + parameters_.apex_height * b.second * lift_direction_ +
                     aM.cross(Mq) + wM.cross(wM.cross(Mq)) + 2.0 * wM.cross(Mqd) + M * qdd;
}

std::vector<SwingTrajectory> planSwings(const ContactPlan& plan) {
  std::vector<SwingTrajectory> swings;
  const int n_phases = static_cast<int>(plan.phases.size());
  for (int c = 0; c < static_cast<int>(plan.contacts.size()); ++c) {
    const PlanContact& contact = plan.contacts[c];
    double toe = -1e300, heel = 1e300;
    for (const auto& v : contact.vertices) {
      toe = std::max(toe, v.x());
      heel = std::min(heel, v.x());
    }
    for (int k = 0; k + 1 < n_phases; ++k) {
      const int j = plan.phases[k].find(c);
      if (j < 0 || plan.phases[k + 1].find(c) >= 0) continue;  // not a release
      int land = k + 1;
      while (land < n_phases && plan.phases[land].find(c) < 0) ++land;
      if (land == n_phases) break;  // released for good
      const PhaseContact& from = plan.phases[k].contacts[j];
      const PhaseContact& to = plan.phases[land].contacts[plan.phases[land].find(c)];
      const double t0 = plan.phaseStart(k + 1);
      swings.emplace_back(c, from.p_WS, from.R_WS, to.p_WS, to.R_WS, t0, plan.phaseStart(land) - t0,
                          contact.swing, toe, heel);
    }
  }
  std::sort(swings.begin(), swings.end(), [](const SwingTrajectory& a, const SwingTrajectory& b) {
    return a.startTime() < b.startTime();
  });
  return swings;
}

}  // namespace mcid
