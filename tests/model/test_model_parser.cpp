// URDF → Model: tree, joint order, merged fixed links, inertias, limits, frames, collision shapes,
// name lookups. Expected values come from the URDF text (and TALOS's README), computed here
// independently of the parser.
#include <cmath>

#include "eigen_compare.hpp"
#include "model_test_utils.hpp"
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

/// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
Transform pose(double x, double y, double z, double r, double p, double yaw) {
  return {rpy(r, p, yaw), Eigen::Vector3d(x, y, z)};
}
Eigen::Matrix3d inertia(double ixx, double ixy, double ixz, double iyy, double iyz, double izz) {
  Eigen::Matrix3d I;
  I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return I;
}
/// 6 × 6 spatial inertia at the origin of frame A of a URDF <inertial> whose link sits at X_AL.
Matrix6d spatialInertia(const Transform& X_AL,
                        const Transform& X_LI,
                        double mass,
                        const Eigen::Matrix3d& I_in_inertial_frame) {
  const Transform X_AI = X_AL * X_LI;
  const Eigen::Vector3d c = X_AI.translation;
  const Eigen::Matrix3d I_c = X_AI.rotation * I_in_inertial_frame * X_AI.rotation.transpose();
  Matrix6d out;
  out << mass * Eigen::Matrix3d::Identity(), -mass * skew(c), mass * skew(c),
      I_c - mass * skew(c) * skew(c);
  return out;
}

// --- TALOS -----------------------------------------------------------------------------------

class Talos : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = new Model(buildModelFromUrdf(talosUrdf())); }
  static void TearDownTestSuite() { delete model_; }
  static Model* model_;
};
Model* Talos::model_ = nullptr;

TEST_F(Talos, DimensionsAndMass) {
  EXPECT_EQ(model_->nq(), 37);
  EXPECT_EQ(model_->nv(), 36);
  EXPECT_EQ(model_->jointCount(), 30);
  EXPECT_EQ(model_->bodyCount(), 31);
  EXPECT_EQ(model_->frameCount(), 56);  // every URDF link is a frame
  EXPECT_TRUE(model_->hasFloatingBase());
  EXPECT_EQ(model_->body(0).name, "base_link");
  EXPECT_NEAR(model_->totalMass(), 93.99122, 1e-5);  // README: 93.991 kg
}

TEST_F(Talos, JointOrderIsDepthFirstWithChildrenInJointNameOrder) {
  const auto& names = model_->jointNames();
  ASSERT_EQ(names.size(), 30u);
  // base_link's children by name: leg_left_1, leg_right_1, torso_1; torso_2's: arm_left_1,
  // arm_right_1, head_1 (imu_joint is fixed).
  EXPECT_EQ(names[0], "leg_left_1_joint");
  EXPECT_EQ(names[5], "leg_left_6_joint");
  EXPECT_EQ(names[6], "leg_right_1_joint");
  EXPECT_EQ(names[12], "torso_1_joint");
  EXPECT_EQ(names[13], "torso_2_joint");
  EXPECT_EQ(names[14], "arm_left_1_joint");
  EXPECT_EQ(names[21], "arm_right_1_joint");
  EXPECT_EQ(names[28], "head_1_joint");
  EXPECT_EQ(names[29], "head_2_joint");
  for (JointIndex j = 0; j < model_->jointCount(); ++j) {
    EXPECT_EQ(model_->joint(j).q_index, 7 + j);
    EXPECT_EQ(model_->joint(j).v_index, 6 + j);
    EXPECT_EQ(model_->jointIndex(names[j]), j);
  }
}

