// Closed-loop scenarios of the whole-body controller in Bullet (label slow): standing 20 s and
// rejecting pushes at the waist, shifting the weight by the ratios, the 11-step walk with and
// without a sideways push mid-walk, and section 5.2's quadruple-support stance with the palms on
// 45° plates. Each assertion is what the scenario promises its user.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "scenario_runs.hpp"
#include <gtest/gtest.h>

namespace mcid::test {
namespace {

/// One run of `file` per force (N, world frame "fx,fy,fz"), pushed 0.1 s at the waist from t0.
std::vector<std::pair<std::string, ScenarioRun>> pushedRuns(const std::string& file,
                                                            double t0,
                                                            const std::vector<std::string>& forces,
                                                            const std::string& extra = "") {
  std::vector<std::pair<std::string, ScenarioRun>> runs;
  for (const std::string& force : forces)
    runs.emplace_back(
        force, runScenario(file, file + "_push_" + force,
                           extra + " --push base_link," + std::to_string(t0) + ",0.1," + force));
  return runs;
}

/// Swing-foot tracking of a walk (issue 12.7), from the log: per swing of a sole (its contact
/// disabled until it is enabled again), the largest |planned − estimated| position of the sole,
/// and at its touchdown (the first tick, 50 ticks or more into the swing, with ≥ 50 N measured)
/// the pitch error of the sole's pose task (planned − estimated).
struct SwingTracking {
  int swings = 0;
  double max_trail = 0.0;                  ///< m
  double max_touchdown_pitch_error = 0.0;  ///< rad
};
SwingTracking swingTracking(const RunLog& log) {
  SwingTracking out;
  for (const std::string foot : {"left_sole", "right_sole"}) {
    const auto& enabled = log[foot + "_enabled"];
    const auto& fz = log[foot + "_wrench_meas_fz"];
    const auto& pitch_error = log[foot + "_pose_err_ry"];
    const std::vector<double>* des[3] = {&log[foot + "_pos_des_x"], &log[foot + "_pos_des_y"],
                                         &log[foot + "_pos_des_z"]};
    const std::vector<double>* est[3] = {&log[foot + "_pos_est_x"], &log[foot + "_pos_est_y"],
                                         &log[foot + "_pos_est_z"]};
    for (std::size_t i = 1; i < log.rows(); ++i) {
      if (!(enabled[i - 1] > 0.5 && enabled[i] < 0.5)) continue;  // a release
      std::size_t j = i;
      for (; j < log.rows() && enabled[j] < 0.5; ++j) {
        double e2 = 0.0;
        for (int a = 0; a < 3; ++a) e2 += std::pow((*des[a])[j] - (*est[a])[j], 2);
        out.max_trail = std::max(out.max_trail, std::sqrt(e2));
      }
      std::size_t k = i + 50;
      while (k < log.rows() && fz[k] < 50.0) ++k;
      if (j == log.rows() || k == log.rows()) continue;
      ++out.swings;
      out.max_touchdown_pitch_error =
          std::max(out.max_touchdown_pitch_error, std::abs(pitch_error[k]));
      i = j;
    }
  }
  return out;
}

}  // namespace

TEST(WbcBulletSlow, StandsTwentySeconds) {
  // Ideal plant: the README's figures are measured so; with realistic sensing, latency and model
  // error (seed 1) the drift is 1.75 cm (the accelerometer bias leans the tilt estimate).
  const ScenarioRun run = runScenario("stand.yaml", "stand20", kIdealPlant);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NEAR(run.summary["sim_time"].get<double>(), 20.0, 1e-6);
  EXPECT_EQ(run.metric("qp_failures"), 0.0);
  // The README's figures: drift 1.3 cm, tilt 0.8°.
  EXPECT_LE(run.metric("max_base_drift"), 0.015);
  EXPECT_LE(run.metric("max_tilt_deg"), 1.0);
  RecordProperty("max_base_drift", ::testing::PrintToString(run.metric("max_base_drift")));
}

TEST(WbcBulletSlow, SurvivesTheIssuesPushesAtTheWaist) {
  // 0.1 s at t = 5 s: the README's 300 N sideways both ways and 325 N forward and backward
  // (the issue asked for 150 N and 120 N; 340 N sideways and 350 N forward or backward fall).
  // The base moves up to 10 cm under them, the unpushed stand's drift criterion: the runs allow
  // 15 cm and the test holds the README's "up to 10 cm".
  for (const auto& [force, run] :
       pushedRuns("stand.yaml", 5.0, {"0,300,0", "0,-300,0", "325,0,0", "-325,0,0"},
                  "--duration 10 --set criteria.max_base_drift=0.15")) {
    EXPECT_EQ(run.exit_code, 0) << force << ": " << run.output;
    EXPECT_EQ(run.summary["fell"], false) << force;
    EXPECT_LE(run.metric("max_base_drift"), 0.105) << force;
  }
}

TEST(WbcBulletSlow, ShiftsTheWeightByTheRatios) {
  const ScenarioRun run = runScenario("weight_shift.yaml", "weight_shift");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_LE(run.metric("ratio_error_steady_max"), 0.045);  // README: 0.041
  RecordProperty("ratio_error_steady_max",
                 ::testing::PrintToString(run.metric("ratio_error_steady_max")));
}

TEST(WbcBulletSlow, WalksTheElevenStepsToThePlannedCoM) {
  // Ideal plant: the README's figures are measured so; with realistic sensing, latency and model
  // error (seed 1) see WithRealisticSensingTheSwingFootTracksItsPlan. Before the swing-foot fix
  // of flat_walk.yaml (issue 12.7) the soles landed 2-3 cm high and pitched 9-12°, and the toe
  // slap 0.17-0.19 s after each registration stepped the torques by up to 22 N·m
  // (docs/bullet_sim.md, app/plots/landing_torque_steps.py). The QP's wall-clock budget off:
  // under a loaded ctest (load
  // 14 on 2 cores) 6 solves met it, their safe commands stepped the torques by up to 24 N·m and
  // the walk ended 1.5 cm off even with the ideal plant; the budget is tested by
  // QpBudgetClosedLoop.
  const ScenarioRun run =
      runScenario("flat_walk.yaml", "flat_walk",
                  kIdealPlant + " --set controller.params.qp.time_limit_fraction=0");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.summary["fell"], false);
  // README: 1.2 cm with the preset's centroidal re-plan and eq. 13 anchored at touchdown (issue
  // 10.5); 1.6 cm with the plan-time reference and the planned anchors
  // (WithThePlanTimeReferenceTheHoldsPutASpuriousErrorIntoTheDcm).
  EXPECT_LE(run.metric("final_com_error_xy"), 0.014);
  // No spurious DCM error at the plan clock's holds: the ZMP modification peaks at 0.069 m
  // (0.090 m with the plan-time reference).
  EXPECT_LE(run.metric("max_zmp_modification"), 0.08);
  // The anti-windup (eq. 28) with s rescaled holds ε near 1 (docs/control.md: mean 1.01).
  EXPECT_GT(run.metric("antiwindup_fraction"), 0.5);
  EXPECT_LE(run.metric("antiwindup_epsilon_mean"), 1.2);
  EXPECT_EQ(run.metric("plan_finished"), 1.0);
  EXPECT_GT(run.metric("max_base_drift"), 2.3);  // it did walk the 2.5 m
  RecordProperty("final_com_error_xy", ::testing::PrintToString(run.metric("final_com_error_xy")));
  // Issue 12.7 (README, docs/control.md "Swing-foot tracking on the flat walk"): the swing foot
  // trails its plan by 1.0-1.1 cm (3.1-3.8 cm with the preset alone) and lands within 0.023 rad
  // of its planned pitch (0.2-0.3 rad off with the preset alone).
  const RunLog swing_log = run.log();
  const SwingTracking tracking = swingTracking(swing_log);
  EXPECT_EQ(tracking.swings, 11);
  EXPECT_LE(tracking.max_trail, 0.012);
  EXPECT_LE(tracking.max_touchdown_pitch_error, 0.035);
  RecordProperty("swing_trail_max", ::testing::PrintToString(tracking.max_trail));
  RecordProperty("touchdown_pitch_error_max",
                 ::testing::PrintToString(tracking.max_touchdown_pitch_error));
  // Issue 14.3: the full-rate log of the 18 s walk (HDF5, float32 signals) stays within 25 MB.
  EXPECT_LE(std::filesystem::file_size(run.dir + "/log.h5"), 25'000'000u);
  RecordProperty("log_bytes",
                 ::testing::PrintToString(std::filesystem::file_size(run.dir + "/log.h5")));

