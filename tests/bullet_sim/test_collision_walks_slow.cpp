// The walks of section 5.1 b, c through `mcid run` (label slow): the uneven floor on seeds 1, 2
// and 6 finishes; in the scaffold the arms meet the guardrails (the paper's Figure 4) and the
// summary and the log report it; the hits amplify a tiny perturbation of the scaffold walk where
// the flat walk does not, but only in the walk's timing; the scaffold walk finishes on perturbed
// runs; the entrance walk finishes while the upper arms hit the posts; section 5.3.1's ablation
// in the scaffold and over the uneven floor (docs/control.md, "The scaffold walk", "The
// anti-windup ablation").
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "scenario_runs.hpp"
#include <gtest/gtest.h>

namespace mcid::test {
namespace {

// Ideal plant (kIdealPlant): with the robot configuration's model error drawn for seed 1 (±5 %
// mass, ±5 % CoM, ±10 % inertia) the uneven walk did not finish (falls at 14.3 s, a knee on a
// tile, measured before the gyro's yaw landed; docs/bullet_sim.md, "The uneven walk under model
// error"). Open: the uneven walks under realistic sensing and model error.
void expectUnevenSeedFinishes(const std::string& seed) {
  const ScenarioRun run =
      runScenario("uneven_walk.yaml", "uneven_s" + seed, "--seed " + seed + " " + kIdealPlant);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.summary["success"], true);
  EXPECT_EQ(run.summary["fell"], false);
  EXPECT_EQ(run.metric("plan_finished"), 1.0);
  // The criterion is 5 cm; seeds 1-10 measure 0.1-0.5 cm with the bipedal preset's centroidal
  // re-plan and touchdown anchors (issue 10.5; 1.4-2.2 cm before, with the swing-foot fix; README).
  EXPECT_LT(run.metric("final_com_error_xy"), 0.01);
  const double yaw = run.metric("max_yaw_deviation_deg");
  EXPECT_GE(yaw, 0.0);
  EXPECT_LT(yaw, 1.2);  // the gyro's yaw: 0.4-0.9 deg on seeds 1-10 (1.4-3.7 with the plan's)
  EXPECT_EQ(run.metric("unexpected_contacts"), 0.0);  // the tiles are ground, the soles expected
  ::testing::Test::RecordProperty("final_com_error_xy",
                                  ::testing::PrintToString(run.metric("final_com_error_xy")));
}

// Seed 1 of the uneven tiles (1 cm): the plan finishes, the final CoM within 5 cm of the plan
// (0.44 cm measured with issue 10.5's re-plan and touchdown anchors, 2.2 cm before, 3.5 cm before
// the swing-foot fix of issue 12.7), the yaw deviation is reported (0.87 deg measured). Seeds 1-10
// all succeed (0.1-0.5 cm; docs/control.md).
TEST(CollisionWalksSlow, UnevenFloorSeedOneFinishes) { expectUnevenSeedFinishes("1"); }

// Seed 6, which falls at 13.6 s with the plan's yaw (max yaw deviation 2.7 deg unseen by the
// estimator), finishes with the gyro's (final CoM 0.20 cm, yaw 0.56 deg measured; 1.8 cm before
// issue 10.5's re-plan and touchdown anchors, 3.3 cm before the swing-foot fix).
TEST(CollisionWalksSlow, UnevenFloorSeedSixFinishesWithTheGyrosYaw) {
  expectUnevenSeedFinishes("6");
}

// Seed 2, which fell at 8.2 s (a late landing over a low tile: the right foot still 2.3 cm up
// when the plan clock's 0.2 s hold timed out, the plan loaded it, a knee on a tile), finishes
// now that the late landing keeps descending (uneven_walk.yaml's transitions.descent_speed;
// final CoM 0.41 cm, yaw 0.48 deg measured; 2.1 cm before issue 10.5's re-plan and touchdown
// anchors, 2.75 cm before the swing-foot fix).
TEST(CollisionWalksSlow, UnevenFloorSeedTwoFinishesWithTheLateLandingDescending) {
  expectUnevenSeedFinishes("2");
}

bool isArm(const std::string& link) { return link.rfind("arm_", 0) == 0; }

// The 11-step walk over the uneven tiles through the 0.62 m-class entrance (2.5 cm per side;
// eq. 13 anchored at touchdown, the yaw from the gyro, the centroidal re-plan with its DCM
// following the plan clock, issue 10.5): it finishes while the upper arms (just below the
// shoulders) hit the entrance posts, as in the paper's Figures 5 and 6 a. Measured: final CoM
// 0.45 cm from the plan (yaw -0.003 deg: 1.95 cm), yaw deviation 3.3 deg, upper-arm hits on both
// posts from 10.05 s; 17 of 17 runs with 0 to +-0.05 deg of initial yaw finish, no QP budget (the
// plan-time reference 15 of 17; docs/control.md, "The entrance walk under the re-plan"). Two here.
TEST(CollisionWalksSlow, EntranceWalkFinishesWhileTheUpperArmsHitThePosts) {
  for (const char* yaw : {"0", "-0.003"}) {
    const ScenarioRun run = runScenario("entrance_walk.yaml", std::string("entrance_") + yaw,
                                        std::string("--set initial_state.yaw_deg=") + yaw);
    ASSERT_FALSE(run.summary.is_null()) << run.output;
    EXPECT_EQ(run.exit_code, 0) << yaw << ": " << run.output;
    EXPECT_EQ(run.summary["success"], true) << yaw;
    EXPECT_EQ(run.summary["fell"], false) << yaw;
    EXPECT_EQ(run.metric("plan_finished"), 1.0) << yaw;
    EXPECT_LT(run.metric("final_com_error_xy"), 0.05) << yaw;
    const double yaw_deviation = run.metric("max_yaw_deviation_deg");
    EXPECT_GE(yaw_deviation, 0.0) << yaw;
    EXPECT_LT(yaw_deviation, 5.0) << yaw;
    int upper_arm_on_post = 0;
    for (const auto& c : run.summary["unexpected_contacts"]) {
      const std::string link = c["link"];
      EXPECT_TRUE(isArm(link)) << yaw << ": " << link << " touched an obstacle";
      for (const auto& o : c["obstacles"])
        if (o.get<std::string>().rfind("entrance_post_", 0) == 0 &&
            link.find("_3_link") != std::string::npos)
          ++upper_arm_on_post;
    }
    EXPECT_GE(upper_arm_on_post, 1) << yaw << ": no upper arm met the entrance";
  }
}

// The first 8 s of the 11-step walk inside the scaffold (3.3 cm per side, eq. 13 anchored at
// touchdown, the yaw from the gyro): the arms hit the guardrails from 1.63 s (8 episodes, 88 N·s
// measured), the summary names the arm links and the rails, the log marks the first hit.
TEST(CollisionWalksSlow, InTheScaffoldTheArmsMeetTheGuardrailsAndTheRunReportsIt) {
  const ScenarioRun run = runScenario("scaffold_walk.yaml", "scaffold_8s", "--duration 8");
  ASSERT_FALSE(run.summary.is_null()) << run.output;
  EXPECT_EQ(run.summary["fell"], false) << run.output;
  EXPECT_GE(run.metric("unexpected_contacts"), 5.0);  // 10 episodes measured
  const double first = run.metric("unexpected_contact_first_time");
  EXPECT_GT(first, 1.0);  // not at the start: the sway of the walk brings the arms out
  EXPECT_LT(first, 5.0);
  EXPECT_GT(run.metric("unexpected_contact_impulse"), 10.0);
  EXPECT_LT(run.metric("max_yaw_deviation_deg"), 5.0);
  int arm_on_rail = 0;
  for (const auto& c : run.summary["unexpected_contacts"]) {
    const std::string link = c["link"];
    EXPECT_TRUE(isArm(link)) << link << " touched an obstacle";
    for (const auto& o : c["obstacles"])
      if (o.get<std::string>().rfind("guardrail_", 0) == 0 && isArm(link)) ++arm_on_rail;
    EXPECT_GE(c["first_time"].get<double>(), first);
    EXPECT_GT(c["impulse"].get<double>(), 0.0);
  }
  EXPECT_GE(arm_on_rail, 1);
  const RunLog log = run.log();
  const auto& marked = log["unexpected_links"];
  const auto& t = log["time"];
  std::size_t first_marked = marked.size();
  for (std::size_t i = 0; i < marked.size(); ++i)
    if (marked[i] > 0.0) {
      first_marked = i;
      break;
    }
  ASSERT_LT(first_marked, marked.size()) << "the log marks no unexpected contact";
  EXPECT_NEAR(t[first_marked], first, 0.0015);
  // Issue 12.5, the anti-windup during the hits: eq. 28's ε on the ticks with an unexpected
  // contact (measured over the whole walk: mean 1.034, max 1.42 in the hits, against 1.015 and
  // 1.09 on the other ticks; with the paper's 5 deg/s² bound it reached 22 in the hit before the
  // fall). The scaling stays gentle while the arms are on the rails.
  const auto& epsilon = log["antiwindup_factor"];
  double hit_sum = 0.0, hit_max = 0.0;
  int hit_ticks = 0;
  for (std::size_t i = 0; i < marked.size(); ++i)
    if (marked[i] > 0.0) {
      hit_sum += epsilon[i];
      hit_max = std::max(hit_max, epsilon[i]);
      ++hit_ticks;
    }
  ASSERT_GT(hit_ticks, 100);
  EXPECT_GE(hit_sum / hit_ticks, 1.0);
  EXPECT_LT(hit_sum / hit_ticks, 1.1);
  EXPECT_LT(hit_max, 2.0);
}

/// Largest horizontal distance between two runs' logs over their common rows, of the true CoMs
/// (`relative` false) or of the true CoMs' offsets from their references, true − desired (true).
double maxComDivergence(const ScenarioRun& a, const ScenarioRun& b, bool relative = false) {
  const RunLog la = a.log(), lb = b.log();
  const std::size_t n = std::min(la.rows(), lb.rows());
  double d = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double dx = la["true_com_x"][i] - lb["true_com_x"][i];
    double dy = la["true_com_y"][i] - lb["true_com_y"][i];
    if (relative) {
      dx -= la["com_des_x"][i] - lb["com_des_x"][i];
      dy -= la["com_des_y"][i] - lb["com_des_y"][i];
    }
    d = std::max(d, std::hypot(dx, dy));
  }
  return d;
}

