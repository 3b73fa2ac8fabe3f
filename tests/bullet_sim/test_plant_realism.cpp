// Plant realism (issue 13): encoder counts and the velocity a joint driver makes of them,
// actuation latency, per-sensor F/T noise, and the model error between plant and controller.
#include <cmath>

#include "eigen_compare.hpp"
#include "talos_rig.hpp"
#include <gtest/gtest.h>

#include "mcid/bullet_sim/model_error.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/com.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"

namespace mcid::test {
namespace {

const Eigen::Vector3d kNoGravity = Eigen::Vector3d::Zero();

RobotMeasurements measure(TalosRig& rig) {
  RobotMeasurements m(rig.model.jointCount(),
                      static_cast<int>(rig.scenario.robot.force_sensors.size()));
  rig.plant->measure(m);
  return m;
}

TEST(PlantRealism, EncodersReadWholeCountsAndDifferenceThemLikeAJointDriver) {
  const double resolution = 2.0 * M_PI / (1 << 19), cutoff = 100.0;
  // Weightless, base welded, the left hip roll swinging under the hold controller.
  TalosRig rig(
      [&](Scenario& s, PlantOptions&) {
        s.plant.fixed_base = true;
        s.initial_state.base_height = 3.0;
        s.controller.hold.gravity_compensation = false;
        s.controller.hold.posture = {{"leg_left_2_joint", -0.5}};
        s.sensor_noise.encoder_resolution = resolution;
        s.joint_velocity = {true, cutoff};
      },
      kNoGravity);
  ClosedLoop& loop = rig.holdLoop(0.5);
  const int hip = rig.model.jointIndex("leg_left_2_joint");
  const double dt = rig.plant->timeStep(), alpha = dt / (dt + 1.0 / (2.0 * M_PI * cutoff));
  // The oracle: v_k = v_{k-1} + α ((p_k − p_{k-1}) / dt − v_{k-1}) on the counts themselves.
  RobotMeasurements previous = measure(rig);
  double expected_velocity = previous.joint_velocity[hip], max_speed = 0.0, max_lag_error = 0.0;
  int ticks = 0;
  while (loop.tick()) {
    const RobotMeasurements m = measure(rig);
    const double true_q = rig.plant->state().q[7 + hip], true_v = rig.plant->state().v[6 + hip];
    // Whole counts, at most half a count from the truth.
    EXPECT_NEAR(m.joint_position[hip] / resolution, std::round(m.joint_position[hip] / resolution),
                1e-6);
    EXPECT_LE(std::abs(m.joint_position[hip] - true_q), 0.5 * resolution + 1e-12);
    expected_velocity +=
        alpha * ((m.joint_position[hip] - previous.joint_position[hip]) / dt - expected_velocity);
    EXPECT_NEAR(m.joint_velocity[hip], expected_velocity, 1e-9) << "tick " << ticks;
    max_speed = std::max(max_speed, std::abs(true_v));
    max_lag_error = std::max(max_lag_error, std::abs(m.joint_velocity[hip] - true_v));
    previous = m;
    ++ticks;
  }
  EXPECT_GT(ticks, 400);
  EXPECT_GT(max_speed, 0.5);  // it did swing
  // The filter lags 1/(2π·100 Hz) = 1.6 ms behind a swing that changes over ~0.1 s: a few %.
  EXPECT_LT(max_lag_error, 0.1 * max_speed);
  EXPECT_GT(max_lag_error, 0.0);
}

TEST(PlantRealism, AtRestTheEncoderVelocityIsExactlyZero) {
  TalosRig rig(
      [](Scenario& s, PlantOptions&) {
        s.plant.fixed_base = true;
        s.sensor_noise.encoder_resolution = 1e-5;
        s.joint_velocity = {true, 100.0};
      },
      kNoGravity);
  for (int k = 0; k < 50; ++k) rig.plant->step();
  EXPECT_EQ(measure(rig).joint_velocity.cwiseAbs().maxCoeff(), 0.0);
}

TEST(PlantRealism, ACommandActsAfterTheActuationLatency) {
  for (const int latency : {0, 1, 2}) {
    TalosRig rig(
        [&](Scenario& s, PlantOptions&) {
          s.plant.fixed_base = true;
          s.plant.actuation_latency_ticks = latency;
        },
        kNoGravity);
    ASSERT_EQ(plantOptionsFor(rig.scenario).actuation_latency_steps, latency);
    const int nj = rig.model.jointCount();
    // Command k is 0.1 k N·m on every joint (within every effort limit); the first also stands
    // for those before it.
    std::vector<double> applied;
    for (int k = 1; k <= 6; ++k) {
      rig.plant->setJointTorques(Eigen::VectorXd::Constant(nj, 0.1 * k));
      EXPECT_DOUBLE_EQ(rig.plant->state().joint_torque[0], 0.1 * std::max(1, k - latency));
      rig.plant->step();
      applied.push_back(rig.plant->state().joint_torque[nj - 1]);
    }
    for (int k = 1; k <= 6; ++k)
      EXPECT_DOUBLE_EQ(applied[static_cast<std::size_t>(k - 1)], 0.1 * std::max(1, k - latency))
          << "latency " << latency << ", step " << k;
  }
}

TEST(PlantRealism, LatencyIsCountedInControlTicks) {
  TalosRig rig([](Scenario& s, PlantOptions&) {
    s.plant_hz = 2000.0;
    s.control_hz = 500.0;
    s.plant.actuation_latency_ticks = 2;
  });
  EXPECT_EQ(plantOptionsFor(rig.scenario).actuation_latency_steps, 8);  // 2 ticks × 4 steps
}

TEST(PlantRealism, EachForceSensorHasItsOwnNoise) {
  TalosRig rig(
      [](Scenario& s, PlantOptions&) {
        s.plant.fixed_base = true;
        s.sensor_noise.force_torque = {2.0, 0.0, 0.0, 0.0};
        s.sensor_noise.force_torque_overrides = {{"left_wrist_ft", {0.2, 0.0, 0.0, 0.5}}};
      },
      kNoGravity);
  const int ankle = 0, wrist = 2;  // talos.yaml order: ankles, then wrists
  ASSERT_EQ(rig.scenario.robot.force_sensors[wrist].name, "left_wrist_ft");
  double ankle2 = 0.0, wrist2 = 0.0;
  Eigen::Vector3d wrist_torque_mean = Eigen::Vector3d::Zero();
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const RobotMeasurements m = measure(rig);  // weightless, at rest: the true wrench is 0
    ankle2 += m.wrenches[ankle].force.squaredNorm() / 3.0;
    wrist2 += m.wrenches[wrist].force.squaredNorm() / 3.0;
    wrist_torque_mean += m.wrenches[wrist].torque / n;
  }
  EXPECT_NEAR(std::sqrt(ankle2 / n), 2.0, 0.1);
  EXPECT_NEAR(std::sqrt(wrist2 / n), 0.2, 0.01);
  // The torque bias: fixed for the run, within ±0.5 N·m, not all zero.
  EXPECT_LE(wrist_torque_mean.cwiseAbs().maxCoeff(), 0.5);
  EXPECT_GT(wrist_torque_mean.cwiseAbs().maxCoeff(), 0.01);
}

TEST(PlantRealism, ModelErrorIsSeededBoundedAndLeavesTheKinematicsAlone) {
  TalosRig rig;
  const Model& nominal = rig.model;
  const ModelErrorConfig error{0.05, 0.05, 0.10};
  const Model a = perturbedModel(nominal, error, 7), b = perturbedModel(nominal, error, 7),
              c = perturbedModel(nominal, error, 8);
  EXPECT_NE(a.totalMass(), nominal.totalMass());
  EXPECT_EQ(a.totalMass(), b.totalMass());
  EXPECT_NE(a.totalMass(), c.totalMass());
  for (BodyIndex i = 0; i < nominal.bodyCount(); ++i) {
    const SpatialInertia &n = nominal.body(i).inertia, &p = a.body(i).inertia;
    EXPECT_LE(std::abs(p.mass / n.mass - 1.0), 0.05 + 1e-12) << nominal.body(i).name;
    const double gyration = std::sqrt(n.inertia.trace() / (2.0 * n.mass));
    EXPECT_LE((p.com - n.com).cwiseAbs().maxCoeff(), 0.05 * gyration + 1e-12);
    const double factor = p.inertia.trace() / n.inertia.trace();
    EXPECT_TRUE(nearAbs(p.inertia, factor * n.inertia, 1e-12));  // the same principal axes
    EXPECT_LE(std::abs(factor - 1.0), 0.10 + 1e-12);
  }
  // Same kinematics (frames, joints), different dynamics, still a valid mass matrix.
  const Eigen::VectorXd q = rig.plant->state().q;
  Data dn(nominal), dp(a);
  forwardKinematics(nominal, dn, q);
  forwardKinematics(a, dp, q);
  const FrameIndex sole = nominal.frameIndex("left_sole_link");
  EXPECT_TRUE(
      nearAbs(framePose(nominal, dn, sole).translation, framePose(a, dp, sole).translation, 1e-15));
  computeMassMatrix(nominal, dn);
  computeMassMatrix(a, dp);
  EXPECT_GT((dn.M - dp.M).norm(), 1e-3);
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(dp.M).info(), Eigen::Success);
  // Zero error: the same model; an error of 100 % is refused.
  EXPECT_EQ(perturbedModel(nominal, {}, 7).totalMass(), nominal.totalMass());
  EXPECT_THROW(perturbedModel(nominal, {1.0, 0.0, 0.0}, 7), InputError);
}

