#pragma once
// Internal to mcid::config: controller parameters from an already parsed document, for the
// scenario loader (which merges a scenario's overrides over a preset).

#include "yaml_node.hpp"

#include "mcid/control/controller_params.hpp"

namespace mcid::config {

ControllerParams readControllerParams(const YamlNode& root);

}  // namespace mcid::config
