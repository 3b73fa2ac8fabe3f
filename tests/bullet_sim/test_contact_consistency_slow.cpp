// Issue 11.3's three contact-consistency options on TALOS's quadruple-support stance (the paper's
// 45° plates, σ_z 0.1 per palm, 10 s, the robot config's sensing, the QP budget off for a
// reproducible run), label slow: the comparison docs/control.md ("Issue 11.3: contacts as tasks,
// as constraints with bounded slack, or first in a prioritised solve") and the README state.
// Measured: Table 2's tasks (the default) drift 1.02 cm; bounded slack at 0.05 falls at 1.29 s
// (the right palm slides off its plate); the prioritised solve drifts 2.08 cm (over the
// stance's 2 cm criterion).
#include <string>

#include "scenario_runs.hpp"
#include <gtest/gtest.h>

namespace mcid::test {
namespace {

constexpr const char* kStance = "stand_multi_contact.yaml";
const std::string kReproducible = "--set controller.params.qp.time_limit_fraction=0";

ScenarioRun stanceWith(const std::string& mode, const std::string& extra = "") {
  return runScenario(
      kStance, "contact_consistency_" + mode,
      kReproducible + " --set controller.params.qp.contact_consistency=" + mode + " " + extra);
}

TEST(ContactConsistencySlow, OnTheQuadrupleStanceTable2sTasksDriftLeast) {
  const ScenarioRun tasks = stanceWith("tasks");
  ASSERT_EQ(tasks.exit_code, 0) << tasks.output;
  const double tasks_drift = tasks.metric("max_base_drift");
  EXPECT_LT(tasks_drift, 0.013);

  const ScenarioRun bounded =
      stanceWith("bounded_slack", "--set controller.params.qp.contact_acceleration_bound=0.05");
  ASSERT_FALSE(bounded.summary.is_null()) << bounded.output;
  EXPECT_NE(bounded.exit_code, 0);
  EXPECT_TRUE(bounded.summary["fell"].get<bool>());
  EXPECT_NEAR(bounded.summary["fall_time"].get<double>(), 1.29, 0.2);

  const ScenarioRun prioritised = stanceWith("hierarchical");
  ASSERT_FALSE(prioritised.summary.is_null()) << prioritised.output;
  EXPECT_FALSE(prioritised.summary["fell"].get<bool>());
  const double drift = prioritised.metric("max_base_drift");
  EXPECT_NEAR(drift, 0.0208, 0.003);
  EXPECT_GT(drift, 1.5 * tasks_drift);
  EXPECT_EQ(prioritised.metric("qp_failures"), 0.0);
}

}  // namespace
}  // namespace mcid::test
