// collisionExtentInSlab: the robot's width inside a horizontal slab, against closed forms for
// boxes (axis-aligned and tilted), spheres, cylinders and mesh hulls (a box's corners among
// interior points), and on TALOS and JVRC-1, whose colliders are meshes (mirror symmetry).
#include <cmath>

#include "model_test_utils.hpp"
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/model/collision_extent.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

/// A fixed-base model whose only link carries `collision` (URDF <collision> contents).
Model oneShape(const std::string& collision) {
  const std::string xml = R"(<robot name="shape"><link name="base">
    <inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision>)" + collision +
                          R"(</collision></link></robot>)";
  return buildModelFromUrdfString(xml, "shape.urdf", UrdfOptions{false});
}

SlabExtent extentOf(const Model& m,
                    double z0,
                    double z1,
                    const Eigen::Vector3d& d = Eigen::Vector3d::UnitY()) {
  Data data(m);
  forwardKinematics(m, data, neutralConfiguration(m));
  return collisionExtentInSlab(m, data, z0, z1, d);
}

TEST(CollisionExtent, AxisAlignedBoxIsItsHalfWidthInsideAndEmptyOutside) {
  const Model m =
      oneShape(R"(<origin xyz="0 0.1 1"/><geometry><box size="0.2 0.4 0.6"/></geometry>)");
  const SlabExtent e = extentOf(m, 0.9, 1.0);
  ASSERT_FALSE(e.empty);
  EXPECT_NEAR(e.min, -0.1, 1e-12);
  EXPECT_NEAR(e.max, 0.3, 1e-12);
  EXPECT_NEAR(e.width(), 0.4, 1e-12);
  EXPECT_EQ(e.min_body, 0);
  EXPECT_TRUE(extentOf(m, 1.31, 1.5).empty);  // the box ends at z = 1.3
  EXPECT_NEAR(extentOf(m, 0.0, 0.0, Eigen::Vector3d::UnitX()).width(), 0.0, 0.0);
  EXPECT_NEAR(extentOf(m, 0.0, 2.0, Eigen::Vector3d::UnitX()).width(), 0.2, 1e-12);
}

TEST(CollisionExtent, TiltedBoxFollowsItsSlopedFaces) {
  // A 0.2 x 0.2 (y, z) square rotated 45 deg about x: a diamond with corners at y = +-0.1414 on
  // z = 0 and z = +-0.1414 on y = 0. In the slab [0.05, 0.1] its reach is that of the edges at
  // z = 0.05: |y| = 0.1414 - 0.05.
  const Model m = oneShape(R"(<origin rpy="0.7853981633974483 0 0"/>
      <geometry><box size="1 0.2 0.2"/></geometry>)");
  const double c = 0.1 * std::sqrt(2.0);
  const SlabExtent e = extentOf(m, 0.05, 0.1);
  EXPECT_NEAR(e.max, c - 0.05, 1e-12);
  EXPECT_NEAR(e.min, -(c - 0.05), 1e-12);
  EXPECT_NEAR(extentOf(m, -1.0, 1.0).width(), 2.0 * c, 1e-12);  // the whole diamond
  EXPECT_NEAR(extentOf(m, 0.0, 0.0).width(), 2.0 * c, 1e-12);   // a plane through the corners
}

TEST(CollisionExtent, SphereIsItsCircleAtTheNearestSlabHeight) {
  const Model m = oneShape(R"(<origin xyz="0 0 1"/><geometry><sphere radius="0.3"/></geometry>)");
  EXPECT_NEAR(extentOf(m, 0.5, 1.5).width(), 0.6, 1e-12);
  EXPECT_NEAR(extentOf(m, 1.2, 1.5).max, std::sqrt(0.09 - 0.04), 1e-12);
  EXPECT_NEAR(extentOf(m, 0.5, 0.8).min, -std::sqrt(0.09 - 0.04), 1e-12);
  EXPECT_TRUE(extentOf(m, 1.31, 2.0).empty);
}

TEST(CollisionExtent, CylinderWithinItsPolygonTolerance) {
  // Axis along x (rotated from z), radius 0.1, at height 1: in the slab [1, 1.05] it reaches
  // |y| = sqrt(0.1^2 - 0^2) = 0.1 at z = 1 (the axis height is inside the slab).
  const Model m = oneShape(R"(<origin xyz="0 0 1" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.1" length="0.5"/></geometry>)");
  const SlabExtent e = extentOf(m, 1.0, 1.05);
  EXPECT_NEAR(e.max, 0.1, 0.1 * 0.0013);
  EXPECT_LE(e.max, 0.1 + 1e-12);  // inscribed polygon: never more than the true reach
  EXPECT_NEAR(extentOf(m, 0.0, 2.0, Eigen::Vector3d::UnitX()).width(), 0.5, 1e-12);
  // Above the axis: the chord at z = 1.06 is sqrt(0.1^2 - 0.06^2) = 0.08; the polygon's radial
  // shortfall (0.12 % of r) grows by r / y along the chord.
  EXPECT_NEAR(extentOf(m, 1.06, 1.2).max, 0.08, 0.1 * 0.0013 * 0.1 / 0.08);
}