  // Contacts enter and leave the QP without steps: around every registration and release, the
  // contact's reference normal force and every joint torque change little from tick to tick —
  // by at most 5 N·m, or by no more than realistic sensing moves them every tick anyway (the
  // 99th percentile of the largest per-tick change away from the transitions: encoder-derived
  // velocities and F/T and IMU noise reach ~8 N·m, against 3 N·m with ideal sensors).
  const RunLog& log = swing_log;
  std::vector<const std::vector<double>*> torques;
  for (const auto& name : log.names)
    if (name.rfind("tau_", 0) == 0 && name.rfind("tau_friction_", 0) != 0)
      torques.push_back(&log[name]);
  std::vector<char> near_transition(log.rows(), 0);
  for (const std::string contact : {"left_sole", "right_sole"}) {
    const auto& enabled = log[contact + "_enabled"];
    for (std::size_t i = 1; i < log.rows(); ++i)
      if (enabled[i] != enabled[i - 1])
        for (std::size_t k = i > 2 ? i - 2 : 0; k < std::min(log.rows(), i + 3); ++k)
          near_transition[k] = 1;
  }
  std::vector<double> background;
  for (std::size_t k = 1; k < log.rows(); ++k) {
    if (near_transition[k]) continue;
    double largest = 0.0;
    for (const auto* tau : torques)
      largest = std::max(largest, std::abs((*tau)[k] - (*tau)[k - 1]));
    background.push_back(largest);
  }
  std::nth_element(background.begin(), background.begin() + background.size() * 99 / 100,
                   background.end());
  const double torque_step = std::max(5.0, background[background.size() * 99 / 100]);
  RecordProperty("per_tick_torque_change_p99", ::testing::PrintToString(torque_step));
  // The sole's impact on the floor is the plant's, not the QP's: since the swing foot lands on
  // time (issue 12.7) it can fall within a tick of the plan's registration (measured: the true
  // normal force jumps 0 → 121 N one tick before it, and the stance ankle's torque follows by
  // 7 N·m). Those ticks are left out of the torque check, and counted.
  int transitions = 0, impacts = 0;
  for (const std::string contact : {"left_sole", "right_sole"}) {
    const auto& enabled = log[contact + "_enabled"];
    const auto& force = log[contact + "_wrench_ref_fz"];
    const auto& true_force = log["true_" + contact + "_fz"];
    for (std::size_t i = 2; i + 2 < log.rows(); ++i) {
      if (enabled[i] == enabled[i - 1]) continue;
      ++transitions;
      for (std::size_t k = i - 1; k <= i + 1; ++k) {
        EXPECT_LE(std::abs(force[k] - force[k - 1]), 10.0) << contact << " at tick " << i;
        if (true_force[k] - true_force[k - 1] > 50.0) {
          ++impacts;
          continue;
        }
        for (const auto* tau : torques)
          EXPECT_LE(std::abs((*tau)[k] - (*tau)[k - 1]), torque_step) << contact;
      }
    }
  }
  EXPECT_EQ(transitions, 22);  // 11 steps: a release and a registration each
  EXPECT_LE(impacts, 11);
  RecordProperty("impacts_at_registrations", ::testing::PrintToString(impacts));
}

