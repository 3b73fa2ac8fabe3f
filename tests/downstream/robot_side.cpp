// A robot-side build: the README's controller snippet, linked against mcid::control and the
// loaders of control and planning only (no Bullet, no simulator). Exits 0 when the controller is
// built from the installed data.
#include <iostream>
#include <string>

#include "mcid/config/controller_params_loader.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/control/whole_body_controller.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"

int main() {
  const std::string mcid_data = MCID_DATA_DIR;
  // --- the README's snippet ---
  const mcid::RobotConfig robot =
      mcid::config::loadRobotConfig(mcid_data + "/config/robots/talos.yaml");
  const mcid::Model model = mcid::buildModelFromUrdf(robot.urdf_path);
  mcid::ContactPlan plan =
      mcid::config::loadContactPlan(mcid_data + "/config/plans/bipedal_walk.yaml");
  mcid::WholeBodyController controller(
      model, robot, plan, mcid::optimizeComTrajectory(plan),
      mcid::config::loadControllerParams(mcid_data + "/config/controllers/bipedal.yaml"));
  // ---
  std::cout << "robot side: " << controller.name() << " for " << robot.name << " (nv " << model.nv()
            << "), plan of " << plan.phases.size() << " phases\n";
  return plan.phases.empty() ? 1 : 0;
}
