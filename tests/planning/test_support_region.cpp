// SupportRegion (support_region.hpp), the fixed-capacity hull the centroidal re-plan bounds its
// ZMP by, against polygon.hpp's vector-based hull and signed distance (an independent
// implementation) and closed forms: two soles' hull, the ray cut with a margin, and the cases a
// tick meets (a zero step, a start already outside, a full region).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "mcid/planning/polygon.hpp"
#include "mcid/planning/support_region.hpp"

namespace mcid {
namespace {

/// A 0.2 × 0.1 m sole centred at (x, y), as TALOS's plan has them.
void addSole(SupportRegion& region, Polygon2d& points, double x, double y) {
  for (const Eigen::Vector2d& v : {Eigen::Vector2d(0.1, 0.05), Eigen::Vector2d(-0.1, 0.05),
                                   Eigen::Vector2d(-0.1, -0.05), Eigen::Vector2d(0.1, -0.05)}) {
    const Eigen::Vector2d p = v + Eigen::Vector2d(x, y);
    ASSERT_TRUE(region.add(p));
    points.push_back(p);
  }
}

TEST(SupportRegion, TheHullOfTwoSolesIsPolygonsHull) {
  SupportRegion region;
  Polygon2d points;
  addSole(region, points, 0.0, 0.085);
  addSole(region, points, 0.25, -0.085);
  region.makeHull();
  const Polygon2d hull = convexHull(points);
  ASSERT_EQ(region.size(), static_cast<int>(hull.size()));
  ASSERT_EQ(region.size(), 6);  // a step: two corners of each sole are inside the hull
  for (int i = 0; i < region.size(); ++i)
    EXPECT_LE((region.vertex(i) - hull[static_cast<std::size_t>(i)]).norm(), 1e-15);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.5);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d p(u(rng), u(rng));
    EXPECT_NEAR(region.signedDistance(p), signedDistance(hull, p), 1e-12);
  }
}

TEST(SupportRegion, TheStepIsCutWhereItLeavesTheShrunkRegion) {
  SupportRegion sole;
  Polygon2d points;
  addSole(sole, points, 0.0, 0.0);
  sole.makeHull();
  // From the centre 0.2 m sideways: the edge at y = 0.05, 1 cm inside it with the margin.
  EXPECT_NEAR(sole.reach(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.0, 0.2), 0.0), 0.25, 1e-15);
  EXPECT_NEAR(sole.reach(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.0, 0.2), 0.01), 0.2, 1e-15);
  // Inside: not cut; a zero step: never cut.
  EXPECT_EQ(sole.reach(Eigen::Vector2d::Zero(), Eigen::Vector2d(0.03, 0.02), 0.01), 1.0);
  EXPECT_EQ(sole.reach(Eigen::Vector2d(0.0, 0.2), Eigen::Vector2d::Zero(), 0.01), 1.0);
  // From beyond the edge: further out is cut to nothing, back in is free.
  EXPECT_EQ(sole.reach(Eigen::Vector2d(0.0, 0.045), Eigen::Vector2d(0.0, 0.01), 0.01), 0.0);
  EXPECT_EQ(sole.reach(Eigen::Vector2d(0.0, 0.045), Eigen::Vector2d(0.0, -0.05), 0.01), 1.0);
  // Random steps from inside the shrunk sole land inside it, on its boundary when cut (the
  // shrunk sole from polygon.hpp's offset, distances from its signed distance).
  const Polygon2d shrunk = offsetConvexPolygon(convexHull(points), -0.01);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> inside(-0.03, 0.03), step(-0.3, 0.3);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector2d from(2.5 * inside(rng), inside(rng)), d(step(rng), step(rng));
    const double s = sole.reach(from, d, 0.01);
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    const double distance = signedDistance(shrunk, from + s * d);
    EXPECT_LE(distance, 1e-12);
    if (s < 1.0) {
      EXPECT_NEAR(distance, 0.0, 1e-12);
    }
  }
}

TEST(SupportRegion, WithoutARegionNothingIsCutAndAFullOneRefusesPoints) {
  SupportRegion region;
  EXPECT_TRUE(region.empty());
  EXPECT_EQ(region.reach(Eigen::Vector2d::Zero(), Eigen::Vector2d(5.0, 5.0), 0.01), 1.0);
  ASSERT_TRUE(region.add({0.0, 0.0}));
  ASSERT_TRUE(region.add({1.0, 0.0}));
  region.makeHull();
  EXPECT_TRUE(region.empty());  // two points bound nothing
  region.clear();
  for (int k = 0; k < SupportRegion::kCapacity; ++k)
    ASSERT_TRUE(region.add({std::cos(0.1 * k), std::sin(0.1 * k)}));
  EXPECT_FALSE(region.add({0.0, 0.0}));
  region.makeHull();
  EXPECT_EQ(region.size(), SupportRegion::kCapacity);  // all on a circle arc: all corners
}

}  // namespace
}  // namespace mcid
