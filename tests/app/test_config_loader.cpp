// The robot configuration loader: the shipped file loads; bad files name the key path.
#include "cli_runner.hpp"
#include <gtest/gtest.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/com.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/hold_plan.hpp"

namespace mcid::test {

namespace {
std::string errorOf(const std::string& yaml) {
  const std::string path = writeTempFile("robot.yaml", yaml);
  try {
    config::loadRobotConfig(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
std::string urdf() { return config::defaultUrdfPath(); }
}  // namespace

TEST(RobotConfigLoader, ShippedTalosLoads) {
  const RobotConfig cfg = config::loadRobotConfig(config::defaultRobotConfigPath());
  EXPECT_EQ(cfg.name, "talos");
  ASSERT_EQ(cfg.surfaces.size(), 4u);
  EXPECT_EQ(cfg.surfaces[0].frame, "left_sole_link");
  EXPECT_EQ(cfg.surfaces[0].kind, ContactSurfaceConfig::Kind::kFoot);
  EXPECT_EQ(cfg.surfaces[2].kind, ContactSurfaceConfig::Kind::kHand);
  EXPECT_EQ(cfg.force_sensors.size(), 4u);
  EXPECT_EQ(cfg.imu.frame, "base_link");
  EXPECT_FALSE(cfg.default_posture.empty());
}

TEST(RobotConfigLoader, ShippedJvrc1Loads) {
  const RobotConfig cfg = config::loadRobotConfig(sourceRoot() + "/config/robots/jvrc1.yaml");
  EXPECT_EQ(cfg.name, "jvrc1");
  ASSERT_EQ(cfg.surfaces.size(), 4u);
  EXPECT_EQ(cfg.surfaces[1].frame, "r_sole");
  EXPECT_EQ(cfg.surfaces[3].kind, ContactSurfaceConfig::Kind::kHand);
  EXPECT_EQ(cfg.force_sensors.size(), 4u);
  EXPECT_EQ(cfg.imu.frame, "gsensor");
  ASSERT_EQ(cfg.meshes.packages.size(), 1u);
  EXPECT_EQ(cfg.meshes.packages[0].first, "jvrc_description");
  EXPECT_EQ(cfg.meshes.packages[0].second, sourceRoot() + "/data/robots/jvrc1");
  EXPECT_EQ(cfg.meshes.collision_hulls,
            sourceRoot() + "/data/robots/jvrc1/convex/jvrc1/{stem}-ch.txt");
}

TEST(RobotConfigLoader, DefaultPosturesStandFlatOnTheSolesWithTheCoMAboveThem) {
  // The robot configurations promise: at default_posture and default_base_height the soles lie
  // flat on a z = 0 floor (and, for JVRC-1, whose posture the stance IK found, the CoM is over
  // the soles' centres).
  for (const char* robot : {"talos", "jvrc1"}) {
    const RobotConfig cfg =
        config::loadRobotConfig(sourceRoot() + "/config/robots/" + robot + ".yaml");
    const Model model = buildRobotModel(cfg);
    const Eigen::VectorXd q = defaultStandingConfiguration(model, cfg);
    Data data(model);
    forwardKinematics(model, data, q);
    computeCenterOfMass(model, data);
    Eigen::Vector2d mid = Eigen::Vector2d::Zero();
    for (const ContactSurfaceConfig& s : cfg.surfaces) {
      if (s.kind != ContactSurfaceConfig::Kind::kFoot) continue;
      const Transform X = framePose(model, data, model.frameIndex(s.frame));
      EXPECT_NEAR(X.translation.z(), 0.0, 2e-4) << robot << " " << s.name;
      EXPECT_GT(X.rotation(2, 2), 1.0 - 1e-8) << robot << " " << s.name;
      mid += 0.5 * X.translation.head<2>();
    }
    if (std::string(robot) == "jvrc1") {
      EXPECT_NEAR(data.com_position.x(), mid.x(), 1e-4);
      // The RSDF puts both soles 1.2 mm to the right of the ankles; the robot is symmetric.
      EXPECT_NEAR(data.com_position.y(), mid.y(), 1.3e-3);
      EXPECT_NEAR(data.com_position.z(), 0.858, 1e-3);
    }
  }
}

TEST(RobotConfigLoader, MeshSourcesAreChecked) {
  auto msg =
      errorOf("name: r\nurdf: " + urdf() +
              "\nmeshes: {packages: {robot_description: /nonexistent/folder}}\nsurfaces: []\n");
  EXPECT_NE(msg.find("meshes.packages.robot_description: folder not found: /nonexistent/folder"),
            std::string::npos)
      << msg;
  msg = errorOf("name: r\nurdf: " + urdf() +
                "\nmeshes: {collision_hulls: '/nonexistent/{stem}.txt'}\nsurfaces: []\n");
  EXPECT_NE(msg.find("meshes.collision_hulls: folder not found: /nonexistent"), std::string::npos)
      << msg;
}

TEST(RobotConfigLoader, UnknownKeyNamesItsPath) {
  const auto msg =
      errorOf("name: r\nurdf: " + urdf() + "\nsurfaces: []\nimu: {frame: a, typo: 1}\n");
  EXPECT_NE(msg.find("imu.typo: unknown key"), std::string::npos) << msg;
}

TEST(RobotConfigLoader, WrongTypeNamesItsPath) {
  const auto msg = errorOf("name: r\nurdf: " + urdf() +
                           "\nsurfaces:\n  - {name: s, frame: f, friction: abc, vertices: "
                           "[[0,0],[1,0],[0,1]]}\n");
  EXPECT_NE(msg.find("surfaces[0].friction: expected a number, got 'abc'"), std::string::npos)
      << msg;
}

TEST(RobotConfigLoader, MissingUrdfIsReported) {
  const auto msg = errorOf("name: r\nurdf: /nonexistent/robot.urdf\nsurfaces: []\n");
  EXPECT_NE(msg.find("urdf: URDF file not found"), std::string::npos) << msg;
}

TEST(RobotConfigLoader, ClockwisePolygonIsRejected) {
  const auto msg = errorOf("name: r\nurdf: " + urdf() +
                           "\nsurfaces:\n  - {name: s, frame: f, vertices: [[0,0],[0,1],[1,0]]}\n");
  EXPECT_NE(msg.find("surfaces[0].vertices: polygon must be counter-clockwise"), std::string::npos)
      << msg;
}

TEST(RobotConfigLoader, ArmatureReachesTheModelsMassMatrixDiagonalOnly) {
  // `armature:` adds Ia to the joint's diagonal entry of M and changes nothing else (CRBA).
  const std::string path =
      writeTempFile("robot_armature.yaml", "name: r\nurdf: " + urdf() +
                                               "\nsurfaces: []\narmature: {default: 0.05, joints: "
                                               "{arm_left_4_joint: 0.3}}\n");
  const RobotConfig cfg = config::loadRobotConfig(path);
  const Model with = buildRobotModel(cfg);
  const Model without = buildModelFromUrdf(cfg.urdf_path);
  ASSERT_TRUE(with.hasArmature());
  EXPECT_FALSE(without.hasArmature());
  const int elbow = with.jointIndex("arm_left_4_joint");
  Eigen::VectorXd expected = Eigen::VectorXd::Constant(with.jointCount(), 0.05);
  expected[elbow] = 0.3;
  EXPECT_EQ(with.armature(), expected);
  const Eigen::VectorXd q = neutralConfiguration(with);
  Data a(with), b(without);
  forwardKinematics(with, a, q);
  forwardKinematics(without, b, q);
  computeMassMatrix(with, a);
  computeMassMatrix(without, b);
  Eigen::MatrixXd difference = a.M - b.M;
  EXPECT_NEAR(difference(6 + elbow, 6 + elbow), 0.3, 1e-12);
  difference.diagonal().tail(with.jointCount()) -= expected;
  EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RobotConfigLoader, BadArmatureIsNamed) {
  const auto negative =
      errorOf("name: r\nurdf: " + urdf() + "\nsurfaces: []\narmature: {default: -0.1}\n");
  EXPECT_NE(negative.find("armature.default: armature must be finite and >= 0"), std::string::npos)
      << negative;
  const auto typo =
      errorOf("name: r\nurdf: " + urdf() + "\nsurfaces: []\narmature: {joint: {a: 1}}\n");
  EXPECT_NE(typo.find("armature.joint: unknown key"), std::string::npos) << typo;
  // A joint the URDF lacks: named, with the closest known name, when the model is built.
  const std::string path = writeTempFile(
      "robot_armature_unknown.yaml",
      "name: r\nurdf: " + urdf() + "\nsurfaces: []\narmature: {joints: {arm_left_4_jiont: 0.1}}\n");
  const RobotConfig cfg = config::loadRobotConfig(path);
  try {
    buildRobotModel(cfg);
    ADD_FAILURE() << "an unknown armature joint was accepted";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("armature.joints: unknown joint 'arm_left_4_jiont'"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("did you mean 'arm_left_4_joint'"), std::string::npos) << msg;
  }
}

TEST(RobotConfigLoader, MalformedYamlNamesLine) {
  const auto msg = errorOf("name: r\nurdf: [unclosed\n");
  EXPECT_NE(msg.find("malformed YAML"), std::string::npos) << msg;
}

}  // namespace mcid::test
