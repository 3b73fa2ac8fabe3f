// `mcid bench tick --json`: every row carries the dense floor measured in the same run (issue
// 15.5) beside the tick's own figures. Timings are not asserted (never in a unit test): the
// contract is the fields, their consistency, and a tick that never fell to the safe command.
#include "cli_runner.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace mcid::test {

TEST(CliBench, TickRowsReportTheDenseFloorBesideEachRow) {
  const auto r = runMcid("bench tick --json --ticks 40");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    const int contacts = row["contacts"];
    EXPECT_EQ(row["variables"], contacts == 2 ? 68 : 100);
    EXPECT_EQ(row["ticks"], 40);
    EXPECT_EQ(row["safety_events"], 0);
    const double median = row["median_us"], floor = row["dense_floor_median_us"];
    EXPECT_GT(floor, 0.0);
    EXPECT_GE(row["dense_floor_p99_us"].get<double>(), floor);
    EXPECT_NEAR(row["floor_ratio"].get<double>(), median / floor, 1e-9 * median / floor);
    EXPECT_GT(row["stages"]["qp_solve"].get<double>(), 0.0);
    // The solver runs inside the QP stage on every tick, so its median cannot exceed the stage's.
    EXPECT_LE(row["stages"]["qp_solve"].get<double>(), row["stages"]["qp"].get<double>());
  }
}

}  // namespace mcid::test
