// 03: the CoM feasible region (Bretl–Lall projection with GLPK LPs) of a stance: where the CoM
// can be for the robot to stand still on its contacts, here the soles and the palms on two 45°
// plates.  ./03_feasible_region [STANCE.yaml]
#include <iostream>
#include <string>

#include "mcid/config/paths.hpp"
#include "mcid/config/stance_loader.hpp"
#include "mcid/planning/feasible_region.hpp"

int main(int argc, char** argv) {
  const std::string stance_file =
      argc > 1 ? argv[1] : mcid::config::dataRoot() + "/config/stances/four_contacts.yaml";
  const mcid::StaticStance stance = mcid::config::loadStance(stance_file);
  const mcid::FeasibleRegion region = mcid::computeFeasibleRegion(stance);
  std::cout << stance.contacts.size() << " contacts: region " << mcid::toString(region.status)
            << ", " << region.vertices.size() << " vertices, area " << region.area() << " m², "
            << region.lp_count << " LPs\n";
  for (const Eigen::Vector2d& v : region.vertices) std::cout << "  " << v.transpose() << "\n";
  // A CoM at the region's centroid admits static equilibrium (an independent check: one LP).
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& v : region.vertices) centroid += v;
  centroid /= static_cast<double>(region.vertices.size());
  const bool feasible = mcid::isStaticallyFeasible(stance, centroid);
  std::cout << "CoM above " << centroid.transpose() << ": "
            << (feasible ? "can stand still" : "cannot stand still") << "\n";
  return region.status == mcid::RegionStatus::kOk && feasible ? 0 : 1;
}
