// The tilt observer converges to the true vertical from a wrong initial guess while the IMU
// rotates and accelerates, and is exact at rest; tilt + yaw recompose the rotation.
#include <cmath>

#include "eigen_compare.hpp"
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "mcid/control/tilt_observer.hpp"

namespace mcid::test {

TEST(TiltObserver, ConvergesWhileTheImuSwaysAndAccelerates) {
  // Ground truth: the IMU sways (roll/pitch/yaw oscillations) and translates; its velocity in
  // its own frame is the "kinematic" measurement.
  TiltObserver obs;
  obs.reset(Eigen::Vector3d(0.3, -0.3, 1.0));  // ~23° off
  const double dt = 1e-3, g = 9.81;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  double worst_late = 0.0, first = -1.0;
  for (int i = 0; i < 6000; ++i) {
    const double t = i * dt;
    const Eigen::Vector3d w(0.4 * std::cos(1.3 * t), -0.3 * std::sin(0.9 * t), 0.2);  // IMU frame
    const Eigen::Vector3d v_world(0.1 * std::sin(2 * t), 0.05 * std::cos(t),
                                  0.02 * std::sin(3 * t));
    const Eigen::Vector3d a_world(0.2 * std::cos(2 * t), -0.05 * std::sin(t),
                                  0.06 * std::cos(3 * t));
    const Eigen::Vector3d a_m = R.transpose() * (a_world + Eigen::Vector3d(0, 0, g));
    obs.update(w, a_m, R.transpose() * v_world, dt);
    R = R * Eigen::AngleAxisd(w.norm() * dt, w.normalized()).toRotationMatrix();
    const double err = std::acos(std::clamp(obs.tilt().dot(R.transpose().col(2)), -1.0, 1.0));
    if (i == 0) first = err;
    if (t > 3.0) worst_late = std::max(worst_late, err);
  }
  EXPECT_GT(first, 0.3);
  EXPECT_LT(worst_late, 2e-3);  // rad, after 3 s
  EXPECT_NEAR(obs.tilt().norm(), 1.0, 1e-12);
}

TEST(TiltObserver, RestsOnTheTrueVertical) {
  TiltObserver obs;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  const Eigen::Vector3d truth = R.transpose().col(2);
  obs.reset(truth);
  for (int i = 0; i < 1000; ++i)
    obs.update(Eigen::Vector3d::Zero(), R.transpose() * Eigen::Vector3d(0, 0, 9.81),
               Eigen::Vector3d::Zero(), 1e-3);
  EXPECT_TRUE(nearAbs(obs.tilt(), truth, 1e-12));
}

TEST(RotationFromTiltAndYaw, RecomposesZyxRotations) {
  for (double roll : {-0.4, 0.0, 0.2})
    for (double pitch : {-0.3, 0.1})
      for (double yaw : {-2.0, 0.0, 1.0}) {
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
        EXPECT_TRUE(nearAbs(rotationFromTiltAndYaw(R.transpose().col(2), yawOf(R)), R, 1e-12));
      }
}

}  // namespace mcid::test