// Issue 12.7 with `mcid run`'s default, realistic sensing (seed 1): the swing foot trails its plan
// by at most 1.1 cm (0.8-1.0 cm with the plan-time centroidal reference, before issue 10.5) and
// lands within 0.023 rad of its planned pitch, 1.7-3.4 mm above the floor when the plan registers
// it; the torque steps after the registrations are 7-13 N·m (median 8.8), where the toe slap gave
// 8-22 N·m (median 19.8) before the fix (docs/control.md). Final CoM 0.49 cm from the plan (1.6 cm
// with the plan-time reference and the planned anchors).
TEST(WbcBulletSlow, WithRealisticSensingTheSwingFootTracksItsPlan) {
  const ScenarioRun run = runScenario("flat_walk.yaml", "flat_walk_realistic",
                                      "--set controller.params.qp.time_limit_fraction=0");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.metric("plan_finished"), 1.0);
  EXPECT_LE(run.metric("final_com_error_xy"), 0.008);
  const SwingTracking tracking = swingTracking(run.log());
  EXPECT_EQ(tracking.swings, 11);
  EXPECT_LE(tracking.max_trail, 0.012);
  EXPECT_LE(tracking.max_touchdown_pitch_error, 0.035);
  RecordProperty("swing_trail_max", ::testing::PrintToString(tracking.max_trail));
  RecordProperty("touchdown_pitch_error_max",
                 ::testing::PrintToString(tracking.max_touchdown_pitch_error));
}

