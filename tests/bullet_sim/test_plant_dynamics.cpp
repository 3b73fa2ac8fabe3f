// The plant's physics on TALOS: pushes change momentum by the impulse, joint limits and friction
// hold, commands are clamped, falls are detected, runs are deterministic and the closed-loop tick
// allocates nothing.
#include <cstring>

#include "alloc_counter.hpp"
#include "eigen_compare.hpp"
#include "talos_rig.hpp"
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/model/kinematics.hpp"

namespace mcid::test {
namespace {

const Eigen::Vector3d kNoGravity = Eigen::Vector3d::Zero();

Eigen::Vector3d linearMomentum(const Model& model, const PlantState& s) {
  Data data(model);
  forwardKinematics(model, data, s.q, s.v);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int b = 0; b < model.bodyCount(); ++b)
    p += (data.body_inertia[b] * data.body_velocity[b]).head<3>();
  return p;
}

int jointOf(const Model& m, const char* name) { return m.jointIndex(name); }

TEST(PlantDynamics, PushChangesMomentumByItsImpulse) {
  // Weightless and 4 m above the floor: only the push acts from outside (friction is internal).
  const Eigen::Vector3d force(100.0, 50.0, -30.0);
  TalosRig rig(
      [&](Scenario& s, PlantOptions&) {
        s.initial_state.base_height = 5.0;
        s.disturbances.push_back({"torso_2_link", 0.0505, 0.2, force});  // 200 steps of 1 ms
      },
      kNoGravity);
  for (int k = 0; k < 300; ++k) rig.plant->step();
  const Eigen::Vector3d p = linearMomentum(rig.model, rig.plant->state());
  // Semi-implicit Euler keeps the momentum of a moving tree only to O(dt²) per step: measured
  // 6e-5 relative after the push (a push one step too long or too short is 5e-3).
  EXPECT_TRUE(nearAbs(p, Eigen::Vector3d(0.2 * force), 5e-4 * 0.2 * force.norm()));
}

TEST(PlantDynamics, JointLimitStopsTheElbow) {
  TalosRig rig([](Scenario& s, PlantOptions&) { s.plant.fixed_base = true; }, kNoGravity);
  const int elbow = jointOf(rig.model, "arm_left_4_joint");
  const double upper = rig.model.joint(elbow).upper;
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(rig.model.jointCount());
  tau[elbow] = 40.0;  // towards the upper bound
  double max_q = -1e9;
  for (int k = 0; k < 1000; ++k) {
    rig.plant->setJointTorques(tau);
    rig.plant->step();
    max_q = std::max(max_q, rig.plant->state().q[7 + elbow]);
  }
  RecordProperty("elbow_overshoot_rad", ::testing::PrintToString(max_q - upper));
  EXPECT_LT(max_q, upper + 7e-3);
  EXPECT_NEAR(rig.plant->state().q[7 + elbow], upper, 7e-3);
}

TEST(PlantDynamics, FrictionHoldsAnArmBelowTheStaticTorque) {
  TalosRig rig([](Scenario& s, PlantOptions&) { s.plant.fixed_base = true; }, kNoGravity);
  const int shoulder = jointOf(rig.model, "arm_left_1_joint");  // Table 1 values, tau_S = 5 N·m
  const double q0 = rig.plant->state().q[7 + shoulder];
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(rig.model.jointCount());
  tau[shoulder] = 4.0;
  for (int k = 0; k < 1000; ++k) {
    rig.plant->setJointTorques(tau);
    rig.plant->step();
  }
  EXPECT_LT(std::abs(rig.plant->state().q[7 + shoulder] - q0), 1e-4);
  EXPECT_NEAR(rig.plant->state().friction_torque[shoulder], -4.0, 1e-3);
  tau[shoulder] = 8.0;
  for (int k = 0; k < 300; ++k) {
    rig.plant->setJointTorques(tau);
    rig.plant->step();
  }
  EXPECT_GT(rig.plant->state().q[7 + shoulder] - q0, 0.01);
}

TEST(PlantDynamics, CommandsAreClampedToTheEffortLimits) {
  TalosRig rig;
  const int nj = rig.model.jointCount();
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(nj, 1e4);
  tau[0] = std::nan("");
  rig.plant->setJointTorques(tau);
  EXPECT_EQ(rig.plant->state().clamped_joints, nj);
  EXPECT_EQ(rig.plant->state().joint_torque[0], 0.0);
  EXPECT_TRUE(nearAbs(rig.plant->state().joint_torque.tail(nj - 1),
                      rig.model.effortLimits().tail(nj - 1), 0.0));
  EXPECT_THROW(rig.plant->setJointTorques(Eigen::VectorXd::Zero(nj - 1)), InputError);
}

/// Zero torque: the robot collapses.
class LimpController final : public Controller {
 public:
  std::string_view name() const override { return "limp"; }
  void start(const RobotMeasurements&) override {}
  TickStatus update(const RobotMeasurements&, ControllerOutput& out) noexcept override {
    out.joint_torques.setZero();
    return {};
  }
};

TEST(PlantDynamics, ALimpRobotIsDetectedFalling) {
  TalosRig rig;
  LimpController limp;
  ClosedLoopOptions o;
  o.duration = 3.0;
  o.fall = rig.scenario.fall;
  ClosedLoop loop(*rig.plant, limp, o);
  const RunSummary s = loop.run();
  EXPECT_TRUE(s.fell);
  EXPECT_FALSE(s.success());
  EXPECT_GT(s.fall_time, 0.0);
  EXPECT_LT(s.fall_time, 3.0);
  EXPECT_FALSE(s.fall_reason.empty());
  EXPECT_NEAR(s.sim_time, s.fall_time, 1e-9);  // the run stops at the fall
}

TEST(PlantDynamics, RunsAreBitwiseDeterministic) {
  auto run = [] {
    TalosRig rig([](Scenario& s, PlantOptions&) {
      s.sensor_noise.joint_velocity_std = 1e-3;  // seeded noise is part of the run
      s.sensor_noise.encoder_resolution = 1.2e-5;
      s.sensor_noise.force_torque = {1.0, 0.03, 4.0, 0.1};
      s.joint_velocity = {true, 100.0};
      s.plant.actuation_latency_ticks = 1;
      s.disturbances.push_back({"base_link", 0.3, 0.1, Eigen::Vector3d(40, 0, 0)});
    });
    ClosedLoop& loop = rig.holdLoop(1.0);
    while (loop.tick()) {
    }
    const LogBuffer& log = loop.log();
    return std::vector<double>(log.row(0),
                               log.row(0) + static_cast<std::size_t>(log.rows()) * log.columns());
  };
  const std::vector<double> a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(PlantDynamics, TheClosedLoopTickAllocatesNothing) {
  TalosRig rig([](Scenario& s, PlantOptions&) {  // with the realism of the shipped robot
    s = config::loadScenario(standHoldPath());
  });
  ClosedLoop& loop = rig.holdLoop(2.0);
  for (int k = 0; k < 200; ++k) loop.tick();
  AllocationCounter count;
  for (int k = 0; k < 300; ++k) loop.tick();
  EXPECT_EQ(count.allocations(), 0u);
}

TEST(PlantDynamics, UnknownNamesAreReported) {
  auto error = [](auto tweak) {
    try {
      TalosRig rig(tweak);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error([](Scenario& s, PlantOptions&) {
              s.disturbances.push_back({"torso_3_link", 0, 1, Eigen::Vector3d::Zero()});
            }).find("disturbances[0].link"),
            std::string::npos);
  EXPECT_NE(error([](Scenario& s, PlantOptions&) {
              s.plant.friction_overrides.emplace_back("arm_left_9_joint", JointFrictionParams{});
            }).find("arm_left_9_joint"),
            std::string::npos);
  EXPECT_NE(error([](Scenario& s, PlantOptions&) {
              s.self_collision_pairs.emplace_back("arm_left_4_link", "no_such_link");
            }).find("no_such_link"),
            std::string::npos);
}

}  // namespace
}  // namespace mcid::test

namespace mcid::test {
namespace {

/// Weightless, base welded, every joint held stiffly by the hold controller whose target swings
/// the left hip roll inwards to -0.5 rad: the hip angle after 1 s.
double hipRollAfterSwing(const std::vector<std::pair<std::string, std::string>>& pairs) {
  TalosRig rig(
      [&](Scenario& s, PlantOptions&) {
        s.plant.fixed_base = true;
        s.initial_state.base_height = 3.0;
        s.self_collision_pairs = pairs;
        s.controller.hold.gravity_compensation = false;
        s.controller.hold.posture = {{"leg_left_2_joint", -0.5}};
      },
      kNoGravity);
  ClosedLoop& loop = rig.holdLoop(1.0);
  while (loop.tick()) {
  }
  return rig.plant->state().q[7 + rig.model.jointIndex("leg_left_2_joint")];
}

TEST(PlantDynamics, SelfCollisionOnlyForTheNamedPairs) {
  // Off by default (TALOS's thigh boxes overlap at rest): the left leg swings through the right
  // one to its target, also when only another pair is named. With the feet named, the left foot
  // is stopped by the right one (both legs yield somewhat: measured -0.38 rad).
  const double free = hipRollAfterSwing({});
  const double other_pair = hipRollAfterSwing({{"arm_left_7_link", "arm_right_7_link"}});
  const double blocked = hipRollAfterSwing({{"leg_left_6_link", "leg_right_6_link"}});
  RecordProperty("hip_roll_blocked_rad", ::testing::PrintToString(blocked));
  EXPECT_NEAR(free, -0.5, 0.02);
  EXPECT_NEAR(other_pair, -0.5, 0.02);
  EXPECT_GT(blocked, free + 0.1);
}

}  // namespace
}  // namespace mcid::test
