// Cross-module check of the planner: the static points of the generated CoM trajectory (where
// the CoM acceleration vanishes, so the CoM could stop there) lie in the CoM feasible region of
// the support phase they belong to; so does the desired ZMP of every support phase.
#include "cli_runner.hpp"
#include <gtest/gtest.h>

#include "mcid/config/plan_loader.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"
#include "mcid/planning/feasible_region.hpp"

namespace mcid::test {
namespace {

std::vector<FeasibleRegion> phaseRegions(const ContactPlan& plan) {
  std::vector<FeasibleRegion> regions;
  for (int k = 0; k < static_cast<int>(plan.phases.size()); ++k) {
    StaticStance stance;
    stance.gravity = plan.gravity;
    for (int j = 0; j < static_cast<int>(plan.phases[k].contacts.size()); ++j)
      stance.contacts.push_back(plan.surface(k, j));
    regions.push_back(computeFeasibleRegion(stance));
    EXPECT_EQ(regions.back().status, RegionStatus::kOk) << "phase " << k;
  }
  return regions;
}

class PlanRegions : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(PlanRegions, StaticPointsOfTheComLieInTheRegions) {
  const ContactPlan plan =
      config::loadContactPlan(sourceRoot() + "/config/plans/" + GetParam() + ".yaml");
  const std::vector<FeasibleRegion> regions = phaseRegions(plan);
  const CentroidalReference ref = optimizeComTrajectory(plan);
  int static_points = 0, mid_walk = 0;
  double worst = -1e9;
  for (const CentroidalState& s : ref.samples()) {
    if (s.com_acceleration.head<2>().norm() > 0.02) continue;  // m/s²: not a static point
    const int k = plan.phaseAt(s.time);
    const double d = signedDistance(regions[k].vertices, s.com.head<2>());
    worst = std::max(worst, d);
    EXPECT_LE(d, 1e-3) << GetParam() << ": CoM at t = " << s.time << " is " << d
                       << " m outside the region of phase " << k;
    ++static_points;
    if (k > 1 && k + 2 < static_cast<int>(plan.phases.size())) ++mid_walk;
  }
  EXPECT_GT(static_points, 200) << GetParam();
  EXPECT_GT(mid_walk, 0) << GetParam() << ": no static point away from the start and the end";
  // The desired ZMP of a support phase (constant ratios) is where the CoM settles: inside too.
  for (int k = 0; k < static_cast<int>(plan.phases.size()); ++k) {
    const Eigen::Vector2d zmp =
        desiredZmpAt(plan, plan.phaseStart(k) + 0.5 * plan.phases[k].duration).zmp;
    EXPECT_TRUE(contains(regions[k].vertices, zmp, 1e-9)) << GetParam() << " phase " << k;
  }
  RecordProperty("static_points", static_points);
  RecordProperty("worst_signed_distance_mm", std::to_string(worst * 1e3));
}

INSTANTIATE_TEST_SUITE_P(ShippedPlans,
                         PlanRegions,
                         ::testing::Values("bipedal_walk", "multi_contact"));

}  // namespace mcid::test
