// 04: stand with the whole-body controller in Bullet. The code between the markers is the
// README's "Using mcid from CMake" snippet, verbatim (tests/downstream checks it): the paper's
// controller on TALOS following the shipped walk plan, whose first phase (1.5 s) holds both
// feet, in closed loop with the Bullet plant for 1 s.
#include <cmath>
#include <iostream>
#include <string>

#include "mcid/bullet_sim/initial_configuration.hpp"
#include "mcid/bullet_sim/plant.hpp"
#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/config/controller_params_loader.hpp"
#include "mcid/config/paths.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/config/plant_config_loader.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/control/whole_body_controller.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"

int main() {
  // --- README snippet ---
  const std::string mcid_data = mcid::config::dataRoot();  // the installed config/ and data/
  const mcid::RobotConfig robot =
      mcid::config::loadRobotConfig(mcid_data + "/config/robots/talos.yaml");
  const mcid::Model model = mcid::buildModelFromUrdf(robot.urdf_path);
  mcid::ContactPlan plan =
      mcid::config::loadContactPlan(mcid_data + "/config/plans/bipedal_walk.yaml");
  mcid::WholeBodyController controller(
      model, robot, plan, mcid::optimizeComTrajectory(plan),
      mcid::config::loadControllerParams(mcid_data + "/config/controllers/bipedal.yaml"));
  // The robot: TALOS in Bullet (mcid::bullet_sim); on hardware, its drivers fill `measurements`.
  mcid::Plant plant(model, robot,
                    mcid::config::loadPlantConfig(mcid_data + "/config/robots/talos.yaml"),
                    mcid::buildWorld(mcid::WorldConfig{}, 0));
  plant.reset(mcid::initialConfiguration(model, robot, mcid::InitialState{}));
  mcid::RobotMeasurements measurements(model.jointCount(),
                                       static_cast<int>(robot.force_sensors.size()));
  mcid::ControllerOutput output(model.jointCount());
  plant.measure(measurements);
  controller.start(measurements);
  int safe_commands = 0;
  for (int tick = 0; tick < 1000; ++tick) {  // 1 s at 1 kHz
    plant.measure(measurements);             // encoders, F/T, IMU
    const mcid::TickStatus status =
        controller.update(measurements, output);  // noexcept, no allocation
    if (!status.ok()) ++safe_commands;  // the safe command went out; status.safety says why
    plant.setJointTorques(output.joint_torques);
    plant.step();
  }
  // --- end of the README snippet ---
  const Eigen::VectorXd& q = plant.state().q;
  const double height = q[2], drift = std::hypot(q[0], q[1]);
  std::cout << "after " << plant.state().time << " s: base at height " << height << " m, "
            << drift * 1e3 << " mm from the start, " << safe_commands << " safe-command ticks\n";
  return height > 0.9 && drift < 0.02 && safe_commands == 0 ? 0 : 1;
}
