// JVRC-1's closed-loop scenarios with the whole-body controller (label slow), held to what
// TALOS's promise: standing 20 s, pushes at the waist, the weight shift, the 11-step walk, the
// quadruple-support stance. Presets: Table 2 with K = λ diag(M) and the changes listed in
// docs/your_robot.md. The README's JVRC-1 column is measured on the ideal plant (kIdealPlant), as
// TALOS's; JVRC-1's robot configuration now carries realistic sensing, 1 tick of latency and
// model error as TALOS's does, and the last tests hold what that gives (docs/your_robot.md,
// "Realistic sensing on JVRC-1").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "scenario_runs.hpp"
#include <gtest/gtest.h>

namespace mcid::test {
namespace {

TEST(Jvrc1ScenariosSlow, StandsTenSeconds) {
  const ScenarioRun run =
      runScenario("jvrc1/stand.yaml", "jvrc1_stand10", "--duration 10 " + kIdealPlant);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NEAR(run.summary["sim_time"].get<double>(), 10.0, 1e-6);
  EXPECT_EQ(run.metric("qp_failures"), 0.0);
  EXPECT_LT(run.metric("max_base_drift"), 0.0035);  // README: 2.3 mm
  EXPECT_LT(run.metric("max_tilt_deg"), 1.0);       // README: 0.7°
  RecordProperty("max_base_drift", ::testing::PrintToString(run.metric("max_base_drift")));
}

TEST(Jvrc1ScenariosSlow, SurvivesTheLargestSearchedPushesAtTheWaist) {
  // 0.1 s at t = 2 s, 3 s to recover. README: 210 N sideways and 225 N forward and backward are
  // the largest survived in 15 N steps (225 N sideways and 240 N forward or backward fall).
  for (const std::string force : {"0,210,0", "0,-210,0", "225,0,0", "-225,0,0"}) {
    const ScenarioRun run =
        runScenario("jvrc1/stand.yaml", "jvrc1_push_" + force,
                    "--duration 5 --push base_link,2,0.1," + force + " " + kIdealPlant);
    EXPECT_EQ(run.exit_code, 0) << force << ": " << run.output;
    EXPECT_EQ(run.summary["fell"], false) << force;
  }
}

TEST(Jvrc1ScenariosSlow, ShiftsTheWeightByTheRatios) {
  const ScenarioRun run = runScenario("jvrc1/weight_shift.yaml", "jvrc1_weight_shift", kIdealPlant);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_LE(run.metric("ratio_error_steady_max"), 0.042);  // README: 0.037 (criterion 0.05)
  RecordProperty("ratio_error_steady_max",
                 ::testing::PrintToString(run.metric("ratio_error_steady_max")));
}

TEST(Jvrc1ScenariosSlow, WalksTheElevenStepsToThePlannedCoM) {
  const ScenarioRun run = runScenario("jvrc1/flat_walk.yaml", "jvrc1_flat_walk", kIdealPlant);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.summary["fell"], false);
  EXPECT_LE(run.metric("final_com_error_xy"), 0.005);  // README: 0.33 cm (criterion 5 cm)
  EXPECT_EQ(run.metric("plan_finished"), 1.0);
  EXPECT_GT(run.metric("max_base_drift"), 2.3);  // it did walk the 2.5 m
  RecordProperty("final_com_error_xy", ::testing::PrintToString(run.metric("final_com_error_xy")));
}

/// The plan clock's catch-ups of a run (rate rising above 1: a touchdown before its plan) with
/// the landing sole's height then (the higher sole frame, m), and the largest |ĉ − c| (xy, m)
/// before `until` s.
static std::pair<std::vector<double>, double> earlyTouchdowns(const ScenarioRun& run,
                                                              double until) {
  const RunLog log = run.log();
  const auto& t = log["time"];
  const auto& rate = log["plan_clock_rate"];
  std::vector<double> heights;
  double estimate = 0.0;
  for (std::size_t k = 1; k < log.rows() && t[k] < until; ++k) {
    if (rate[k] > 1.0 + 1e-6 && rate[k - 1] <= 1.0 + 1e-6)
      heights.push_back(std::max(log["true_left_sole_z"][k], log["true_right_sole_z"][k]));
    estimate = std::max(estimate, std::hypot(log["com_est_x"][k] - log["true_com_x"][k],
                                             log["com_est_y"][k] - log["true_com_y"][k]));
  }
  for (const double h : heights)
    std::printf("catch-up with the landing sole %.1f cm up\n", 100 * h);
  std::printf("largest |estimated - true CoM| %.2f cm\n", 100 * estimate);
  return {heights, estimate};
}

// Issue 10.5 on JVRC-1 (docs/control.md, "JVRC-1's walk under the re-plan"). Ideal plant. With
// the re-planned pendulum alone (dcm_follows_clock off) the DCM runs on through each hold, the
// late feet hover at the plan's floor height below the 50 N threshold to the hold's 0.2 s
// timeout, and three swing feet strike early, their sole frames still 2.2-3.2 cm up (a heel or
// an edge), bounce off, and the clock catches up at 1.6-3x; the estimate, anchored at those
// touchdowns, moves 2.5 cm off, and the walk falls at 11.6 s. With the preset's re-plan, whose
// DCM follows the clock (held while the clock holds), every landing but the last ends its hold
// by a heel strike within 0.09-0.13 s, no foot strikes early, and the estimate stays within
// 0.14 cm of the true CoM.
TEST(Jvrc1ScenariosSlow, WithThePendulumAloneTheFeetStrikeEarlyAndWithTheDcmHeldTheyDoNot) {
  const ScenarioRun shipped =
      runScenario("jvrc1/flat_walk.yaml", "jvrc1_flat_walk_replan_dcm", kIdealPlant);
  ASSERT_FALSE(shipped.summary.is_null()) << shipped.output;
  EXPECT_EQ(shipped.summary["fell"], false);
  const auto [shipped_heights, shipped_estimate] = earlyTouchdowns(shipped, 10.9);
  EXPECT_TRUE(shipped_heights.empty());
  EXPECT_LE(shipped_estimate, 0.005);

  const ScenarioRun pendulum =
      runScenario("jvrc1/flat_walk.yaml", "jvrc1_flat_walk_replan_pendulum",
                  "--set controller.params.transitions.centroidal_replan.dcm_follows_clock=false " +
                      kIdealPlant);
  ASSERT_FALSE(pendulum.summary.is_null()) << pendulum.output;
  EXPECT_EQ(pendulum.summary["fell"], true);
  const auto [heights, estimate] = earlyTouchdowns(pendulum, 10.9);
  EXPECT_GE(std::count_if(heights.begin(), heights.end(), [](double h) { return h >= 0.02; }), 2);
  EXPECT_GE(estimate, 0.02);
}

TEST(Jvrc1ScenariosSlow, HoldsTheQuadrupleSupportStanceWithThePalmsOnThePlates) {
  const ScenarioRun run =
      runScenario("jvrc1/stand_multi_contact.yaml", "jvrc1_stand_mc", kIdealPlant);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.metric("qp_failures"), 0.0);
  EXPECT_LE(run.metric("max_base_drift"), 0.006);       // README: 4.2 mm
  EXPECT_LE(run.metric("final_com_error_xy"), 0.0045);  // README: 3.0 mm
  // Each palm carries its ratio (σ_z = 0.1) of the weight, measured by its wrist F/T sensor,
  // and stays on its plate.
  const RunLog log = run.log();
  for (const std::string palm : {"left_palm", "right_palm"}) {
    const auto& measured = log[palm + "_ratio_meas_z"];
    const auto& contact = log["contact_" + palm];
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = log.rows() / 2; i < log.rows(); ++i, ++n) {
      EXPECT_EQ(contact[i], 1.0) << palm << " left its plate at tick " << i;
      sum += measured[i];
    }
    EXPECT_NEAR(sum / n, 0.1, 0.03) << palm;
    RecordProperty(palm + "_ratio", ::testing::PrintToString(sum / n));
  }
}

