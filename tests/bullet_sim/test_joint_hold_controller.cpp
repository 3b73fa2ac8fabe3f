// The joint hold controller: its gravity compensation is the static balance of the floating base
// on the support surfaces (checked against an independent least-squares solve), its PD holds the
// start posture, its torques respect the effort limits, and its tick allocates nothing.
#include "alloc_counter.hpp"
#include "eigen_compare.hpp"
#include "seeded_rng.hpp"
#include <Eigen/QR>
#include <gtest/gtest.h>

#include "mcid/bullet_sim/initial_configuration.hpp"
#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/control/joint_hold_controller.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

class HoldController : public ::testing::Test {
 protected:
  HoldController()
      : model_(buildModelFromUrdf(config::defaultUrdfPath())),
        robot_(config::loadRobotConfig(config::defaultRobotConfigPath())),
        q_(initialConfiguration(model_, robot_, InitialState{})) {}

  /// Measurements of the robot at q_ at rest, the IMU on base_link (the shipped configuration).
  RobotMeasurements measure(const Eigen::VectorXd& q) const {
    RobotMeasurements m(model_.jointCount(), static_cast<int>(robot_.force_sensors.size()));
    m.joint_position = q.tail(model_.jointCount());
    m.imu.orientation = Eigen::Quaterniond(q[6], q[3], q[4], q[5]);
    return m;
  }

  Model model_;
  RobotConfig robot_;
  Eigen::VectorXd q_;
};

TEST_F(HoldController, GravityTorquesBalanceTheRobotOnItsFeet) {
  ASSERT_EQ(robot_.imu.frame, "base_link");
  JointHoldParams params;
  JointHoldController hold(model_, robot_, params);
  SeededRng rng(21);
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd q = q_;
    q.tail(model_.jointCount()) += rng.uniformVector(model_.jointCount(), -0.05, 0.05);
    const Eigen::Quaterniond tilt(Eigen::AngleAxisd(
        0.05 * rng.uniform(), Eigen::Vector3d(rng.uniform(), rng.uniform(), 1).normalized()));
    q.segment<4>(3) << tilt.x(), tilt.y(), tilt.z(), tilt.w();
    const RobotMeasurements m = measure(q);
    hold.start(m);
    ControllerOutput out(model_.jointCount());
    EXPECT_TRUE(hold.update(m, out).ok());
    const Eigen::VectorXd& tau = out.joint_torques;
    // Independent: g = Jᵀ f + [0; τ] with the minimum-norm f over both soles.
    Data data(model_);
    forwardKinematics(model_, data, q);
    computeGravity(model_, data);
    Eigen::MatrixXd J(12, model_.nv());
    frameJacobian(model_, data, model_.frameIndex("left_sole_link"), J.topRows(6));
    frameJacobian(model_, data, model_.frameIndex("right_sole_link"), J.bottomRows(6));
    const Eigen::VectorXd f =
        J.leftCols(6).transpose().completeOrthogonalDecomposition().solve(data.g.head(6));
    const Eigen::VectorXd expected =
        data.g.tail(model_.jointCount()) - J.rightCols(model_.jointCount()).transpose() * f;
    EXPECT_TRUE(nearRel(hold.gravityTorque(), expected, 1e-9)) << "state " << k;
    EXPECT_NEAR(f[2] + f[8], model_.totalMass() * 9.81, 1e-6 * model_.totalMass() * 9.81);
    // At the start posture the PD part is zero: the command is the gravity torque (clamped).
    const Eigen::VectorXd clamped =
        expected.cwiseMax(-model_.effortLimits()).cwiseMin(model_.effortLimits());
    EXPECT_TRUE(nearRel(tau, clamped, 1e-9));
  }
}

TEST_F(HoldController, PdPullsTowardsTheTargetWithinTheEffortLimits) {
  JointHoldParams params;
  params.gravity_compensation = false;
  params.target = JointHoldParams::Target::kDefault;
  params.posture = {{"arm_left_4_joint", -1.0}};
  JointHoldController hold(model_, robot_, params);
  RobotMeasurements m = measure(q_);  // elbow at the default -1.5
  hold.start(m);
  const int elbow = model_.jointIndex("arm_left_4_joint");
  EXPECT_DOUBLE_EQ(hold.target()[elbow], -1.0);
  ControllerOutput out(model_.jointCount());
  Eigen::VectorXd& tau = out.joint_torques;
  hold.update(m, out);
  // 0.5 rad error at kp = 10/rad: 5 x the effort, clamped to the 70 N·m limit.
  EXPECT_DOUBLE_EQ(tau[elbow], model_.effortLimits()[elbow]);
  tau[elbow] = 0.0;
  EXPECT_LT(tau.cwiseAbs().maxCoeff(), 1e-12);  // every other joint is at its target
  m.joint_velocity[elbow] = 0.2;
  m.joint_position[elbow] = -1.0;
  hold.update(m, out);
  EXPECT_DOUBLE_EQ(tau[elbow], -0.5 * 70.0 * 0.2);  // kd = 0.5 s/rad x effort
}

TEST_F(HoldController, UnknownNamesAreErrors) {
  JointHoldParams params;
  params.posture = {{"arm_left_44_joint", 0.0}};
  try {
    JointHoldController hold(model_, robot_, params);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("arm_left_44_joint"), std::string::npos) << e.what();
  }
  params.posture.clear();
  params.support_surfaces = {"left_foot"};
  EXPECT_THROW(JointHoldController(model_, robot_, params), ModelError);
}

TEST_F(HoldController, UpdateAllocatesNothing) {
  JointHoldController hold(model_, robot_, JointHoldParams{});
  const RobotMeasurements m = measure(q_);
  hold.start(m);
  ControllerOutput out(model_.jointCount());
  hold.update(m, out);
  AllocationCounter count;
  for (int k = 0; k < 100; ++k) hold.update(m, out);
  EXPECT_EQ(count.allocations(), 0u);
}

TEST_F(HoldController, WrongSizesAreRejectedWithoutReadingPastTheEnd) {
  JointHoldController hold(model_, robot_, JointHoldParams{});
  RobotMeasurements m = measure(q_);
  hold.start(m);
  const int nj = model_.jointCount();
  ControllerOutput out(nj);
  out.joint_torques.setConstant(1.0);
  RobotMeasurements short_velocity = m;
  short_velocity.joint_velocity.resize(nj - 1);
  TickStatus st = hold.update(short_velocity, out);
  EXPECT_EQ(st.safety, SafetyReason::kMeasurementRejected);
  EXPECT_EQ(st.fault, MeasurementFault::kWrongSize);
  EXPECT_EQ(st.fault_index, 1);
  EXPECT_EQ(out.joint_torques, Eigen::VectorXd::Zero(nj));
  RobotMeasurements long_position = m;
  long_position.joint_position.resize(nj + 1);
  long_position.joint_position.setZero();
  EXPECT_EQ(hold.update(long_position, out).fault_index, 0);
  ControllerOutput small(nj - 1);
  EXPECT_EQ(hold.update(m, small).safety, SafetyReason::kOutputWrongSize);
}

}  // namespace
}  // namespace mcid::test