/// Largest difference between two runs' plan times (s) over their common rows.
double maxPlanTimeOffset(const ScenarioRun& a, const ScenarioRun& b) {
  const RunLog la = a.log(), lb = b.log();
  const std::size_t n = std::min(la.rows(), lb.rows());
  double d = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    d = std::max(d, std::abs(la["plan_time"][i] - lb["plan_time"][i]));
  return d;
}

// The arm–guardrail impacts amplify a tiny perturbation (0.001 deg of initial yaw, 0.3 µm of CoM)
// where the flat walk only carries it along (28 µm by 9 s), and with the bipedal preset's
// centroidal re-plan (issue 10.5) and the flat walk's feet the amplified part is mostly the walk's
// timing: its landings are nearly on time, so a few ms decide between a short hold of the plan
// clock and a catch-up at 1.1-1.3x, the re-planned reference follows the clock, and a late plan is
// not brought back to time. Measured by 9 s: the plan times part by up to 50 ms, the true CoMs by
// 1.4 cm, each CoM's offset from its own reference by 4.4 mm (with the plan-time reference and
// the preset's feet, every landing late by 85-150 ms: 2 ms, 0.69 mm and 0.69 mm). The outcome does
// not hinge on it: 6 of 6 runs with 0-0.01 deg of initial yaw finish 0.2-0.3 cm from the plan.
// With the paper's 5 deg/s² bound the perturbation grew past 1 cm by 7.4 s and decided the walk's
// outcome (docs/control.md, "The scaffold walk", "The centroidal reference under the plan clock").
TEST(CollisionWalksSlow, TheHitsAmplifyATinyPerturbationMostlyIntoTheWalksTiming) {
  // On the ideal plant: the test measures the dynamics' sensitivity, and realistic sensing's
  // noise (seeded, but fed through a turned robot) separates even the flat walks by 0.7 mm.
  const std::string nine = "--duration 9 " + kIdealPlant + " ";
  const std::string tilt = "--set initial_state.yaw_deg=0.001";
  const ScenarioRun scaffold = runScenario("scaffold_walk.yaml", "chaos_s0", nine);
  const ScenarioRun scaffold_tilted = runScenario("scaffold_walk.yaml", "chaos_s1", nine + tilt);
  const ScenarioRun flat = runScenario("flat_walk.yaml", "chaos_f0", nine);
  const ScenarioRun flat_tilted = runScenario("flat_walk.yaml", "chaos_f1", nine + tilt);
  for (const ScenarioRun* r : {&scaffold, &scaffold_tilted, &flat, &flat_tilted}) {
    ASSERT_FALSE(r->summary.is_null()) << r->output;
    ASSERT_EQ(r->summary["fell"], false) << r->output;
  }
  const double on_flat = maxComDivergence(flat, flat_tilted);
  const double in_scaffold = maxComDivergence(scaffold, scaffold_tilted);
  const double in_scaffold_relative = maxComDivergence(scaffold, scaffold_tilted, true);
  EXPECT_LT(on_flat, 1e-4);
  EXPECT_GT(in_scaffold, 5.0 * on_flat);
  EXPECT_LT(in_scaffold, 0.02);
  EXPECT_LT(maxPlanTimeOffset(scaffold, scaffold_tilted), 0.07);
  EXPECT_LT(in_scaffold_relative, 0.006);
  RecordProperty("in_scaffold", ::testing::PrintToString(in_scaffold));
  RecordProperty("in_scaffold_relative", ::testing::PrintToString(in_scaffold_relative));
}

