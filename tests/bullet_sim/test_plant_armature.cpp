// The plant's reflected rotor inertia (Joint::armature, carried by the joint rows) against MuJoCo
// 2.2.2's `armature` (M + diag(Ia)): JVRC-1 welded at the base, friction off, every joint given a
// seeded armature, swinging freely under gravity from a bent posture; the joint trajectories of
// the plant and of MuJoCo (RK4 at the plant's 1 ms) agree within 1 cm·rad where the rotors
// change the swing by radians.
#include <algorithm>
#include <cmath>

#include "cli_runner.hpp"
#include "model_test_utils.hpp"
#include "mujoco_oracle.hpp"
#include <gtest/gtest.h>

#include "mcid/bullet_sim/plant.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

constexpr double kDuration = 0.3;  // s, 300 plant steps
constexpr int kSteps = 300;

struct Swing {
  Eigen::MatrixXd plant, mujoco;  // joints x steps
};

/// Both simulators from the same state: joints at the middle of their range plus a seeded
/// offset (away from every limit over the swing), at rest, zero torque.
Swing swing(const Model& model, const RobotConfig& robot) {
  PlantConfig config;
  config.friction_enabled = false;
  config.fixed_base = true;
  Plant plant(model, robot, config, WorldGeometry{});  // no floor: no contact
  MujocoOracle oracle(robot.urdf_path, model);
  SeededRng rng(3);
  Eigen::VectorXd q(model.jointCount());
  for (JointIndex j = 0; j < model.jointCount(); ++j) {
    const Joint& joint = model.joint(j);
    q[j] = 0.5 * (joint.lower + joint.upper) + 0.15 * (joint.upper - joint.lower) * rng.uniform();
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  plant.reset(q, zero);
  oracle.setState(q, zero);
  Swing s{Eigen::MatrixXd(model.jointCount(), kSteps), Eigen::MatrixXd(model.jointCount(), kSteps)};
  for (int k = 0; k < kSteps; ++k) {
    plant.setJointTorques(Eigen::VectorXd::Zero(model.jointCount()));
    plant.step();
    oracle.integrate(zero, plant.timeStep(), 1);
    s.plant.col(k) = plant.state().q;
    s.mujoco.col(k) = oracle.jointPositions();
  }
  return s;
}

TEST(PlantArmature, JvrcSwingsAsMujocoWithTheSameArmature) {
  const RobotConfig robot = config::loadRobotConfig(sourceRoot() + "/config/robots/jvrc1.yaml");
  const Model bare = buildModelFromUrdf(robot.urdf_path, {false, Eigen::Vector3d(0, 0, -9.81)});
  SeededRng rng(7);
  Eigen::VectorXd armature(bare.jointCount());
  for (int j = 0; j < armature.size(); ++j) armature[j] = rng.uniform(0.05, 0.2);
  const Model rotors = bare.withArmature(armature);
  const Swing without = swing(bare, robot), with = swing(rotors, robot);
  auto maxAbs = [](const Eigen::MatrixXd& d) { return d.cwiseAbs().maxCoeff(); };
  const double error_without = maxAbs(without.plant - without.mujoco);
  const double error_with = maxAbs(with.plant - with.mujoco);
  const double effect = maxAbs(with.mujoco - without.mujoco);
  RecordProperty("max_error_no_armature_rad", ::testing::PrintToString(error_without));
  RecordProperty("max_error_armature_rad", ::testing::PrintToString(error_with));
  RecordProperty("armature_effect_rad", ::testing::PrintToString(effect));
  std::printf("over %.1f s: plant vs MuJoCo %.3g rad (no armature %.3g), armature's effect %.3g\n",
              kDuration, error_with, error_without, effect);
  // Measured: 4.6 mrad with the rotors; without them the light distal joints (~1e-3 kg·m²) whip
  // round and the two integrators (Bullet's semi-implicit Euler, MuJoCo's RK4) part by 0.9 rad.
  // The rotors change the swing by 2.3 rad.
  EXPECT_GT(effect, 1.0);
  EXPECT_LT(error_with, 0.01);
  EXPECT_LT(error_with, 0.005 * effect);
}

}  // namespace
}  // namespace mcid::test
