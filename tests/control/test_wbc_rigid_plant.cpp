// The whole-body controller on TALOS standing on the rigid-contact plant (the model's own
// dynamics, soles welded): it holds the CoM on the plan, sends finite torques within limits,
// allocates nothing per tick, and answers each injected fault with its safe command.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "wbc_fixture.hpp"
#include <gtest/gtest.h>

#include "mcid/control/task_shares.hpp"
#include "mcid/testing/rigid_contact_plant.hpp"

namespace mcid::test {
namespace {

class WbcRigidPlant : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setup_ = new StandingSetup(20.0); }
  static void TearDownTestSuite() { delete setup_; }
  static StandingSetup* setup_;

  void SetUp() override {
    plant_ =
        std::make_unique<RigidContactPlant>(setup_->model, setup_->robot, setup_->q0,
                                            std::vector<std::string>{"left_sole", "right_sole"});
    measurements_ = RobotMeasurements(setup_->model.jointCount(),
                                      static_cast<int>(setup_->robot.force_sensors.size()));
    out_ = ControllerOutput(setup_->model.jointCount());
  }
  void run(WholeBodyController& c, int ticks) {
    for (int i = 0; i < ticks; ++i) {
      plant_->measure(measurements_);
      c.update(measurements_, out_);
      plant_->step(out_.joint_torques, 1e-3);
    }
  }
  /// Finite and within the effort limits.
  bool torquesSafe() const {
    return out_.joint_torques.allFinite() &&
           (out_.joint_torques.cwiseAbs().array() <= setup_->model.effortLimits().array()).all();
  }
  std::unique_ptr<RigidContactPlant> plant_;
  RobotMeasurements measurements_;
  ControllerOutput out_;
  Eigen::VectorXd& tau_ = out_.joint_torques;
};
StandingSetup* WbcRigidPlant::setup_ = nullptr;

TEST_F(WbcRigidPlant, StandsOnThePlanWithFiniteTorquesWithinLimits) {
  auto c = setup_->controller();
  plant_->measure(measurements_);
  c->start(measurements_);
  const Eigen::Vector3d com0 = plant_->centerOfMass();
  const Eigen::VectorXd& limits = setup_->model.effortLimits();
  for (int i = 0; i < 2000; ++i) {
    plant_->measure(measurements_);
    const TickStatus st = c->update(measurements_, out_);
    ASSERT_EQ(st.safety, SafetyReason::kNone)
        << "tick " << i << ": " << c->lastQpResult().messageView();
    ASSERT_TRUE(st.qp_attempted);
    ASSERT_EQ(st.qp_status, QpStatus::kSolved);
    ASSERT_EQ(st.qp_backend, QpBackend::kActiveSet);
    ASSERT_TRUE(tau_.allFinite());
    ASSERT_TRUE((tau_.cwiseAbs().array() <= limits.array() + 1e-9).all());
    plant_->step(tau_, 1e-3);
  }
  EXPECT_LT((plant_->centerOfMass() - com0).head<2>().norm(), 0.01);
  EXPECT_LT(plant_->velocity().norm(), 0.05);
}

// diagnostics.task_shares (task_shares.hpp): the split sums back to the QP's solution, and its
// reference torque is the torque the controller sends (integral term off: τ = M α̇ + h − D ρ),
// under each qp.contact_consistency. With `hierarchical` the split is of the second level: the
// contacts' accelerations held from the first level are its constraints, so their share is in
// "constraints".
class WbcTaskShares : public WbcRigidPlant,
                      public ::testing::WithParamInterface<ContactConsistency> {};