// Issue 12.2 (section 5.1 b): the 11-step walk inside the scaffold finishes, the final CoM within
// 5 cm of the plan, the yaw deviation reported, the arms hit the guardrails, with the robot's
// realistic sensing (`mcid run`'s default). Measured on 6 of 6 runs with 0, ±0.001, ±0.003 and
// +0.01 deg of initial yaw: final CoM 0.2-0.3 cm, yaw deviation 0.56-0.63 deg, 17-22 contact
// episodes with the bipedal preset's centroidal re-plan and the flat walk's feet (0.3-0.5 cm,
// 0.4-0.5 deg, 13-17 before); four of them here (with the paper's 5 deg/s² base bound 0 of 6
// finished).
TEST(CollisionWalksSlow, ScaffoldWalkFinishesWhileTheArmsMeetTheGuardrails) {
  for (const char* yaw : {"0", "0.001", "-0.003", "0.01"}) {
    const ScenarioRun run = runScenario("scaffold_walk.yaml", std::string("scaffold_") + yaw,
                                        std::string("--set initial_state.yaw_deg=") + yaw);
    ASSERT_FALSE(run.summary.is_null()) << run.output;
    EXPECT_EQ(run.exit_code, 0) << yaw << ": " << run.output;
    EXPECT_EQ(run.summary["fell"], false) << yaw;
    EXPECT_EQ(run.metric("plan_finished"), 1.0) << yaw;
    EXPECT_LT(run.metric("final_com_error_xy"), 0.015) << yaw;  // the criterion is 5 cm
    EXPECT_EQ(run.summary["success"], true) << yaw;
    EXPECT_LT(run.metric("max_yaw_deviation_deg"), 1.5) << yaw;
    EXPECT_GE(run.metric("unexpected_contacts"), 8.0) << yaw;
    int arm_on_rail = 0;
    for (const auto& c : run.summary["unexpected_contacts"])
      for (const auto& o : c["obstacles"])
        if (o.get<std::string>().rfind("guardrail_", 0) == 0 && isArm(c["link"].get<std::string>()))
          ++arm_on_rail;
    EXPECT_GE(arm_on_rail, 2) << yaw;
  }
}

