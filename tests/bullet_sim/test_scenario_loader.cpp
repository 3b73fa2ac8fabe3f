// Scenario and plant configuration files: the shipped ones load with the documented values; bad
// files fail with the file and key path of the culprit.
#include <cmath>
#include <filesystem>

#include "cli_runner.hpp"
#include <gtest/gtest.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/plant_config_loader.hpp"
#include "mcid/config/scenario_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/robot_model.hpp"

namespace mcid::test {
namespace {

std::string scenarioDir() { return sourceRoot() + "/config/scenarios"; }

/// The ConfigError message of loading `yaml` as a scenario next to the shipped ones.
std::string errorOf(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  const std::string path = writeTempFile("scenario.yaml", yaml);
  try {
    config::loadScenario(path, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string minimal() {
  return "robot: " + config::defaultRobotConfigPath() + "\ncontroller: {type: hold}\n";
}

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scenarioDir())) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(config::loadScenario(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(ScenarioLoader, ScenariosSenseRealisticallyUnlessTheySayIdeal) {
  // The robot configuration's sensors and plant realism (config/robots/talos.yaml).
  const Scenario s = config::loadScenario(scenarioDir() + "/stand_hold.yaml");
  EXPECT_FALSE(s.ideal_sensors);
  EXPECT_NEAR(s.sensor_noise.encoder_resolution, 2.0 * M_PI / (1 << 19), 1e-9);
  EXPECT_TRUE(s.joint_velocity.from_encoders);
  EXPECT_DOUBLE_EQ(s.joint_velocity.cutoff_hz, 100.0);
  EXPECT_DOUBLE_EQ(s.sensor_noise.forceTorqueFor("left_ankle_ft").force_std, 1.2);
  EXPECT_DOUBLE_EQ(s.sensor_noise.forceTorqueFor("right_wrist_ft").force_std, 0.25);
  EXPECT_DOUBLE_EQ(s.sensor_noise.forceTorqueFor("right_wrist_ft").torque_bias, 0.02);
  EXPECT_GT(s.sensor_noise.gyro_std, 0.0);
  EXPECT_GT(s.sensor_noise.accelerometer_bias, 0.0);
  EXPECT_EQ(s.plant.actuation_latency_ticks, 1);
  EXPECT_DOUBLE_EQ(s.plant.model_error.mass, 0.05);
  EXPECT_EQ(plantOptionsFor(s).actuation_latency_steps, 1);

  // --set reaches the robot's values, which the scenario file does not repeat.
  const Scenario o = config::loadScenario(
      scenarioDir() + "/stand_hold.yaml",
      {"sensors.imu.gyro_std=0.01", "sensors.noise_scale=2", "plant.actuation_latency_ticks=2",
       "plant.model_error.mass=0.1", "sensors.force_torque.sensors.left_wrist_ft.force_std=3"});
  EXPECT_DOUBLE_EQ(o.sensor_noise.gyro_std, 0.01);
  EXPECT_DOUBLE_EQ(o.sensor_noise.forceTorqueFor("left_wrist_ft").force_std, 3.0);
  EXPECT_DOUBLE_EQ(plantOptionsFor(o).noise.gyro_std, 0.02);  // scaled
  EXPECT_EQ(o.plant.actuation_latency_ticks, 2);
  EXPECT_DOUBLE_EQ(o.plant.model_error.mass, 0.1);
  EXPECT_DOUBLE_EQ(o.plant.friction.static_torque, 5.0);  // the rest of the robot's plant stays
  EXPECT_NE(
      errorOf(minimal(), {"sensors.imu.gyro_sdt=1"}).find("sensors.imu.gyro_sdt: no such key"),
      std::string::npos);

  // `sensors: ideal`: exact encoders, simulator velocities, no noise, no bias.
  const Scenario ideal =
      config::loadScenario(writeTempFile("ideal.yaml", minimal() + "sensors: ideal\n"));
  EXPECT_TRUE(ideal.ideal_sensors);
  EXPECT_FALSE(ideal.joint_velocity.from_encoders);
  EXPECT_EQ(ideal.sensor_noise.encoder_resolution, 0.0);
  EXPECT_FALSE(ideal.sensor_noise.forceTorqueFor("left_ankle_ft").any());
  EXPECT_EQ(ideal.sensor_noise.gyro_bias, 0.0);
  EXPECT_EQ(ideal.plant.actuation_latency_ticks, 1);  // latency and model error are the plant's

  // A scenario's partial section merges over the robot's.
  const Scenario partial = config::loadScenario(
      writeTempFile("partial.yaml",
                    minimal() + "sensors: {imu: {gyro_std: 0}}\nplant: {model_error: {com: 0}}\n"));
  EXPECT_EQ(partial.sensor_noise.gyro_std, 0.0);
  EXPECT_GT(partial.sensor_noise.accelerometer_std, 0.0);
  EXPECT_EQ(partial.plant.model_error.com, 0.0);
  EXPECT_DOUBLE_EQ(partial.plant.model_error.inertia, 0.1);
}

TEST(ScenarioLoader, StandHoldHasTheDocumentedValues) {
  const Scenario s = config::loadScenario(scenarioDir() + "/stand_hold.yaml");
  EXPECT_EQ(s.name, "stand_hold");
  EXPECT_EQ(s.controller.type, "hold");
  EXPECT_EQ(s.world.kind, WorldKind::kFlat);
  EXPECT_DOUBLE_EQ(s.duration, 10.0);
  EXPECT_DOUBLE_EQ(s.plant_hz, 1000.0);
  EXPECT_DOUBLE_EQ(s.control_hz, 1000.0);
  // The robot's plant section: Table 1 by default, scaled overrides on the weak joints.
  EXPECT_DOUBLE_EQ(s.plant.friction.static_torque, 5.0);
  EXPECT_DOUBLE_EQ(s.plant.friction.viscous, 4.0);
  EXPECT_DOUBLE_EQ(s.plant.frictionFor("head_2_joint").static_torque, 0.4);
  EXPECT_DOUBLE_EQ(s.plant.frictionFor("head_2_joint").breakaway_velocity, 0.05);
  EXPECT_DOUBLE_EQ(s.plant.frictionFor("leg_left_4_joint").static_torque, 5.0);
  ASSERT_EQ(s.plant.surface_compliance.size(), 4u);
  EXPECT_DOUBLE_EQ(s.plant.surface_compliance[0].second.stiffness, 1e5);
}

TEST(ScenarioLoader, WorldFilesAndOverrides) {
  const Scenario s = config::loadScenario(scenarioDir() + "/stand_scaffold.yaml",
                                          {"duration=2.5", "rates.control_hz=500"});
  EXPECT_EQ(s.world.kind, WorldKind::kScaffold);
  EXPECT_DOUBLE_EQ(s.world.scaffold.width, 0.898);  // sized to TALOS (config/worlds/scaffold.yaml)
  EXPECT_DOUBLE_EQ(s.world.obstacle_friction, 0.5);
  EXPECT_DOUBLE_EQ(s.duration, 2.5);
  EXPECT_DOUBLE_EQ(s.control_hz, 500.0);
  const Scenario tiles = config::loadScenario(scenarioDir() + "/stand_uneven.yaml");
  EXPECT_FALSE(tiles.world.uneven.entrance);  // config/worlds/uneven.yaml: the tiles only
}

TEST(ScenarioLoader, CriteriaWithSmallestRequiredMetrics) {
  const Scenario s = config::loadScenario(writeTempFile(
      "scenario.yaml", minimal() +
                           "world: {type: uneven, obstacle_friction: 0.3, uneven: {entrance: "
                           "true, entrance_width: 0.8}}\ncriteria: {metrics: {final_com_error_xy: "
                           "0.05}, min_metrics: {unexpected_contacts: 1}}\n"));
  ASSERT_EQ(s.criteria.metric_minimums.size(), 1u);
  EXPECT_EQ(s.criteria.metric_minimums[0].first, "unexpected_contacts");
  EXPECT_DOUBLE_EQ(s.criteria.metric_minimums[0].second, 1.0);
  EXPECT_DOUBLE_EQ(s.world.obstacle_friction, 0.3);
  EXPECT_TRUE(s.world.uneven.entrance);
  EXPECT_DOUBLE_EQ(s.world.uneven.entrance_width, 0.8);
}

TEST(ScenarioLoader, BadFilesNameTheKeyPath) {
  const std::string base = minimal();
  struct Case {
    std::string yaml;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {base + "duraton: 3\n", "duraton: unknown key"},
      {base + "duration: abc\n", "duration: expected a number, got 'abc'"},
      {base + "duration: -1\n", "duration: expected a positive number"},
      {"robot: nowhere.yaml\ncontroller: {type: hold}\n", "robot: robot configuration not found"},
      {base + "world: {type: moon}\n",
       "world.type: expected one of flat, scaffold, uneven, guardrail, got 'moon'"},
      {base + "world: {type: scaffold, scaffold: {widht: 1}}\n",
       "world.scaffold.widht: unknown key"},
      {base + "world: no_such_world.yaml\n", "world: world file not found"},
      {base + "world: {obstacle_friction: -1}\n",
       "world.obstacle_friction: expected a number >= 0"},
      {base + "world: {type: uneven, uneven: {entrance: maybe}}\n", "world.uneven.entrance"},
      {base + "criteria: {min_metrics: [1]}\n",
       "criteria.min_metrics: expected a map metric name -> smallest required value"},
      {"robot: " + config::defaultRobotConfigPath() + "\ncontroller: {type: wbcc}\n",
       "controller.type: unknown controller type 'wbcc'"},
      {"robot: " + config::defaultRobotConfigPath() + "\ncontroller: {type: hold, kp: 3}\n",
       "controller.kp: unknown key"},
      {"robot: " + config::defaultRobotConfigPath() +
           "\ncontroller: {type: hold, support_surfaces: [left_foot]}\n",
       "controller.support_surfaces[0]: unknown contact surface 'left_foot'"},
      {base + "rates: {plant_hz: 1000, control_hz: 300}\n",
       "rates: plant_hz must be an integer multiple"},
      {base + "disturbances: [{link: base_link, start: 0, duration: 1, force: [1, 2]}]\n",
       "disturbances[0].force: expected 3 numbers, got 2"},
      {base + "disturbances: [{start: 0, duration: 1, force: [1, 2, 3]}]\n",
       "disturbances[0].link: missing required key"},
      {base + "plant: {contact: {left_foot: {stiffness: 1}}}\n",
       "plant.contact.left_foot: unknown contact surface 'left_foot'"},
      {base + "plant: {joint_friction: {default: {static: 1, kinetic: 2}}}\n",
       "plant.joint_friction.default: expected 0 <= kinetic <= static"},
      {base + "sensors: {imu: {gyro_std: -1}}\n", "sensors.imu.gyro_std: expected a number >= 0"},
      {base + "sensors: {noise: {gyro_std: 1}}\n", "sensors.noise: replaced by sensors.encoders"},
      {base + "sensors: perfect\n", "sensors: expected 'ideal' or a map"},
      {base + "sensors: {force_torque: {sensors: {left_knee_ft: {force_std: 1}}}}\n",
       "sensors.force_torque.sensors.left_knee_ft: unknown force sensor 'left_knee_ft'"},
      {base + "sensors: {encoders: {velocity_from: guess}}\n",
       "sensors.encoders.velocity_from: expected 'encoders' or 'simulator'"},
      {base + "plant: {actuation_latency_ticks: -1}\n",
       "plant.actuation_latency_ticks: expected an integer in 0..100"},
      {base + "plant: {model_error: {mass: 1.5}}\n",
       "plant.model_error.mass: expected a relative error below 1"},
      {base + "self_collision_pairs: [[a]]\n", "self_collision_pairs[0]: expected a pair"},
      {base + "seed: 1.5\n", "seed: expected an integer"},
      {base + "initial_state: {surface_poses: [{surface: tail, position: [0, 0, 1]}]}\n",
       "initial_state.surface_poses[0].surface: unknown contact surface 'tail'"},
      {base + "initial_state: {surface_poses: [{surface: left_palm}]}\n",
       "initial_state.surface_poses[0].position: missing required key"},
      {base + "initial_state: {com_xy: [0, 0]}\n",
       "initial_state.com_xy: com_xy needs surface_poses"},
      {"robot: " + config::defaultRobotConfigPath() +
           "\ncontroller: {type: wbc, ratios: [[0.5, 0.5, 0.5]]}\n",
       "controller.ratios: expected one [sx, sy, sz] per support surface (2)"},
      {"robot: " + config::defaultRobotConfigPath() +
           "\ncontroller: {type: wbc, ratios: [[0.5, 0.5, 0.6], [0.5, 0.5, 0.5]]}\n",
       "controller.ratios: ratios must sum to 1 along each axis"},
      {"robot: " + config::defaultRobotConfigPath() + "\ncontroller: {type: wbc, plan: " +
           config::dataRoot() + "/config/plans/multi_contact.yaml, plan_first_phase: -1}\n",
       "controller.plan_first_phase: expected an integer >= 0"},
      {"robot: " + config::defaultRobotConfigPath() +
           "\ncontroller: {type: wbc, params: {tasks: {base: {orientation: tilted}}}}\n",
       "controller.params.tasks.base.orientation: expected 'upright' or 'start', got 'tilted'"},
  };
  for (const auto& c : cases) {
    const std::string message = errorOf(c.yaml);
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in '" << message << "'";
    EXPECT_NE(message.find("scenario.yaml"), std::string::npos) << message;  // names the file
  }
}

// Section 5.2's stance: the palms' poses and the CoM for the IK, the hold plan's ratios, the lean.
TEST(ScenarioLoader, MultiContactStanceHasItsStartAndRatios) {
  const Scenario s = config::loadScenario(scenarioDir() + "/stand_multi_contact.yaml");
  ASSERT_EQ(s.initial_state.surface_poses.size(), 2u);
  EXPECT_EQ(s.initial_state.surface_poses[0].surface, "left_palm");
  EXPECT_NEAR(s.initial_state.surface_poses[1].position.y(), -0.25, 1e-12);
  // rpy (0, -45°, 0): the palm normal (z) is (−sin 45°, 0, cos 45°), into the hand.
  const Eigen::Vector3d n = s.initial_state.surface_poses[0].rotation.col(2);
  EXPECT_NEAR(n.x(), -std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(n.z(), std::sqrt(0.5), 1e-9);
  ASSERT_TRUE(s.initial_state.com_xy.has_value());
  ASSERT_EQ(s.controller.ratios.size(), 4u);
  EXPECT_NEAR(s.controller.ratios[2].z(), 0.1, 1e-12);
  EXPECT_TRUE(s.controller.wbc.base_lean_from_start);
  EXPECT_TRUE(s.controller.wbc.chest_lean_from_start);
  EXPECT_EQ(s.controller.wbc.preset, "multi_contact");
}

TEST(ScenarioLoader, OverridesOfUnknownKeysAreErrors) {
  EXPECT_NE(errorOf(minimal(), {"controller.kp_per_efort=3"})
                .find("controller.kp_per_efort: no such key"),
            std::string::npos);
  EXPECT_NE(errorOf(minimal(), {"controller=3"}).find("--set can only override a scalar"),
            std::string::npos);
}

TEST(ScenarioLoader, TheRobotsArmatureIsOffUntilAScenarioTurnsItOn) {
  // JVRC-1 ships AIST's armature with `enabled: false` (docs/your_robot.md, "Rotor inertia");
  // `--set armature.enabled=true` reaches it, and the model built from the scenario carries it.
  const std::string stand = scenarioDir() + "/jvrc1/stand.yaml";
  const Scenario off = config::loadScenario(stand);
  EXPECT_FALSE(off.robot.armature.enabled);
  EXPECT_EQ(off.robot.armature.joints.size(), 32u);
  EXPECT_FALSE(buildRobotModel(off.robot).hasArmature());
  const Scenario on = config::loadScenario(stand, {"armature.enabled=true"});
  const Model model = buildRobotModel(on.robot);
  ASSERT_TRUE(model.hasArmature());
  EXPECT_DOUBLE_EQ(model.armature()[model.jointIndex("R_WRIST_Y")], 0.1240);
  EXPECT_DOUBLE_EQ(model.armature()[model.jointIndex("L_HIP_P")], 0.1925);
  EXPECT_THROW(config::loadScenario(stand, {"armature.enabld=true"}), ConfigError);
  // TALOS's URDF gives no armature: none.
  EXPECT_FALSE(buildRobotModel(config::loadScenario(scenarioDir() + "/stand_hold.yaml").robot)
                   .hasArmature());
}

TEST(PlantConfigLoader, ShippedRobotPlantSection) {
  const PlantConfig p = config::loadPlantConfig(config::defaultRobotConfigPath());
  EXPECT_TRUE(p.friction_enabled);
  EXPECT_EQ(p.friction_overrides.size(), 8u);
  EXPECT_DOUBLE_EQ(p.frictionFor("arm_right_5_joint").static_torque, 2.0);
  EXPECT_DOUBLE_EQ(p.frictionFor("arm_right_5_joint").kinetic_torque, 0.12);
  EXPECT_EQ(p.solver_iterations, 10);
}

}  // namespace
}  // namespace mcid::test
