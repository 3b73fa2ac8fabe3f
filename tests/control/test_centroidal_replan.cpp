// The centroidal reference under the plan clock (issue 10.5, centroidal_replanner.hpp): with the
// re-plan on, a late touchdown (the clock holds, rate 0) and an early one (it catches up, rate
// 2) leave the reference continuous and self-consistent: the sampled CoM's finite differences
// are its velocity and acceleration, the DCM is c + ċ/ω and its finite differences its velocity,
// and it rejoins the plan at the clock's time after the event. On time it is the plan. The plan
// sampled at plan time (the default) fails the same finite-difference check during a hold.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "alloc_counter.hpp"
#include "walk_plan_fixture.hpp"
#include <gtest/gtest.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/control/contact_set.hpp"
#include "mcid/control/plan_follower.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"

namespace mcid::test {
namespace {

constexpr double kDt = 1e-3;
/// m: how far the DCM-following reference's DCM may lead the held plan's through a 0.15 s hold.
constexpr double kDcmLeadInHold = 0.012;  // 9.3 mm measured

struct Tick {
  double wall = 0.0, plan_time = 0.0, rate = 1.0;
  CentroidalState ref, plan;
  SupportRegion support;  ///< the phase's (with the support bound on)
};

class CentroidalReplanTest : public WalkPlanTest {
 protected:
  /// `seconds` of wall time; the left foot reports contact on time, the right foot (step 1
  /// swings it from 2.0 to 2.7 s of plan time) by `right_touch(wall, on_time)`.
  template <class Touch>
  std::vector<Tick> run(bool replan, double seconds, Touch right_touch) const {
    CentroidalReplanSettings settings;
    settings.enabled = replan;
    return run(settings, seconds, right_touch);
  }
  template <class Touch>
  std::vector<Tick> run(const CentroidalReplanSettings& settings,
                        double seconds,
                        Touch right_touch) const {
    ContactSet c = contacts();
    PlanFollower f(*plan_, *centroidal_, c, 0.05, {0.2, 0.1}, settings);
    std::vector<Tick> ticks;
    double wall = 0.0;
    for (int i = 0; i < static_cast<int>(seconds / kDt + 0.5); ++i) {
      // On time: a foot reports contact in the tick its plan phase registers it.
      const int next = plan_->phaseAt(f.reference().plan_time + kDt + 1e-6);
      const bool left_planned = plan_->phases[next].find(0) >= 0;
      const bool right_planned = plan_->phases[next].find(1) >= 0;
      c.state(0).force_sensor_in_contact = left_planned;
      c.state(1).force_sensor_in_contact = right_touch(wall, right_planned);
      f.update(kDt, c);
      wall += kDt;
      const MotionReference& r = f.reference();
      ticks.push_back({wall, r.plan_time, r.rate, r.centroidal, r.plan_centroidal, r.support});
    }
    return ticks;
  }
};

/// The largest departures, over consecutive ticks, of the sampled reference from its own
/// derivatives (trapezoidal finite differences), and of the DCM from c + ċ/ω.
struct Consistency {
  double velocity = 0.0;           ///< m/s: |Δc/dt − mean ċ|, x, y, z
  double acceleration = 0.0;       ///< m/s²: |Δċ/dt − mean c̈|
  double dcm = 0.0;                ///< m: |ξ − (c + ċ/ω)|
  double dcm_velocity = 0.0;       ///< m/s: |Δξ/dt − mean ξ̇|
  double acceleration_step = 0.0;  ///< m/s² per tick: |Δc̈|
};

Consistency consistency(const std::vector<Tick>& ticks, std::size_t from, std::size_t to) {
  Consistency out;
  for (std::size_t k = from + 1; k < to; ++k) {
    const CentroidalState& a = ticks[k - 1].ref;
    const CentroidalState& b = ticks[k].ref;
    const Eigen::Vector3d v_fd = (b.com - a.com) / kDt,
                          a_fd = (b.com_velocity - a.com_velocity) / kDt;
    out.velocity = std::max(out.velocity,
                            (v_fd - 0.5 * (a.com_velocity + b.com_velocity)).cwiseAbs().maxCoeff());
    out.acceleration =
        std::max(out.acceleration,
                 (a_fd - 0.5 * (a.com_acceleration + b.com_acceleration)).cwiseAbs().maxCoeff());
    out.acceleration_step = std::max(
        out.acceleration_step, (b.com_acceleration - a.com_acceleration).cwiseAbs().maxCoeff());
    const Eigen::Vector2d dcm = b.com.head<2>() + b.com_velocity.head<2>().cwiseQuotient(b.omega);
    out.dcm = std::max(out.dcm, (b.dcm - dcm).cwiseAbs().maxCoeff());
    const Eigen::Vector2d xi_fd = (b.dcm - a.dcm) / kDt;
    out.dcm_velocity = std::max(
        out.dcm_velocity, (xi_fd - 0.5 * (a.dcm_velocity + b.dcm_velocity)).cwiseAbs().maxCoeff());
  }
  return out;
}

/// Largest |reference − plan at the clock's time| of the CoM (xyz) and the DCM over [from, to).
std::pair<double, double> distanceToPlan(const std::vector<Tick>& ticks,
                                         std::size_t from,
                                         std::size_t to) {
  double com = 0.0, dcm = 0.0;
  for (std::size_t k = from; k < to; ++k) {
    com = std::max(com, (ticks[k].ref.com - ticks[k].plan.com).cwiseAbs().maxCoeff());
    dcm = std::max(dcm, (ticks[k].ref.dcm - ticks[k].plan.dcm).cwiseAbs().maxCoeff());
  }
  return {com, dcm};
}

std::size_t firstTick(const std::vector<Tick>& ticks, bool (*pred)(const Tick&)) {
  for (std::size_t k = 0; k < ticks.size(); ++k)
    if (pred(ticks[k])) return k;
  return ticks.size();
}

/// The late touchdown's hold: its first tick (rate 0) and the tick the clock resumes after it.
struct Hold {
  std::size_t start, resume;
};

Hold lateTouchdownHold(const std::vector<Tick>& ticks) {
  const Hold h{firstTick(ticks, [](const Tick& t) { return t.rate == 0.0; }),
               firstTick(ticks, [](const Tick& t) { return t.wall > 2.75 && t.rate > 0.0; })};
  EXPECT_LT(h.start, ticks.size());
  EXPECT_LT(h.resume, ticks.size());
  return h;
}

// The right foot's sensed contact when it touches 0.15 s after its planned landing (2.7 s): as the
// plan has it, but not from its lift-off (before 2.0 s) until 2.85 s.
bool landsLate(double wall, bool on_time) { return on_time && (wall < 2.0 || wall >= 2.85); }

// Every contact sensed as the plan has it.
bool onPlan(double, bool on_time) { return on_time; }

// From tick `from` on, the reference's CoM and DCM are back on the plan's (within 3 mm).
void expectBackOnThePlanFrom(const std::vector<Tick>& ticks, std::size_t from) {
  const auto [com, dcm] = distanceToPlan(ticks, from, ticks.size());
  EXPECT_LE(com, 3e-3);
  EXPECT_LE(dcm, 3e-3);
}

// On time the reference's DCM is the plan's (within the pendulum's discretisation, 1 mm).
void expectOnTimeThePlan(const std::vector<Tick>& ticks) {
  EXPECT_LE(distanceToPlan(ticks, 0, ticks.size()).second, 1e-3);
}

void expectConsistent(const Consistency& c) {
  // A reference whose finite differences are its derivatives to the integration's O(dt).
  EXPECT_LE(c.velocity, 2e-4);
  // c̈ has kinks where the plan's ω, linearly interpolated between its 5 ms samples, does.
  EXPECT_LE(c.acceleration, 0.05);
  EXPECT_LE(c.dcm, 1e-9);
  EXPECT_LE(c.dcm_velocity, 5e-3);
  EXPECT_LE(c.acceleration_step, 0.1);  // c̈ continuous: at most 0.1 m/s² per 1 ms tick
}

TEST_F(CentroidalReplanTest, OnTimeTheReferenceIsThePlan) {
  const std::vector<Tick> ticks = run(true, 4.0, onPlan);
  for (const Tick& t : ticks) ASSERT_NEAR(t.rate, 1.0, 1e-9);
  // Within the pendulum's discretisation of the plan's 5 ms samples (0.5 mm measured).
  const auto [com, dcm] = distanceToPlan(ticks, 0, ticks.size());
  EXPECT_LE(com, 1e-3);
  EXPECT_LE(dcm, 1e-3);
  expectConsistent(consistency(ticks, 0, ticks.size()));
}

// The right foot touches 0.15 s after its planned landing (2.7 s): the clock holds 0.15 s.
TEST_F(CentroidalReplanTest, ALateTouchdownKeepsTheReferenceConsistentAndRejoinsThePlan) {
  const std::vector<Tick> ticks = run(true, 5.0, landsLate);
  const auto [hold, resume] = lateTouchdownHold(ticks);
  ASSERT_LT(resume, ticks.size());
  EXPECT_NEAR(ticks[resume].wall - ticks[hold].wall, 0.15, 2e-3);
  EXPECT_NEAR(ticks.back().wall - ticks.back().plan_time, 0.15, 5e-3);

  // On the plan before the hold; consistent through it and after.
  EXPECT_LE(distanceToPlan(ticks, 0, hold).second, 1e-3);
  expectConsistent(consistency(ticks, 0, ticks.size()));
  // While the clock holds the plan's ZMP stays where the plan holds it, and the reference's
  // ZMP within the re-plan's bound of it: the CoM moves on as the pendulum does (it does not
  // stop, which no ZMP in the stance foot could do).
  const CentroidalReplanSettings defaults;
  double speed_in_hold = 0.0;
  for (std::size_t k = hold; k < resume; ++k) {
    EXPECT_LE((ticks[k].plan.zmp - ticks[hold].plan.zmp).norm(), 1e-12);
    EXPECT_LE((ticks[k].ref.zmp - ticks[k].plan.zmp).cwiseAbs().maxCoeff(),
              defaults.max_zmp_shift + 1e-12);
    speed_in_hold = std::max(speed_in_hold, ticks[k].ref.com_velocity.head<2>().norm());
  }
  EXPECT_GT(speed_in_hold, 0.1);
  // The hold moved the reference ahead of the (held) plan; 1.5 s after the touchdown it is back
  // on the plan at the clock's time, 0.15 s late.
  EXPECT_GT(distanceToPlan(ticks, hold, resume).second, 0.01);
  const std::size_t settled = resume + 1500;
  const auto [com, dcm] = distanceToPlan(ticks, settled, ticks.size());
  EXPECT_LE(com, 3e-3);
  EXPECT_LE(dcm, 3e-3);

  // Today's reference (the plan sampled at plan time) fails the check during the hold: its CoM
  // stops while its velocity keeps the plan's value.
  const std::vector<Tick> sampled = run(false, 3.0, landsLate);
  const Consistency c = consistency(sampled, hold - 5, resume + 5);
  EXPECT_GT(c.velocity, 0.1);
}

// With the support bound the same 0.15 s hold keeps the reference's ZMP in the stance sole
// (shrunk by the margin), where the constant bound alone lets it leave the sole; the reference
// stays consistent and rejoins the plan, and on time it is still the plan.
TEST_F(CentroidalReplanTest, WithTheSupportBoundTheZmpStaysInTheStanceSoleThroughAHold) {
  CentroidalReplanSettings settings;
  settings.enabled = true;
  settings.support_bound = true;
  const std::vector<Tick> bounded = run(settings, 5.0, landsLate);
  const std::vector<Tick> constant = run(true, 5.0, landsLate);
  const auto [hold, resume] = lateTouchdownHold(bounded);
  ASSERT_LT(resume, bounded.size());
  double bounded_out = -1.0, constant_out = -1.0;
  for (std::size_t k = hold; k < resume; ++k) {
    const SupportRegion& sole = bounded[k].support;
    ASSERT_EQ(sole.size(), 4);  // the left sole alone: single support
    bounded_out = std::max(bounded_out, sole.signedDistance(bounded[k].ref.zmp));
    constant_out = std::max(constant_out, sole.signedDistance(constant[k].ref.zmp));
  }
  EXPECT_LE(bounded_out, -settings.support_margin + 1e-9);
  EXPECT_GT(constant_out, 0.0) << "the constant bound alone kept the ZMP in the sole";
  expectConsistent(consistency(bounded, 0, bounded.size()));
  // The bounded return is slower (its DCM ran further during the hold): 2 s instead of 1.5.
  expectBackOnThePlanFrom(bounded, resume + 2000);
  expectOnTimeThePlan(run(settings, 4.0, onPlan));
}

// With the DCM following the clock the same 0.15 s hold keeps the reference's DCM at the plan's
// (held) one: its ZMP goes to the DCM while the CoM moves on towards it. δ's 0.02 s smoothing
// lets the DCM drift 9 mm at the hold's start, which the feedback then takes back (e/T, 3 cm/s);
// the pendulum alone leads by 6.5 cm. Consistent throughout (ξ's finite differences within
// 0.015 m/s of ξ̇: the ZMP moves up to 7 mm per tick at the hold's start and the exact step holds
// it over the tick), on the plan on time and back on it after the touchdown.
TEST_F(CentroidalReplanTest, WithTheDcmFollowingTheClockAHoldStopsTheDcmAndTheCoMMovesOn) {
  CentroidalReplanSettings settings;
  settings.enabled = true;
  settings.dcm_follows_clock = true;
  // δ's bound large enough for the feedforward ξ̇_plan/ω (up to 0.15 m here): with the presets'
  // 0.10 m it is clipped and the DCM drifts on, more slowly (docs/control.md).
  settings.max_zmp_shift = 0.3;
  const std::vector<Tick> ticks = run(settings, 5.0, landsLate);
  CentroidalReplanSettings alone = settings;
  alone.dcm_follows_clock = false;
  const std::vector<Tick> pendulum = run(alone, 5.0, landsLate);

  const auto [hold, resume] = lateTouchdownHold(ticks);
  ASSERT_LT(resume, ticks.size());
  const Consistency c = consistency(ticks, 0, ticks.size());
  EXPECT_LE(c.velocity, 2e-4);
  EXPECT_LE(c.acceleration, 0.05);
  EXPECT_LE(c.dcm, 1e-9);
  EXPECT_LE(c.dcm_velocity, 0.015);  // 0.012
  EXPECT_LE(c.acceleration_step, 0.1);
  const double lead = distanceToPlan(ticks, hold, resume).second;
  std::printf("DCM lead in the hold %.4f m (the pendulum alone %.4f m)\n", lead,
              distanceToPlan(pendulum, hold, resume).second);
  EXPECT_LE(lead, kDcmLeadInHold);
  EXPECT_GT(distanceToPlan(pendulum, hold, resume).second, 5.0 * lead);
  double speed_in_hold = 0.0, dcm_speed_late_in_hold = 0.0;
  for (std::size_t k = hold; k < resume; ++k) {
    speed_in_hold = std::max(speed_in_hold, ticks[k].ref.com_velocity.head<2>().norm());
    if (k >= hold + 100)  // after 5 smoothing time constants
      dcm_speed_late_in_hold =
          std::max(dcm_speed_late_in_hold, ticks[k].ref.dcm_velocity.head<2>().norm());
  }
  std::printf("CoM speed in the hold %.3f m/s, DCM speed after 0.1 s %.4f m/s\n", speed_in_hold,
              dcm_speed_late_in_hold);
  EXPECT_GT(speed_in_hold, 0.1);
  EXPECT_LE(dcm_speed_late_in_hold, 0.04);  // 0.034: the feedback taking the drift back
  expectBackOnThePlanFrom(ticks, resume + 1500);
  expectOnTimeThePlan(run(settings, 4.0, onPlan));
}

// The right foot touches at 2.6 s, 0.1 s before its planned landing: the clock catches up the
// 0.1 s at rate 2 over the next 0.1 s.
TEST_F(CentroidalReplanTest, AnEarlyTouchdownKeepsTheReferenceConsistentAndRejoinsThePlan) {
  const auto early = [](double wall, bool on_time) {
    return (wall >= 2.6 && wall < 2.8) || on_time;
  };
  const std::vector<Tick> ticks = run(true, 5.0, early);
  const std::size_t fast = firstTick(ticks, [](const Tick& t) { return t.rate > 1.5; });
  ASSERT_LT(fast, ticks.size());
  const std::size_t done = firstTick(
      ticks, [](const Tick& t) { return t.wall > 2.65 && std::abs(t.rate - 1.0) < 1e-9; });
  ASSERT_LT(done, ticks.size());
  EXPECT_NEAR(ticks.back().plan_time - ticks.back().wall, 0.1, 2e-3);  // caught up

  EXPECT_LE(distanceToPlan(ticks, 0, fast).second, 1e-3);
  expectConsistent(consistency(ticks, 0, ticks.size()));
  // The plan ran ahead at twice the rate; the pendulum follows it and rejoins it within 1.5 s.
  EXPECT_GT(distanceToPlan(ticks, fast, done).second, 0.005);
  const auto [com, dcm] = distanceToPlan(ticks, done + 1500, ticks.size());
  EXPECT_LE(com, 3e-3);
  EXPECT_LE(dcm, 3e-3);

  const std::vector<Tick> sampled = run(false, 3.0, early);
  EXPECT_GT(consistency(sampled, fast - 5, done + 5).velocity, 0.05);
}

// The re-plan runs in the tick: through a late and an early touchdown the follower's update
// with it and its support bound allocates nothing (fixed-size state; test_tick_no_alloc covers the
// controller).
TEST_F(CentroidalReplanTest, TheRePlanAllocatesNothingPerTick) {
  ContactSet c = contacts();
  CentroidalReplanSettings settings;
  settings.enabled = true;
  settings.support_bound = true;  // the support region is built every tick too
  PlanFollower f(*plan_, *centroidal_, c, 0.05, {0.2, 0.1}, settings);
  double wall = 0.0;
  std::size_t allocations = 0;
  for (int i = 0; i < 6000; ++i, wall += kDt) {
    const int next = plan_->phaseAt(f.reference().plan_time + kDt + 1e-6);
    const bool late_right = wall >= 2.0 && wall < 2.85;  // 0.15 s late
    const bool early_left = wall >= 3.75 && wall < 3.9;  // before its 3.9 s landing
    c.state(0).force_sensor_in_contact = plan_->phases[next].find(0) >= 0 || early_left;
    c.state(1).force_sensor_in_contact = plan_->phases[next].find(1) >= 0 && !late_right;
    AllocationCounter count;
    f.update(kDt, c);
    allocations += count.allocations();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(std::abs(f.reference().plan_time - wall), 1e-3);  // the clock did move
}

}  // namespace
}  // namespace mcid::test