/// `mcid run` of a walk with the anti-windup off at `lambda` (section 5.3.1), with the robot's
/// realistic sensing and without the QP's wall-clock budget, as `mcid reproduce` runs the rows.
ScenarioRun runWithoutAntiWindup(const std::string& scenario, const std::string& lambda) {
  return runScenario(scenario + ".yaml", scenario + "_no_aw_" + lambda,
                     "--set controller.params.qp.time_limit_fraction=0 "
                     "--set controller.params.anti_windup.enabled=false "
                     "--set controller.params.torque_law.lambda=" +
                         lambda);
}

/// The run's fall time (s); NaN, with a test failure, when it has no summary or did not fall.
double fallTime(const ScenarioRun& run) {
  if (run.summary.is_null() || !run.summary["fell"].get<bool>()) {
    ADD_FAILURE() << "expected a fall: " << run.output;
    return std::numeric_limits<double>::quiet_NaN();
  }
  return run.summary["fall_time"].get<double>();
}

/// The run's final CoM error (m); NaN, with a test failure, unless the scenario succeeded.
double finalComErrorOfSuccess(const ScenarioRun& run) {
  if (run.summary.is_null() || !run.summary["success"].get<bool>()) {
    ADD_FAILURE() << "expected success: " << run.output;
    return std::numeric_limits<double>::quiet_NaN();
  }
  return run.metric("final_com_error_xy");
}