// Realistic sensing (the robot configuration's `sensors:`), 1 tick of latency and model error
// drawn for seed 1; the QP's wall-clock budget off so that the machine's load does not enter.
const std::string kRealisticSeedOne = "--set controller.params.qp.time_limit_fraction=0";

/// The walk ran to its end: no fall, the plan finished, the final CoM within `max_com_error` (m).
void expectWalkFinished(const ScenarioRun& run, double max_com_error, const std::string& what) {
  ASSERT_EQ(run.exit_code, 0) << what << ": " << run.output;
  EXPECT_EQ(run.summary["fell"], false) << what;
  EXPECT_EQ(run.metric("plan_finished"), 1.0) << what;
  EXPECT_LE(run.metric("final_com_error_xy"), max_com_error) << what;
}

TEST(Jvrc1ScenariosSlow, WithRealisticSensingStandsAndHoldsTheQuadrupleStance) {
  const ScenarioRun stand =
      runScenario("jvrc1/stand.yaml", "jvrc1_stand_real", "--duration 10 " + kRealisticSeedOne);
  ASSERT_EQ(stand.exit_code, 0) << stand.output;
  EXPECT_LE(stand.metric("max_base_drift"), 0.015);  // docs/your_robot.md: 1.2 cm (ideal 2.3 mm)
  EXPECT_LT(stand.metric("max_tilt_deg"), 1.0);      // 0.6°
  const ScenarioRun stance =
      runScenario("jvrc1/stand_multi_contact.yaml", "jvrc1_stand_mc_real", kRealisticSeedOne);
  ASSERT_EQ(stance.exit_code, 0) << stance.output;
  EXPECT_LE(stance.metric("max_base_drift"), 0.008);       // 6.7 mm (ideal 4.2 mm)
  EXPECT_LE(stance.metric("final_com_error_xy"), 0.0045);  // 3.8 mm (ideal 3.0 mm)
}