TEST(CollisionExtent, TalosIsMirrorSymmetricAtItsDefaultPosture) {
  const Model m = buildModelFromUrdf(talosUrdf());
  Data data(m);
  Eigen::VectorXd q = neutralConfiguration(m);
  q[2] = 1.0;
  forwardKinematics(m, data, q);
  const SlabExtent e = collisionExtentInSlab(m, data, 1.0, 1.1);
  ASSERT_FALSE(e.empty);
  EXPECT_NEAR(e.max, -e.min, 1e-9);
  EXPECT_NE(m.body(e.max_body).name.find("left"), std::string::npos);  // +y is TALOS's left
  EXPECT_NE(m.body(e.min_body).name.find("right"), std::string::npos);
  EXPECT_EQ(e.skipped_meshes, 0);
}

TEST(CollisionExtent, MeshHullIsExactlyTheBoxItsPointsSpan) {
  // The tilted box above as a mesh collider: its 8 corners among 200 points inside it. The hull's
  // extent is the box's closed form; without hull points the mesh is skipped and counted.
  const Model m = oneShape(R"(<origin rpy="0.7853981633974483 0 0"/>
      <geometry><mesh filename="not_read.stl"/></geometry>)");
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i)
    points.emplace_back((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.1 : -0.1, (i & 4) ? 0.1 : -0.1);
  SeededRng rng(7);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d u = rng.uniformVector(3, -1.0, 1.0);
    points.push_back(Eigen::Vector3d(0.5, 0.1, 0.1).cwiseProduct(u));
  }
  const CollisionHullPoints hulls{{points}};
  Data data(m);
  forwardKinematics(m, data, neutralConfiguration(m));
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const double c = 0.1 * std::sqrt(2.0);
  const SlabExtent e = collisionExtentInSlab(m, data, 0.05, 0.1, y, &hulls);
  EXPECT_NEAR(e.max, c - 0.05, 1e-12);
  EXPECT_NEAR(e.min, -(c - 0.05), 1e-12);
  EXPECT_EQ(e.skipped_meshes, 0);
  EXPECT_NEAR(collisionExtentInSlab(m, data, -1.0, 1.0, y, &hulls).width(), 2.0 * c, 1e-12);
  EXPECT_NEAR(collisionExtentInSlab(m, data, -1, 1, Eigen::Vector3d::UnitX(), &hulls).width(), 1.0,
              1e-12);
  EXPECT_TRUE(collisionExtentInSlab(m, data, 0.15, 0.2, y, &hulls).empty);  // above the top corner
  const SlabExtent skipped = collisionExtentInSlab(m, data, -1.0, 1.0);
  EXPECT_TRUE(skipped.empty);
  EXPECT_EQ(skipped.skipped_meshes, 1);
  const CollisionHullPoints wrong{{points, points}};  // two shapes for a one-shape body
  EXPECT_THROW(collisionExtentInSlab(m, data, 0.0, 1.0, y, &wrong), InputError);
}

TEST(CollisionExtent, Jvrc1sMeshHullsAreMirrorSymmetricAtItsNeutralPosture) {
  const Model m = buildModelFromUrdf(jvrc1Urdf());
  MeshSources sources;
  sources.collision_hulls =
      std::string(MCID_SOURCE_ROOT) + "/data/robots/jvrc1/convex/jvrc1/{stem}-ch.txt";
  const CollisionHullPoints hulls = loadCollisionHullPoints(m, jvrc1Urdf(), sources);
  Data data(m);
  Eigen::VectorXd q = neutralConfiguration(m);
  q[2] = 1.0;
  forwardKinematics(m, data, q);
  EXPECT_GT(collisionExtentInSlab(m, data, 0.9, 1.0).skipped_meshes, 10);  // meshes everywhere
  const SlabExtent e = collisionExtentInSlab(m, data, 0.9, 1.0, Eigen::Vector3d::UnitY(), &hulls);
  ASSERT_FALSE(e.empty);
  EXPECT_EQ(e.skipped_meshes, 0);
  EXPECT_NEAR(e.max, -e.min, 1e-6);  // the hull files are mirror images to their print precision
  EXPECT_GT(e.width(), 0.3);         // at least the pelvis and thighs
  EXPECT_LT(e.width(), 1.0);
}

TEST(CollisionExtent, BadSlabsAndDirectionsAreErrors) {
  const Model m = oneShape(R"(<geometry><sphere radius="0.3"/></geometry>)");
  Data data(m);
  forwardKinematics(m, data, neutralConfiguration(m));
  EXPECT_THROW(collisionExtentInSlab(m, data, 1.0, 0.0), InputError);
  EXPECT_THROW(collisionExtentInSlab(m, data, 0.0, NAN), InputError);
  EXPECT_THROW(collisionExtentInSlab(m, data, 0.0, 1.0, Eigen::Vector3d::UnitZ()), InputError);
  EXPECT_THROW(collisionExtentInSlab(m, data, 0.0, 1.0, Eigen::Vector3d(1, 1, 0)), InputError);
}

}  // namespace
}  // namespace mcid::test
