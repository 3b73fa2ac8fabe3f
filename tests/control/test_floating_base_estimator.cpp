// The floating-base estimator (section 2.4) against ground truth: JVRC-1 on the rigid-contact
// plant (the model's own dynamics, both soles welded where the tilted, yawed start puts them),
// its joints held by the hold controller while a force on the pelvis sways it. The estimator sees
// only the encoders, the IMU and the soles' known positions; the plant's state is the truth.
// Also the yaw sources: the plan's (section 2.4) or the gyro's integral.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "mcid/config/robot_config_loader.hpp"
#include "mcid/control/floating_base_estimator.hpp"
#include "mcid/control/joint_hold_controller.hpp"
#include "mcid/control/tilt_observer.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/hold_plan.hpp"
#include "mcid/testing/rigid_contact_plant.hpp"

namespace mcid::test {
namespace {

using YawSource = FloatingBaseEstimatorParams::YawSource;

Eigen::Matrix3d rotationOf(const Eigen::VectorXd& q) {
  const Eigen::Vector4d xyzw = q.segment<4>(3);
  return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]).toRotationMatrix();
}

/// The worst estimation errors over a run, after the first `settle` seconds.
struct EstimationErrors {
  double tilt = 0.0;                   ///< rad, angle between the estimated and true vertical
  double yaw = 0.0;                    ///< rad
  double position = 0.0;               ///< m, base origin
  double linear_velocity = 0.0;        ///< m/s
  double angular_velocity = 0.0;       ///< rad/s, world frame
  double body_angular_velocity = 0.0;  ///< rad/s, base frame (what the gyro gives)
  double joints = 0.0;                 ///< rad and rad/s
  double true_motion = 0.0;            ///< m, how far the true base moved (the test is not trivial)
  double true_yaw_change = 0.0;        ///< rad
};

class EstimatorOnRigidPlant : public ::testing::Test {
 protected:
  static constexpr double kDt = 1e-3;
  static constexpr double kStartYaw = 0.3;

  EstimatorOnRigidPlant()
      : robot_(
            config::loadRobotConfig(std::string(MCID_SOURCE_ROOT) + "/config/robots/jvrc1.yaml")),
        model_(buildRobotModel(robot_)) {}

