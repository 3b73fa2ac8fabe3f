// The floating-base estimator's start-up IMU calibration (docs/bullet_sim.md, "What realistic
// sensing does to the shipped scenarios"): standing still in the planned stance, the leg
// kinematics say what the accelerometer should read; the mean difference is its bias, the gyro's
// mean its bias. Without it the tilt observer leans by |b_xy| / g.
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "mcid/control/floating_base_estimator.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

constexpr double kGravity = 9.81;

struct StandingStill {
  Model model =
      buildModelFromUrdf(std::string(MCID_SOURCE_ROOT) + "/data/robots/talos/talos_wbc.urdf");
  FrameIndex imu = model.frameIndex("base_link");
  std::vector<EstimatorContact> contacts;
  Eigen::Matrix3d R_WB_true;  ///< the base's true orientation, set by the planned sole's
  RobotMeasurements m{model.jointCount(), 0};

  /// The left sole carries the weight at a planned orientation 0.03 rad about x and 0.02 about y
  /// (a slope): the true base orientation is R_Wl R_Blᵀ, and an ideal accelerometer at the base
  /// reads R_WBᵀ g e_z.
  StandingStill(const Eigen::Vector3d& accelerometer_bias, const Eigen::Vector3d& gyro_bias) {
    EstimatorContact c;
    c.frame = model.frameIndex("left_sole_link");
    c.ratio = Eigen::Vector3d::Ones();
    c.desired_rotation = (Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitX()) *
                          Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitY()))
                             .toRotationMatrix();
    contacts.push_back(c);
    Data data(model);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
    q[6] = 1.0;
    forwardKinematics(model, data, q);
    R_WB_true = c.desired_rotation * framePose(model, data, c.frame).rotation.transpose();
    m.imu.linear_acceleration =
        R_WB_true.transpose() * Eigen::Vector3d(0, 0, kGravity) + accelerometer_bias;
    m.imu.angular_velocity = gyro_bias;
  }

  /// The estimated base orientation after `seconds` at 1 kHz.
  Eigen::Matrix3d estimate(FloatingBaseEstimator& estimator, double seconds) {
    estimator.reset(m, contacts, 0.0);
    for (int k = 0; k < static_cast<int>(std::lround(seconds * 1000)); ++k)
      estimator.update(m, contacts, 0.0, 1e-3);
    return estimator.baseRotation();
  }
};

/// The angle between the estimated and the true vertical (rad).
double tiltError(const Eigen::Matrix3d& R_est, const Eigen::Matrix3d& R_true) {
  const Eigen::Vector3d z_est = R_est.transpose().col(2), z_true = R_true.transpose().col(2);
  return std::acos(std::min(1.0, z_est.dot(z_true)));
}

TEST(ImuCalibration, RemovesTheAccelerometerAndGyroBiasesMeasuredStandingStill) {
  const Eigen::Vector3d b_a(0.049, -0.03, 0.02), b_g(7e-4, -5e-4, 3e-4);
  StandingStill rig(b_a, b_g);
  FloatingBaseEstimatorParams params;
  params.accelerometer_calibration_time = 0.5;
  params.tilt.gravity = kGravity;
  FloatingBaseEstimator estimator(rig.model, rig.imu, params);
  const Eigen::Matrix3d R = rig.estimate(estimator, 3.0);
  EXPECT_LT((estimator.accelerometerBias() - b_a).norm(), 1e-9);
  EXPECT_LT((estimator.gyroBias() - b_g).norm(), 1e-12);
  EXPECT_LT(tiltError(R, rig.R_WB_true), 1e-4);  // 0.1 mrad; the slope itself is ~36 mrad
}

TEST(ImuCalibration, WithoutItTheTiltLeansByTheBiasOverGravity) {
  const Eigen::Vector3d b_a(0.049, -0.03, 0.0);
  StandingStill rig(b_a, Eigen::Vector3d::Zero());
  FloatingBaseEstimatorParams params;
  params.accelerometer_calibration_time = 0.0;
  params.tilt.gravity = kGravity;
  FloatingBaseEstimator estimator(rig.model, rig.imu, params);
  const Eigen::Matrix3d R = rig.estimate(estimator, 3.0);
  EXPECT_TRUE(estimator.accelerometerBias().isZero());
  // The reading's direction is off the truth's by ~|b_xy| / g = 5.9 mrad: the observer believes it.
  EXPECT_NEAR(tiltError(R, rig.R_WB_true), b_a.head<2>().norm() / kGravity, 0.5e-3);
}

TEST(ImuCalibration, OnlyWhileAContactCarriesWeightAndOnlyForItsWindow) {
  StandingStill rig(Eigen::Vector3d(0.04, 0, 0), Eigen::Vector3d(1e-3, 0, 0));
  FloatingBaseEstimatorParams params;
  params.accelerometer_calibration_time = 0.5;
  params.tilt.gravity = kGravity;
  FloatingBaseEstimator estimator(rig.model, rig.imu, params);
  // No weight-bearing contact: nothing to calibrate against.
  std::vector<EstimatorContact> none = rig.contacts;
  none[0].ratio.setZero();
  estimator.reset(rig.m, none, 0.0);
  for (int k = 0; k < 100; ++k) estimator.update(rig.m, none, 0.0, 1e-3);
  EXPECT_TRUE(estimator.accelerometerBias().isZero());
  EXPECT_TRUE(estimator.gyroBias().isZero());
  // After the window, a changed reading (the robot moving) no longer moves the estimate.
  rig.estimate(estimator, 1.0);
  const Eigen::Vector3d calibrated = estimator.accelerometerBias();
  rig.m.imu.linear_acceleration += Eigen::Vector3d(0.5, 0.0, 0.0);
  for (int k = 0; k < 100; ++k) estimator.update(rig.m, rig.contacts, 0.0, 1e-3);
  EXPECT_EQ(estimator.accelerometerBias(), calibrated);
}

}  // namespace
}  // namespace mcid::test