/// A flat walk (ideal plant, no QP budget, as WalksTheElevenStepsToThePlannedCoM) with `extra`
/// ran to its end: no fall, the plan finished; the final CoM error recorded for the report.
ScenarioRun flatWalkFinished(const std::string& tag, const std::string& extra) {
  ScenarioRun run =
      runScenario("flat_walk.yaml", tag,
                  kIdealPlant + " --set controller.params.qp.time_limit_fraction=0 " + extra);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.summary["fell"], false) << run.output;
  EXPECT_EQ(run.metric("plan_finished"), 1.0);
  ::testing::Test::RecordProperty("final_com_error_xy",
                                  ::testing::PrintToString(run.metric("final_com_error_xy")));
  return run;
}

// Issue 10.5, the reference the preset re-plans: with the plan sampled at plan time (the CoM
// target frozen while the clock holds, its velocity the plan's unscaled) and the paper's planned
// anchors, the DCM reference runs ċ/ω ahead of the held CoM target at each hold and the ZMP
// modification peaks at 0.090 m, against 0.069 m with the re-plan; the walk ends 1.6 cm from its
// plan against 1.2 cm (docs/control.md, "The centroidal reference under the plan clock").
TEST(WbcBulletSlow, WithThePlanTimeReferenceTheHoldsPutASpuriousErrorIntoTheDcm) {
  const ScenarioRun run =
      flatWalkFinished("flat_walk_plan_time",
                       "--set controller.params.transitions.centroidal_replan.enabled=false"
                       " --set controller.params.estimator.anchor=planned");
  EXPECT_GE(run.metric("max_zmp_modification"), 0.085);
  EXPECT_LE(run.metric("final_com_error_xy"), 0.02);
}

// Issue 10.5: the re-plan with the paper's planned anchors: each late landing puts the foot a
// little short of its plan, eq. 13 puts it on its plan, and the estimate moves ahead by as much:
// 1.85 cm from the plan at the end, against 1.2 cm anchored at touchdown; the ZMP modification
// the same 0.069 m (docs/control.md).
TEST(WbcBulletSlow, WithTheReplanAndPlannedAnchorsTheEstimateDriftsAhead) {
  const ScenarioRun run = flatWalkFinished("flat_walk_replan_planned",
                                           "--set controller.params.estimator.anchor=planned");
  EXPECT_LE(run.metric("max_zmp_modification"), 0.08);
  EXPECT_LE(run.metric("final_com_error_xy"), 0.025);
  EXPECT_GE(run.metric("final_com_error_xy"), 0.014);
}

/// What parts the entrance walk's references (docs/control.md, "The entrance walk under the
/// re-plan"), from a run's log: when a link first meets a post; when one meets the right post, in
/// which plan phase; how far the first left landing after that lands inward of its plan (y, 0.2 s
/// after the landing phase starts); how long, and by how much, the reference's ZMP lies outside the
/// loaded sole in single support (a sole loaded: activation 1, the other 0, so a landing the clock
/// holds for counts); how far the reference's DCM runs ahead of the plan's at the clock's time (x).
struct EntranceMeasures {
  double first_hit = 0.0, hit_time = 0.0, left_landing_error = 0.0, outside = 0.0;
  double max_outside = -1.0, lead = 0.0;
  int hit_phase = -1;
};