TEST_P(WbcTaskShares, SumToTheTorqueTheControllerSends) {
  ControllerParams params = StandingSetup::defaultParams();
  params.torque_law.integral_enabled = false;
  params.qp.contact_consistency = GetParam();
  if (GetParam() == ContactConsistency::kBoundedSlack) params.qp.contact_acceleration_bound = 0.05;
  params.task_share_joints = {"arm_left_2_joint", "leg_left_4_joint", "torso_2_joint"};
  auto c = setup_->controller(params);
  ASSERT_NE(c->taskShares(), nullptr);
  EXPECT_EQ(setup_->controller()->taskShares(), nullptr);  // off by default
  const TaskShares& shares = *c->taskShares();
  const auto width = static_cast<Eigen::Index>(shares.labels().size());
  ASSERT_EQ(shares.labels()[static_cast<std::size_t>(width) - 4], "constraints");
  plant_->measure(measurements_);
  c->start(measurements_);
  for (int i = 0; i < 300; ++i) {
    plant_->measure(measurements_);
    ASSERT_EQ(c->update(measurements_, out_).safety, SafetyReason::kNone);
    for (std::size_t k = 0; k < shares.joints().size(); ++k) {
      const auto row = shares.values().segment(static_cast<Eigen::Index>(k) * width, width);
      const double tau = tau_[setup_->model.jointIndex(shares.joints()[k])];
      ASSERT_LT(row[width - 1], 1e-6) << "tick " << i;  // |Σ x_t + x_c − x|
      ASSERT_NEAR(row[width - 2], tau, 1e-6 * (1.0 + std::abs(tau))) << "tick " << i;
      ASSERT_NEAR(row.head(width - 2).sum(), tau, 1e-4 * (1.0 + std::abs(tau))) << "tick " << i;
    }
    plant_->step(tau_, 1e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(EachContactConsistency,
                         WbcTaskShares,
                         ::testing::Values(ContactConsistency::kTasks,
                                           ContactConsistency::kBoundedSlack,
                                           ContactConsistency::kHierarchical),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST_F(WbcRigidPlant, TickAllocatesNothing) {
  auto c = setup_->controller();
  plant_->measure(measurements_);
  c->start(measurements_);
  run(*c, 100);  // warm-up
  std::size_t allocations = 0;
  for (int i = 0; i < 1000; ++i) {
    plant_->measure(measurements_);
    {
      AllocationCounter count;
      c->update(measurements_, out_);
      allocations += count.allocations();
    }
    plant_->step(tau_, 1e-3);
  }
  EXPECT_EQ(allocations, 0u);
}

TEST_F(WbcRigidPlant, RejectsEachMeasurementFaultWithTheSafeCommand) {
  auto c = setup_->controller();
  plant_->measure(measurements_);
  c->start(measurements_);
  run(*c, 50);
  const Eigen::VectorXd& limits = setup_->model.effortLimits();
  struct Fault {
    const char* name;
    MeasurementFault expected;
    void (*spoil)(RobotMeasurements&);
  };
  const Fault faults[] = {
      {"NaN joint position", MeasurementFault::kNonFinite,
       [](RobotMeasurements& m) {
         m.joint_position[3] = std::numeric_limits<double>::quiet_NaN();
       }},
      {"NaN wrench", MeasurementFault::kNonFinite,
       [](RobotMeasurements& m) {
         m.wrenches[0].force.z() = std::numeric_limits<double>::quiet_NaN();
       }},
      {"joint out of range", MeasurementFault::kJointPositionOutOfRange,
       [](RobotMeasurements& m) { m.joint_position[0] = 5.0; }},
      {"absurd wrench", MeasurementFault::kWrenchOutOfRange,
       [](RobotMeasurements& m) { m.wrenches[1].force.z() = 1e6; }},
      {"IMU invalid", MeasurementFault::kImuInvalid,
       [](RobotMeasurements& m) { m.imu.orientation.coeffs() << 0, 0, 0, 3; }},
      {"stale", MeasurementFault::kStale, [](RobotMeasurements& m) { m.time -= 1e-3; }},
  };
  for (const Fault& f : faults) {
    plant_->measure(measurements_);
    f.spoil(measurements_);
    const TickStatus st = c->update(measurements_, out_);
    EXPECT_EQ(st.safety, SafetyReason::kMeasurementRejected) << f.name;
    EXPECT_EQ(st.fault, f.expected) << f.name;
    EXPECT_FALSE(st.qp_attempted) << f.name;
    EXPECT_TRUE(tau_.allFinite()) << f.name;
    EXPECT_TRUE((tau_.cwiseAbs().array() <= limits.array()).all()) << f.name;
    plant_->step(tau_, 1e-3);
    run(*c, 20);  // recovers with good data
    EXPECT_EQ(c->lastStatus().safety, SafetyReason::kNone) << f.name << " recovery";
  }
}

TEST_F(WbcRigidPlant, BothSolversFailingGivesTheSafeCommand) {
  // An infeasible QP: a self-collision pair already "inside" its safety distance with an absurd
  // damper demands a separation acceleration no joint can give within its acceleration bounds
  // (the base cancels out of a distance between two links). Both the active-set method and Ipopt,
  // its fallback, fail, and the chain reports it.
  ControllerParams params = StandingSetup::defaultParams();
  params.qp.solver = "auto";
  params.self_collision.pairs = {{"arm_left_7_link", "leg_left_3_link"}};
  params.self_collision.influence_distance = 20.0;
  params.self_collision.safety_distance = 10.0;
  params.self_collision.damping = 1e6;
  auto c = setup_->controller(params);
  plant_->measure(measurements_);
  c->start(measurements_);
  plant_->measure(measurements_);
  const TickStatus st = c->update(measurements_, out_);
  EXPECT_EQ(st.safety, SafetyReason::kQpFailed);
  EXPECT_TRUE(st.qp_attempted);
  EXPECT_NE(st.qp_status, QpStatus::kSolved);
  EXPECT_TRUE(st.qp_fallback);
  EXPECT_EQ(st.qp_backend, QpBackend::kNone) << c->lastQpResult().messageView();
  EXPECT_TRUE(tau_.allFinite());
  EXPECT_TRUE((tau_.cwiseAbs().array() <= setup_->model.effortLimits().array()).all());
}

TEST_F(WbcRigidPlant, EveryMeasurementOfTheWrongSizeGetsTheSafeCommand) {
  // Issue 10.4: every field of the measurements of the wrong size, through the controller. The
  // safe command must not read a short vector past its end (ASan checks it in the sanitizer
  // build) and the torques stay finite and within the limits. The IMU's fields are fixed-size
  // types: non-finite values in each of them are rejected instead.
  auto c = setup_->controller();
  plant_->measure(measurements_);
  c->start(measurements_);
  run(*c, 50);
  const int nj = setup_->model.jointCount();
  const int sensors = static_cast<int>(setup_->robot.force_sensors.size());
  ASSERT_GE(sensors, 2);
  struct Case {
    std::string name;
    std::function<void(RobotMeasurements&)> spoil;
    MeasurementFault fault;
    int index;
  };
  std::vector<Case> cases = {
      {"short joint positions", [&](RobotMeasurements& m) { m.joint_position.resize(nj - 1); },
       MeasurementFault::kWrongSize, 0},
      {"long joint positions",
       [&](RobotMeasurements& m) { m.joint_position.conservativeResize(nj + 3); },
       MeasurementFault::kWrongSize, 0},
      {"empty joint positions", [&](RobotMeasurements& m) { m.joint_position.resize(0); },
       MeasurementFault::kWrongSize, 0},
      {"short joint velocities", [&](RobotMeasurements& m) { m.joint_velocity.resize(nj - 1); },
       MeasurementFault::kWrongSize, 1},
      {"long joint velocities",
       [&](RobotMeasurements& m) { m.joint_velocity.conservativeResize(nj + 3); },
       MeasurementFault::kWrongSize, 1},
      {"empty joint velocities", [&](RobotMeasurements& m) { m.joint_velocity.resize(0); },
       MeasurementFault::kWrongSize, 1},
      {"no wrenches", [&](RobotMeasurements& m) { m.wrenches.clear(); },
       MeasurementFault::kWrongSize, 2},
      {"an extra wrench", [&](RobotMeasurements& m) { m.wrenches.emplace_back(); },
       MeasurementFault::kWrongSize, 2},
      {"NaN IMU orientation",
       [&](RobotMeasurements& m) {
         m.imu.orientation.w() = std::numeric_limits<double>::quiet_NaN();
       },
       MeasurementFault::kNonFinite, -1},
      {"NaN gyro",
       [&](RobotMeasurements& m) {
         m.imu.angular_velocity.z() = std::numeric_limits<double>::quiet_NaN();
       },
       MeasurementFault::kNonFinite, -1},
      {"NaN accelerometer",
       [&](RobotMeasurements& m) {
         m.imu.linear_acceleration.x() = std::numeric_limits<double>::infinity();
       },
       MeasurementFault::kNonFinite, -1},
      {"NaN time", [&](RobotMeasurements& m) { m.time = std::numeric_limits<double>::quiet_NaN(); },
       MeasurementFault::kNonFinite, -1},
  };
  for (int s = 0; s < sensors; ++s)  // each wrench missing in turn
    cases.push_back({"wrench " + std::to_string(s) + " missing",
                     [s](RobotMeasurements& m) { m.wrenches.erase(m.wrenches.begin() + s); },
                     MeasurementFault::kWrongSize, 2});
  for (const Case& k : cases) {
    for (int repeat = 0; repeat < 3; ++repeat) {  // the safe command holds over several ticks
      plant_->measure(measurements_);
      RobotMeasurements bad = measurements_;
      k.spoil(bad);
      const TickStatus st = c->update(bad, out_);
      EXPECT_EQ(st.safety, SafetyReason::kMeasurementRejected) << k.name;
      EXPECT_EQ(st.fault, k.fault) << k.name;
      EXPECT_EQ(st.fault_index, k.index) << k.name;
      EXPECT_TRUE(torquesSafe()) << k.name;
      plant_->step(tau_, 1e-3);
    }
    run(*c, 20);  // recovers with good data
    EXPECT_TRUE(c->lastStatus().ok()) << k.name << " recovery";
    EXPECT_TRUE(torquesSafe()) << k.name;
  }
  // An output of the wrong size is reported and left alone.
  ControllerOutput small(nj - 1);
  small.joint_torques.setConstant(7.0);
  plant_->measure(measurements_);
  EXPECT_EQ(c->update(measurements_, small).safety, SafetyReason::kOutputWrongSize);
  EXPECT_EQ(small.joint_torques, Eigen::VectorXd::Constant(nj - 1, 7.0));
}

TEST_F(WbcRigidPlant, UpdateBeforeStartSendsTheSafeCommand) {
  auto c = setup_->controller();
  plant_->measure(measurements_);
  const TickStatus st = c->update(measurements_, out_);
  EXPECT_EQ(st.safety, SafetyReason::kNotStarted);
  EXPECT_TRUE(torquesSafe());
}

}  // namespace
}  // namespace mcid::test