// Section 5.3.1 in the scaffold (docs/control.md, "The anti-windup ablation"): without the
// anti-windup the walk falls at both gains, as the paper's became unstable: at λ = 0.2 at 5.4 s,
// at λ = 2 at 14.8 s, a knee on the floor. With the plan-time centroidal reference (before issue
// 10.5 made the re-plan the bipedal preset's default) and the preset's feet it fell at 10.6 s at
// λ = 0.2 and finished at λ = 2 (0.8 cm). One test per gain, so that the slow set runs the two
// long falling runs (no QP budget, Ipopt answering as it falls) in parallel.
TEST(CollisionWalksSlow, WithoutTheAntiWindupTheScaffoldWalkFallsAtLambdaPointTwo) {
  EXPECT_NEAR(fallTime(runWithoutAntiWindup("scaffold_walk", "0.2")), 5.4, 0.5);  // 5.36 s
}
TEST(CollisionWalksSlow, WithoutTheAntiWindupTheScaffoldWalkFallsAtLambdaTwo) {
  EXPECT_NEAR(fallTime(runWithoutAntiWindup("scaffold_walk", "2.0")), 14.8, 0.5);  // 14.82 s
}

// Section 5.3.1 on the uneven tiles without the entrance (seed 1): without the anti-windup the
// walk falls at both gains, as the paper's became unstable: at λ = 0.2 at 6.8 s, at λ = 2 at
// 17.9 s (the base sinking below 0.6 m as the integral terms wind up; 17.4 s with the plan-time
// centroidal reference); with it, it succeeds (realistic sensing). Before uneven_walk.yaml took
// the flat walk's swing-foot fix (issue 12.7): 14.2 s, and finishing 7.4 cm off at λ = 2.
TEST(CollisionWalksSlow, WithoutTheAntiWindupTheUnevenWalkFallsAtBothGains) {
  EXPECT_LT(fallTime(runWithoutAntiWindup("uneven_walk", "0.2")), 10.0);  // 6.84 s measured
  EXPECT_GT(fallTime(runWithoutAntiWindup("uneven_walk", "2.0")), 14.0);  // 17.89 s measured
}

// Section 5.3.1 on the flat floor (docs/control.md, "The anti-windup ablation"), the outcome
// table's rows, with the bipedal preset's centroidal re-plan and touchdown anchors (issue 10.5):
// without the anti-windup the walk finishes at λ = 2, 0.3 cm from the plan (the paper's became
// unstable), and falls at λ = 0.2 at 5.1 s, a knee on the floor (the paper's only success without
// it). With the plan-time reference and planned anchors λ = 0.2 finished 1.7 cm off and λ = 2
// 1.3 cm; with either change alone λ = 0.2 falls (5.7 s, 9.0 s): an outcome, measured, that the
// ablation's marginal case does not keep (docs/control.md).
TEST(CollisionWalksSlow, WithoutTheAntiWindupTheFlatWalkFallsAtLambdaPointTwoOnly) {
  EXPECT_NEAR(fallTime(runWithoutAntiWindup("flat_walk", "0.2")), 5.1, 0.5);           // 5.13 s
  EXPECT_LT(finalComErrorOfSuccess(runWithoutAntiWindup("flat_walk", "2.0")), 0.006);  // 0.27 cm
}

// Section 5.3.1 on the uneven floor through the entrance: without the anti-windup the walk fails
// at both gains, as the paper's did; with it, it succeeds
// (EntranceWalkFinishesWhileTheUpperArmsHitThePosts). With the re-plan whose DCM follows the clock
// (entrance_walk.yaml, issue 10.5) λ = 2 no longer falls (8.4 s with the plan-time reference): it
// walks to the end 5.7 cm off, missing the 5 cm criterion, its ratio error 0.178; λ = 0.2 falls
// at 11.5 s (12.2 s with the plan-time reference).
TEST(CollisionWalksSlow, WithoutTheAntiWindupTheEntranceWalkFailsAtBothGains) {
  const ScenarioRun high = runWithoutAntiWindup("entrance_walk", "2.0");
  ASSERT_FALSE(high.summary.is_null()) << high.output;
  EXPECT_EQ(high.summary["success"], false);
  EXPECT_TRUE(high.summary["fell"].get<bool>() || high.metric("final_com_error_xy") > 0.05);
  EXPECT_GT(fallTime(runWithoutAntiWindup("entrance_walk", "0.2")), 10.0);  // 11.5 s measured
}

}  // namespace
}  // namespace mcid::test