// With realistic sensing, latency and model error (the robot configuration's default), anchored
// at touchdown (the scenario's eq. 13 anchor; with the plan's anchors seed 1 falls at 9.25 s):
// docs/your_robot.md, "Realistic sensing on JVRC-1", seeds 1-6 all finished at 0.1-2.2 cm with the
// plan-time reference; with the preset's re-plan (issue 10.5) seeds 1-3 finish 0.37, 1.19 and
// 0.51 cm off (0.46, 2.2 and 0.13 before).
TEST(Jvrc1ScenariosSlow, WalksTheElevenStepsWithRealisticSensing) {
  const ScenarioRun run =
      runScenario("jvrc1/flat_walk.yaml", "jvrc1_flat_walk_real", kRealisticSeedOne);
  expectWalkFinished(run, 0.006, "seed 1");  // README: 0.37 cm (criterion 5 cm)
  for (const int seed : {2, 3}) {
    const std::string s = std::to_string(seed);
    expectWalkFinished(runScenario("jvrc1/flat_walk.yaml", "jvrc1_flat_walk_real_seed" + s,
                                   kRealisticSeedOne + " --set seed=" + s),
                       0.02, "seed " + s);  // 1.19 and 0.51 cm
  }
}

// The entrance walk (section 5.1 c) on JVRC-1, realistic sensing, seed 1: the tiles, and the
// shoulders on the posts (docs/your_robot.md, "The collision walks on JVRC-1"), with the
// preset's centroidal re-plan and the ZMP modification bounded at 0.20 m (docs/your_robot.md,
// "The entrance walk under the re-plan": at the preset's 0.10 m seeds 1-10 all fall).
TEST(Jvrc1ScenariosSlow, EntranceWalkFinishesWhileTheShouldersMeetThePosts) {
  const ScenarioRun run =
      runScenario("jvrc1/entrance_walk.yaml", "jvrc1_entrance_walk", kRealisticSeedOne);
  expectWalkFinished(run, 0.008, "entrance");           // README: 0.70 cm (criterion 5 cm)
  EXPECT_LT(run.metric("max_yaw_deviation_deg"), 2.0);  // 1.3 deg
  EXPECT_GE(run.metric("unexpected_contacts"), 5.0);    // 6 episodes on the posts, from 10.0 s
  bool shoulder = false;
  for (const auto& hit : run.summary["unexpected_contacts"])
    shoulder |= hit["link"].get<std::string>().find("SHOULDER") != std::string::npos;
  EXPECT_TRUE(shoulder);
}

