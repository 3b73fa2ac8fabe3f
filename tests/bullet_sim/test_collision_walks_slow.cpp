// The walks of section 5.1 b, c through `mcid run` (label slow): the uneven floor on one seed
// finishes; the scaffold walk finishes while its arms meet the guardrails (the paper's Figure 4)
// and the summary and the log report it. Open (issue 12, not asserted): the entrance walk still
// falls (docs/control.md, "Where the walks fail").
#include <algorithm>
#include <string>

#include "scenario_runs.hpp"
#include <gtest/gtest.h>

namespace mcid::test {
namespace {

// Seed 1 of the uneven tiles (1 cm): the plan finishes, the final CoM within 5 cm of the plan
// (2.2 cm measured), the yaw deviation is reported (1.7 deg measured). Ideal plant: with the
// robot configuration's model error drawn for seed 1 (±5 % mass, ±5 % CoM, ±10 % inertia) this
// walk does not finish yet (falls at 14.3 s, a knee on a tile); with realistic sensing and
// latency but no model error it finished (3.9 cm) with the QP budget off and fell at 13.1 s once
// under a loaded ctest (docs/bullet_sim.md, "The uneven walk under model error"). Open.
TEST(CollisionWalksSlow, UnevenFloorSeedOneFinishes) {
  const ScenarioRun run = runScenario("uneven_walk.yaml", "uneven_s1", "--seed 1 " + kIdealPlant);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.summary["success"], true);
  EXPECT_EQ(run.summary["fell"], false);
  EXPECT_EQ(run.metric("plan_finished"), 1.0);
  EXPECT_LT(run.metric("final_com_error_xy"), 0.05);
  const double yaw = run.metric("max_yaw_deviation_deg");
  EXPECT_GE(yaw, 0.0);
  EXPECT_LT(yaw, 5.0);
  EXPECT_EQ(run.metric("unexpected_contacts"), 0.0);  // the tiles are ground, the soles expected
  RecordProperty("final_com_error_xy", ::testing::PrintToString(run.metric("final_com_error_xy")));
}

bool isArm(const std::string& link) { return link.rfind("arm_", 0) == 0; }

// The 11-step walk inside the scaffold (3.3 cm per side, eq. 13 anchored at touchdown): the plan
// finishes, the final CoM within 5 cm of the plan (0.9 cm measured), the yaw deviation reported
// (1.8 deg), the arms hit the guardrails (from 1.56 s) and the summary names links and rails.
TEST(CollisionWalksSlow, ScaffoldWalkFinishesWhileTheArmsMeetTheGuardrails) {
  const ScenarioRun run = runScenario("scaffold_walk.yaml", "scaffold");
  ASSERT_FALSE(run.summary.is_null()) << run.output;
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.summary["success"], true);
  EXPECT_EQ(run.summary["fell"], false) << run.output;
  EXPECT_EQ(run.metric("plan_finished"), 1.0);
  EXPECT_LT(run.metric("final_com_error_xy"), 0.05);
  EXPECT_GE(run.metric("max_yaw_deviation_deg"), 0.0);
  EXPECT_LT(run.metric("max_yaw_deviation_deg"), 5.0);
  EXPECT_GE(run.metric("unexpected_contacts"), 5.0);  // 25 episodes measured
  const double first = run.metric("unexpected_contact_first_time");
  EXPECT_GT(first, 1.0);  // not at the start: the sway of the walk brings the arms out
  EXPECT_LT(first, 5.0);
  EXPECT_GT(run.metric("unexpected_contact_impulse"), 10.0);
  RecordProperty("final_com_error_xy", ::testing::PrintToString(run.metric("final_com_error_xy")));
  int arm_on_rail = 0;
  for (const auto& c : run.summary["unexpected_contacts"]) {
    const std::string link = c["link"];
    EXPECT_TRUE(isArm(link)) << link << " touched an obstacle";
    for (const auto& o : c["obstacles"])
      if (o.get<std::string>().rfind("guardrail_", 0) == 0 && isArm(link)) ++arm_on_rail;
    EXPECT_GE(c["first_time"].get<double>(), first);
    EXPECT_GT(c["impulse"].get<double>(), 0.0);
  }
  EXPECT_GE(arm_on_rail, 1);
  const RunLog log = run.log();
  const auto& marked = log["unexpected_links"];
  const auto& t = log["time"];
  std::size_t first_marked = marked.size();
  for (std::size_t i = 0; i < marked.size(); ++i)
    if (marked[i] > 0.0) {
      first_marked = i;
      break;
    }
  ASSERT_LT(first_marked, marked.size()) << "the log marks no unexpected contact";
  EXPECT_NEAR(t[first_marked], first, 0.0015);
}

}  // namespace
}  // namespace mcid::test
