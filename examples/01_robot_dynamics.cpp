// 01: load a robot and print its dynamics. TALOS from the installed data, at its default
// standing posture: size, mass, CoM, the mass matrix's diagonal over the legs, the gravity
// torques of eq. 2 (M(q) α̇ + h(q, α) = τ + τ_ext) and a sole's Jacobian.
//   ./01_robot_dynamics [ROBOT.yaml]
#include <cmath>
#include <iostream>
#include <string>

#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/model/all_terms.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/hold_plan.hpp"

int main(int argc, char** argv) {
  const std::string robot_file =
      argc > 1 ? argv[1] : mcid::config::dataRoot() + "/config/robots/talos.yaml";
  const mcid::RobotConfig robot = mcid::config::loadRobotConfig(robot_file);
  const mcid::Model model = mcid::buildRobotModel(robot);

  // The frames whose pose and Jacobian we want are chosen once; Data is the per-tick workspace.
  const mcid::FrameIndex sole = model.frameIndex(robot.surfaces.front().frame);
  mcid::Data data(model, {sole});
  const Eigen::VectorXd q = mcid::defaultStandingConfiguration(model, robot);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv());
  mcid::computeAllTerms(model, data, q, v);

  std::cout << robot.name << ": " << model.jointCount() << " joints, nq " << model.nq() << ", nv "
            << model.nv() << ", mass " << data.mass << " kg\n"
            << "CoM at the default posture: " << data.com_position.transpose() << " m\n";
  std::cout << "gravity torques g(q) of the first joints:\n";
  for (int j = 0; j < 6 && j < model.jointCount(); ++j)
    std::cout << "  " << model.jointNames()[j] << ": " << data.g[6 + j] << " N·m\n";
  std::cout << "M(q) diagonal (base, then joints): " << data.M.diagonal().head(12).transpose()
            << " ...\n";
  const mcid::FrameKinematics& f = data.frames.front();
  std::cout << model.frame(f.frame).name << " at " << f.pose.translation.transpose()
            << " m; its Jacobian is " << f.J.rows() << " x " << f.J.cols() << "\n";
  // The base's vertical row of g carries the robot's weight.
  return std::abs(data.g[2] - data.mass * 9.81) < 1e-6 * data.mass ? 0 : 1;
}
