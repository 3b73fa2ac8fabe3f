// Mesh colliders in the plant: a body whose only collision shape is an OBJ mesh (an octagonal
// prism, scaled) becomes its convex hull, rests on the floor and on a box at their known contact
// heights, sinks m g / (4 k) on a compliant surface, carries the weight in its contact wrench,
// gives the same contact from a ready hull file with interior points, and collides with another
// link of the robot exactly when the pair is listed. A mesh that cannot be read stops the plant
// with the link and the file named.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_runner.hpp"
#include <gtest/gtest.h>

#include "mcid/bullet_sim/plant.hpp"
#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

namespace fs = std::filesystem;

constexpr double kMass = 10.0;
constexpr double kHalfHeight = 0.03;  // the prism's half height after the URDF's scale (1, 1, 2)

fs::path testRoot() {
  static const fs::path root = [] {
    const fs::path r =
        fs::path(writeTempFile("hull_collision_root", "")).parent_path() / "hull_test";
    fs::create_directories(r / "meshes");
    fs::create_directories(r / "urdf");
    fs::create_directories(r / "convex");
    return r;
  }();
  return root;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

/// An octagonal prism of circumradius 0.1 m and height 0.03 m (z in ±0.015) as an OBJ mesh,
/// with two interior points that are vertices of no face; the same points as a hull file.
void writePrism() {
  std::string obj, points;
  std::vector<Eigen::Vector3d> v;
  for (int k = 0; k < 8; ++k)
    for (double z : {-0.015, 0.015})
      v.emplace_back(0.1 * std::cos(k * M_PI / 4), 0.1 * std::sin(k * M_PI / 4), z);
  v.emplace_back(0.0, 0.0, 0.0);
  v.emplace_back(0.02, -0.01, 0.005);
  for (const auto& p : v) {
    char line[100];
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    obj += std::string("v ") + line;
    points += line;
  }
  std::string bottom = "f", top = "f";
  for (int k = 0; k < 8; ++k) {
    bottom += " " + std::to_string(2 * (7 - k) + 1);
    top += " " + std::to_string(2 * k + 2);
    const int a = 2 * k + 1, b = 2 * ((k + 1) % 8) + 1;
    obj += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(b + 1) + " " +
           std::to_string(a + 1) + "\n";
  }
  obj += bottom + "\n" + top + "\n";
  write(testRoot() / "meshes" / "prism.obj", obj);
  write(testRoot() / "convex" / "prism-ch.txt",
        "3\n" + std::to_string(v.size()) + " 10 24\n" + points);
}

/// A free-floating 10 kg body with the prism (rotated 0.3 rad about z) as its only collider and
/// a "bottom" frame on its lower face.
std::string blockUrdf(const std::string& mesh) {
  const fs::path path = testRoot() / "urdf" / ("block_" + fs::path(mesh).stem().string() + ".urdf");
  write(path, R"(<robot name="block">
  <link name="block">
    <inertial><mass value="10"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.05"/></inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0.3"/>
      <geometry><mesh filename="package://hull_test/meshes/)" +
                  mesh + R"(" scale="1 1 2"/></geometry>
    </collision>
  </link>
  <joint name="bottom_joint" type="fixed"><parent link="block"/><child link="bottom"/>
    <origin xyz="0 0 -0.03"/></joint>
  <link name="bottom"/>
</robot>)");
  return path.string();
}

RobotConfig blockRobot(const std::string& urdf) {
  RobotConfig robot;
  robot.name = "block";
  robot.urdf_path = urdf;
  robot.imu.frame = "block";
  robot.surfaces.push_back(
      {"bottom", "bottom", {{0.05, 0.05}, {-0.05, 0.05}, {-0.05, -0.05}, {0.05, -0.05}}, 1.0});
  return robot;
}

struct Rest {
  double height = 0.0;        // base frame z after settling
  double tilt = 0.0;          // rad
  double normal_force = 0.0;  // the bottom surface's vertical contact force
};

/// Drops the block from 2 mm above `support_height`, lets it settle for 1 s, then averages the
/// height and the normal force over 0.5 s (the tilt is the largest seen then).
Rest settle(const RobotConfig& robot,
            const WorldGeometry& world,
            double support_height,
            double stiffness = 0.0) {
  const Model model = buildRobotModel(robot);
  PlantConfig config;
  config.friction_enabled = false;
  if (stiffness > 0) config.surface_compliance.push_back({"bottom", {stiffness, 2e3}});
  Plant plant(model, robot, config, world);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q << 0.0, 0.0, support_height + kHalfHeight + 0.002, 0, 0, 0, 1;
  plant.reset(q);
  // Averages over the last 0.5 s: Bullet swaps the 4 points it keeps per manifold among the
  // hull face's 8 corners now and then, a transient of a few µm and 1e-4 rad.
  Rest r;
  const int settled = 1000, steps = 1500;
  for (int k = 0; k < steps; ++k) {
    plant.step();
    if (k < settled) continue;
    const Eigen::VectorXd& q_now = plant.state().q;
    r.height += q_now[2] / (steps - settled);
    r.tilt = std::max(r.tilt, 2.0 * std::asin(std::min(1.0, q_now.segment<2>(3).norm())));
    r.normal_force += plant.state().surface_wrench[0][2] / (steps - settled);
  }
  return r;
}

WorldGeometry floorOnly() { return buildWorld(WorldConfig{}, 0); }

class HullCollision : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { writePrism(); }
};

