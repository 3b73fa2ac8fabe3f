// Controller presets: the shipped ones carry Table 2's values; bad files name the key path;
// --set-style overrides reach the struct.
#include "cli_runner.hpp"
#include <gtest/gtest.h>

#include "mcid/config/controller_params_loader.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::test {

namespace {
std::string errorOf(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    config::loadControllerParams(writeTempFile("controller.yaml", yaml), overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ControllerParamsLoader, BipedalPresetIsTable2) {
  const ControllerParams p = config::loadControllerParams(config::controllerPresetPath("bipedal"));
  EXPECT_EQ(p.preset, "bipedal");
  EXPECT_EQ(p.posture.gains.kp, 800);
  EXPECT_EQ(p.base.weight, 4000);
  EXPECT_EQ(p.base.mask, (Vector6d() << 0, 0, 1, 1, 1, 1).finished());
  EXPECT_EQ(p.com.weight, 1e10);
  EXPECT_EQ(p.zmp.mask, Eigen::Vector3d(1, 1, 0.1));
  EXPECT_EQ(p.feet.admittance.force.kp, 1e-3);
  EXPECT_EQ(p.hands.admittance.force.kd, 1e-7);
  EXPECT_EQ(p.angular_momentum.mask, Eigen::Vector3d(1, 1, 5));
  EXPECT_EQ(p.torque_law.lambda, 2.0);
  EXPECT_EQ(p.anti_windup.torque_fraction, 0.1);
}

TEST(ControllerParamsLoader, MultiContactPresetIsTable2) {
  const ControllerParams p =
      config::loadControllerParams(config::controllerPresetPath("multi_contact"));
  EXPECT_EQ(p.base.weight, 10000);
  EXPECT_EQ(p.chest.mask, (Vector6d() << 0, 0, 0, 1, 0.1, 1).finished());
  EXPECT_EQ(p.hands.pose.gains.kp, 1000);
  EXPECT_EQ(p.force_distribution.weight, 10);
  EXPECT_EQ(p.hands.admittance.moment.kp, 0.5);
  EXPECT_EQ(p.torque_law.lambda, 20.0);
}

TEST(ControllerParamsLoader, OverridesReachTheStruct) {
  const ControllerParams p =
      config::loadControllerParams(config::controllerPresetPath("bipedal"),
                                   {"torque_law.lambda=0.2", "anti_windup.enabled=false",
                                    "tasks.feet.admittance.null_space=false"});
  EXPECT_EQ(p.torque_law.lambda, 0.2);
  EXPECT_FALSE(p.anti_windup.enabled);
  EXPECT_FALSE(p.feet.admittance.null_space);
}

// A support contact's pose task weighs contact_weight, its swing pose.weight (issue 11.3); the
// multi-contact preset ships 0 (the paper: the pose weight in support and swing).
TEST(ControllerParamsLoader, ContactWeightIsSelectableInTheMultiContactPreset) {
  const ControllerParams p = config::loadControllerParams(
      config::controllerPresetPath("multi_contact"), {"tasks.hands.contact_weight=1e10"});
  EXPECT_EQ(p.hands.contact_weight, 1e10);
  EXPECT_EQ(p.hands.poseTaskWeight(), 1e10);
  EXPECT_EQ(p.feet.contact_weight, 0.0);
  EXPECT_EQ(p.feet.poseTaskWeight(), p.feet.pose.weight);
}

// Contact consistency (issue 11.3): Table 2's tasks only in the preset; bounded slack and the
// prioritised solve selectable; a bound only where it means something.
TEST(ControllerParamsLoader, ContactConsistencyIsSelectableInTheMultiContactPreset) {
  const ControllerParams d =
      config::loadControllerParams(config::controllerPresetPath("multi_contact"));
  EXPECT_EQ(d.qp.contact_consistency, ContactConsistency::kTasks);
  EXPECT_EQ(d.qp.contact_acceleration_bound, 0.0);
  const ControllerParams b = config::loadControllerParams(
      config::controllerPresetPath("multi_contact"),
      {"qp.contact_consistency=bounded_slack", "qp.contact_acceleration_bound=0.05"});
  EXPECT_EQ(b.qp.contact_consistency, ContactConsistency::kBoundedSlack);
  EXPECT_EQ(b.qp.contact_acceleration_bound, 0.05);
  const ControllerParams h = config::loadControllerParams(
      config::controllerPresetPath("multi_contact"), {"qp.contact_consistency=hierarchical"});
  EXPECT_EQ(h.qp.contact_consistency, ContactConsistency::kHierarchical);
  EXPECT_EQ(h.qp.contact_hold_tolerance, 1e-6);
  EXPECT_NE(errorOf("qp: {contact_consistency: bounded_slack}")
                .find("qp.contact_consistency: contact_acceleration_bound must be > 0 with "
                      "contact_consistency: bounded_slack"),
            std::string::npos);
  EXPECT_NE(errorOf("qp: {contact_acceleration_bound: 0.05}")
                .find("qp.contact_acceleration_bound: contact_acceleration_bound must be > 0 "
                      "with contact_consistency: bounded_slack and 0 otherwise "
                      "(contact_consistency is tasks)"),
            std::string::npos);
  EXPECT_NE(errorOf("qp: {contact_consistency: rigid}")
                .find("qp.contact_consistency: expected one of tasks, bounded_slack, "
                      "hierarchical, got"),
            std::string::npos);
  EXPECT_NE(errorOf("qp: {contact_hold_tolerance: 0}")
                .find("qp.contact_hold_tolerance: contact_hold_tolerance must be > 0"),
            std::string::npos);
  EXPECT_EQ(h.qp.contact_hold_min_force, 0.0);
  EXPECT_NE(errorOf("qp: {contact_hold_min_force: -1}")
                .find("qp.contact_hold_min_force: contact_hold_min_force must be >= 0 (N)"),
            std::string::npos);
}

// A support contact's pose target (issue 11.3): the plan's placement by default, the pose at
// touchdown on request; the multi-contact preset lists the key so that --set reaches it.
TEST(ControllerParamsLoader, SupportTargetIsSelectableInTheMultiContactPreset) {
  const ControllerParams p = config::loadControllerParams(
      config::controllerPresetPath("multi_contact"), {"tasks.feet.support_target=touchdown"});
  EXPECT_EQ(p.feet.support_target, ContactAnchor::kTouchdown);
  EXPECT_EQ(p.hands.support_target, ContactAnchor::kPlanned);
  EXPECT_NE(errorOf("tasks: {hands: {support_target: sideways}}")
                .find("tasks.hands.support_target: expected one of planned, touchdown, got "
                      "'sideways'"),
            std::string::npos);
}

TEST(ControllerParamsLoader, JvrcOnesScaffoldWalkSoftensThePostureButTheWaist) {
  // config/scenarios/jvrc1/scaffold_walk.yaml's controller.params, as a preset overlay reads them
  const ControllerParams p = config::loadControllerParams(writeTempFile(
      "controller.yaml",
      "tasks: {posture: {kp: 100, kd: 20, joint_gains: {\"WAIST_*\": {kp: 800, kd: 200}}}}"));
  EXPECT_EQ(p.posture.gains.kp, 100);
  EXPECT_EQ(p.posture.gains.kd, 20);
  ASSERT_EQ(p.posture.joint_gains.size(), 1u);
  EXPECT_EQ(p.posture.joint_gains[0].first, "WAIST_*");
  EXPECT_EQ(p.posture.joint_gains[0].second.kp, 800);
  EXPECT_EQ(p.posture.joint_gains[0].second.kd, 200);
  EXPECT_NE(errorOf("tasks: {posture: {joint_gains: {WAIST_R: {kp: 1}}}}")
                .find("tasks.posture.joint_gains.WAIST_R: expected both kp and kd"),
            std::string::npos);
  EXPECT_NE(errorOf("tasks: {posture: {joint_gains: {WAIST_R: {kp: 1, kd: 1, ki: 1}}}}")
                .find("tasks.posture.joint_gains.WAIST_R.ki: unknown key"),
            std::string::npos);
}

TEST(ControllerParamsLoader, DiagnosticsNameTheJointsWhoseTorqueIsSplitIntoTaskShares) {
  EXPECT_TRUE(config::loadControllerParams(config::controllerPresetPath("bipedal"))
                  .task_share_joints.empty());
  const ControllerParams p = config::loadControllerParams(writeTempFile(
      "controller.yaml", "diagnostics: {task_shares: [arm_left_2_joint, torso_2_joint]}"));
  EXPECT_EQ(p.task_share_joints, (std::vector<std::string>{"arm_left_2_joint", "torso_2_joint"}));
  EXPECT_NE(errorOf("diagnostics: {task_share: [a]}").find("diagnostics.task_share: unknown key"),
            std::string::npos);
}

TEST(ControllerParamsLoader, BadFilesNameTheKeyPath) {
  EXPECT_NE(errorOf("tasks: {posture: {kp: 1, kpp: 2}}").find("tasks.posture.kpp: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("torque_law: {lambda: fast}")
                .find("torque_law.lambda: expected a number, got 'fast'"),
            std::string::npos);
  EXPECT_NE(errorOf("torque_law: {lambda: -1}").find("torque_law.lambda: lambda must be > 0"),
            std::string::npos);
  EXPECT_NE(
      errorOf("tasks: {zmp: {mask: [1, 1]}}").find("tasks.zmp.mask: expected 3 numbers, got 2"),
      std::string::npos);
  EXPECT_NE(errorOf("tasks: {feet: {contact_weight: -1}}")
                .find("tasks.feet.contact_weight: contact_weight must be >= 0"),
            std::string::npos);
  EXPECT_NE(errorOf("qp: {solver: osqp}").find("qp.solver: expected auto, active-set or ipopt"),
            std::string::npos);
  EXPECT_NE(errorOf("transitions: {hand_contact_force_threshold: 0}")
                .find("transitions.hand_contact_force_threshold: hand_contact_force_threshold "
                      "must be > 0 N"),
            std::string::npos);
  EXPECT_NE(errorOf("preset: x\n", {"torque_law.lambda=3"}).find("torque_law: no such key"),
            std::string::npos);
}

// Section 5.1's contact detection: feet and hands each at their own normal force, 50 N in every
// shipped preset (10 N for the palms is measured in docs/control.md, issue 10.5, not shipped).
TEST(ControllerParamsLoader, TouchdownThresholdsPerKindOfContact) {
  for (const char* preset : {"bipedal", "multi_contact"}) {
    const ControllerParams p = config::loadControllerParams(config::controllerPresetPath(preset));
    EXPECT_EQ(p.transitions.contact_force_threshold, 50.0) << preset;
    EXPECT_EQ(p.transitions.hand_contact_force_threshold, 50.0) << preset;
  }
  const ControllerParams p =
      config::loadControllerParams(config::controllerPresetPath("multi_contact"),
                                   {"transitions.hand_contact_force_threshold=10"});
  EXPECT_EQ(p.transitions.hand_contact_force_threshold, 10.0);
  EXPECT_EQ(p.transitions.contact_force_threshold, 50.0);
}

// Eq. 13's contact anchors: the paper's planned positions by default (the code's and the
// multi-contact preset's), touchdown on request and in the bipedal preset. Both presets re-plan
// the centroidal reference for the plan clock (issue 10.5; docs/control.md).
TEST(ControllerParamsLoader, EstimatorAnchor) {
  const ControllerParams bipedal =
      config::loadControllerParams(config::controllerPresetPath("bipedal"));
  EXPECT_EQ(bipedal.estimator.anchor, ContactAnchor::kTouchdown);
  EXPECT_TRUE(bipedal.transitions.centroidal_replan.enabled);
  const ControllerParams multi_contact =
      config::loadControllerParams(config::controllerPresetPath("multi_contact"));
  EXPECT_EQ(multi_contact.estimator.anchor, ContactAnchor::kPlanned);
  EXPECT_TRUE(multi_contact.transitions.centroidal_replan.enabled);
  // The DCM following the clock while it holds: JVRC-1's bipedal preset (and entrance_walk.yaml);
  // off in TALOS's presets and by default.
  EXPECT_FALSE(bipedal.transitions.centroidal_replan.dcm_follows_clock);
  EXPECT_FALSE(multi_contact.transitions.centroidal_replan.dcm_follows_clock);
  const ControllerParams jvrc1 =
      config::loadControllerParams(config::controllerPresetPath("jvrc1/bipedal"));
  EXPECT_TRUE(jvrc1.transitions.centroidal_replan.enabled);
  EXPECT_TRUE(jvrc1.transitions.centroidal_replan.dcm_follows_clock);
  EXPECT_FALSE(config::loadControllerParams(writeTempFile("default.yaml", "preset: x\n"))
                   .transitions.centroidal_replan.dcm_follows_clock);
  EXPECT_EQ(
      config::loadControllerParams(writeTempFile("default.yaml", "preset: x\n")).estimator.anchor,
      ContactAnchor::kPlanned);
  const ControllerParams p =
      config::loadControllerParams(writeTempFile("anchor.yaml", "estimator: {anchor: touchdown}"));
  EXPECT_EQ(p.estimator.anchor, ContactAnchor::kTouchdown);
  EXPECT_NE(errorOf("estimator: {anchor: sideways}")
                .find("estimator.anchor: expected one of planned, touchdown, got 'sideways'"),
            std::string::npos);
}

}  // namespace mcid::test
