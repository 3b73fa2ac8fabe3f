#pragma once
// A plan that holds contacts where they are at a given configuration: the robot's surfaces
// (robot config) placed by forward kinematics, ratios shared equally, the CoM height of that
// configuration. Used for standing scenarios, benchmarks and tests.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"
#include "mcid/planning/contact_plan.hpp"

namespace mcid {

/// One phase of `duration` s with `surfaces` (robot config names) where q puts them, with the
/// given ratios σ (one per surface; empty: shared equally). Throws InputError naming an unknown
/// surface or inconsistent ratios.
ContactPlan holdPlan(const Model& model,
                     const RobotConfig& robot,
                     const Eigen::VectorXd& q,
                     const std::vector<std::string>& surfaces,
                     double duration,
                     const std::vector<Eigen::Vector3d>& ratios = {});

/// q with the base at robot.default_base_height and the default posture.
Eigen::VectorXd defaultStandingConfiguration(const Model& model, const RobotConfig& robot);

}  // namespace mcid
