// The shipped worlds' geometry: the paper's dimensions (section 5), seeded determinism, errors.
#include <cmath>

#include <gtest/gtest.h>

#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::test {
namespace {

const StaticBox& named(const WorldGeometry& w, const std::string& name) {
  const int i = w.find(name);
  EXPECT_GE(i, 0) << name;
  return w.boxes.at(static_cast<std::size_t>(std::max(i, 0)));
}

double topOf(const StaticBox& b) { return b.pose.translation().z() + 0.5 * b.size.z(); }

TEST(WorldBuilders, FlatFloorTopIsZero) {
  const WorldGeometry w = buildWorld(WorldConfig{}, 0);
  ASSERT_EQ(w.boxes.size(), 1u);
  EXPECT_NEAR(topOf(named(w, "floor")), 0.0, 1e-12);
  EXPECT_TRUE(named(w, "floor").ground);
}

TEST(WorldBuilders, ScaffoldInnerWidthAndRailHeight) {
  WorldConfig cfg;
  cfg.kind = WorldKind::kScaffold;
  const WorldGeometry w = buildWorld(cfg, 0);
  const StaticBox& left = named(w, "guardrail_left");
  const StaticBox& right = named(w, "guardrail_right");
  const double inner = (left.pose.translation().y() - 0.5 * left.size.y()) -
                       (right.pose.translation().y() + 0.5 * right.size.y());
  EXPECT_NEAR(inner, 0.866, 1e-12);  // paper 5.1 b
  EXPECT_NEAR(left.pose.translation().z(), cfg.scaffold.rail_height, 1e-12);
  EXPECT_FALSE(left.ground);
}

TEST(WorldBuilders, UnevenTilesAreSeededAndBounded) {
  WorldConfig cfg;
  cfg.kind = WorldKind::kUneven;
  cfg.uneven.amplitude = 0.02;
  const WorldGeometry a = buildWorld(cfg, 7), b = buildWorld(cfg, 7), c = buildWorld(cfg, 8);
  ASSERT_EQ(a.boxes.size(), b.boxes.size());
  bool differs = false;
  double max_top = 0.0;
  for (std::size_t i = 0; i < a.boxes.size(); ++i) {
    EXPECT_EQ(a.boxes[i].pose.translation(), b.boxes[i].pose.translation());
    EXPECT_EQ(a.boxes[i].size, b.boxes[i].size);
    differs = differs || a.boxes[i].size != c.boxes[i].size;
    if (a.boxes[i].name.rfind("tile_", 0) == 0) {
      EXPECT_GE(topOf(a.boxes[i]), 0.0);
      max_top = std::max(max_top, topOf(a.boxes[i]));
    }
  }
  EXPECT_TRUE(differs) << "another seed must give another terrain";
  EXPECT_LE(max_top, 0.02);
  EXPECT_GT(max_top, 0.015);  // 12 x 6 tiles: the maximum comes close to the amplitude
  const StaticBox& left = named(a, "entrance_post_left");
  const StaticBox& right = named(a, "entrance_post_right");
  const double gap = (left.pose.translation().y() - 0.5 * left.size.y()) -
                     (right.pose.translation().y() + 0.5 * right.size.y());
  EXPECT_NEAR(gap, 0.62, 1e-12);  // paper 5.1 c
}

TEST(WorldBuilders, GuardrailPlatePassesThroughThePalmContacts) {
  WorldConfig cfg;
  cfg.kind = WorldKind::kGuardrail;
  const WorldGeometry w = buildWorld(cfg, 0);
  const StaticBox& plate = named(w, "slanted_plate");
  const Eigen::Vector3d n = guardrailPlateNormal();
  EXPECT_NEAR(n.x(), -std::sin(M_PI / 4), 1e-15);
  EXPECT_NEAR(n.z(), std::cos(M_PI / 4), 1e-15);
  // The box's +z face is the surface: its normal is n and it contains (0.45, ±0.25, 1.25).
  EXPECT_NEAR((plate.pose.linear().col(2) - n).norm(), 0.0, 1e-15);
  const Eigen::Vector3d face_centre = plate.pose * Eigen::Vector3d(0, 0, 0.5 * plate.size.z());
  for (double y : {-0.25, 0.25}) {
    const Eigen::Vector3d palm(0.45, y, 1.25);
    EXPECT_NEAR(n.dot(palm - face_centre), 0.0, 1e-12);  // on the surface plane
    const Eigen::Vector3d local = plate.pose.inverse() * palm;
    EXPECT_LE(std::abs(local.x()), 0.5 * plate.size.x());  // and within the plate
    EXPECT_LE(std::abs(local.y()), 0.5 * plate.size.y());
  }
  EXPECT_GE(plate.size.y(), 3.0);  // long along y: the robot moves sideways along +y
}

TEST(WorldBuilders, GuardrailSlopeTurnsThePlateAboutY) {
  WorldConfig cfg;
  cfg.kind = WorldKind::kGuardrail;
  cfg.guardrail.slope_deg = 0.0;  // level plate: the surface faces straight up
  cfg.guardrail.contact_z = 1.0;
  const WorldGeometry w = buildWorld(cfg, 0);
  const StaticBox& plate = named(w, "slanted_plate");
  EXPECT_NEAR((plate.pose.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
  const Eigen::Vector3d top = plate.pose * Eigen::Vector3d(0, 0, 0.5 * plate.size.z());
  EXPECT_NEAR(top.z(), 1.0, 1e-12);
  EXPECT_NEAR((guardrailPlateNormal(30.0) - Eigen::Vector3d(-0.5, 0, std::sqrt(0.75))).norm(), 0.0,
              1e-15);
  cfg.guardrail.slope_deg = 90.0;
  EXPECT_THROW(buildWorld(cfg, 0), InputError);
}

TEST(WorldBuilders, PassagesAreTheGapsBetweenTheObstaclesInnerFaces) {
  WorldConfig cfg;
  cfg.kind = WorldKind::kScaffold;
  cfg.scaffold.width = 0.9;
  const WorldGeometry s = buildWorld(cfg, 0);
  ASSERT_EQ(s.passages.size(), 1u);
  const Passage& rails = s.passages[0];
  const StaticBox& left = named(s, "guardrail_left");
  EXPECT_EQ(rails.name, "guardrails");
  EXPECT_NEAR(rails.y_left, left.pose.translation().y() - 0.5 * left.size.y(), 1e-12);
  EXPECT_NEAR(rails.width(), 0.9, 1e-12);
  EXPECT_NEAR(rails.z_min, left.pose.translation().z() - 0.5 * left.size.z(), 1e-12);
  EXPECT_NEAR(rails.z_max, left.pose.translation().z() + 0.5 * left.size.z(), 1e-12);
  EXPECT_NEAR(left.friction, cfg.obstacle_friction, 0.0);  // obstacles: their own friction
  EXPECT_NEAR(named(s, "floor").friction, cfg.floor_friction, 0.0);

  cfg.kind = WorldKind::kUneven;
  const WorldGeometry u = buildWorld(cfg, 3);
  ASSERT_EQ(u.passages.size(), 1u);
  const StaticBox& post = named(u, "entrance_post_right");
  EXPECT_EQ(u.passages[0].name, "entrance");
  EXPECT_NEAR(u.passages[0].y_right, post.pose.translation().y() + 0.5 * post.size.y(), 1e-12);
  EXPECT_NEAR(u.passages[0].width(), 0.62, 1e-12);
  EXPECT_NEAR(u.passages[0].z_max, 2.0, 1e-12);

  cfg.uneven.entrance = false;  // the tiles only
  const WorldGeometry tiles = buildWorld(cfg, 3);
  EXPECT_TRUE(tiles.passages.empty());
  EXPECT_LT(tiles.find("entrance_post_left"), 0);
  EXPECT_LT(tiles.find("entrance_beam"), 0);
  EXPECT_EQ(tiles.boxes.size(), u.boxes.size() - 3);
}

TEST(WorldBuilders, BadParametersNameTheKey) {
  WorldConfig cfg;
  cfg.kind = WorldKind::kScaffold;
  cfg.scaffold.width = -1.0;
  try {
    buildWorld(cfg, 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scaffold.width"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mcid::test