static EntranceMeasures entranceMeasures(const ScenarioRun& run) {
  EntranceMeasures m;
  m.first_hit = m.hit_time = 1e9;
  for (const auto& contact : run.summary["unexpected_contacts"]) {
    const std::string obstacles = contact["obstacles"].dump();
    const double first = contact["first_time"].get<double>();
    if (obstacles.find("entrance_post") != std::string::npos)
      m.first_hit = std::min(m.first_hit, first);
    if (obstacles.find("entrance_post_right") != std::string::npos)
      m.hit_time = std::min(m.hit_time, first);
  }
  const RunLog log = run.log();
  const auto& t = log["time"];
  double landing = -1.0;
  for (std::size_t k = 1; k < log.rows(); ++k) {
    const double dt = t[k] - t[k - 1];
    if (m.hit_phase < 0 && t[k] >= m.hit_time) m.hit_phase = static_cast<int>(log["plan_phase"][k]);
    if (landing < 0.0 && t[k] > m.hit_time && log["left_sole_enabled"][k] > 0.5 &&
        log["left_sole_enabled"][k - 1] < 0.5)
      landing = t[k];
    if (landing > 0.0 && m.left_landing_error == 0.0 && t[k] >= landing + 0.2)
      m.left_landing_error = log["true_left_sole_y"][k] - log["left_sole_pos_des_y"][k];
    m.lead = std::max(m.lead, log["dcm_des_x"][k] - log["dcm_plan_x"][k]);
    const double left = log["left_sole_activation"][k], right = log["right_sole_activation"][k];
    const bool left_alone = left >= 0.99 && right <= 0.0,
               right_alone = right >= 0.99 && left <= 0.0;
    if (!left_alone && !right_alone) continue;
    const std::string sole = left_alone ? "left_sole" : "right_sole";
    // The sole's 0.20 × 0.10 m polygon, axis-aligned at the walk's small yaw.
    const double out = std::max(std::abs(log["zmp_des_x"][k] - log[sole + "_pos_des_x"][k]) - 0.10,
                                std::abs(log["zmp_des_y"][k] - log[sole + "_pos_des_y"][k]) - 0.05);
    m.max_outside = std::max(m.max_outside, out);
    if (out > 0.0) m.outside += dt;
  }
  std::printf(
      "first post hit %.2f s, right post %.2f s in plan phase %d, next left landing %+.1f cm, "
      "reference ZMP outside the loaded sole %.2f s (max %.1f cm), DCM lead %.1f cm\n",
      m.first_hit, m.hit_time, m.hit_phase, 100 * m.left_landing_error, m.outside,
      100 * m.max_outside, 100 * m.lead);
  return m;
}

// Issue 10.5 on the entrance walk (docs/control.md, "The entrance walk under the re-plan"; 17
// initial yaws: 17 finish with the shipped re-plan, its DCM following the clock, 15 with the
// plan-time reference, 7 with the re-planned pendulum alone, 0 with the pendulum bounded by the
// support). The clock holds at nearly every landing on the tiles. The pendulum alone runs on
// through each hold: its DCM leads the plan's by up to 9 cm (x), and δ, steering it back, puts
// the reference's ZMP up to 4.4 cm outside the loaded sole; the body then meets the right post a
// plan phase earlier (phase 15, the double support before the left swing, not mid-swing: phase
// 16), the push comes through the whole left swing, and the left foot lands 3.2-3.9 cm inward of
// its plan, which the falls follow. Bounding that ZMP by the support region lets the reference's
// DCM run off during each hold: the body meets the left post at 9.0 s and the walk falls at
// 10.3 s. With the DCM held while the clock holds (its ZMP at the DCM, δ at its 0.10 m bound:
// outside the sole by up to 4.9 cm in the holds, the DCM's lead cut to 6.1 cm) the body meets the
// right post mid-swing as the plan-time reference's does, the left foot lands 0.7 cm inward and
// the walk finishes 0.45 cm off. Yaw 0, no QP budget.
TEST(WbcBulletSlow,
     OnTheEntranceTheReplanWithTheDcmHeldMeetsThePostMidSwingAsThePlanTimeReference) {
  const std::string no_budget = " --set controller.params.qp.time_limit_fraction=0";
  const std::string k = "--set controller.params.transitions.centroidal_replan.";
  const ScenarioRun plan_time =
      runScenario("entrance_walk.yaml", "entrance_plan_time", k + "enabled=false" + no_budget);
  ASSERT_FALSE(plan_time.summary.is_null()) << plan_time.output;
  EXPECT_EQ(plan_time.exit_code, 0) << plan_time.output;
  const EntranceMeasures p = entranceMeasures(plan_time);
  EXPECT_EQ(p.hit_phase, 16);
  EXPECT_GE(p.left_landing_error, -0.02);
  EXPECT_LE(p.max_outside, 0.0);
  EXPECT_LE(p.lead, 1e-6);

  const ScenarioRun shipped = runScenario("entrance_walk.yaml", "entrance_replan_dcm", no_budget);
  ASSERT_FALSE(shipped.summary.is_null()) << shipped.output;
  EXPECT_EQ(shipped.exit_code, 0) << shipped.output;
  EXPECT_LE(shipped.metric("final_com_error_xy"), 0.007);  // 0.45 cm
  const EntranceMeasures d = entranceMeasures(shipped);
  EXPECT_EQ(d.hit_phase, 16);
  EXPECT_GE(d.left_landing_error, -0.015);  // -0.7 cm
  EXPECT_LE(d.lead, 0.07);                  // 6.1 cm

  const std::string pendulum = k + "dcm_follows_clock=false";
  const ScenarioRun replanned =
      runScenario("entrance_walk.yaml", "entrance_replan", pendulum + no_budget);
  ASSERT_FALSE(replanned.summary.is_null()) << replanned.output;
  const EntranceMeasures r = entranceMeasures(replanned);
  EXPECT_EQ(r.hit_phase, 15);
  EXPECT_LE(r.left_landing_error, -0.03);
  EXPECT_GE(r.outside, 0.5);
  EXPECT_GE(r.max_outside, 0.03);
  EXPECT_GE(r.lead, 0.07);
  EXPECT_GT(r.lead, d.lead + 0.02);

  const ScenarioRun bounded = runScenario("entrance_walk.yaml", "entrance_replan_support",
                                          pendulum + " " + k + "support_bound=true" + no_budget);
  ASSERT_FALSE(bounded.summary.is_null()) << bounded.output;
  const EntranceMeasures b = entranceMeasures(bounded);
  EXPECT_LE(b.max_outside, 0.0);
  EXPECT_LE(b.first_hit, 9.2);
  EXPECT_EQ(bounded.summary["fell"], true);
  EXPECT_LE(bounded.summary["fall_time"].get<double>(), 10.6);
}

