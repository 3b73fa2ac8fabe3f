#pragma once
// TALOS from the shipped stand_hold scenario, as the plant tests use it.
#include <memory>
#include <string>

#include "cli_runner.hpp"

#include "mcid/bullet_sim/closed_loop.hpp"
#include "mcid/bullet_sim/initial_configuration.hpp"
#include "mcid/bullet_sim/plant.hpp"
#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/config/scenario_loader.hpp"
#include "mcid/control/joint_hold_controller.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {

inline std::string standHoldPath() { return sourceRoot() + "/config/scenarios/stand_hold.yaml"; }

struct TalosRig {
  Scenario scenario;
  Model model;
  std::unique_ptr<Plant> plant;
  std::unique_ptr<JointHoldController> controller;
  std::unique_ptr<ClosedLoop> loop;

  /// `tweak` edits the scenario (plant, world, ...) before the plant is built.
  template <class Tweak>
  explicit TalosRig(Tweak tweak, const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81))
      : scenario(config::loadScenario(standHoldPath())),
        model(buildModelFromUrdf(scenario.robot.urdf_path, {true, gravity})) {
    // Exact physics: ideal sensors, no latency, the plant's robot is the model (a tweak may
    // turn any of them back on).
    scenario.sensor_noise = {};
    scenario.joint_velocity = {};
    scenario.plant.actuation_latency_ticks = 0;
    scenario.plant.model_error = {};
    // The tweak edits the scenario (whose plant, sensing and disturbances make the options) and
    // what only the options carry (expected surfaces).
    PlantOptions direct;
    tweak(scenario, direct);
    PlantOptions options = plantOptionsFor(scenario);
    options.expected_surfaces = direct.expected_surfaces;
    plant = std::make_unique<Plant>(model, scenario.robot, scenario.plant,
                                    buildWorld(scenario.world, scenario.seed), options);
    plant->reset(initialConfiguration(model, scenario.robot, scenario.initial_state));
  }
  TalosRig() : TalosRig([](Scenario&, PlantOptions&) {}) {}

  /// The hold controller in a closed loop of `duration` seconds (started).
  ClosedLoop& holdLoop(double duration) {
    controller =
        std::make_unique<JointHoldController>(model, scenario.robot, scenario.controller.hold);
    ClosedLoopOptions o;
    o.duration = duration;
    o.control_hz = scenario.control_hz;
    o.fall = scenario.fall;
    o.criteria = scenario.criteria;
    o.log_chunk_rows = static_cast<int>(duration * scenario.control_hz) + 2;
    loop = std::make_unique<ClosedLoop>(*plant, *controller, o);
    loop->start();
    return *loop;
  }
};

}  // namespace mcid::test
