// The whole-body controller closes the loop in Bullet (friction on, compliant soles): a short
// stand in the default test set, so that every change meets the real plant.
#include "scenario_runs.hpp"
#include <gtest/gtest.h>

namespace mcid::test {

TEST(WbcBullet, StandsThreeSecondsWithoutSafetyEvents) {
  const ScenarioRun run = runScenario("stand.yaml", "stand3", "--duration 3");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.summary["fell"], false);
  EXPECT_EQ(run.metric("qp_failures"), 0.0);
  EXPECT_EQ(run.metric("measurement_rejections"), 0.0);
  EXPECT_EQ(run.metric("clamped_ticks"), 0.0);
  EXPECT_LT(run.metric("max_base_drift"), 0.03);
  EXPECT_LT(run.metric("max_tilt_deg"), 2.0);
}

}  // namespace mcid::test
