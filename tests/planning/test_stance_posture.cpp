// The stance IK (solveStancePosture) on TALOS: soles held, palms onto section 5.2's 45° plates,
// optionally the CoM over a given point; checked by forward kinematics, the joint limits, and the
// posture pull having settled (the base as upright as the targets allow, not wherever the first
// pose match left it).
#include <gtest/gtest.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/model/com.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/hold_plan.hpp"
#include "mcid/planning/stance_posture.hpp"

namespace mcid::test {
namespace {

struct PlatesStance {
  RobotConfig robot = config::loadRobotConfig(config::defaultRobotConfigPath());
  Model model = buildRobotModel(robot);
  Eigen::VectorXd q0 = defaultStandingConfiguration(model, robot);
  std::vector<PostureTarget> targets;

  PlatesStance() {
    Data data(model);
    forwardKinematics(model, data, q0);
    for (const char* sole : {"left_sole", "right_sole"}) {
      const FrameIndex f = frameOf(sole);
      targets.push_back({f, framePose(model, data, f)});
    }
    const Eigen::Matrix3d plate =
        Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
    targets.push_back({frameOf("left_palm"), Transform{plate, Eigen::Vector3d(0.45, 0.25, 1.25)}});
    targets.push_back(
        {frameOf("right_palm"), Transform{plate, Eigen::Vector3d(0.45, -0.25, 1.25)}});
  }
  FrameIndex frameOf(const std::string& surface) const {
    return model.frameIndex(robot.surfaces[robot.surfaceIndex(surface)].frame);
  }
  void expectReached(const StancePostureResult& r, double tol) const {
    ASSERT_TRUE(r.converged) << r.max_error;
    Data data(model);
    forwardKinematics(model, data, r.q);
    for (const auto& t : targets) {
      const Transform X = framePose(model, data, t.frame);
      EXPECT_LE((X.translation - t.pose.translation).norm(), tol);
      EXPECT_LE((X.rotation - t.pose.rotation).norm(), tol);
    }
    for (int j = 0; j < model.jointCount(); ++j) {
      EXPECT_GE(r.q[7 + j], model.lowerPositionLimits()[j] - 1e-12) << model.jointNames()[j];
      EXPECT_LE(r.q[7 + j], model.upperPositionLimits()[j] + 1e-12) << model.jointNames()[j];
    }
  }
};

}  // namespace

TEST(StancePosture, ReachesThePlatesWithTheSolesHeld) {
  const PlatesStance s;
  const StancePostureResult r = solveStancePosture(s.model, s.q0, s.targets);
  s.expectReached(r, 1e-5);
  // Settled: ten times the iterations would not have moved it (the posture pull has converged,
  // it did not stop at the first pose match).
  EXPECT_LT(r.iterations, StancePostureSettings{}.max_iterations);
  StancePostureSettings longer;
  longer.max_iterations = 2000;
  const StancePostureResult more = solveStancePosture(s.model, s.q0, s.targets, longer);
  EXPECT_LE((more.q - r.q).cwiseAbs().maxCoeff(), 1e-4) << more.iterations;
}

TEST(StancePosture, PutsTheCoMWhereAsked) {
  const PlatesStance s;
  const Eigen::Vector2d com(0.09, 0.0);
  StancePostureSettings settings;
  settings.tolerance = 1e-5;
  const StancePostureResult r = solveStancePosture(s.model, s.q0, s.targets, settings, com);
  s.expectReached(r, 1e-4);
  Data data(s.model);
  forwardKinematics(s.model, data, r.q);
  computeCenterOfMass(s.model, data);
  EXPECT_LE((data.com_position.head<2>() - com).norm(), 1e-4);
}

TEST(StancePosture, KeepsTheJointsTheMarginInsideTheirRange) {
  const PlatesStance s;
  StancePostureSettings settings;
  settings.tolerance = 1e-5;
  const StancePostureResult plain = solveStancePosture(s.model, s.q0, s.targets, settings);
  settings.limit_margin = 0.1;
  const StancePostureResult r = solveStancePosture(s.model, s.q0, s.targets, settings);
  s.expectReached(r, 1e-4);
  double plain_margin = 1.0, margin = 1.0;
  for (int j = 0; j < s.model.jointCount(); ++j) {
    const double lo = s.model.lowerPositionLimits()[j], hi = s.model.upperPositionLimits()[j];
    if (hi - lo < 0.2) continue;  // a range narrower than twice the margin keeps its middle
    margin = std::min({margin, r.q[7 + j] - lo, hi - r.q[7 + j]});
    plain_margin = std::min({plain_margin, plain.q[7 + j] - lo, hi - plain.q[7 + j]});
  }
  EXPECT_GE(margin, 0.1 - 1e-12);
  EXPECT_LT(plain_margin, 0.01);  // without it some joint rests on its stop (torso, wrist)
}

TEST(StancePosture, ReportsAnUnreachableTarget) {
  PlatesStance s;
  s.targets[2].pose.translation = Eigen::Vector3d(3.0, 0.25, 1.25);  // 3 m in front
  StancePostureSettings settings;
  settings.restarts = 2;
  const StancePostureResult r = solveStancePosture(s.model, s.q0, s.targets, settings);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.max_error, 0.5);  // the arm falls short by most of a metre
}

}  // namespace mcid::test
