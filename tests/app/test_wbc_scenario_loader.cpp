// Scenarios of the whole-body controller: preset, scenario params merged over it, --set on
// controller.params, plan files; bad ones name the scenario file and the key path.
#include "cli_runner.hpp"
#include <gtest/gtest.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/scenario_loader.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::test {
namespace {

std::string scenarioFile(const std::string& controller) {
  return writeTempFile("wbc_scenario.yaml", "name: t\nrobot: " + config::defaultRobotConfigPath() +
                                                "\ncontroller:\n" + controller);
}
std::string errorOf(const std::string& controller, const std::vector<std::string>& set = {}) {
  try {
    config::loadScenario(scenarioFile(controller), set);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(WbcScenarioLoader, ShippedScenariosCarryTheirPresetAndPlan) {
  const Scenario stand = config::loadScenario(config::dataRoot() + "/config/scenarios/stand.yaml");
  EXPECT_EQ(stand.controller.type, "wbc");
  EXPECT_EQ(stand.controller.wbc.preset, "bipedal");
  EXPECT_EQ(stand.controller.wbc.torque_law.lambda, 2.0);
  EXPECT_TRUE(stand.controller.plan_file.empty());  // hold plan
  EXPECT_EQ(stand.controller.support_surfaces,
            (std::vector<std::string>{"left_sole", "right_sole"}));
  const Scenario walk =
      config::loadScenario(config::dataRoot() + "/config/scenarios/flat_walk.yaml");
  EXPECT_NE(walk.controller.plan_file.find("bipedal_walk.yaml"), std::string::npos);
}

TEST(WbcScenarioLoader, ParamsMergeOverThePresetAndSetOverridesThem) {
  const std::string file =
      scenarioFile("  type: wbc\n  preset: multi_contact\n  params: {torque_law: {lambda: 7.0}}\n");
  const Scenario s = config::loadScenario(file);
  EXPECT_EQ(s.controller.wbc.torque_law.lambda, 7.0);
  EXPECT_EQ(s.controller.wbc.base.weight, 10000.0);  // the preset's value survives the merge
  const Scenario o = config::loadScenario(file, {"controller.params.torque_law.lambda=3",
                                                 "controller.params.anti_windup.enabled=false"});
  EXPECT_EQ(o.controller.wbc.torque_law.lambda, 3.0);
  EXPECT_FALSE(o.controller.wbc.anti_windup.enabled);
}

TEST(WbcScenarioLoader, BadControllerSectionsNameFileAndKey) {
  std::string msg = errorOf("  type: wbc\n  params: {torque_law: {lamda: 2}}\n");
  EXPECT_NE(msg.find("wbc_scenario.yaml: controller.params.torque_law.lamda: unknown key"),
            std::string::npos)
      << msg;
  msg = errorOf("  type: wbc\n  preset: sprinting\n");
  EXPECT_NE(msg.find("controller.preset: no preset 'sprinting'"), std::string::npos) << msg;
  msg = errorOf("  type: wbc\n  plan: missing_plan.yaml\n");
  EXPECT_NE(msg.find("controller.plan: plan file not found"), std::string::npos) << msg;
  msg = errorOf("  type: wbc\n  support_surfaces: [left_foot]\n");
  EXPECT_NE(msg.find("unknown contact surface 'left_foot'"), std::string::npos) << msg;
  msg = errorOf("  type: wbc\n", {"controller.params.torque_law.gain=half_mass"});
  EXPECT_NE(msg.find("torque_law.gain: expected one of diagonal_mass, full_mass, got 'half_mass'"),
            std::string::npos)
      << msg;
  msg = errorOf("  type: hold\n", {"controller.params.torque_law.lambda=3"});
  EXPECT_NE(msg.find("controller.params exists only for controller type wbc"), std::string::npos)
      << msg;
}

}  // namespace mcid::test
