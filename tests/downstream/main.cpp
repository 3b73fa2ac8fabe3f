// Uses the installed mcid as a downstream project would: loads the shipped TALOS configuration
// from the install tree, builds the model, runs the per-tick model update and sizes a QP.
// Exits 0 when the public headers, the libraries and the installed data all work.
#include <filesystem>
#include <iostream>
#include <string>

#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/model/all_terms.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/model/version.hpp"
#include "mcid/optimization/qp_solver.hpp"
#include "mcid/planning/hold_plan.hpp"

int main() {
  const mcid::RobotConfig robot =
      mcid::config::loadRobotConfig(std::string(MCID_DATA_DIR) + "/config/robots/talos.yaml");
  const mcid::Model model = mcid::buildModelFromUrdf(robot.urdf_path);
  mcid::Data data(model);
  const Eigen::VectorXd q = mcid::defaultStandingConfiguration(model, robot);
  mcid::computeAllTerms(model, data, q, Eigen::VectorXd::Zero(model.nv()));
  const auto solver = mcid::makeQpSolver("active-set");
  std::cout << "mcid " << mcid::version() << ": " << robot.name << " nv " << model.nv() << ", mass "
            << data.mass << " kg, CoM height " << data.com_position.z() << " m, solver "
            << solver->name() << "\n";
  // The installed libraries read the installed data, even though the source tree they were built
  // from still exists.
  const std::string root = mcid::config::dataRoot();
  const bool installed_data = std::filesystem::equivalent(root, MCID_DATA_DIR);
  std::cout << "data root " << root
            << (installed_data ? " (the install tree)" : " (NOT the install tree)") << "\n";
  return (installed_data && model.nv() == 36 && data.mass > 90.0 &&
          data.M.ldlt().info() == Eigen::Success)
             ? 0
             : 1;
}
