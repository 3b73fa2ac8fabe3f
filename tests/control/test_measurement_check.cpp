// Each kind of bad sensor data is rejected with its own fault and culprit; good data passes.
#include <limits>

#include "alloc_counter.hpp"
#include <gtest/gtest.h>

#include "mcid/control/measurement_check.hpp"
#include "mcid/control/safe_command.hpp"

namespace mcid::test {

namespace {
struct Fixture {
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(3, -1.0);
  Eigen::VectorXd upper = Eigen::VectorXd::Constant(3, 1.0);
  Eigen::VectorXd vlim = Eigen::VectorXd::Constant(3, 2.0);
  MeasurementCheck check{MeasurementCheckParams{}, lower, upper, vlim, 2};
  RobotMeasurements good() const {
    RobotMeasurements m(3, 2);
    m.time = 1.0;
    m.imu.linear_acceleration << 0, 0, 9.81;
    m.wrenches[0].force << 0, 0, 400;
    return m;
  }
};
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST(MeasurementCheck, AcceptsGoodDataWithoutAllocating) {
  Fixture f;
  RobotMeasurements m = f.good();
  AllocationCounter count;
  for (int i = 0; i < 100; ++i) {
    m.time += 1e-3;
    EXPECT_EQ(f.check.check(m), MeasurementFault::kNone);
  }
  EXPECT_EQ(count.allocations(), 0u);
}

TEST(MeasurementCheck, RejectsEachFaultAndNamesTheCulprit) {
  struct Case {
    MeasurementFault fault;
    int culprit;
    void (*spoil)(RobotMeasurements&);
  };
  const Case cases[] = {
      {MeasurementFault::kNonFinite, 1, [](RobotMeasurements& m) { m.joint_position[1] = kNan; }},
      {MeasurementFault::kNonFinite, 2, [](RobotMeasurements& m) { m.joint_velocity[2] = kNan; }},
      {MeasurementFault::kNonFinite, 1,
       [](RobotMeasurements& m) { m.wrenches[1].torque.x() = kNan; }},
      {MeasurementFault::kNonFinite, -1,
       [](RobotMeasurements& m) { m.imu.angular_velocity.y() = kNan; }},
      {MeasurementFault::kJointPositionOutOfRange, 0,
       [](RobotMeasurements& m) { m.joint_position[0] = 1.5; }},
      {MeasurementFault::kJointVelocityOutOfRange, 2,
       [](RobotMeasurements& m) { m.joint_velocity[2] = -7.0; }},
      {MeasurementFault::kWrenchOutOfRange, 0,
       [](RobotMeasurements& m) { m.wrenches[0].force.z() = 5e4; }},
      {MeasurementFault::kImuInvalid, -1,
       [](RobotMeasurements& m) { m.imu.orientation.coeffs() *= 1.1; }},
      {MeasurementFault::kWrongSize, 0,
       [](RobotMeasurements& m) { m.joint_position.conservativeResize(2); }},
      {MeasurementFault::kWrongSize, 1,
       [](RobotMeasurements& m) { m.joint_velocity.conservativeResize(4); }},
      {MeasurementFault::kWrongSize, 2, [](RobotMeasurements& m) { m.wrenches.pop_back(); }},
  };
  for (const auto& c : cases) {
    Fixture f;
    RobotMeasurements m = f.good();
    c.spoil(m);
    EXPECT_EQ(f.check.check(m), c.fault) << toString(c.fault);
    EXPECT_EQ(f.check.culprit(), c.culprit) << toString(c.fault);
  }
}

TEST(MeasurementCheck, RejectsTimeThatDoesNotAdvance) {
  Fixture f;
  RobotMeasurements m = f.good();
  EXPECT_EQ(f.check.check(m), MeasurementFault::kNone);
  EXPECT_EQ(f.check.check(m), MeasurementFault::kStale);  // same time stamp again
  m.time += 1.0;                                          // a one-second gap
  EXPECT_EQ(f.check.check(m), MeasurementFault::kStale);
}

TEST(SafeCommand, DecaysTheLastGoodTorquesIntoDampingWithinLimits) {
  const Eigen::VectorXd limits = Eigen::Vector2d(50.0, 5.0);
  SafeCommand safe(SafeCommandParams{0.1, 10.0}, limits);
  safe.recordGood(Eigen::Vector2d(40.0, -4.0));
  Eigen::VectorXd tau(2);
  safe.compute(Eigen::Vector2d::Zero(), 1e-3, tau);
  EXPECT_NEAR(tau[0], 40.0 * std::exp(-0.01), 1e-9);
  for (int i = 0; i < 999; ++i) safe.compute(Eigen::Vector2d(0.1, kNan), 1e-3, tau);
  EXPECT_NEAR(tau[0], 40.0 * std::exp(-10.0) - 1.0, 1e-6);  // decayed; damping −10·0.1
  EXPECT_NEAR(tau[1], -4.0 * std::exp(-10.0), 1e-6);        // NaN velocity → no damping
  safe.compute(Eigen::Vector2d(-100.0, 100.0), 1e-3, tau);
  EXPECT_EQ(tau[0], 50.0);  // clamped to the effort limits
  EXPECT_EQ(tau[1], -5.0);
  Eigen::VectorXd bad(2);
  bad << kNan, 1.0;
  EXPECT_FALSE(safe.clampToLimits(bad));
  EXPECT_EQ(bad, Eigen::Vector2d::Zero());
}

}  // namespace mcid::test
