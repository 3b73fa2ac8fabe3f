// The plan follower: contacts are registered and released with their activation ramps, targets
// follow the placements and swings, and the F/T-based touchdown detection shifts the plan time
// within ±0.2 s (section 5.1).
#include "walk_plan_fixture.hpp"
#include <gtest/gtest.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/control/contact_set.hpp"
#include "mcid/control/plan_follower.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"

namespace mcid::test {
namespace {

class PlanFollowerTest : public WalkPlanTest {};

// Advances with the F/T flags of each contact following `touching(t)`.
template <class Touching>
void advance(PlanFollower& f, ContactSet& c, double seconds, Touching touching) {
  for (int i = 0; i < static_cast<int>(seconds * 1000.0 + 0.5); ++i) {
    for (int k = 0; k < c.size(); ++k)
      c.state(k).force_sensor_in_contact = touching(k, f.reference());
    f.update(1e-3, c);
  }
}

TEST_F(PlanFollowerTest, RegistersAndReleasesWithRampsOnTime) {
  ContactSet c = contacts();
  PlanFollower f(*plan_, *centroidal_, c, 0.05, {});
  // Contacts touch exactly when the plan says: plan time = wall time.
  const auto on_plan = [](int k, const MotionReference& r) { return r.contacts[k].enabled; };
  advance(f, c, 1.0, on_plan);
  EXPECT_TRUE(f.reference().contacts[0].enabled && f.reference().contacts[1].enabled);
  EXPECT_DOUBLE_EQ(f.reference().contacts[1].activation, 1.0);
  // 1.5 s hold + 0.5 s transfer: the right foot ramps out over the last 0.05 s of the transfer.
  advance(f, c, 0.975, on_plan);
  EXPECT_NEAR(f.reference().contacts[1].activation, 0.5, 0.03);
  EXPECT_LT(f.reference().contacts[1].ratio.z(), 0.01);
  advance(f, c, 0.1, on_plan);
  EXPECT_FALSE(f.reference().contacts[1].enabled);
  EXPECT_TRUE(f.reference().contacts[1].swinging);
  EXPECT_NEAR(f.reference().plan_time, 2.075, 1e-9);
}

TEST_F(PlanFollowerTest, EarlyTouchdownSkipsAheadAndLateOneHolds) {
  // Step 1: the right foot swings from 2.0 s to 2.7 s. It reports contact 0.1 s early.
  ContactSet c = contacts();
  PlanFollower early(*plan_, *centroidal_, c, 0.05, {0.2, 0.1});
  advance(early, c, 2.6, [](int k, const MotionReference& r) {
    return k == 0 || r.plan_time >= 2.6 || r.contacts[k].enabled;
  });
  advance(early, c, 0.2, [](int, const MotionReference&) { return true; });
  EXPECT_NEAR(early.reference().plan_time - 2.8, 0.1, 2e-3);  // caught up the 0.1 s
  EXPECT_TRUE(early.reference().contacts[1].enabled);

  // Late: the foot touches 0.15 s after its planned landing; the plan holds meanwhile.
  ContactSet c2 = contacts();
  PlanFollower late(*plan_, *centroidal_, c2, 0.05, {0.2, 0.1});
  double wall = 0.0;
  for (int i = 0; i < 3000; ++i, wall += 1e-3) {
    for (int k = 0; k < 2; ++k)
      c2.state(k).force_sensor_in_contact = k == 0 || wall < 2.0 || wall >= 2.85;
    late.update(1e-3, c2);
  }
  EXPECT_NEAR(wall - late.reference().plan_time, 0.15, 2e-3);  // 0.15 s behind the wall clock
  EXPECT_TRUE(late.reference().contacts[1].enabled);
}

// transitions.descent_speed: while plan time holds for a late landing, the swing foot's target
// moves on into the floor at that speed (along the placement's normal), from the landing pose, so
// that a foot that trails its swing reaches the ground; it is the placement again once the
// contact is detected. Off (0), the target stays at the landing pose.
TEST_F(PlanFollowerTest, ALateLandingsTargetDescendsIntoTheFloorWhileThePlanHolds) {
  for (const double speed : {0.0, 0.1}) {
    ContactSet c = contacts();
    PlanFollower f(*plan_, *centroidal_, c, 0.05, {0.2, 0.1, speed});
    // The right foot swings from 2.0 s to 2.7 s (plan time) and touches 0.15 s late.
    double wall = 0.0;
    const auto step = [&](double until) {
      for (; wall < until - 1e-9; wall += 1e-3) {
        for (int k = 0; k < 2; ++k)
          c.state(k).force_sensor_in_contact = k == 0 || wall < 2.0 || wall >= 2.85;
        f.update(1e-3, c);
      }
    };
    step(2.8);  // 0.1 s into the hold
    const ContactReference& right = f.reference().contacts[1];
    const ContactPhase& landed = plan_->phases[f.reference().phase];
    const int i = landed.find(plan_->contactIndex("right_sole"));
    ASSERT_GE(i, 0) << speed;
    const double landing_z = landed.contacts[i].p_WS.z();
    EXPECT_NEAR(f.reference().plan_time, 2.7, 1e-9) << speed;
    EXPECT_EQ(f.clock().holdingContact(), 1) << speed;
    EXPECT_NEAR(f.clock().heldTime(), 0.1, 1.5e-3) << speed;
    EXPECT_NEAR(right.target.pose.translation.z(), landing_z - speed * 0.1, 2e-4) << speed;
    EXPECT_NEAR(right.target.velocity.z(), -speed, 1e-12) << speed;
    EXPECT_NEAR(right.target.velocity.head<2>().norm(), 0.0, 1e-12) << speed;
    step(2.9);  // touched down at 2.85 s: the placement again
    EXPECT_EQ(f.clock().holdingContact(), -1) << speed;
    EXPECT_NEAR(f.reference().contacts[1].target.pose.translation.z(), landing_z, 1e-12) << speed;
    EXPECT_NEAR(f.reference().contacts[1].target.velocity.norm(), 0.0, 1e-12) << speed;
  }
  EXPECT_THROW(PlanClock(*plan_, {0.2, 0.1, -0.1}), InputError);
}

TEST_F(PlanFollowerTest, RejectsAContactThePlanDoesNotHave) {
  const std::vector<Eigen::Vector2d> palm{
      {0.05, 0.08}, {-0.05, 0.08}, {-0.05, -0.08}, {0.05, -0.08}};
  ContactSet hands(*model_,
                   {{"left_palm", model_->frameIndex("left_palm_link"), palm, 0.7, -1, 0}});
  EXPECT_THROW(PlanFollower(*plan_, *centroidal_, hands, 0.05, {}), InputError);
}

// Section 5.2's plan adds the palms in its second phase: from where they start (measured), they
// follow an approach swing that begins at the start pose and ends on the first placement, with
// continuous targets, instead of jumping to the plates at t = 0.
TEST_F(PlanFollowerTest, HandsApproachTheirFirstPlacementFromTheStartPose) {
  const ContactPlan plan =
      config::loadContactPlan(config::dataRoot() + "/config/plans/multi_contact.yaml");
  const CentroidalReference centroidal = optimizeComTrajectory(plan);
  const std::vector<Eigen::Vector2d> sole{{0.1, 0.05}, {-0.1, 0.05}, {-0.1, -0.05}, {0.1, -0.05}};
  const std::vector<Eigen::Vector2d> palm{
      {0.05, 0.08}, {-0.05, 0.08}, {-0.05, -0.08}, {0.05, -0.08}};
  ContactSet c(*model_, {{"left_sole", model_->frameIndex("left_sole_link"), sole, 0.7, 0, 0},
                         {"right_sole", model_->frameIndex("right_sole_link"), sole, 0.7, 1, 0},
                         {"left_palm", model_->frameIndex("left_palm_link"), palm, 0.7, 2, 0},
                         {"right_palm", model_->frameIndex("right_palm_link"), palm, 0.7, 3, 0}});
  PlanFollower f(plan, centroidal, c, 0.05, {});
  std::vector<Transform> start(4);
  start[2] = Transform{Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.43, 0.3, 0.97)};
  start[3] = Transform{Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.43, -0.3, 0.97)};
  f.planApproaches(start);
  const auto& hand = f.reference().contacts[2];
  EXPECT_FALSE(hand.enabled);
  EXPECT_TRUE(hand.swinging);
  EXPECT_LE((hand.target.pose.translation - start[2].translation).norm(), 1e-12);
  const double reach = plan.phaseStart(1);
  Eigen::Vector3d last = hand.target.pose.translation;
  double worst_step = 0.0;
  const auto on_plan = [](int k, const MotionReference& r) { return r.contacts[k].enabled; };
  for (int i = 0; i < static_cast<int>(reach * 1000.0) - 1; ++i) {
    advance(f, c, 1e-3, on_plan);
    worst_step = std::max(worst_step, (hand.target.pose.translation - last).norm());
    last = hand.target.pose.translation;
  }
  EXPECT_LE(worst_step, 1e-3);  // ≤ 1 m/s at 1 kHz: no jump
  const PhaseContact& placement = plan.phases[1].contacts[plan.phases[1].find(2)];
  EXPECT_LE((hand.target.pose.translation - placement.p_WS).norm(), 1e-4);
  EXPECT_LE((hand.target.pose.rotation - placement.R_WS).norm(), 1e-3);
  advance(f, c, 0.01, on_plan);
  EXPECT_TRUE(hand.enabled);
  // Without planApproaches the hand would hold its first placement from t = 0 (the old jump).
  PlanFollower g(plan, centroidal, c, 0.05, {});
  EXPECT_FALSE(g.reference().contacts[2].swinging);
  EXPECT_LE((g.reference().contacts[2].target.pose.translation - placement.p_WS).norm(), 1e-12);
}

}  // namespace
}  // namespace mcid::test
