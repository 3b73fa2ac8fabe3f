// JVRC-1, mcid's second robot, through `mcid run` (default set, short runs): its hull colliders
// stand on the floor under the hold controller and the whole-body controller, and its ankle
// F/T sensors carry the weight; `mcid bench tick` runs both its rows on it without a
// safe-command tick. The long runs are in test_jvrc1_scenarios_slow.cpp.
#include <cmath>
#include <string>

#include "cli_runner.hpp"
#include "scenario_runs.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace mcid::test {
namespace {

constexpr double kWeight = 62.4 * 9.81;

TEST(Jvrc1Scenarios, HoldControllerStandsOnTheHullSoles) {
  const ScenarioRun run = runScenario("jvrc1/stand_hold.yaml", "jvrc1_hold", "--duration 1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_LT(run.metric("max_base_drift"), 0.005);
  EXPECT_LT(run.metric("max_tilt_deg"), 1.0);
  // The soles rest where the robot configuration's base height puts them (0.82 m), sunk by the
  // compliant contact (a few 0.1 mm).
  EXPECT_NEAR(run.metric("final_base_height"), 0.82, 1.5e-3);
  const RunLog log = run.log();
  const double fz = log["left_ankle_ft_fz"].back() + log["right_ankle_ft_fz"].back();
  EXPECT_NEAR(fz, kWeight, 0.01 * kWeight);  // the weight compensation removes the feet's own
  EXPECT_EQ(log["contact_left_sole"].back(), 1.0);
  EXPECT_EQ(log["contact_right_sole"].back(), 1.0);
}

TEST(Jvrc1Scenarios, WholeBodyControllerStandsWithTableTwo) {
  const ScenarioRun run = runScenario("jvrc1/stand.yaml", "jvrc1_stand", "--duration 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.metric("qp_failures"), 0.0);
  EXPECT_LT(run.metric("max_base_drift"), 0.01);
  EXPECT_LT(run.metric("final_com_error_xy"), 0.005);
}

TEST(Jvrc1Scenarios, BenchTickRunsBothRowsOnItsOwnPresetsAndStance) {
  // 2 contacts: the soles at the default posture, JVRC-1's bipedal preset (whose J_r keeps the
  // sampled integral loop stable: test_integral_loop_gain); 4: the palms on the plates where
  // jvrc1/stand_multi_contact.yaml puts them, its multi-contact preset. nv = 38.
  const CliResult r = runMcid("bench tick --json --ticks 300 --robot " +
                              std::string(MCID_SOURCE_ROOT) + "/config/robots/jvrc1.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["variables"], 38 + 2 * 16);  // 4 generators at each of 4 vertices per sole
  EXPECT_EQ(rows[1]["variables"], 38 + 4 * 16);
  for (const auto& row : rows) EXPECT_EQ(row["safety_events"], 0) << row.dump();
}

TEST(Jvrc1Scenarios, BenchTickNamesAStanceThatPlacesNoPalms) {
  // A scenario whose start puts no palm on a plate is no 4-contact stance.
  const CliResult r = runMcid("bench tick --ticks 10 --robot " + std::string(MCID_SOURCE_ROOT) +
                              "/config/robots/jvrc1.yaml --stance " +
                              std::string(MCID_SOURCE_ROOT) + "/config/scenarios/jvrc1/stand.yaml");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("stand.yaml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mcid::test
