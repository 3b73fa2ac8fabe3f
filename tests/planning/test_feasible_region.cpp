// CoM feasible regions against independent oracles: convex hull, closed-form pinch, monotonicity,
// membership by a separately formulated LP, invariances, LP count, bad input.
#include <cmath>

#include "eigen_compare.hpp"
#include "independent_static_lp.hpp"
#include "seeded_rng.hpp"
#include "stance_fixtures.hpp"
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/planning/feasible_region.hpp"

namespace mcid::test {
namespace {

Polygon2d cornersHull(const StaticStance& s) {
  std::vector<Eigen::Vector2d> pts;
  for (const auto& c : s.contacts)
    for (std::size_t k = 0; k < c.vertices.size(); ++k) pts.push_back(c.vertexInWorld(k).head<2>());
  return convexHull(pts);
}

double maxAlong(const Polygon2d& p, const Eigen::Vector2d& d) {
  double m = -1e300;
  for (const auto& v : p) m = std::max(m, d.dot(v));
  return m;
}

// Every vertex of `inner` lies in `outer` (tolerance 1e-6 m).
::testing::AssertionResult isSubset(const Polygon2d& inner, const Polygon2d& outer) {
  for (const auto& v : inner)
    if (!contains(outer, v, 1e-6))
      return ::testing::AssertionFailure()
             << "vertex (" << v.transpose() << ") is " << signedDistance(outer, v) << " m outside";
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(FrictionPyramid, GeneratorsSpanTheDiamondPyramid) {
  const Eigen::Matrix3d R = rpy(0.3, -0.7, 1.1);
  const double mu = 0.6;
  const auto beta = frictionPyramidGenerators(R, mu);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(beta.col(j).norm(), 1.0, 1e-15);
    const double fn = beta.col(j).dot(R.col(2));
    EXPECT_NEAR(fn, 1.0 / std::sqrt(1 + mu * mu), 1e-15);
    // Each generator lies on the boundary |f·t_x| + |f·t_y| = μ f·n: pure-x ratio is μ.
    EXPECT_NEAR(std::abs(beta.col(j).dot(R.col(0))) + std::abs(beta.col(j).dot(R.col(1))), mu * fn,
                1e-15);
  }
}

TEST(FrictionPyramid, WrenchMatrixIsForceAndMomentAboutThePoint) {
  const ContactSurface s = palm("p", 0.25, 0.7);
  const Eigen::Vector3d about(0.1, -0.2, 0.3);
  const Eigen::MatrixXd W = contactWrenchMatrix(s, about);
  ASSERT_EQ(W.cols(), 16);
  SeededRng rng(3);
  const Eigen::VectorXd rho = rng.uniformVector(16, 0.0, 1.0);
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  const auto beta = frictionPyramidGenerators(s.R_WS, s.friction);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d fk = beta * rho.segment<4>(4 * k);
    f += fk;
    n += (s.vertexInWorld(k) - about).cross(fk);
  }
  EXPECT_TRUE(nearAbs(W.topRows<3>() * rho, f, 1e-14));
  EXPECT_TRUE(nearAbs(W.bottomRows<3>() * rho, n, 1e-14));
}

// Oracle 1: coplanar horizontal contacts give the convex hull of the corners, for any μ.
TEST(FeasibleRegion, CoplanarFeetGiveTheHullOfTheCorners) {
  for (double mu : {0.0, 0.3, 0.7, 1.5}) {
    StaticStance parallel = feetStance(mu);
    StaticStance staggered = feetStance(mu);
    staggered.contacts = {sole("l", 0.12, 0.1, 0.3, mu), sole("r", -0.05, -0.09, -0.2, mu)};
    for (const StaticStance* s : {&parallel, &staggered}) {
      const FeasibleRegion r = computeFeasibleRegion(*s);
      ASSERT_EQ(r.status, RegionStatus::kOk);
      const Polygon2d hull = cornersHull(*s);
      EXPECT_LT(hausdorffDistance(r.vertices, hull), 1e-7) << "mu " << mu;
      EXPECT_EQ(r.vertices.size(), hull.size());
      EXPECT_GT(signedArea(r.vertices), 0.0);  // counter-clockwise
      // Exact mode costs one LP per vertex and one per edge, less one per tie (an LP whose
      // direction is normal to a region edge finalises that edge with its answer).
      EXPECT_LE(r.lp_count, 2 * static_cast<int>(r.vertices.size())) << "mu " << mu;
      EXPECT_GE(r.lp_count, 2 * static_cast<int>(r.vertices.size()) - 3) << "mu " << mu;
    }
  }
}

// Oracle 2: with μ = 0 contacts at different heights still give the hull; with μ > 0 a superset.
TEST(FeasibleRegion, FrictionlessStepsGiveTheHull) {
  StaticStance s = feetStance(0.0);
  s.contacts[0].p_WS.z() = 0.15;
  s.contacts[0].p_WS.x() = 0.25;
  const FeasibleRegion r0 = computeFeasibleRegion(s);
  ASSERT_EQ(r0.status, RegionStatus::kOk);
  EXPECT_LT(hausdorffDistance(r0.vertices, cornersHull(s)), 1e-7);
  for (auto& c : s.contacts) c.friction = 0.8;
  const FeasibleRegion r1 = computeFeasibleRegion(s);
  EXPECT_TRUE(isSubset(cornersHull(s), r1.vertices));
}

// Oracle 3, closed form ("pinch"): two horizontal strips at x1 (z = 0) and x2 = x1 + L
// (z = Δz), width w, both spanning y ∈ [−b, b]. Internal squeeze forces with v1 = v2 = mg/2
// extend the x range to [x1 − w/2 − e, x2 + w/2 + e], e = max(0, (μ Δz − L) / 2). mcid's pyramid
// lets a pure x friction force reach μ (the notes' inner pyramid has μ/√2 there). When the
// strips are stacked (L = 0) the same squeeze along y grows the y range by μ Δz / 2; with L > 0
// the y squeeze would also need a yaw moment, so no simple closed form holds there.
TEST(FeasibleRegion, PinchMatchesClosedForm) {
  const double w = 0.04, b = 0.1;
  int cases = 0;
  for (double L : {0.0, 0.05, 0.2, 0.5})
    for (double dz : {0.1, 0.4, 0.8})
      for (double mu : {0.2, 0.6, 1.0}) {
        StaticStance s;
        s.contacts = {rectangle("low", {0.0, 0.0, 0.0}, Eigen::Matrix3d::Identity(), w, 2 * b, mu),
                      rectangle("high", {L, 0.0, dz}, Eigen::Matrix3d::Identity(), w, 2 * b, mu)};
        const FeasibleRegion r = computeFeasibleRegion(s);
        ASSERT_EQ(r.status, RegionStatus::kOk);
        const double e = std::max(0.0, (mu * dz - L) / 2);
        EXPECT_NEAR(maxAlong(r.vertices, {1, 0}), L + w / 2 + e, 1e-7)
            << L << " " << dz << " " << mu;
        EXPECT_NEAR(-maxAlong(r.vertices, {-1, 0}), -w / 2 - e, 1e-7)
            << L << " " << dz << " " << mu;
        if (L == 0.0) {
          EXPECT_NEAR(maxAlong(r.vertices, {0, 1}), b + mu * dz / 2, 1e-7);
          EXPECT_NEAR(-maxAlong(r.vertices, {0, -1}), -b - mu * dz / 2, 1e-7);
        }
        ++cases;
      }
  EXPECT_EQ(cases, 36);
}

// Oracle 4: frictionless slanted hands whose normals cannot cancel carry nothing.
TEST(FeasibleRegion, FrictionlessHandsAddNothing) {
  const FeasibleRegion r = computeFeasibleRegion(fourContactStance(0.0));
  ASSERT_EQ(r.status, RegionStatus::kOk);
  EXPECT_LT(hausdorffDistance(r.vertices, cornersHull(feetStance(0.0))), 1e-7);
}

// Oracle 5: monotone in μ, under added contacts, and under added caps.
TEST(FeasibleRegion, MonotoneInFrictionContactsAndCaps) {
  const FeasibleRegion feet = computeFeasibleRegion(feetStance(0.6));
  Polygon2d previous = feet.vertices;
  for (double mu : {0.5, 0.6, 0.7, 0.9}) {
    const FeasibleRegion r = computeFeasibleRegion(fourContactStance(mu));
    ASSERT_EQ(r.status, RegionStatus::kOk);
    EXPECT_TRUE(isSubset(previous, r.vertices)) << "mu " << mu;
    EXPECT_GT(signedArea(r.vertices), signedArea(previous) + 1e-3) << "mu " << mu;
    previous = r.vertices;
  }
  StaticStance three = feetStance(0.6);
  three.contacts.push_back(palm("left_palm", 0.25, 0.6));
  const FeasibleRegion r3 = computeFeasibleRegion(three);
  const FeasibleRegion r4 = computeFeasibleRegion(fourContactStance(0.6));
  EXPECT_TRUE(isSubset(feet.vertices, r3.vertices));
  EXPECT_TRUE(isSubset(r3.vertices, r4.vertices));
  StaticStance capped = fourContactStance(0.6);
  const double mg = capped.mass * capped.gravity;
  capped.max_normal_force = {kLpInfinity, kLpInfinity, 0.15 * mg, 0.15 * mg};
  const FeasibleRegion rc = computeFeasibleRegion(capped);
  ASSERT_EQ(rc.status, RegionStatus::kOk);
  EXPECT_TRUE(isSubset(rc.vertices, r4.vertices));
  EXPECT_LT(signedArea(rc.vertices), signedArea(r4.vertices) - 1e-3);
  EXPECT_TRUE(isSubset(feet.vertices, rc.vertices));
}

// Oracle 7: 1 cm inside the polygon is feasible and 1 cm outside is not, by an LP written
// independently (force variables, H-form friction, GLPK with presolve).
TEST(FeasibleRegion, MembershipAgreesWithIndependentLp) {
  StaticStance capped = fourContactStance(0.6);
  capped.max_normal_force = {kLpInfinity, kLpInfinity, 300.0, 300.0};
  StaticStance stepped = feetStance(0.7);
  stepped.contacts[0].p_WS = {0.3, 0.1, 0.2};
  stepped.contacts[0].R_WS = rpy(0.1, -0.2, 0.3);
  int probes = 0;
  for (const StaticStance& s :
       {feetStance(0.7), fourContactStance(0.5), fourContactStance(0.8), capped, stepped}) {
    const FeasibleRegion r = computeFeasibleRegion(s);
    ASSERT_EQ(r.status, RegionStatus::kOk);
    const Polygon2d inside = offsetConvexPolygon(r.vertices, -0.01);
    const Polygon2d outside = offsetConvexPolygon(r.vertices, 0.01);
    for (std::size_t i = 0; i < r.vertices.size(); ++i) {
      EXPECT_TRUE(independentlyFeasible(s, inside[i])) << inside[i].transpose();
      EXPECT_FALSE(independentlyFeasible(s, outside[i])) << outside[i].transpose();
      // Edge midpoints pushed 1 cm in and out.
      const Eigen::Vector2d a = r.vertices[i], b = r.vertices[(i + 1) % r.vertices.size()];
      const Eigen::Vector2d n = Eigen::Vector2d(b.y() - a.y(), a.x() - b.x()).normalized();
      EXPECT_TRUE(independentlyFeasible(s, 0.5 * (a + b) - 0.01 * n));
      EXPECT_FALSE(independentlyFeasible(s, 0.5 * (a + b) + 0.01 * n));
      // mcid's own fixed-CoM query agrees.
      EXPECT_TRUE(isStaticallyFeasible(s, inside[i]));
      EXPECT_FALSE(isStaticallyFeasible(s, outside[i]));
      probes += 6;
    }
  }
  EXPECT_GT(probes, 100);
}

// Oracle 6: translating and yawing every contact moves the region rigidly; mass does not matter
// without caps; a mirror-symmetric stance gives a mirror-symmetric region.
TEST(FeasibleRegion, InvariantUnderRigidMotionMassAndMirror) {
  const StaticStance base = fourContactStance(0.7);
  const FeasibleRegion r = computeFeasibleRegion(base);
  ASSERT_EQ(r.status, RegionStatus::kOk);
  const double yaw = 0.7;
  const Eigen::Vector3d shift(1.5, -2.0, 0.3);
  const Eigen::Matrix3d Rz = rpy(0, 0, yaw);
  StaticStance moved = base;
  moved.mass = 20.0;
  for (auto& c : moved.contacts) {
    c.p_WS = Rz * c.p_WS + shift;
    c.R_WS = Rz * c.R_WS;
  }
  const FeasibleRegion rm = computeFeasibleRegion(moved);
  Polygon2d expected;
  for (const auto& v : r.vertices)
    expected.push_back(Rz.topLeftCorner<2, 2>() * v + shift.head<2>());
  EXPECT_LT(hausdorffDistance(rm.vertices, expected), 1e-7);
  Polygon2d mirrored;
  for (const auto& v : r.vertices) mirrored.push_back({v.x(), -v.y()});
  EXPECT_LT(hausdorffDistance(r.vertices, mirrored), 1e-7);
}

TEST(FeasibleRegion, AreaToleranceGivesAnInnerOuterSandwich) {
  const StaticStance s = fourContactStance(0.6);
  const FeasibleRegion exact = computeFeasibleRegion(s);
  FeasibleRegionSettings coarse;
  coarse.area_tolerance = 1e-3;
  const FeasibleRegion r = computeFeasibleRegion(s, coarse);
  EXPECT_LT(r.lp_count, exact.lp_count);
  EXPECT_TRUE(isSubset(r.vertices, exact.vertices));
  EXPECT_TRUE(isSubset(exact.vertices, r.outer));
  EXPECT_LE(signedArea(r.outer) - signedArea(r.vertices), 1e-3 + 1e-9);
}

TEST(FeasibleRegion, ImpossibleAndUnboundedStancesAreReported) {
  StaticStance ceiling;
  ceiling.contacts = {rectangle("ceiling", {0, 0, 2}, rpy(M_PI, 0, 0), 0.2, 0.2, 0.5)};
  EXPECT_EQ(computeFeasibleRegion(ceiling).status, RegionStatus::kEmpty);
  EXPECT_FALSE(isStaticallyFeasible(ceiling, {0, 0}));
  // Two facing walls with friction: squeezing holds the CoM anywhere along x.
  StaticStance walls;
  walls.contacts = {rectangle("w1", {-0.5, 0, 1}, rpy(0, M_PI / 2, 0), 0.2, 0.2, 1.0),
                    rectangle("w2", {0.5, 0, 1}, rpy(0, -M_PI / 2, 0), 0.2, 0.2, 1.0)};
  EXPECT_EQ(computeFeasibleRegion(walls).status, RegionStatus::kUnbounded);
}

TEST(FeasibleRegion, BadStancesGetClearErrors) {
  auto message = [](const StaticStance& s) -> std::string {
    try {
      computeFeasibleRegion(s);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message(StaticStance{}).find("expected at least one contact"), std::string::npos);
  StaticStance s = feetStance(0.7);
  s.contacts[1].friction = -0.1;
  EXPECT_NE(message(s).find("contact 1 'right_sole': friction coefficient must be finite and >= 0"),
            std::string::npos)
      << message(s);
  s = feetStance(0.7);
  s.contacts[0].vertices = {{0, 0}, {0.1, 0}, {0.2, 0}};
  EXPECT_NE(message(s).find("contact 0 'left_sole': polygon must be counter-clockwise with "
                            "non-zero area"),
            std::string::npos)
      << message(s);
  s = feetStance(0.7);
  s.contacts[0].vertices = {{0, 0}, {0.1, 0}};
  EXPECT_NE(message(s).find("needs at least 3 vertices"), std::string::npos);
  s = feetStance(0.7);
  s.contacts[0].vertices = {{0, 0}, {0.1, 0}, {0.02, 0.02}, {0, 0.1}};
  EXPECT_NE(message(s).find("must be convex"), std::string::npos) << message(s);
  s = feetStance(0.7);
  s.contacts[0].p_WS.x() = std::nan("");
  EXPECT_NE(message(s).find("pose must be finite"), std::string::npos);
  s = feetStance(0.7);
  s.mass = 0.0;
  EXPECT_NE(message(s).find("mass must be > 0"), std::string::npos);
  s = feetStance(0.7);
  s.max_normal_force = {100.0};
  EXPECT_NE(message(s).find("max_normal_force: expected size 2, got 1"), std::string::npos);
}

TEST(Polygon, HullKeepsCornersNearDuplicates) {
  // A corner next to a near-duplicate of another point must survive (the notes' hull bug).
  std::vector<Eigen::Vector2d> pts = {{0, 0},     {1, 0},     {1, 1},   {0, 1},
                                      {0.5, 0.5}, {1, 1e-13}, {0.5, 0}, {1 + 1e-9, 0.5}};
  const Polygon2d h = convexHull(pts);
  ASSERT_EQ(h.size(), 5u);
  EXPECT_NEAR(signedArea(h), 1.0 + 0.5e-9, 1e-12);
  EXPECT_TRUE(contains(h, {0.5, 0.5}));
  EXPECT_FALSE(contains(h, {1.1, 0.5}));
  EXPECT_NEAR(signedDistance(h, {2, 0.5}), 1.0 - 1e-9, 1e-12);
  const Polygon2d grown = offsetConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.1);
  EXPECT_NEAR(signedArea(grown), 1.44, 1e-12);
}

// Oracle 8: a second LP engine and a second edge order. mcid's dense simplex (the default) and
// GLPK give the same polygon, swept in angular order or refined largest-uncertainty first, each
// within one LP per vertex and one per edge; the fixed-CoM query agrees too.
TEST(FeasibleRegion, BackendsAndEdgeOrdersGiveTheSameRegion) {
  StaticStance capped = fourContactStance(0.6);
  capped.max_normal_force = {kLpInfinity, kLpInfinity, 300.0, 300.0};
  StaticStance stepped = feetStance(0.7);
  stepped.contacts[0].p_WS = {0.3, 0.1, 0.2};
  stepped.contacts[0].R_WS = rpy(0.1, -0.2, 0.3);
  int cases = 0;
  for (const StaticStance& s : {feetStance(0.0), feetStance(0.7), fourContactStance(0.0),
                                fourContactStance(0.5), fourContactStance(0.8), capped, stepped}) {
    FeasibleRegionSettings glpk;
    glpk.lp_backend = LpBackend::kGlpk;
    glpk.edge_order = EdgeOrder::kLargestUncertainty;
    const FeasibleRegion reference = computeFeasibleRegion(s, glpk);
    ASSERT_EQ(reference.status, RegionStatus::kOk);
    for (LpBackend backend : {LpBackend::kDenseSimplex, LpBackend::kGlpk})
      for (EdgeOrder order : {EdgeOrder::kAutomatic, EdgeOrder::kLargestUncertainty}) {
        FeasibleRegionSettings settings;
        settings.lp_backend = backend;
        settings.edge_order = order;
        const FeasibleRegion r = computeFeasibleRegion(s, settings);
        ASSERT_EQ(r.status, RegionStatus::kOk);
        EXPECT_LT(hausdorffDistance(r.vertices, reference.vertices), 1e-9) << cases;
        EXPECT_EQ(r.vertices.size(), reference.vertices.size()) << cases;
        EXPECT_LE(r.lp_count, 2 * static_cast<int>(r.vertices.size())) << cases;
        ++cases;
      }
    const Polygon2d inside = offsetConvexPolygon(reference.vertices, -1e-4);
    const Polygon2d outside = offsetConvexPolygon(reference.vertices, 1e-4);
    for (std::size_t i = 0; i < inside.size(); ++i) {
      EXPECT_TRUE(isStaticallyFeasible(s, inside[i], {}, LpBackend::kDenseSimplex));
      EXPECT_TRUE(isStaticallyFeasible(s, inside[i], {}, LpBackend::kGlpk));
      EXPECT_FALSE(isStaticallyFeasible(s, outside[i], {}, LpBackend::kDenseSimplex));
      EXPECT_FALSE(isStaticallyFeasible(s, outside[i], {}, LpBackend::kGlpk));
    }
  }
  EXPECT_EQ(cases, 28);
  // The empty and the unbounded stance get the same status from both engines.
  StaticStance ceiling;
  ceiling.contacts = {rectangle("ceiling", {0, 0, 2}, rpy(M_PI, 0, 0), 0.2, 0.2, 0.5)};
  StaticStance walls;
  walls.contacts = {rectangle("w1", {-0.5, 0, 1}, rpy(0, M_PI / 2, 0), 0.2, 0.2, 1.0),
                    rectangle("w2", {0.5, 0, 1}, rpy(0, -M_PI / 2, 0), 0.2, 0.2, 1.0)};
  for (LpBackend backend : {LpBackend::kDenseSimplex, LpBackend::kGlpk}) {
    FeasibleRegionSettings settings;
    settings.lp_backend = backend;
    EXPECT_EQ(computeFeasibleRegion(ceiling, settings).status, RegionStatus::kEmpty);
    EXPECT_EQ(computeFeasibleRegion(walls, settings).status, RegionStatus::kUnbounded);
  }
}

}  // namespace mcid::test