  /// Runs `seconds` with the pelvis pushed by `force(t)` (world frame, N).
  EstimationErrors run(YawSource yaw_source, double seconds, double settle) {
    // The standing posture, rolled, pitched, yawed and moved as a whole: the soles are welded
    // where that puts them, on a tilted "floor".
    Eigen::VectorXd q0 = defaultStandingConfiguration(model_, robot_);
    const Eigen::Matrix3d R0 = (Eigen::AngleAxisd(kStartYaw, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(-0.04, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
    q0.head<3>() = R0 * q0.head<3>() + Eigen::Vector3d(0.4, -0.2, 0.0);
    q0.segment<4>(3) = Eigen::Quaterniond(R0).coeffs();
    const std::vector<std::string> soles = {"left_sole", "right_sole"};
    RigidContactPlant plant(model_, robot_, q0, soles);

    Data data(model_);
    forwardKinematics(model_, data, q0);
    std::vector<EstimatorContact> contacts;
    for (const auto& name : soles) {
      EstimatorContact c;
      c.frame = model_.frameIndex(robot_.surfaces[robot_.surfaceIndex(name)].frame);
      c.ratio = Eigen::Vector3d::Constant(0.5);
      c.desired_position = framePose(model_, data, c.frame).translation;
      contacts.push_back(c);
    }

    JointHoldParams hold;
    hold.support_surfaces = soles;
    JointHoldController controller(model_, robot_, hold);
    FloatingBaseEstimatorParams params;
    params.yaw_source = yaw_source;
    FloatingBaseEstimator estimator(model_, model_.frameIndex(robot_.imu.frame), params);
    RobotMeasurements m(model_.jointCount(), static_cast<int>(robot_.force_sensors.size()));
    ControllerOutput out(model_.jointCount());
    plant.measure(m);
    controller.start(m);
    estimator.reset(m, contacts, kStartYaw);

    EstimationErrors e;
    const int nj = model_.jointCount();
    for (int i = 1; i * kDt <= seconds + 1e-9; ++i) {
      const double t = i * kDt;
      controller.update(m, out);
      const Eigen::Vector3d push(80.0 * std::sin(2.0 * M_PI * 0.7 * t),
                                 60.0 * std::sin(2.0 * M_PI * 1.1 * t), 0.0);
      plant.step(out.joint_torques, kDt, push);
      plant.measure(m);
      estimator.update(m, contacts, kStartYaw, kDt);

      const Eigen::VectorXd& q = plant.configuration();
      const Eigen::VectorXd& v = plant.velocity();
      const Eigen::VectorXd& q_hat = estimator.configuration();
      const Eigen::VectorXd& v_hat = estimator.velocity();
      const Eigen::Matrix3d R = rotationOf(q), R_hat = rotationOf(q_hat);
      e.true_motion = std::max(e.true_motion, (q.head<3>() - q0.head<3>()).norm());
      e.true_yaw_change = std::max(e.true_yaw_change, std::abs(yawOf(R) - kStartYaw));
      if (t < settle) continue;
      const double cos_tilt = std::clamp(R.row(2).dot(R_hat.row(2)), -1.0, 1.0);
      e.tilt = std::max(e.tilt, std::acos(cos_tilt));
      e.yaw = std::max(e.yaw, std::abs(yawOf(R_hat) - yawOf(R)));
      e.position = std::max(e.position, (q_hat.head<3>() - q.head<3>()).norm());
      e.linear_velocity = std::max(e.linear_velocity, (v_hat.head<3>() - v.head<3>()).norm());
      e.angular_velocity =
          std::max(e.angular_velocity, (v_hat.segment<3>(3) - v.segment<3>(3)).norm());
      e.body_angular_velocity = std::max(
          e.body_angular_velocity,
          (R_hat.transpose() * v_hat.segment<3>(3) - R.transpose() * v.segment<3>(3)).norm());
      e.joints = std::max({e.joints, (q_hat.tail(nj) - q.tail(nj)).cwiseAbs().maxCoeff(),
                           (v_hat.tail(nj) - v.tail(nj)).cwiseAbs().maxCoeff()});
    }
    return e;
  }

  RobotConfig robot_;
  Model model_;
};

TEST_F(EstimatorOnRigidPlant, IsExactAtRestOnATiltedStance) {
  // At rest the accelerometer reads the vertical: tilt exact, eq. 13 puts the base where it is.
  const EstimationErrors e = run(YawSource::kPlan, 0.0, 0.0);
  EXPECT_EQ(e.true_motion, 0.0);
  const EstimationErrors first = run(YawSource::kPlan, kDt, 0.0);
  EXPECT_LT(first.tilt, 1e-6);
  EXPECT_LT(first.position, 1e-6);
  EXPECT_LT(first.linear_velocity, 1e-3);
}

TEST_F(EstimatorOnRigidPlant, TracksTheSwayingBaseFromEncodersImuAndSoles) {
  const EstimationErrors e = run(YawSource::kPlan, 4.0, 0.5);
  ASSERT_GT(e.true_motion, 0.01) << "the push must move the base";
  EXPECT_LT(e.tilt, 2e-3);  // rad
  // m: eq. 13 with the estimated tilt and the plan's yaw, off by what the base turned (1.6e-2 rad
  // here) times the soles' lever arm
  EXPECT_LT(e.position, 5e-3);
  EXPECT_LT(e.linear_velocity, 1e-2);          // m/s
  EXPECT_LT(e.body_angular_velocity, 1e-9);    // the gyro, rotated by the encoders' kinematics
  EXPECT_LT(e.joints, 1e-12);                  // encoders passed through
  EXPECT_LT(e.yaw, e.true_yaw_change + 1e-9);  // the plan's yaw: off by what the base turned
}

TEST_F(EstimatorOnRigidPlant, GyroYawFollowsTheTrueYaw) {
  const EstimationErrors e = run(YawSource::kGyro, 4.0, 0.0);
  ASSERT_GT(e.true_yaw_change, 0.01) << "the push must turn the base";
  EXPECT_LT(e.yaw, 1e-3);  // rad, 4 s of integration
  EXPECT_LT(e.tilt, 2e-3);
  EXPECT_LT(e.position, 1.5e-3);
  EXPECT_LT(e.linear_velocity, 2e-3);
  EXPECT_LT(e.angular_velocity, 3e-3);
}

/// The estimated base yaw after 2 s of the IMU (the base) turning at 0.5 rad/s about the
/// vertical, with the plan asking for a constant 0.3 rad.
double yawAfterTurning(YawSource source) {
  const Model model =
      buildModelFromUrdf(std::string(MCID_SOURCE_ROOT) + "/data/robots/talos/talos_wbc.urdf");
  FloatingBaseEstimatorParams params;
  params.yaw_source = source;
  FloatingBaseEstimator estimator(model, model.frameIndex("base_link"), params);
  RobotMeasurements m(model.jointCount(), 0);
  m.imu.linear_acceleration = Eigen::Vector3d(0, 0, 9.81);
  estimator.reset(m, {}, 0.3);
  m.imu.angular_velocity = Eigen::Vector3d(0, 0, 0.5);
  for (int k = 0; k < 2000; ++k) estimator.update(m, {}, 0.3, 1e-3);
  return yawOf(estimator.baseRotation());
}

TEST(FloatingBaseEstimator, YawIsThePlansOrTheGyrosIntegral) {
  EXPECT_NEAR(yawAfterTurning(YawSource::kPlan), 0.3, 1e-12);
  EXPECT_NEAR(yawAfterTurning(YawSource::kGyro), 0.3 + 1.0, 1e-9);
}

}  // namespace
}  // namespace mcid::test