// The scaffold walk (section 5.1 b) on JVRC-1, realistic sensing, seed 1, with the issue-12
// criteria of TALOS's (CollisionWalksSlow.ScaffoldWalkFinishesWhileTheArmsMeetTheGuardrails): the
// plan finishes, the final CoM near the plan, the yaw deviation reported, and both elbows met the
// guardrails. The scenario softens the posture task but the waist and weighs the angular momentum
// at 500 (docs/your_robot.md, "The collision walks on JVRC-1"; with the preset it falls at 4.6 s).
// Seeds 2 and 3: 12.1 cm (finishes leaning on the right rail) and 0.61 cm.
TEST(Jvrc1ScenariosSlow, ScaffoldWalkFinishesWhileTheArmsMeetTheGuardrails) {
  const ScenarioRun run =
      runScenario("jvrc1/scaffold_walk.yaml", "jvrc1_scaffold_walk", kRealisticSeedOne);
  expectWalkFinished(run, 0.012, "scaffold");  // README: 0.58 cm (criterion 5 cm)
  EXPECT_EQ(run.summary["success"], true);
  EXPECT_LT(run.metric("max_yaw_deviation_deg"), 2.5);  // 1.5 deg
  EXPECT_GE(run.metric("unexpected_contacts"), 6.0);    // 12 episodes, from 1.73 s
  std::set<std::string> elbows_on_rails;
  for (const auto& hit : run.summary["unexpected_contacts"])
    for (const auto& o : hit["obstacles"])
      if (o.get<std::string>().rfind("guardrail_", 0) == 0 &&
          hit["link"].get<std::string>().find("ELBOW") != std::string::npos)
        elbows_on_rails.insert(hit["link"].get<std::string>());
  EXPECT_EQ(elbows_on_rails.size(), 2u);  // L_ELBOW_P_S and R_ELBOW_P_S
}

// The diagnosis behind it (docs/your_robot.md, docs/figures/jvrc1_scaffold_task_shares.png): with
// the preset alone the QP's reference torque at the left shoulder roll, split into task shares,
// is first the posture task's push back on the arm the rail pushed in, then the chest and swing
// foot's tasks turning the chest with the arm.
TEST(Jvrc1ScenariosSlow, WithThePresetTheChestAndSwingFootTasksPressTheElbowIntoTheRail) {
  const ScenarioRun run = runScenario("jvrc1/scaffold_walk_table2.yaml", "jvrc1_scaffold_shares",
                                      kRealisticSeedOne + " --duration 2.4");
  ASSERT_EQ(run.exit_code, 1) << run.output;  // the criteria fail: the plan is not finished
  const RunLog log = readRunLog(run.dir);
  const auto at = [&](double t, const std::string& name) {
    const std::vector<double>& time = log["time"];
    const auto i =
        static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), t) - time.begin());
    return log["share_L_SHOULDER_R_" + name].at(i);
  };
  EXPECT_LT(at(1.9, "residual"), 1e-4);
  EXPECT_NEAR(at(1.9, "posture"), 4.9, 1.0);  // N.m, the elbow on the rail
  EXPECT_GT(at(1.9, "tau_ref"), 8.0);         // 9.9
  EXPECT_NEAR(at(2.3, "chest"), 7.7, 1.5);
  EXPECT_NEAR(at(2.3, "right_sole_pose"), 5.2, 1.5);
  EXPECT_GT(at(2.3, "tau_ref"), 18.0);  // 21.4
}

}  // namespace
}  // namespace mcid::test