TEST(PlantRealism, ThePlantWeighsWhatItsPerturbedModelWeighs) {
  // The F/T sensors of a plant built on the perturbed model feel its weight, not the URDF's.
  TalosRig nominal;
  const Model heavy = perturbedModel(nominal.model, {0.05, 0.0, 0.0}, 3);
  auto standing_weight = [&](const Model& model) {  // mean ankle force over the last 0.5 s of 2 s
    const Scenario& s = nominal.scenario;
    Plant plant(model, s.robot, s.plant, buildWorld(s.world, 1), plantOptionsFor(s));
    plant.reset(initialConfiguration(model, s.robot, s.initial_state));
    JointHoldController hold(model, s.robot, s.controller.hold);
    ClosedLoopOptions o;
    o.duration = 2.0;
    ClosedLoop loop(plant, hold, o);
    loop.start();
    double sum = 0.0;
    int n = 0;
    while (loop.tick()) {
      if (plant.state().time < 1.5) continue;
      RobotMeasurements m(model.jointCount(), 4);
      plant.measure(m);
      sum += m.wrenches[0].force.norm() + m.wrenches[1].force.norm();
      ++n;
    }
    return sum / n;
  };
  const double g = 9.81;  // standing still, the ankles carry the whole weight
  const double difference = std::abs(heavy.totalMass() - nominal.model.totalMass()) * g;
  ASSERT_GT(difference, 0.2);
  EXPECT_NEAR(standing_weight(heavy), heavy.totalMass() * g, 0.1 * difference);
  EXPECT_NEAR(standing_weight(nominal.model), nominal.model.totalMass() * g, 0.1 * difference);
}

}  // namespace
}  // namespace mcid::test
