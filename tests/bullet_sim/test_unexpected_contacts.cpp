// Unexpected contacts: the robot's contacts with the world that no expected (plan) surface
// explains are reported per link with the obstacle, time, impulse and force; the soles standing
// on the floor are not, unless they are not expected; the log marks them per tick.
#include <algorithm>
#include <cmath>
#include <string>

#include "talos_rig.hpp"
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"

namespace mcid::test {
namespace {

const UnexpectedContactRecord* recordOf(const RunSummary& s, const std::string& link) {
  for (const auto& r : s.unexpected_contacts)
    if (r.link == link) return &r;
  return nullptr;
}

double metric(const RunSummary& s, const std::string& name) {
  for (const auto& [n, v] : s.metrics)
    if (n == name) return v;
  ADD_FAILURE() << "no metric " << name;
  return 0.0;
}

/// A wall along x whose inner face is `intrusion` m inside TALOS's left arm at its widest (the
/// upper arm at y = 0.5024 m in the default posture, `mcid clearance`).
StaticBox wallAtTheLeftArm(double intrusion) {
  StaticBox b;
  b.name = "wall";
  b.size = {1.0, 0.1, 0.3};
  b.pose.translation() = Eigen::Vector3d(0.0, 0.5024 - intrusion + 0.05, 1.1);
  b.friction = 0.5;
  return b;
}

TEST(UnexpectedContacts, AStandOnTheFloorHasNone) {
  TalosRig rig;
  ClosedLoop& loop = rig.holdLoop(0.5);
  while (loop.tick()) {
  }
  const RunSummary s = loop.summary();
  EXPECT_TRUE(s.unexpected_contacts.empty());
  EXPECT_EQ(metric(s, "unexpected_contacts"), 0.0);
  EXPECT_EQ(metric(s, "unexpected_contact_impulse"), 0.0);
  EXPECT_TRUE(std::isnan(metric(s, "unexpected_contact_first_time")));
}

TEST(UnexpectedContacts, AnArmPressedOnAWallIsReportedWithItsObstacle) {
  TalosRig rig(
      [](Scenario& s, PlantOptions&) { s.world.extra_boxes.push_back(wallAtTheLeftArm(0.003)); });
  ClosedLoop& loop = rig.holdLoop(0.5);
  while (loop.tick()) {
  }
  const RunSummary s = loop.summary();
  const UnexpectedContactRecord* arm = recordOf(s, "arm_left_3_link");
  ASSERT_NE(arm, nullptr) << "links: " << s.unexpected_contacts.size();
  ASSERT_EQ(arm->obstacles.size(), 1u);
  EXPECT_EQ(arm->obstacles[0], "wall");
  EXPECT_GE(arm->episodes, 1);
  EXPECT_LT(arm->first_time, 0.01);
  EXPECT_GT(arm->impulse, 0.0);
  EXPECT_GT(arm->max_force, 0.0);
  EXPECT_EQ(recordOf(s, "leg_left_6_link"), nullptr);  // the soles are expected
  EXPECT_EQ(recordOf(s, "leg_right_6_link"), nullptr);
  EXPECT_GE(metric(s, "unexpected_contacts"), 1.0);
  EXPECT_NEAR(metric(s, "unexpected_contact_first_time"), arm->first_time, 1e-12);
  double impulse = 0.0;
  for (const auto& r : s.unexpected_contacts) impulse += r.impulse;
  EXPECT_NEAR(metric(s, "unexpected_contact_impulse"), impulse, 1e-12);
  // The log marks it: links in contact, their force, the strongest link and point.
  const LogRegistry& reg = loop.registry();
  auto column = [&](const std::string& name) {
    const auto& names = reg.names();
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return static_cast<std::size_t>(it - names.begin());
  };
  const std::size_t links = column("unexpected_links"), force = column("unexpected_force"),
                    link = column("unexpected_link"), y = column("unexpected_point_y");
  const LogBuffer& log = loop.log();
  const double* last = log.row(log.rows() - 1);
  EXPECT_GE(last[links], 1.0);
  EXPECT_GT(last[force], 0.0);
  EXPECT_EQ(rig.model.body(static_cast<int>(last[link])).name.rfind("arm_left", 0), 0u);
  EXPECT_NEAR(last[y], 0.5024 - 0.003, 0.01);  // on the wall's face
}

TEST(UnexpectedContacts, ASurfaceThatIsNotExpectedIsUnexpected) {
  TalosRig rig([](Scenario&, PlantOptions& o) { o.expected_surfaces = {"left_sole"}; });
  ClosedLoop& loop = rig.holdLoop(0.2);
  while (loop.tick()) {
  }
  const RunSummary s = loop.summary();
  ASSERT_NE(recordOf(s, "leg_right_6_link"), nullptr);
  EXPECT_EQ(recordOf(s, "leg_right_6_link")->obstacles, std::vector<std::string>{"floor"});
  EXPECT_EQ(recordOf(s, "leg_left_6_link"), nullptr);
  EXPECT_EQ(recordOf(s, "leg_right_6_link")->episodes, 1);  // one continuous contact
}

TEST(UnexpectedContacts, AnUnknownExpectedSurfaceIsAnError) {
  auto unknown = [](Scenario&, PlantOptions& o) { o.expected_surfaces = {"left_foot"}; };
  EXPECT_THROW(TalosRig{unknown}, InputError);
}

}  // namespace
}  // namespace mcid::test

namespace mcid::test {
namespace {

// TALOS's torso box (its mesh's bounding box, shoulders included) overlaps its elbow's box when
// the arms hang: such a pair would start with one violent depenetration impulse, so the plant
// refuses it, naming the pair (the collision walks list the pairs that start apart).
TEST(SelfCollisionPairs, APairThatOverlapsAtTheStartIsRefused) {
  auto overlapping = [](Scenario& s, PlantOptions&) {
    s.initial_state.posture = {{"arm_left_2_joint", 0.01}};
    s.self_collision_pairs = {{"arm_left_4_link", "torso_2_link"}};
  };
  try {
    TalosRig rig{overlapping};
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(torso_2_link, arm_left_4_link) overlaps by"),
              std::string::npos)
        << e.what();
  }
  auto apart = [](Scenario& s, PlantOptions&) {
    s.self_collision_pairs = {{"arm_left_3_link", "base_link"}, {"arm_left_7_link", "base_link"}};
  };
  EXPECT_NO_THROW(TalosRig{apart});
}

}  // namespace
}  // namespace mcid::test