TEST_F(HullCollision, MeshHullRestsOnTheFloorAtItsContactHeight) {
  const Rest r = settle(blockRobot(blockUrdf("prism.obj")), floorOnly(), 0.0);
  RecordProperty("rest_height_m", std::to_string(r.height));
  EXPECT_NEAR(r.height, kHalfHeight, 1e-4);  // the scaled hull's bottom face on z = 0
  EXPECT_LT(r.tilt, 1e-3);
  EXPECT_NEAR(r.normal_force, kMass * 9.81, 0.01 * kMass * 9.81);
}

TEST_F(HullCollision, MeshHullRestsOnABoxOfKnownHeight) {
  WorldGeometry world = floorOnly();
  StaticBox step;
  step.name = "step";
  step.size = Eigen::Vector3d(0.6, 0.6, 0.25);
  step.pose.translation() = Eigen::Vector3d(0.05, -0.03, 0.125);
  world.boxes.push_back(step);
  const Rest r = settle(blockRobot(blockUrdf("prism.obj")), world, 0.25);
  EXPECT_NEAR(r.height, 0.25 + kHalfHeight, 1e-4);
  EXPECT_LT(r.tilt, 1e-3);
}

TEST_F(HullCollision, CompliantHullSinksWeightOverFourPointStiffness) {
  const double k = 1e5;
  const Rest r = settle(blockRobot(blockUrdf("prism.obj")), floorOnly(), 0.0, k);
  const double expected = kMass * 9.81 / (4.0 * k);  // Bullet keeps 4 points per manifold
  EXPECT_NEAR(kHalfHeight - r.height, expected, 0.03 * expected);
  EXPECT_NEAR(r.normal_force, kMass * 9.81, 0.01 * kMass * 9.81);
}

TEST_F(HullCollision, ReadyHullFileGivesTheSameContact) {
  RobotConfig robot = blockRobot(blockUrdf("prism.obj"));
  robot.meshes.collision_hulls = (testRoot() / "convex" / "{stem}-ch.txt").string();
  const Rest r = settle(robot, floorOnly(), 0.0);
  EXPECT_NEAR(r.height, kHalfHeight, 1e-4);
  EXPECT_LT(r.tilt, 1e-3);
}

TEST_F(HullCollision, UnreadableMeshNamesTheLinkAndTheFile) {
  const RobotConfig robot = blockRobot(blockUrdf("missing.dae"));
  const Model model = buildRobotModel(robot);
  try {
    Plant plant(model, robot, PlantConfig{}, floorOnly());
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("link 'block': collision mesh 'package://hull_test/meshes/missing.dae'"),
              std::string::npos)
        << msg;
  }
  write(testRoot() / "meshes" / "broken.dae", "<COLLADA><library_geometries>");
  const RobotConfig broken = blockRobot(blockUrdf("broken.dae"));
  try {
    Plant plant(buildRobotModel(broken), broken, PlantConfig{}, floorOnly());
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find((testRoot() / "meshes" / "broken.dae").string() +
                                         ": not valid XML"),
              std::string::npos)
        << e.what();
  }
}

