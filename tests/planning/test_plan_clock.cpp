// The plan clock shrinks or extends a support phase by at most max_shift on contact detection,
// keeps plan time (and so every reference) continuous, and allocates nothing per tick.
#include <cmath>
#include <map>

#include "alloc_counter.hpp"
#include "cli_runner.hpp"
#include <gtest/gtest.h>

#include "mcid/config/plan_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/planning/plan_clock.hpp"
#include "mcid/planning/swing_trajectory.hpp"

namespace mcid::test {
namespace {

using Flags = Eigen::Array<bool, Eigen::Dynamic, 1>;

ContactPlan walk() {
  return config::loadContactPlan(sourceRoot() + "/config/plans/bipedal_walk.yaml");
}

// A simple world: a contact leaves the ground when the plan releases it and lands again after
// its nominal swing duration (in wall time, from its lift-off) plus a per-landing offset.
struct ClockRun {
  std::vector<double> plan_time, wall_time, rate;
  std::vector<ClockEvent> events;
  double max_step = 0.0;        // largest plan-time step per tick
  double max_swing_jump = 0.0;  // largest swing-reference position step per tick
};

ClockRun simulate(const ContactPlan& plan,
                  const std::map<int, double>& landing_offset,
                  const PlanClockSettings& settings = {},
                  double dt = 0.001) {
  PlanClock clock(plan, settings);
  const std::vector<SwingTrajectory> swings = planSwings(plan);
  const int n = static_cast<int>(plan.contacts.size());
  Flags contact = Flags::Constant(n, true);
  std::vector<long> lands_at(n, -1);  // tick of the next real touchdown
  std::vector<int> swing_of(n, -1);
  std::vector<Eigen::Vector3d> last_pos(n);
  int landing_count = 0;
  ClockRun run;
  for (long tick = 1;
       clock.planTime() < plan.duration() - 1e-9 && tick * dt < plan.duration() + 5.0; ++tick) {
    // Touchdowns due by the end of this tick (the sensors are read at the end of the tick).
    for (int c = 0; c < n; ++c)
      if (!contact[c] && lands_at[c] >= 0 && tick >= lands_at[c]) contact[c] = true;
    const double before = clock.planTime();
    clock.update(dt, contact);
    run.max_step = std::max(run.max_step, clock.planTime() - before);
    // Lift-offs: the plan has started a swing of a contact still on the ground.
    for (std::size_t s = 0; s < swings.size(); ++s) {
      const int c = swings[s].contact();
      if (contact[c] && swings[s].startTime() < clock.planTime() - 1e-9 &&
          swings[s].endTime() > clock.planTime() && swing_of[c] != static_cast<int>(s)) {
        contact[c] = false;
        swing_of[c] = static_cast<int>(s);
        const auto off = landing_offset.find(landing_count++);
        const double offset = off == landing_offset.end() ? 0.0 : off->second;
        lands_at[c] = tick + std::lround((swings[s].endTime() - clock.planTime() + offset) / dt);
        last_pos[c] = Eigen::Vector3d::Constant(std::nan(""));
      }
    }
    // The swing references the controller would track, evaluated at plan time.
    for (int c = 0; c < n; ++c) {
      if (swing_of[c] < 0) continue;
      SwingState st;
      swings[swing_of[c]].evaluate(clock.planTime(), st);
      if (!std::isnan(last_pos[c].x()))
        run.max_swing_jump = std::max(run.max_swing_jump, (st.position - last_pos[c]).norm());
      last_pos[c] = st.position;
    }
    run.plan_time.push_back(clock.planTime());
    run.wall_time.push_back(tick * dt);
    run.rate.push_back(clock.rate());
    run.events.push_back(clock.lastEvent());
  }
  return run;
}

int count(const ClockRun& r, ClockEvent e) {
  return static_cast<int>(std::count(r.events.begin(), r.events.end(), e));
}

}  // namespace

TEST(PlanClock, OnTimeTouchdownsKeepPlanTimeEqualToWallTime) {
  const ContactPlan plan = walk();
  const ClockRun r = simulate(plan, {});
  for (std::size_t i = 0; i < r.plan_time.size(); ++i)
    ASSERT_NEAR(r.plan_time[i], r.wall_time[i], 1e-9) << i;
  EXPECT_EQ(count(r, ClockEvent::kEarlyTouchdown), 0);
  EXPECT_EQ(count(r, ClockEvent::kHoldTimeout), 0);
}

TEST(PlanClock, EarlyTouchdownShrinksTheSupportPhase) {
  const ContactPlan plan = walk();
  const double early = 0.12;
  const ClockRun r = simulate(plan, {{3, -early}});  // the 4th landing comes 0.12 s early
  EXPECT_EQ(count(r, ClockEvent::kEarlyTouchdown), 1);
  EXPECT_NEAR(r.plan_time.back() - r.wall_time.back(), early, 2e-3);
  // Catch-up at rate 1 + 0.12 / 0.1; plan time stays continuous (one tick's worth at most).
  const double max_rate = *std::max_element(r.rate.begin(), r.rate.end());
  EXPECT_NEAR(max_rate, 1.0 + early / 0.1, 1e-6);
  EXPECT_LE(r.max_step, max_rate * 0.001 + 1e-12);
  // Swing references stay continuous: at most the peak swing speed (< 2 m/s) times the rate per
  // tick.
  EXPECT_LT(r.max_swing_jump, 2.0 * max_rate * 0.001);
}

TEST(PlanClock, EarlyTouchdownIsCappedAtMaxShift) {
  const ContactPlan plan = walk();
  // 0.35 s early: only accepted inside the last 0.2 s of the swing, so the skip is 0.2 s.
  const ClockRun r = simulate(plan, {{2, -0.35}});
  EXPECT_EQ(count(r, ClockEvent::kEarlyTouchdown), 1);
  EXPECT_NEAR(r.plan_time.back() - r.wall_time.back(), 0.2, 2e-3);
}

TEST(PlanClock, LateTouchdownExtendsTheSupportPhase) {
  const ContactPlan plan = walk();
  const ClockRun r = simulate(plan, {{5, 0.15}});
  EXPECT_GT(count(r, ClockEvent::kHoldForTouchdown), 100);
  EXPECT_EQ(count(r, ClockEvent::kTouchdown), 1);
  EXPECT_NEAR(r.plan_time.back() - r.wall_time.back(), -0.15, 2e-3);
  EXPECT_LE(r.max_step, 0.001 + 1e-12);
  EXPECT_LT(r.max_swing_jump, 2.0 * 0.001);
}

TEST(PlanClock, MissingTouchdownHoldsAtMostMaxShift) {
  const ContactPlan plan = walk();
  const ClockRun r =
      simulate(plan, {{1, 0.5}});  // lands 0.5 s late: the clock gives up after 0.2 s
  EXPECT_EQ(count(r, ClockEvent::kHoldTimeout), 1);
  EXPECT_NEAR(r.plan_time.back() - r.wall_time.back(), -0.2, 2e-3);
}

TEST(PlanClock, UpdateDoesNotAllocateAndChecksSizes) {
  const ContactPlan plan = walk();
  PlanClock clock(plan);
  Flags contact = Flags::Constant(2, true);
  AllocationCounter count;
  for (int i = 0; i < 20000; ++i) clock.update(0.001, contact);
  EXPECT_EQ(count.allocations(), 0u);
  EXPECT_THROW(clock.update(0.001, Flags::Constant(3, true)), InputError);
  EXPECT_THROW(PlanClock(plan, {0.2, 0.0}), InputError);
}

}  // namespace mcid::test