// Issue 10.9: eqs. 27-29 as written (u_c scaled alone) let the velocity error wind on behind the
// bounded term; docs/control.md measures mean ε 168 and a final CoM error of 4.0 cm on the walk
// with the preset's ω̇_B,max (the paper's 5 deg/s²), against 1.09 and 0.8 cm with s rescaled.
// flat_walk.yaml's 25 deg/s² (issue 12.7) bounds the base rows less, and with the preset's
// centroidal re-plan and touchdown anchors (issue 10.5) it measures mean ε 42 and 1.7 cm, against
// 1.01 and 1.2 cm with s rescaled (WalksTheElevenStepsToThePlannedCoM). Ideal plant, no QP budget.
TEST(AntiWindupSlow, ThePapersScalingAloneWindsUpOnTheWalk) {
  const ScenarioRun run =
      runScenario("flat_walk.yaml", "flat_walk_paper_antiwindup",
                  "--set controller.params.anti_windup.rescale_velocity_error=false "
                  "--set controller.params.qp.time_limit_fraction=0 " +
                      kIdealPlant);  // as docs/control.md measured it
  // It walks to the end but may miss the scenario's 5 cm CoM criterion (exit status 1).
  ASSERT_FALSE(run.summary.is_null()) << run.output;
  EXPECT_EQ(run.summary["fell"], false);
  EXPECT_EQ(run.metric("plan_finished"), 1.0);
  EXPECT_GT(run.metric("antiwindup_epsilon_mean"), 10.0);
  EXPECT_GT(run.metric("final_com_error_xy"), 0.015);
}

TEST(WbcBulletSlow, WalksThroughASidewaysPushMidWalk) {
  for (const auto& [force, run] : pushedRuns("flat_walk.yaml", 6.0, {"0,60,0", "0,-60,0"})) {
    EXPECT_EQ(run.exit_code, 0) << force << ": " << run.output;
    EXPECT_EQ(run.summary["fell"], false) << force;
  }
}

/// The mean over the second half of a palm's share of the weight: as its wrist F/T measures it
/// and as the QP's reference asks; every tick of that half with the palm on its plate.
static std::pair<double, double> palmShare(const RunLog& log, const std::string& palm) {
  const auto& measured = log[palm + "_ratio_meas_z"];
  const auto& reference = log[palm + "_ratio_ref_z"];
  const auto& contact = log["contact_" + palm];
  double meas = 0.0, ref = 0.0;
  int n = 0;
  for (std::size_t i = log.rows() / 2; i < log.rows(); ++i, ++n) {
    EXPECT_EQ(contact[i], 1.0) << palm << " left its plate at tick " << i;
    meas += measured[i];
    ref += reference[i];
  }
  return {meas / n, ref / n};
}

