#pragma once
// TALOS standing at its default posture with a whole-body controller and a double-support plan,
// shared by the controller's tests and benchmarks.

#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/control/controller_params.hpp"
#include "mcid/control/whole_body_controller.hpp"
#include "mcid/model/all_terms.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"
#include "mcid/planning/hold_plan.hpp"

namespace mcid::test {

struct StandingSetup {
  Model model;
  RobotConfig robot;
  Eigen::VectorXd q0;
  ContactPlan plan;
  CentroidalReference centroidal;

  explicit StandingSetup(double duration = 10.0)
      : model(buildModelFromUrdf(config::defaultUrdfPath())),
        robot(config::loadRobotConfig(config::defaultRobotConfigPath())),
        q0(defaultStandingConfiguration(model, robot)),
        plan(holdPlan(model, robot, q0, {"left_sole", "right_sole"}, duration)),
        centroidal(optimizeComTrajectory(plan)) {}

  /// The struct defaults plus the one robot-specific field, TALOS's chest link.
  static ControllerParams defaultParams() {
    ControllerParams params;
    params.chest_frame = "torso_2_link";
    return params;
  }

  std::unique_ptr<WholeBodyController> controller(
      const ControllerParams& params = defaultParams()) const {
    return std::make_unique<WholeBodyController>(model, robot, plan, centroidal, params);
  }
};

}  // namespace mcid::test