TEST_F(Talos, LimitsAsInTheUrdf) {
  const Joint& elbow = model_->joint(model_->jointIndex("arm_left_4_joint"));
  EXPECT_EQ(elbow.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(elbow.lower, -2.234021442552742);
  EXPECT_DOUBLE_EQ(elbow.upper, -0.003490658503988659);
  EXPECT_DOUBLE_EQ(elbow.effort_limit, 70.0);
  EXPECT_DOUBLE_EQ(elbow.velocity_limit, 4.58);
  EXPECT_DOUBLE_EQ(elbow.damping, 1.0);
  EXPECT_TRUE(nearAbs(elbow.axis, Eigen::Vector3d::UnitY(), 0.0));
  EXPECT_TRUE(nearAbs(elbow.placement.translation, Eigen::Vector3d(0.02, 0.0, -0.2782), 1e-15));
  const JointIndex k = model_->jointIndex("leg_left_4_joint");
  EXPECT_DOUBLE_EQ(model_->effortLimits()[k], 400.0);
  EXPECT_DOUBLE_EQ(model_->velocityLimits()[k], 7.0);
  EXPECT_DOUBLE_EQ(model_->lowerPositionLimits()[k], 0.0);
}

TEST_F(Talos, FixedLinksAreMergedAndKeptAsFrames) {
  const BodyIndex foot = model_->bodyIndex("leg_left_6_link");
  const auto& merged = model_->body(foot).merged_links;
  EXPECT_NE(std::find(merged.begin(), merged.end(), "left_sole_link"), merged.end());
  for (const char* name : {"left_sole_link", "right_sole_link", "left_palm_link", "right_palm_link",
                           "imu_link", "wrist_left_ft_link", "left_foot_upper_left",
                           "left_foot_lower_right", "base_link", "leg_left_6_link"})
    EXPECT_TRUE(model_->hasFrame(name)) << name;
  const Frame& sole = model_->frame(model_->frameIndex("left_sole_link"));
  EXPECT_EQ(sole.body, foot);
  EXPECT_TRUE(nearAbs(sole.placement.translation, Eigen::Vector3d(0, 0, -0.107), 1e-15));
  EXPECT_TRUE(nearAbs(sole.placement.rotation, Eigen::Matrix3d::Identity(), 0.0));
  // A body frame is the frame of its moving link.
  const Frame& body_frame = model_->frame(model_->frameIndex("leg_left_6_link"));
  EXPECT_EQ(body_frame.body, foot);
  EXPECT_TRUE(nearAbs(body_frame.placement.translation, Eigen::Vector3d::Zero(), 0.0));
}

TEST_F(Talos, SolePlateBottomFaceIsTheSoleFrame) {
  // README: the sole_plate box (0.2208 x 0.1344 x 0.030) has its bottom face on the sole frame.
  const Body& foot = model_->body(model_->bodyIndex("leg_left_6_link"));
  const Frame& sole = model_->frame(model_->frameIndex("left_sole_link"));
  bool found = false;
  for (const CollisionShape& s : foot.collisions) {
    if (s.kind != CollisionShape::Kind::kBox || std::abs(s.box_size.z() - 0.030) > 1e-9) continue;
    found = true;
    EXPECT_TRUE(
        nearAbs(s.box_size, Eigen::Vector3d(0.2208, 0.1344, 0.030), 1e-4));  // README rounds
    EXPECT_NEAR(s.placement.translation.z() - 0.015, sole.placement.translation.z(), 1e-9);
  }
  EXPECT_TRUE(found);
}

TEST_F(Talos, UnknownNamesSuggestTheClosest) {
  try {
    model_->frameIndex("left_sol_link");
    FAIL() << "no exception";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown frame 'left_sol_link'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("did you mean 'left_sole_link'?"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(model_->jointIndex("knee"), ModelError);
  EXPECT_THROW(model_->bodyIndex("left_sole_link"), ModelError);  // a frame, not a body
  try {
    model_->jointIndex("completely_different_name_xyz");
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
}

// --- mixed_chain.urdf --------------------------------------------------------------------------

TEST(MixedChain, JointsAxesAndLimits) {
  const Model model = buildModelFromUrdf(testUrdf("mixed_chain.urdf"));
  EXPECT_EQ(model.jointNames(),
            (std::vector<std::string>{"hip", "knee_slide", "slider", "spin", "elbow"}));
  EXPECT_EQ(model.nq(), 12);
  EXPECT_EQ(model.nv(), 11);
  const Joint& slider = model.joint(model.jointIndex("slider"));
  EXPECT_EQ(slider.type, JointType::kPrismatic);
  EXPECT_TRUE(nearAbs(slider.axis, Eigen::Vector3d(1, 1, 0.5) / 1.5, 1e-15));
  EXPECT_DOUBLE_EQ(slider.lower, -0.3);
  EXPECT_DOUBLE_EQ(slider.upper, 0.4);
  const Joint& spin = model.joint(model.jointIndex("spin"));
  EXPECT_EQ(spin.type, JointType::kRevolute);
  EXPECT_TRUE(spin.continuous);
  EXPECT_TRUE(std::isinf(spin.lower) && spin.lower < 0);
  EXPECT_TRUE(std::isinf(spin.upper) && spin.upper > 0);
  EXPECT_DOUBLE_EQ(spin.effort_limit, 30.0);
  EXPECT_TRUE(nearAbs(spin.axis, Eigen::Vector3d(0, 0.6, 0.8), 1e-15));
  const Joint& elbow = model.joint(model.jointIndex("elbow"));
  EXPECT_DOUBLE_EQ(elbow.damping, 0.1);
  EXPECT_DOUBLE_EQ(elbow.friction, 0.05);
}

TEST(MixedChain, MovingChildOfAFixedLinkIsPlacedThroughIt) {
  const Model model = buildModelFromUrdf(testUrdf("mixed_chain.urdf"));
  const Body& forearm = model.body(model.bodyIndex("forearm"));
  EXPECT_EQ(forearm.parent, model.bodyIndex("wheel"));
  const Transform expected = pose(0.2, 0, 0, 0, 0.7, 0) * pose(0.1, -0.1, 0.2, -0.4, 0.3, 0.9);
  EXPECT_TRUE(nearAbs(forearm.joint.placement.translation, expected.translation, 1e-15));
  EXPECT_TRUE(nearAbs(forearm.joint.placement.rotation, expected.rotation, 1e-15));
  const Frame& sole = model.frame(model.frameIndex("sole"));
  EXPECT_EQ(sole.body, model.bodyIndex("shin"));
  const Transform sole_expected = pose(0, 0, -0.25, 0, -0.1, 0) * pose(0.03, 0, -0.04, 0, 0, 0);
  EXPECT_TRUE(nearAbs(sole.placement.translation, sole_expected.translation, 1e-15));
  EXPECT_TRUE(nearAbs(sole.placement.rotation, sole_expected.rotation, 1e-15));
  const Frame& tool = model.frame(model.frameIndex("tool_frame"));
  EXPECT_EQ(tool.body, model.bodyIndex("forearm"));
  EXPECT_TRUE(nearAbs(tool.placement.rotation, rpy(0, 0, 1.5708), 1e-15));
}

TEST(MixedChain, MergedInertiaIsTheSumOfTheSpatialInertias) {
  const Model model = buildModelFromUrdf(testUrdf("mixed_chain.urdf"));
  const Body& wheel = model.body(model.bodyIndex("wheel"));
  EXPECT_EQ(wheel.merged_links, std::vector<std::string>{"weight"});
  EXPECT_NEAR(wheel.inertia.mass, 0.8 + 2.5, 1e-15);
  const Matrix6d expected =
      spatialInertia(Transform::identity(), pose(0.0, 0.02, 0.01, 0, 0, 0), 0.8,
                     inertia(0.004, 0.0002, 0.0001, 0.006, -0.0003, 0.004)) +
      spatialInertia(pose(0.2, 0, 0, 0, 0.7, 0), pose(0.05, 0.01, -0.02, 0.2, 0.3, 0.1), 2.5,
                     inertia(0.020, 0.003, -0.002, 0.025, 0.001, 0.018));
  EXPECT_TRUE(nearAbs(wheel.inertia.matrix(), expected, 1e-15));
  // The root body: base's own inertial only (imu_frame is massless).
  const Matrix6d base =
      spatialInertia(Transform::identity(), pose(0.05, -0.02, 0.10, 0.1, 0.2, -0.3), 3.0,
                     inertia(0.050, 0.004, -0.003, 0.060, 0.002, 0.070));
  EXPECT_TRUE(nearAbs(model.body(0).inertia.matrix(), base, 1e-15));
  EXPECT_NEAR(model.totalMass(), 3.0 + 1.2 + 0.8 + 2.5 + 0.6 + 1.5 + 0.9 + 0.4, 1e-14);
}

TEST(MixedChain, CollisionShapesInTheBodyFrame) {
  const Model model = buildModelFromUrdf(testUrdf("mixed_chain.urdf"));
  const Body& wheel = model.body(model.bodyIndex("wheel"));
  ASSERT_EQ(wheel.collisions.size(), 2u);
  EXPECT_EQ(wheel.collisions[0].kind, CollisionShape::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(wheel.collisions[0].radius, 0.1);
  EXPECT_DOUBLE_EQ(wheel.collisions[0].length, 0.03);
  EXPECT_EQ(wheel.collisions[1].kind, CollisionShape::Kind::kSphere);
  EXPECT_EQ(wheel.collisions[1].link, "weight");
  const Transform expected = pose(0.2, 0, 0, 0, 0.7, 0) * pose(0.05, 0, 0, 0, 0, 0);
  EXPECT_TRUE(nearAbs(wheel.collisions[1].placement.translation, expected.translation, 1e-15));
  const Body& base = model.body(0);
  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_TRUE(nearAbs(base.collisions[0].box_size, Eigen::Vector3d(0.3, 0.2, 0.1), 0.0));
}

TEST(MixedChain, FixedBaseOption) {
  const Model model = buildModelFromUrdf(testUrdf("mixed_chain.urdf"), {.floating_base = false});
  EXPECT_FALSE(model.hasFloatingBase());
  EXPECT_EQ(model.body(0).joint.type, JointType::kFixed);
  EXPECT_EQ(model.nq(), 5);
  EXPECT_EQ(model.nv(), 5);
  EXPECT_EQ(model.joint(0).q_index, 0);
}

TEST(BranchingTree, MasslessRootLinkIsMergedWithItsFixedChildren) {
  const Model model = buildModelFromUrdf(testUrdf("branching_tree.urdf"));
  EXPECT_EQ(model.body(0).name, "root_frame");
  EXPECT_EQ(model.body(0).merged_links, (std::vector<std::string>{"torso", "fl_mount"}));
  EXPECT_NEAR(model.body(0).inertia.mass, 8.7, 1e-14);
  EXPECT_EQ(model.jointNames(), (std::vector<std::string>{"fl_hip", "fl_knee", "fr_hip", "fr_roll",
                                                          "rear_yaw", "rl_hip", "rr_hip"}));
  EXPECT_EQ(model.body(model.bodyIndex("fr_wheel")).parent, model.bodyIndex("fr_upper"));
}

TEST(ModelTree, SubtreesAreContiguousAndParentsComeFirst) {
  for (const char* robot : kRobotFiles) {
    const Model model = buildModelFromUrdf(robotPath(robot));
    // Depth-first order: each subtree is a contiguous index range starting at its root.
    std::vector<int> end(model.bodyCount());
    for (BodyIndex b = model.bodyCount() - 1; b >= 0; --b) {
      end[b] = b + 1;
      for (BodyIndex c : model.children(b)) end[b] = std::max(end[b], end[c]);
    }
    for (BodyIndex b = 1; b < model.bodyCount(); ++b) {
      const BodyIndex p = model.body(b).parent;
      EXPECT_LT(p, b) << robot;
      EXPECT_LE(end[b], end[p]) << robot;
    }
    for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
      const auto& ch = model.children(b);
      for (std::size_t i = 1; i < ch.size(); ++i)
        EXPECT_LT(model.body(ch[i - 1]).joint.name, model.body(ch[i]).joint.name) << robot;
    }
  }
}

TEST(ModelConstruction, RejectsInconsistentDescriptions) {
  Body root;
  root.name = "root";
  root.joint.type = JointType::kFree;
  root.inertia = {1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
  Body child = root;
  child.name = "child";
  child.parent = 0;
  child.joint.name = "j";
  child.joint.type = JointType::kRevolute;
  EXPECT_NO_THROW(Model("ok", {root, child}, {}));
  Body bad_parent = child;
  bad_parent.parent = 1;
  EXPECT_THROW(Model("m", {root, bad_parent}, {}), ModelError);
  Body massless = child;
  massless.inertia.mass = 0.0;
  EXPECT_THROW(Model("m", {root, massless}, {}), ModelError);
  Body zero_axis = child;
  zero_axis.joint.axis.setZero();
  EXPECT_THROW(Model("m", {root, zero_axis}, {}), ModelError);
  EXPECT_THROW(Model("m", {root, child, child}, {}), ModelError);  // duplicate names
  EXPECT_THROW(Model("m", {root, child}, {Frame{"f", 2, {}}}), ModelError);
  const Model m("ok", {root, child}, {});
  EXPECT_EQ(m.frameCount(), 2);  // body frames added
  EXPECT_THROW(m.frame(2), ModelError);
  EXPECT_THROW(m.joint(1), ModelError);
  EXPECT_THROW(Data(m, {0, 7}), ModelError);
  EXPECT_TRUE(nearAbs(m.withGravity(Eigen::Vector3d(0, 0, -1.62)).gravity(),
                      Eigen::Vector3d(0, 0, -1.62), 0.0));
}

}  // namespace
}  // namespace mcid::test
