#pragma once
// The robot-posture form of a stance file (internal to mcid::config; see stance_loader.hpp).
#include <string>

#include "yaml_node.hpp"

#include "mcid/planning/feasible_region.hpp"

namespace mcid::config {

StaticStance loadRobotStance(const YamlNode& root, const std::string& yaml_path);

}  // namespace mcid::config