TEST(WbcBulletSlow, HoldsTheQuadrupleSupportStanceWithThePalmsOnThePlates) {
  // Realistic sensing, latency and model error (the robot configuration's).
  // Ideal plant: the README's figures are measured so; realistic sensing: the next test.
  const ScenarioRun run =
      runScenario("stand_multi_contact.yaml", "stand_multi_contact", kIdealPlant);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.metric("qp_failures"), 0.0);
  // The README's figures: base drift 6 mm, final CoM 2.2 mm from the plan.
  EXPECT_LE(run.metric("max_base_drift"), 0.008);
  EXPECT_LE(run.metric("final_com_error_xy"), 0.003);
  // Each sole carries its 0.4 (README: soles 0.41 / 0.43). Each palm's wrist F/T measures what
  // the QP asks of it, and the palms keep most of their planned share (σ_z = 0.1; README: palms
  // 0.077 / 0.091). With realistic sensing the accelerometer's bias leans the tilt estimate by
  // |b_xy| / g (~5 mrad), the CoM estimate moves by ~5 mm and the QP moves up to 0.04 of the
  // weight between the palms (docs/bullet_sim.md, "What realistic sensing does to the shipped
  // scenarios").
  const RunLog log = run.log();
  for (const std::string sole : {"left_sole", "right_sole"}) {
    const auto& measured = log[sole + "_ratio_meas_z"];
    double sum = 0.0;
    for (std::size_t i = log.rows() / 2; i < log.rows(); ++i) sum += measured[i];
    EXPECT_NEAR(sum / static_cast<double>(log.rows() - log.rows() / 2), 0.4, 0.035) << sole;
  }
  for (const std::string palm : {"left_palm", "right_palm"}) {
    const auto [measured, reference] = palmShare(log, palm);
    EXPECT_NEAR(measured, reference, 0.03) << palm;
    EXPECT_NEAR(measured, 0.1, 0.03) << palm;
    RecordProperty(palm + "_share", ::testing::PrintToString(measured));
  }
}

TEST(WbcBulletSlow, WithRealisticSensingThePalmsFollowTheQpReference) {
  // The same stance with the robot configuration's sensing, latency and model error (seed 1):
  // drift 1.05 cm, final CoM 9 mm. Each palm's wrist F/T measures what the QP asks of it within
  // 0.03, and the palms keep most of their planned share (σ_z = 0.1 ± 0.045): the accelerometer's
  // bias leans the tilt estimate by |b_xy| / g (~5 mrad), the CoM estimate moves by ~5 mm and the
  // QP moves up to 0.04 of the weight between the palms (docs/bullet_sim.md).
  const ScenarioRun run = runScenario("stand_multi_contact.yaml", "stand_multi_contact_real");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_LE(run.metric("max_base_drift"), 0.02);
  const RunLog log = run.log();
  for (const std::string palm : {"left_palm", "right_palm"}) {
    const auto [measured, reference] = palmShare(log, palm);
    EXPECT_NEAR(measured, reference, 0.03) << palm;
    EXPECT_NEAR(measured, 0.1, 0.045) << palm;
  }
}

TEST(WbcBulletSlow, QuadrupleSupportSurvivesPushesAtTheWaist) {
  // 150 N each way: the base comes back within 5 cm. The README's figures: no fall at 400 N
  // sideways both ways and forward, 300 N backward (-400 N pulls the palms off the plates).
  for (const auto& [force, run] :
       pushedRuns("stand_multi_contact.yaml", 4.0, {"0,150,0", "0,-150,0", "150,0,0", "-150,0,0"},
                  "--duration 8")) {
    EXPECT_EQ(run.summary["fell"], false) << force << ": " << run.output;
    EXPECT_LE(run.metric("max_base_drift"), 0.05) << force;
  }
  for (const auto& [force, run] : pushedRuns(
           "stand_multi_contact.yaml", 4.0, {"0,400,0", "0,-400,0", "400,0,0", "-300,0,0"},
           "--duration 8 " + kIdealPlant)) {  // the README's (ideal plant; realistic: 10.1 cm)
    EXPECT_EQ(run.summary["fell"], false) << force << ": " << run.output;
    EXPECT_LE(run.metric("max_base_drift"), 0.1) << force;  // 0.09 measured at ±400 N sideways
  }
}

}  // namespace mcid::test
