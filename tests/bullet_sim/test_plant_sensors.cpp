// The plant's sensors on TALOS standing with the hold controller: F/T forces sum to the weight,
// the F/T torques match the contact wrench, the IMU reads gravity and no rotation, seeded noise.
#include <cmath>

#include "eigen_compare.hpp"
#include "talos_rig.hpp"
#include <gtest/gtest.h>

#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"

namespace mcid::test {
namespace {

/// Averages over the last `window` s of a `duration` s stand: the world-frame sum of the ankle
/// F/T forces, and the largest gap between each ankle F/T torque and the true contact wrench
/// moved to the sensor.
struct StandFigures {
  Eigen::Vector3d ankle_force_sum = Eigen::Vector3d::Zero();
  double max_torque_gap = 0.0;
  Eigen::Vector3d accelerometer_world = Eigen::Vector3d::Zero();
  double max_gyro = 0.0;
  double max_orientation_error = 0.0;
};

StandFigures stand(TalosRig& rig, double duration, double window) {
  ClosedLoop& loop = rig.holdLoop(duration);
  Data data(rig.model);
  const RobotConfig& robot = rig.scenario.robot;
  StandFigures f;
  int samples = 0;
  while (loop.tick()) {
    if (rig.plant->state().time < duration - window) continue;
    // The tick measured at the start of the period and stepped since: measure again now.
    RobotMeasurements m(rig.model.jointCount(), static_cast<int>(robot.force_sensors.size()));
    rig.plant->measure(m);
    forwardKinematics(rig.model, data, rig.plant->state().q);
    for (std::size_t s = 0; s < 2; ++s) {  // the ankle sensors
      const Transform X_WS =
          framePose(rig.model, data, rig.model.frameIndex(robot.force_sensors[s].frame));
      f.ankle_force_sum += X_WS.rotation * m.wrenches[s].force;
      const int surface = robot.surfaceIndex(robot.force_sensors[s].surface);
      const Vector6d& W = rig.plant->state().surface_wrench[static_cast<std::size_t>(surface)];
      const Transform X_WF =
          framePose(rig.model, data, rig.model.frameIndex(robot.surfaces[surface].frame));
      // The contact wrench about the surface origin, moved to the sensor origin, in the sensor
      // frame.
      const Eigen::Vector3d n_S =
          X_WS.rotation.transpose() *
          (W.tail<3>() + (X_WF.translation - X_WS.translation).cross(W.head<3>()));
      f.max_torque_gap =
          std::max(f.max_torque_gap, (m.wrenches[s].torque - n_S).cwiseAbs().maxCoeff());
    }
    const Transform X_WI = framePose(rig.model, data, rig.model.frameIndex(robot.imu.frame));
    f.accelerometer_world += X_WI.rotation * m.imu.linear_acceleration;
    f.max_gyro = std::max(f.max_gyro, m.imu.angular_velocity.cwiseAbs().maxCoeff());
    f.max_orientation_error =
        std::max(f.max_orientation_error,
                 m.imu.orientation.angularDistance(Eigen::Quaterniond(X_WI.rotation)));
    ++samples;
  }
  EXPECT_FALSE(loop.summary().fell) << loop.summary().fall_reason;
  f.ankle_force_sum /= samples;
  f.accelerometer_world /= samples;
  return f;
}

TEST(PlantSensors, StandingAnkleForcesSumToTheWeight) {
  TalosRig rig;
  const StandFigures f = stand(rig, 1.5, 0.5);
  const double weight = rig.model.totalMass() * 9.81;
  RecordProperty("ankle_fz_sum_over_weight",
                 ::testing::PrintToString(f.ankle_force_sum.z() / weight));
  RecordProperty("max_torque_gap_Nm", ::testing::PrintToString(f.max_torque_gap));
  EXPECT_NEAR(f.ankle_force_sum.z(), weight, 0.01 * weight);  // the 1 %
  EXPECT_LT(std::hypot(f.ankle_force_sum.x(), f.ankle_force_sum.y()), 0.01 * weight);
  EXPECT_LT(f.max_torque_gap, 0.5);  // N·m: standing still, reading = contact wrench at the sensor
}

TEST(PlantSensors, RawReadingsCarryTheFeetWeight) {
  TalosRig rig([](Scenario& s, PlantOptions&) { s.ft_weight_compensation = false; });
  const StandFigures f = stand(rig, 1.5, 0.5);
  double feet = 0.0;
  for (const auto& sensor : rig.scenario.robot.force_sensors)
    if (sensor.surface.find("sole") != std::string::npos)
      feet += rig.model.body(rig.model.frame(rig.model.frameIndex(sensor.frame)).body).inertia.mass;
  const double expected = (rig.model.totalMass() - feet) * 9.81;
  EXPECT_NEAR(f.ankle_force_sum.z(), expected, 0.01 * expected);
}

TEST(PlantSensors, ImuReadsGravityAndNoRotationStanding) {
  TalosRig rig;
  const StandFigures f = stand(rig, 1.0, 0.5);
  RecordProperty("accelerometer_world",
                 ::testing::PrintToString(f.accelerometer_world.transpose()));
  RecordProperty("max_gyro", ::testing::PrintToString(f.max_gyro));
  EXPECT_TRUE(nearAbs(f.accelerometer_world, Eigen::Vector3d(0, 0, 9.81), 0.02));  // m/s²
  EXPECT_LT(f.max_gyro, 0.02);                                                     // rad/s
  EXPECT_LT(f.max_orientation_error, 1e-12);  // no noise configured
}

RobotMeasurements measureOnce(TalosRig& rig) {
  RobotMeasurements m(rig.model.jointCount(),
                      static_cast<int>(rig.scenario.robot.force_sensors.size()));
  rig.plant->measure(m);
  return m;
}

TEST(PlantSensors, NoiseIsSeededAndHasTheConfiguredSpread) {
  auto noisy = [](std::uint64_t seed) {
    return [seed](Scenario& s, PlantOptions&) {
      s.seed = seed;
      s.sensor_noise.joint_position_std = 1e-3;
      s.sensor_noise.gyro_std = 2e-3;
      s.sensor_noise.force_torque.force_std = 1.0;
    };
  };
  TalosRig a(noisy(3)), b(noisy(3)), c(noisy(4));
  double sum2 = 0.0;
  int n = 0;
  bool differs = false;
  for (int k = 0; k < 200; ++k) {  // the encoders are read once per plant step
    a.plant->step(), b.plant->step(), c.plant->step();
    const RobotMeasurements ma = measureOnce(a), mb = measureOnce(b), mc = measureOnce(c);
    EXPECT_EQ(ma.joint_position, mb.joint_position);
    EXPECT_EQ(ma.wrenches[0].force, mb.wrenches[0].force);
    differs = differs || ma.joint_position != mc.joint_position;
    const Eigen::VectorXd truth = a.plant->state().q.tail(a.model.jointCount());
    sum2 += (ma.joint_position - truth).squaredNorm();
    n += static_cast<int>(truth.size());
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(std::sqrt(sum2 / n), 1e-3, 0.05e-3);  // 6000 draws: within 5 %
}

}  // namespace
}  // namespace mcid::test