/// A fixed-base chain: a welded 0.2 m cube (hull), a massless-ish hinge about z held by
/// stiction, and a 10 kg, 0.3 m arm (hull) on a hinge about y 0.25 m above the cube's centre,
/// horizontal at q = 0. Gravity swings the arm down over the cube's top edge (at θ ≈ 0.87 rad).
/// Returns the largest arm angle over 1.5 s.
double largestArmAngle(bool pair_listed) {
  const fs::path urdf = testRoot() / "urdf" / "swing.urdf";
  write(testRoot() / "meshes" / "cube.obj",
        "v -0.1 -0.1 -0.1\nv 0.1 -0.1 -0.1\nv -0.1 0.1 -0.1\nv 0.1 0.1 -0.1\n"
        "v -0.1 -0.1 0.1\nv 0.1 -0.1 0.1\nv -0.1 0.1 0.1\nv 0.1 0.1 0.1\nf 1 2 4 3\n");
  write(testRoot() / "meshes" / "bar.obj",
        "v 0 -0.02 -0.02\nv 0.3 -0.02 -0.02\nv 0 0.02 -0.02\nv 0.3 0.02 -0.02\n"
        "v 0 -0.02 0.02\nv 0.3 -0.02 0.02\nv 0 0.02 0.02\nv 0.3 0.02 0.02\nf 1 2 4 3\n");
  write(urdf, R"(<robot name="swing">
  <link name="cube"><inertial><mass value="5"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
    <collision><geometry><mesh filename="../meshes/cube.obj"/></geometry></collision></link>
  <link name="hinge"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <link name="arm"><inertial><origin xyz="0.15 0 0"/><mass value="10"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.075" iyz="0" izz="0.075"/></inertial>
    <collision><geometry><mesh filename="../meshes/bar.obj"/></geometry></collision></link>
  <joint name="yaw" type="revolute"><parent link="cube"/><child link="hinge"/><origin xyz="0 0 0.25"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1000" velocity="10"/></joint>
  <joint name="pitch" type="revolute"><parent link="hinge"/><child link="arm"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1000" velocity="10"/></joint>
</robot>)");
  const Model model = buildModelFromUrdf(urdf.string(), {false});
  RobotConfig robot;
  robot.name = "swing";
  robot.urdf_path = urdf.string();
  robot.imu.frame = "cube";
  PlantConfig config;
  config.fixed_base = true;
  config.friction.static_torque = config.friction.kinetic_torque = config.friction.viscous = 0.0;
  JointFrictionParams hold;  // the yaw hinge is held by stiction, the pitch hinge swings freely
  hold.static_torque = hold.kinetic_torque = 100.0;
  config.friction_overrides.push_back({"yaw", hold});
  PlantOptions options;
  if (pair_listed) options.self_collision_pairs = {{"cube", "arm"}};
  WorldGeometry nothing;
  Plant plant(model, robot, config, nothing, options);
  plant.reset(Eigen::VectorXd::Zero(2));
  double largest = 0.0;
  for (int k = 0; k < 1500; ++k) {
    plant.step();
    largest = std::max(largest, plant.state().q[1]);
  }
  return largest;
}

TEST_F(HullCollision, SelfCollisionPairsStopHullsOnlyWhenListed) {
  // The arm's underside (0.02 m below its axis) meets the cube's top edge (0.1, 0.1) from the
  // hinge 0.15 m above it when 0.1 sin θ − 0.15 cos θ = −0.02: θ ≈ 0.87 rad.
  const double stopped = largestArmAngle(true), free = largestArmAngle(false);
  RecordProperty("stopped_rad", std::to_string(stopped));
  EXPECT_NEAR(stopped, 0.87, 0.05);
  EXPECT_GT(free, 1.5);  // swings through the cube to hang and beyond
}

}  // namespace
}  // namespace mcid::test
