// Section 5.2's multi-contact walk (issue 11.1), label slow: LF → LH → RH → RF three times along
// the guardrail, TALOS on the level plates of docs/control.md ("Section 5.2: per-phase
// feasibility"). Success as the issue defines it, read from the run's summary and log: no fall
// and the plan finished; the final CoM within 3 cm of the plan; in every quadruple-support hold
// each palm's measured vertical ratio (wrist F/T) within 0.05 of its σ_z; no measurement-check
// trip; no joint beyond its speed limit; and no contact slips (each sole's and palm's true position
// moves less than 1 cm while it is a full support). And the same walk survives 0.1 s waist pushes
// mid-walk. Measured (docs/control.md, "Section 5.2 in closed loop"): final CoM 1.5 cm, palm ratio
// errors ≤ 0.022 per hold, joint speeds ≤ 0.64 of their limits, contacts move ≤ 6.6 mm.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scenario_runs.hpp"
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

constexpr const char* kWalk = "multi_contact_walk_level.yaml";
constexpr const char* kReachWalk = "multi_contact_walk_level_reach.yaml";

// Worst |q̇_j| / q̇_max,j over the run (joints with a finite velocity limit).
double worstSpeedRatio(const RunLog& log, const std::string& robot_file) {
  const RobotConfig robot = config::loadRobotConfig(
      robot_file.empty() ? config::defaultRobotConfigPath()
                         : config::dataRoot() + "/config/robots/" + robot_file);
  const Model model = buildRobotModel(robot);
  double worst = 0.0;
  for (int j = 0; j < model.jointCount(); ++j) {
    const double limit = model.velocityLimits()[j];
    if (!std::isfinite(limit) || limit <= 0.0) continue;
    for (double v : log["qd_" + model.jointNames()[j]])
      worst = std::max(worst, std::abs(v) / limit);
  }
  return worst;
}

/// What the README states of a walk, measured by measureWalk.
struct WalkFigures {
  double final_com_error = 0.0;   ///< m
  double worst_palm_error = 0.0;  ///< |mean measured − σ_z| of the worst palm hold
  double worst_speed_ratio = 0.0;
  double worst_slip = 0.0;  ///< m
};

/// One palm in one quadruple-support hold: its measured vertical ratio's mean error to σ_z.
struct PalmHold {
  double start = 0.0;  ///< s
  std::string palm;
  double error = 0.0;
};

/// Issue 11.1's log-side figures of one run: the palms' holds, the joints' speeds, the slips.
struct WalkMeasures {
  WalkFigures figures;
  int holds = 0;
  std::vector<PalmHold> palm_holds;
  std::map<std::string, double> slip;  ///< contact -> worst displacement in a support episode (m)
};

WalkMeasures measureWalk(const RunLog& log, const std::string& robot_file) {
  WalkMeasures m;
  m.figures.worst_speed_ratio = worstSpeedRatio(log, robot_file);
  // Quadruple-support holds: every tick with all four contacts registered, past the first
  // 0.3 s of the hold (the ratios are interpolated through it; the F/T signal settles): the
  // palm's measured vertical ratio, averaged over each hold, against σ_z.
  const auto& t = log["time"];
  const auto& phase = log["plan_phase"];
  std::vector<std::string> all{"left_sole", "right_sole", "left_palm", "right_palm"};
  for (std::size_t i = 0; i < log.rows();) {
    auto quad = [&](std::size_t k) {
      for (const auto& c : all)
        if (log[c + "_enabled"][k] < 0.5) return false;
      return true;
    };
    if (!quad(i)) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < log.rows() && quad(end) && phase[end] == phase[i]) ++end;
    for (const std::string palm : {"left_palm", "right_palm"}) {
      double error = 0.0;
      int n = 0;
      for (std::size_t k = i; k < end; ++k) {
        if (t[k] - t[i] >= 0.3) {
          error += log[palm + "_ratio_meas_z"][k] - log[palm + "_ratio_des_z"][k];
          ++n;
        }
      }
      if (n > 0) {
        m.palm_holds.push_back({t[i], palm, error / n});
        m.figures.worst_palm_error = std::max(m.figures.worst_palm_error, std::abs(error / n));
      }
    }
    ++m.holds;
    i = end;
  }
  // Slip: per support episode (enabled and fully ramped in), the contact's true horizontal
  // displacement from where the episode started.
  for (const auto& c : all) {
    const auto& x = log["true_" + c + "_x"];
    const auto& y = log["true_" + c + "_y"];
    double worst = 0.0;
    std::size_t start = 0;
    bool in_episode = false;
    for (std::size_t k = 0; k < log.rows(); ++k) {
      const bool support = log[c + "_enabled"][k] > 0.5 && log[c + "_activation"][k] >= 0.999;
      if (!support) {
        in_episode = false;
        continue;
      }
      if (!in_episode) {
        start = k;
        in_episode = true;
      }
      worst = std::max(worst, std::hypot(x[k] - x[start], y[k] - y[start]));
    }
    m.slip[c] = worst;
    m.figures.worst_slip = std::max(m.figures.worst_slip, worst);
  }
  return m;
}

/// A palm's measured vertical ratio against the plan's sigma_z, RMS over the ticks it is enabled.
double palmRatioRms(const RunLog& log, const std::string& palm) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < log.rows(); ++k) {
    if (log[palm + "_enabled"][k] < 0.5) continue;
    sum += std::pow(log[palm + "_ratio_meas_z"][k] - log[palm + "_ratio_des_z"][k], 2);
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

/// Whether a contact's slip (true horizontal displacement within a support episode) is held to
/// the tests' 1 cm no-slip criterion or only measured (JVRC-1's 45° palms, which creep: open).
enum class Slip { kCriterion, kMeasuredOnly };

// The success criteria of issue 11.1 on one run (of TALOS unless `robot_file` names another): the
// issue's five (no fall and the plan finishes, final CoM within 3 cm, each palm's measured ratio
// within 0.05 of sigma_z per quadruple hold, no measurement-check trip, no joint beyond its speed
// limit) and the tests' own no-slip criterion unless `slip` says it is only measured.
WalkFigures expectTheWalkSucceeds(const ScenarioRun& run,
                                  const std::string& robot_file = "",
                                  Slip slip = Slip::kCriterion) {
  EXPECT_EQ(run.exit_code, 0) << run.output;
  if (run.exit_code != 0) return {};
  EXPECT_FALSE(run.summary["fell"].get<bool>());
  EXPECT_LE(run.metric("plan_time_left"), 0.05);
  EXPECT_LE(run.metric("final_com_error_xy"), 0.03);
  EXPECT_EQ(run.metric("measurement_rejections"), 0.0);
  EXPECT_EQ(run.metric("qp_failures"), 0.0);
  WalkMeasures m = measureWalk(run.log(), robot_file);
  m.figures.final_com_error = run.metric("final_com_error_xy");
  EXPECT_LE(m.figures.worst_speed_ratio, 1.0);
  for (const PalmHold& h : m.palm_holds)
    EXPECT_LE(std::abs(h.error), 0.05) << h.palm << " in the hold from t = " << h.start << " s";
  EXPECT_GE(m.holds, 12);  // 3 cycles × 4 moves (and the start and stop holds)
  if (slip == Slip::kCriterion) {
    for (const auto& [contact, moved] : m.slip) EXPECT_LE(moved, 0.01) << contact << " slips";
  }
  const WalkFigures& f = m.figures;
  std::printf("final CoM %.4f m, worst palm ratio error %.4f, speed ratio %.3f, slip %.4f m\n",
              f.final_com_error, f.worst_palm_error, f.worst_speed_ratio, f.worst_slip);
  return f;
}

/// Each of a walk's figures at most its bound (the README's figures, near their values).
void expectFiguresWithin(const WalkFigures& f, const WalkFigures& bound) {
  EXPECT_LE(f.final_com_error, bound.final_com_error);
  EXPECT_LE(f.worst_palm_error, bound.worst_palm_error);
  EXPECT_LE(f.worst_speed_ratio, bound.worst_speed_ratio);
  EXPECT_LE(f.worst_slip, bound.worst_slip);
}

/// One hold of the plan clock (rate 0, section 5.1's late touchdown): when, for how long, the
/// contact that lands (registered at the hold, not 0.1 s before it) and its largest F/T normal
/// force during the hold.
struct ClockHold {
  double start = 0.0, duration = 0.0;
  std::string contact;
  double max_force = 0.0;
};

std::vector<ClockHold> clockHolds(const RunLog& log) {
  const std::vector<std::string> all{"left_sole", "right_sole", "left_palm", "right_palm"};
  const auto& t = log["time"];
  const auto& rate = log["plan_clock_rate"];
  std::vector<ClockHold> holds;
  for (std::size_t i = 0; i < log.rows();) {
    if (rate[i] > 1e-9) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < log.rows() && rate[end] <= 1e-9) ++end;
    std::size_t before = i;
    while (before > 0 && t[i] - t[before] < 0.1) --before;
    ClockHold h;
    h.start = t[i];
    h.duration = t[std::min(end, log.rows() - 1)] - t[i];
    for (const auto& c : all) {
      if (log[c + "_enabled"][i] < 0.5 || log[c + "_enabled"][before] > 0.5) continue;
      h.contact = c;
      for (std::size_t k = i; k < end; ++k)
        h.max_force = std::max(h.max_force, log[c + "_wrench_meas_fz"][k]);
    }
    holds.push_back(h);
    i = end;
  }
  return holds;
}

/// The median share of the QP's ZMP modification (zmp_qp − zmp_des, where it exceeds 3 cm, after
/// the first second) that the measured ZMP realises: (Δ_meas · Δ_qp) / |Δ_qp|².
double realisedZmpShare(const RunLog& log) {
  std::vector<double> share;
  for (std::size_t k = 0; k < log.rows(); ++k) {
    const double mx = log["zmp_qp_x"][k] - log["zmp_des_x"][k];
    const double my = log["zmp_qp_y"][k] - log["zmp_des_y"][k];
    const double m2 = mx * mx + my * my;
    if (log["time"][k] < 1.0 || m2 < 0.03 * 0.03) continue;
    share.push_back(((log["zmp_est_x"][k] - log["zmp_des_x"][k]) * mx +
                     (log["zmp_est_y"][k] - log["zmp_des_y"][k]) * my) /
                    m2);
  }
  if (share.empty()) return 0.0;
  std::nth_element(share.begin(), share.begin() + static_cast<std::ptrdiff_t>(share.size() / 2),
                   share.end());
  return share[share.size() / 2];
}

int palmTimeouts(const std::vector<ClockHold>& holds, double max_shift) {
  int n = 0;
  for (const ClockHold& h : holds)
    if (h.contact.find("palm") != std::string::npos && h.duration >= max_shift - 0.002) ++n;
  return n;
}

TEST(MultiContactWalkSlow, WalksSidewaysAlongTheGuardrail) {
  const ScenarioRun run = runScenario(kWalk, "multi_contact_walk");
  // The README's figures (measured 0.39 cm, 0.019, 0.38, 3.0 mm), near their values.
  expectFiguresWithin(expectTheWalkSucceeds(run), {0.006, 0.022, 0.42, 0.0035});
  if (run.exit_code != 0) return;
  const RunLog log = run.log();
  // Issue 10.5's diagnosis (docs/control.md, "The multi-contact walk under the plan clock"): a
  // palm lands at σ = 0 and the plan clock's hold freezes its ratio ramp at 0, so the force that
  // would end the hold (50 N) is never asked for: every palm hold runs to the 0.2 s timeout with
  // the palm's F/T far below 50 N (measured: 6 of 6 palm landings, <= 12 N).
  const std::vector<ClockHold> holds = clockHolds(log);
  int palm_holds = 0;
  for (const ClockHold& h : holds) {
    if (h.contact.find("palm") == std::string::npos) continue;
    ++palm_holds;
    EXPECT_NEAR(h.duration, 0.2, 0.002) << h.contact << " at " << h.start << " s";
    EXPECT_LT(h.max_force, 20.0) << h.contact << " at " << h.start << " s";
  }
  EXPECT_EQ(palm_holds, 6);
  EXPECT_EQ(palmTimeouts(holds, 0.2), 6);
  // The clock does hold (and catch up), so the re-plan departs from the plan there: the
  // re-planned DCM is the plan's within 0.1 mm until the clock's first hold or catch-up and parts
  // from it by 2.2 cm after.
  double first_event = 1e9;
  for (std::size_t k = 0; k < log.rows() && first_event > 1e8; ++k)
    if (std::abs(log["plan_clock_rate"][k] - 1.0) > 1e-9) first_event = log["time"][k];
  double on_time = 0.0, parted = 0.0;
  for (std::size_t k = 0; k < log.rows(); ++k) {
    const double d = std::hypot(log["dcm_des_x"][k] - log["dcm_plan_x"][k],
                                log["dcm_des_y"][k] - log["dcm_plan_y"][k]);
    if (log["time"][k] < first_event)
      on_time = std::max(on_time, d);
    else
      parted = std::max(parted, d);
  }
  EXPECT_LE(on_time, 5e-4);
  EXPECT_GE(parted, 0.015);
  // At the end the controller holds its estimated CoM on the reference within 0.20 cm, and the
  // estimate is 0.58 cm off the true CoM (eq. 13 with the plan's yaw; 1.16 cm with the equal palm
  // targets before session 8).
  const auto at_end = [&](const std::string& a, const std::string& b) {
    return std::hypot(log[a + "_x"].back() - log[b + "_x"].back(),
                      log[a + "_y"].back() - log[b + "_y"].back());
  };
  std::printf("on time %.5f m, parted %.4f m, final: est - true %.4f m, des - est %.4f m\n",
              on_time, parted, at_end("com_est", "true_com"), at_end("com_des", "com_est"));
  EXPECT_LE(at_end("com_des", "com_est"), 0.005);
  EXPECT_LE(at_end("com_est", "true_com"), 0.008);
  // What stays open: of the ZMP modification the DCM feedback asks the QP for, the measured ZMP
  // shows 0.16 (median; 0.06-0.30 over seeds 1-10 and every reference; the flat bipedal walk in
  // single support 0.88).
  const double share = realisedZmpShare(log);
  std::printf("realised share of the ZMP modification %.3f\n", share);
  EXPECT_LE(share, 0.25);
  EXPECT_GE(share, 0.05);
}

// Issue 10.5: seeds (sensor noise) on which the preset before the switch (the plan-time
// reference, equal palm targets) fell, at 14.7 and 13.4 s, finish with the re-plan (measured 1.27
// and 0.46 cm with the left palm turned; over seeds 1-10, 10 of 10 finish within 3 cm, against 8
// of 10 with equal targets and 5 of 10 with the plan-time reference, docs/control.md).
TEST(MultiContactWalkSlow, FinishesOnTheSeedsThePlanTimeReferenceFellOn) {
  for (const int seed : {3, 4}) {
    SCOPED_TRACE(seed);
    const ScenarioRun run = runScenario(kWalk, "multi_contact_seed" + std::to_string(seed),
                                        "--seed " + std::to_string(seed));
    const WalkFigures f = expectTheWalkSucceeds(run);
    EXPECT_LE(f.final_com_error, 0.016);
  }
}

// Issue 11.6, the paper's ablation: the same walk with the original admittance of eq. 42 (no
// null-space projection). The paper found it fails earlier; on TALOS with the level plates it
// finishes under the same criteria (measured: final CoM 1.05 cm with the left palm turned, 2.7 cm
// with equal palm targets and the preset's centroidal re-plan, 2.5 cm before it; palm ratio
// errors ≤ 0.021) with an ideal plant. With the robot configuration's sensing, latency and model
// error (seed 1) it fell at 15.2 s (a knee on the ground) with the plan-time reference, as the
// paper's did; with the re-plan (issue 10.5) it finishes (`mcid reproduce`'s 5.3.2 b row): the
// ablation's difference, not yet measured over seeds (open).
TEST(MultiContactWalkSlow, FinishesWithTheOriginalAdmittanceToo) {
  const ScenarioRun run =
      runScenario(kWalk, "multi_contact_eq42",
                  "--set controller.params.tasks.feet.admittance.null_space=false"
                  " --set controller.params.tasks.hands.admittance.null_space=false " +
                      kIdealPlant);
  EXPECT_LE(expectTheWalkSucceeds(run).final_com_error, 0.014);
}

// Issue 11.7: 0.1 s waist pushes mid-walk, 100 N sideways and 80 N forward, in the second cycle's
// one-hand support (RF-LF-RH, the least supported phase). Measured: final CoM 0.71, 0.47 and
// 0.96 cm (README).
TEST(MultiContactWalkSlow, SurvivesWaistPushesMidWalk) {
  for (const std::string force : {"0,100,0", "0,-100,0", "80,0,0"}) {
    const ScenarioRun run =
        runScenario(kWalk, "multi_contact_push", "--push base_link,15.0,0.1," + force);
    SCOPED_TRACE(force);
    EXPECT_LE(expectTheWalkSucceeds(run).final_com_error, 0.012);
  }
}

// Issue 11.1, the paper's start: the hands reach for the plates from the walking posture in the
// plan's first phase, then the same walk (multi_contact_walk_level_reach.yaml: the plan's left
// palm target turned 180° about the plate normal, docs/control.md "The hands' reach from the
// walking posture"), with the robot configuration's sensing, latency and model error. Measured
// (seed 1): final CoM 0.50 cm, palm ratio errors <= 0.026 per hold, joint speeds <= 0.65 of their
// limits (arm_right_5, in the reach), contacts move <= 9.5 mm (the right sole, settling after the
// walk's last landing, which the F/T registers on the sole's edge 2 cm off its plan: issue 10.5's
// open touchdown policy); seeds 1-10: docs/control.md.
TEST(MultiContactWalkSlow, ReachesThePlatesFromTheWalkingPostureAndWalks) {
  const ScenarioRun run = runScenario(kReachWalk, "multi_contact_reach");
  expectFiguresWithin(expectTheWalkSucceeds(run), {0.007, 0.03, 0.7, 0.01});
}

/// What the reach (the plan's first phase, feet only, until `reach_end`) did to the left arm and
/// the body.
struct ReachFigures {
  double left_wrist_max = 0.0;     ///< max arm_left_7 position (its range: ±0.68 rad)
  double left_wrist_torque = 0.0;  ///< max |τ| of arm_left_7 (its rating: 8 N·m)
  double left_knee_min = 1e9;      ///< min leg_left_4 position (the walking posture: 0.80 rad)
  double torso_pitch_max = 0.0;    ///< max torso_2 position
  double palm_error_at_end = 0.0;  ///< the left palm's true position from its target at the end, m
};

ReachFigures reachFigures(const RunLog& log, double reach_end) {
  ReachFigures r;
  const auto& t = log["time"];
  for (std::size_t k = 0; k < log.rows() && t[k] <= reach_end; ++k) {
    r.left_wrist_max = std::max(r.left_wrist_max, log["q_arm_left_7_joint"][k]);
    r.left_wrist_torque = std::max(r.left_wrist_torque, std::abs(log["tau_arm_left_7_joint"][k]));
    r.left_knee_min = std::min(r.left_knee_min, log["q_leg_left_4_joint"][k]);
    r.torso_pitch_max = std::max(r.torso_pitch_max, log["q_torso_2_joint"][k]);
    Eigen::Vector3d e;
    for (int a = 0; a < 3; ++a) {
      const std::string axis(1, "xyz"[a]);
      e[a] = log["left_palm_pos_des_" + axis][k] - log["true_left_palm_" + axis][k];
    }
    r.palm_error_at_end = e.norm();
  }
  return r;
}

Eigen::Matrix3d palmRotationAtStart(const RunLog& log, const std::string& palm) {
  const auto angle = [&](const char* a) { return log["true_" + palm + "_" + a][0]; };
  return (Eigen::AngleAxisd(angle("yaw"), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(angle("pitch"), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angle("roll"), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The diagnosis behind the turned palm (docs/control.md, "The hands' reach from the walking
// posture"). TALOS's palm frames are not mirror images: in the walking posture (mirror-symmetric
// joint angles) the right palm's frame is the left's mirrored in the sagittal plane and turned
// 180° about its normal, so the plan's equal palm targets ask the two arms for non-mirror
// postures. The right arm's is reachable; the left one's is not from there: with the plan's
// equal targets (multi_contact_level_equal_palms.yaml) the left palm leaves its path from 0.45 s,
// the 1e4 palm pose task takes the legs and the torso (the left knee straightens from 0.80 to 0.0
// rad, the torso pitches 0.69 rad), arm_left_7 reaches its 8 N·m rating and then its +0.68 rad
// limit (where the stance IK at the plates puts it too), the palm ends the reach 17 cm off its
// target and the robot falls. Turned (the reach scenario, whose reach also takes 2.5 s instead
// of 1.5 s), the reach needs at most 2.5 N·m of that wrist and keeps the palm within 1 cm (1.7 mm
// at the end). Ideal plant: the mechanism is deterministic (the robot config's sensing gives the
// same fall, and so do Table 1's friction off, K without J_r, and equal targets with a 3.0 or 4.5 s
// reach).
TEST(MultiContactWalkSlow, WithEqualPalmTargetsTheLeftArmCannotReachFromTheWalkingPosture) {
  const std::string plant = "--set duration=4.0 " + kIdealPlant;
  const ScenarioRun equal =
      runScenario(kReachWalk, "multi_contact_reach_equal",
                  "--set controller.plan=../plans/multi_contact_level_equal_palms.yaml " + plant);
  const ScenarioRun turned = runScenario(kReachWalk, "multi_contact_reach_turned", plant);
  ASSERT_FALSE(equal.summary.is_null()) << equal.output;
  ASSERT_FALSE(turned.summary.is_null()) << turned.output;
  const RunLog equal_log = equal.log();
  // The frames: R_right = S R_left S Rz(π) at t = 0, S the sagittal mirror.
  const Eigen::Matrix3d S = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  const Eigen::Matrix3d mirrored_turned =
      S * palmRotationAtStart(equal_log, "left_palm") * S *
      Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LE((mirrored_turned - palmRotationAtStart(equal_log, "right_palm")).norm(), 0.02);
  const ReachFigures e = reachFigures(equal_log, 1.5);
  const ReachFigures t = reachFigures(turned.log(), 2.5);
  for (const auto& [name, r] : {std::pair{"equal targets", e}, std::pair{"turned", t}})
    std::printf("%s: wrist %.3f rad, %.2f N·m, knee %.3f rad, torso %.3f rad, palm %.4f m\n", name,
                r.left_wrist_max, r.left_wrist_torque, r.left_knee_min, r.torso_pitch_max,
                r.palm_error_at_end);
  EXPECT_FALSE(equal.summary["success"].get<bool>());
  EXPECT_GE(e.left_wrist_max, 0.66);
  EXPECT_GE(e.left_wrist_torque, 7.99);
  EXPECT_LE(e.left_knee_min, 0.1);
  EXPECT_GE(e.torso_pitch_max, 0.5);
  EXPECT_GE(e.palm_error_at_end, 0.12);
  EXPECT_LE(t.left_wrist_max, 0.1);
  EXPECT_LE(t.left_wrist_torque, 4.0);
  EXPECT_GE(t.left_knee_min, 0.7);
  EXPECT_LE(t.torso_pitch_max, 0.05);
  EXPECT_LE(t.palm_error_at_end, 0.005);
}

// Issue 11.1 on the paper's 45° plates (OPEN, disabled until it passes): TALOS with its hands
// turned 90° about the plate normal, the plates at 0.95 m (multi_contact_walk_turned.yaml). It
// falls at 5.0 s, in the first LH move's quadruple support: arm_*_6 sits at its 8 N·m limit from
// t = 0 because the force-distribution task's vertical palm force needs 1.8-2.8x the wrist's
// rating (test_plan_feasibility.cpp), and when the left palm unloads it slips off its plate
// (arm_left_7 at its range limit). docs/control.md, "Section 5.2 on the 45° plates".
TEST(MultiContactWalkSlow, DISABLED_WalksOnThe45DegreePlates) {
  const ScenarioRun run = runScenario("multi_contact_walk_turned.yaml", "multi_contact_turned");
  expectTheWalkSucceeds(run);
}

// What a JVRC-1 palm carries on a 45° plate, per tick: the torsion about its normal, and its CoP
// across the palm (its local y, m), in the palm's true frame, from the QP's (`ref`) or the F/T's
// (`meas`) wrench about the anchor (the palm frame's origin: no local-CoP offset in the plan).
struct PalmLoad {
  std::vector<double> torsion, cop_y;
};

PalmLoad palmLoad(const RunLog& log, const std::string& palm, const std::string& kind) {
  PalmLoad out;
  const std::string w = palm + "_wrench_" + kind + "_";
  for (std::size_t k = 0; k < log.rows(); ++k) {
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(log["true_" + palm + "_yaw"][k], Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(log["true_" + palm + "_pitch"][k], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(log["true_" + palm + "_roll"][k], Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    const Eigen::Vector3d f =
        R.transpose() * Eigen::Vector3d(log[w + "fx"][k], log[w + "fy"][k], log[w + "fz"][k]);
    const Eigen::Vector3d n =
        R.transpose() * Eigen::Vector3d(log[w + "nx"][k], log[w + "ny"][k], log[w + "nz"][k]);
    out.torsion.push_back(n.z());
    out.cop_y.push_back(f.z() > 5.0 ? n.x() / f.z() : 0.0);
  }
  return out;
}

// The median of a logged column over rows.
double medianOver(const RunLog& log,
                  const std::string& column,
                  const std::vector<std::size_t>& rows) {
  std::vector<double> v;
  for (std::size_t k : rows) v.push_back(log[column][k]);
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// The first 3.5 s of `file` on the ideal plant (LF's unloading and move; the plan unfinished, no
/// fall), and its log.
RunLog firstMovesOnTheIdealPlant(const std::string& file, const std::string& tag) {
  const ScenarioRun run = runScenario(file, tag, "--set duration=3.5 " + kIdealPlant);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_FALSE(run.summary.value("fell", true)) << run.output;
  return run.log();
}

// Issue 11.1 on JVRC-1, the diagnosis of what turns the fingertip palms on the 45° plates
// (docs/control.md, "JVRC-1 on the 45° plates: what turns the palms"), over the first unloading
// of LF and its move (1.0-3.5 s) of jvrc1/multi_contact_walk_high.yaml on the ideal plant:
// 1. At Table 2's local-CoP weight (10) the QP buys palm torsion by putting each palm's CoP on its
//    polygon's edge (measured 2.43-2.45 of 2.45 cm at 1.0-1.5 s); from 1.3 s the left palm rests
//    on its thumb alone (the plant's loaded contact points: 2, from 8-9 before).
// 2. At the scenario's 1e4 the QP plans no torsion (≤ 0.04 N·m), yet the F/T measures 1.2-1.3
//    N·m: minus the friction torque of the wrist yaw joint, whose axis is the palm's normal
//    (rms difference 0.02-0.04 N·m), and the palm rolls its CoP 1.8-2.4 cm off the QP's (the left
//    palm on 2 loaded points from 1.3 s).
// 3. With the arms' joint friction off (a diagnosis scenario) the palms carry what the QP plans
//    (torsion within 0.011 N·m rms, CoP within 2.2 mm rms), turn ≤ 6 mrad and stay on 6 / 9
//    loaded points.
TEST(MultiContactWalkSlow, JvrcPalmTorsionIsTheWristYawFriction) {
  const std::vector<std::pair<std::string, std::string>> palms{{"left_palm", "L_WRIST_Y"},
                                                               {"right_palm", "R_WRIST_Y"}};
  auto window = [](const RunLog& log, double from, double to) {
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < log.rows(); ++k)
      if (log["time"][k] >= from && log["time"][k] < to) rows.push_back(k);
    return rows;
  };
  {
    const ScenarioRun run =
        runScenario("jvrc1/multi_contact_walk_high.yaml", "jvrc1_palms_table2",
                    "--set duration=1.6 --set controller.params.tasks.hands.local_cop.weight=10"
                    " --set controller.params.qp.contact_consistency=tasks"
                    " --set controller.params.qp.contact_acceleration_bound=0 " +
                        kIdealPlant);
    ASSERT_EQ(run.exit_code, 1) << run.output;  // the plan does not finish in 1.6 s
    const RunLog log = run.log();
    for (const auto& [palm, joint] : palms) {
      const PalmLoad qp = palmLoad(log, palm, "ref");
      double smallest = 1.0;
      for (std::size_t k : window(log, 1.0, 1.5))
        smallest = std::min(smallest, std::abs(qp.cop_y[k]));
      std::printf("%s, local CoP weight 10: the QP's CoP |y| >= %.4f m at 1.0-1.5 s\n",
                  palm.c_str(), smallest);
      EXPECT_GT(smallest, 0.0235) << palm << ": the QP's CoP is not on the polygon's edge (0.0245)";
    }
    EXPECT_GE(medianOver(log, "contact_points_left_palm", window(log, 0.3, 1.0)), 6.0);
    EXPECT_LE(medianOver(log, "contact_points_left_palm", window(log, 1.3, 1.6)), 3.0);
  }
  {
    const RunLog log =
        firstMovesOnTheIdealPlant("jvrc1/multi_contact_walk_high.yaml", "jvrc1_palms");
    const auto rows = window(log, 1.0, 3.5);
    for (const auto& [palm, joint] : palms) {
      const PalmLoad qp = palmLoad(log, palm, "ref"), ft = palmLoad(log, palm, "meas");
      const auto& friction = log["tau_friction_" + joint];
      double planned = 0.0, measured = 0.0, gap = 0.0, cop_gap = 0.0;
      for (std::size_t k : rows) {
        planned = std::max(planned, std::abs(qp.torsion[k]));
        measured += ft.torsion[k] / static_cast<double>(rows.size());
        gap += std::pow(ft.torsion[k] + friction[k], 2) / static_cast<double>(rows.size());
        cop_gap += std::pow(ft.cop_y[k] - qp.cop_y[k], 2) / static_cast<double>(rows.size());
      }
      std::printf(
          "%s: QP torsion <= %.3f N·m, F/T %.3f N·m, rms(F/T + friction) %.3f N·m, "
          "rms CoP gap %.4f m\n",
          palm.c_str(), planned, measured, std::sqrt(gap), std::sqrt(cop_gap));
      SCOPED_TRACE(palm);
      EXPECT_LT(planned, 0.08);              // measured 0.04 N·m
      EXPECT_GT(measured, 0.9);              // measured 1.21-1.27 N·m
      EXPECT_LT(std::sqrt(gap), 0.1);        // measured 0.022-0.039 N·m
      EXPECT_GT(std::sqrt(cop_gap), 0.015);  // measured 2.4-2.7 cm
    }
    EXPECT_LE(medianOver(log, "contact_points_left_palm", window(log, 1.5, 3.5)), 3.0);
  }
  {
    const RunLog log = firstMovesOnTheIdealPlant(
        "jvrc1/multi_contact_walk_high_arm_friction_off.yaml", "jvrc1_palms_frictionless_arms");
    const auto rows = window(log, 1.0, 3.5);
    for (const auto& [palm, joint] : palms) {
      const PalmLoad qp = palmLoad(log, palm, "ref"), ft = palmLoad(log, palm, "meas");
      double gap = 0.0, cop_gap = 0.0;
      for (std::size_t k : rows) {
        gap += std::pow(ft.torsion[k] - qp.torsion[k], 2) / static_cast<double>(rows.size());
        cop_gap += std::pow(ft.cop_y[k] - qp.cop_y[k], 2) / static_cast<double>(rows.size());
      }
      std::printf("%s, arms frictionless: rms torsion gap %.4f N·m, rms CoP gap %.4f m\n",
                  palm.c_str(), std::sqrt(gap), std::sqrt(cop_gap));
      SCOPED_TRACE(palm);
      EXPECT_LT(std::sqrt(gap), 0.05);       // measured 0.000-0.011 N·m
      EXPECT_LT(std::sqrt(cop_gap), 0.005);  // measured 1.7-2.2 mm
      for (std::size_t k : rows)
        ASSERT_GE(log["contact_points_" + palm][k], 5.0) << "t = " << log["time"][k];
      const double yaw0 = log["true_" + palm + "_yaw"][0];
      for (std::size_t k = 0; k < rows.back(); ++k)
        ASSERT_LT(std::abs(log["true_" + palm + "_yaw"][k] - yaw0), 0.02)
            << "t = " << log["time"][k];
    }
  }
}

// Issue 11.1 on JVRC-1: Table 1's stiction freezes the wrist in the hands' swings, as it froze
// TALOS's swinging ankle (docs/control.md, "what turns the palms", item 3). In the first cycle's
// RH move (plan phase 6, 7.4-8.9 s of jvrc1/multi_contact_walk_high.yaml, ideal plant) the
// wrist's three joints (ELBOW_Y, WRIST_R, WRIST_Y) do not move (measured ≤ 0.003 rad) under
// commands of 0.5-1.9 N·m against their 5 N·m stiction, and the palm ends its swing 7.4 cm off its
// target; with the arms' friction off they move 0.07-0.37 rad and the palm ends 2.2 cm off.
TEST(MultiContactWalkSlow, JvrcWristsStickInTheHandsSwings) {
  struct Swing {
    double wrist_motion = 0.0;  ///< the largest |q_end − q_start| of the three wrist joints, rad
    double end_error = 0.0;     ///< the palm's distance to its target at the swing's end, m
  };
  auto rightHandSwing = [](const std::string& file, const std::string& tag) {
    const ScenarioRun run = runScenario(file, tag, "--set duration=9.0 " + kIdealPlant);
    EXPECT_EQ(run.exit_code, 1) << run.output;  // the plan does not finish in 9 s
    EXPECT_FALSE(run.summary["fell"].get<bool>());
    const RunLog log = run.log();
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < log.rows(); ++k)
      if (log["plan_phase"][k] == 6.0 && log["right_palm_enabled"][k] < 0.5) rows.push_back(k);
    Swing s;
    if (rows.size() < 500) {
      ADD_FAILURE() << file << ": no RH swing in plan phase 6";
      return s;
    }
    for (const std::string joint : {"R_ELBOW_Y", "R_WRIST_R", "R_WRIST_Y"})
      s.wrist_motion = std::max(s.wrist_motion, std::abs(log["q_" + joint][rows.back()] -
                                                         log["q_" + joint][rows.front()]));
    const std::size_t k = rows.back();
    s.end_error =
        std::sqrt(std::pow(log["true_right_palm_x"][k] - log["right_palm_pos_des_x"][k], 2) +
                  std::pow(log["true_right_palm_y"][k] - log["right_palm_pos_des_y"][k], 2) +
                  std::pow(log["true_right_palm_z"][k] - log["right_palm_pos_des_z"][k], 2));
    std::printf("%s: wrist joints move <= %.4f rad, the palm ends %.4f m off\n", file.c_str(),
                s.wrist_motion, s.end_error);
    return s;
  };
  const Swing with = rightHandSwing("jvrc1/multi_contact_walk_high.yaml", "jvrc1_swing");
  EXPECT_LT(with.wrist_motion, 0.01);
  EXPECT_GT(with.end_error, 0.05);
  const Swing without = rightHandSwing("jvrc1/multi_contact_walk_high_arm_friction_off.yaml",
                                       "jvrc1_swing_frictionless_arms");
  EXPECT_GT(without.wrist_motion, 0.1);
  EXPECT_LT(without.end_error, 0.03);
}

// The same on JVRC-1 (wrists rated 100 N·m), the fallback (TALOS's wrists cannot carry the
// 45° plates), with the tests' own no-slip criterion, seed 1 with the robot config's sensing: the
// shipped jvrc1/multi_contact_walk.yaml, on the 0.90 m plates (at 0.80 m the four-contact chain
// nearly locks the CoM's forward lean, docs/control.md "the closed chain's CoM mobility") with
// JVRC-1's rotor inertia and the prioritised solve (docs/control.md, "JVRC-1 on the 45° plates
// (session 8)"), and since session 9 the base yaw from the gyro, the hands' normal force
// admittance x10 in the plate's frame and the plan walking 5 cm lower (docs/control.md, "JVRC-1's
// 45° walk: where the palms' creep comes from"), and since session 10 issue 10.5's centroidal
// re-plan with the ZMP modification bounded at 0.20 m (docs/control.md, "JVRC-1's 45° walk under
// the re-plan"). It meets the issue's five criteria and the no-slip one: the plan finishes, the
// final CoM is 1.53 cm from the plan (plan-time reference: 1.23 cm), each palm's measured sigma_z
// is within 0.030 of the plan's in every quadruple hold (0.026), no measurement-check trip, the
// joints stay <= 0.15 of their speed limits, no contact moves more than 7.4 mm within a support
// episode (7.0 mm; before session 9: the palms 14.8 / 11.7 mm, the left sole 10.4 mm), and no palm
// turns about its plate normal by more than 0.1 rad (2.3-2.5 rad with the bounded_slack rows).
// Seeds 2-6 in the docs.
TEST(MultiContactWalkSlow, JvrcWalksOnThe45DegreePlates) {
  const ScenarioRun run = runScenario("jvrc1/multi_contact_walk.yaml", "jvrc1_multi_contact_s1");
  const WalkFigures f = expectTheWalkSucceeds(run, "jvrc1.yaml");
  expectFiguresWithin(f, {0.017, 0.032, 0.2, 0.0085});  // 1.53 cm, 0.030, 0.15, 7.4 mm
  if (run.exit_code != 0) return;
  const RunLog log = run.log();
  // The palms stay put about their normals: each palm's rotation about its own normal since t = 0
  // (every placement has the plan's orientation), from its true roll, pitch and yaw.
  double worst_turn = 0.0;
  for (const std::string palm : {"left_palm", "right_palm"}) {
    auto rotation = [&](std::size_t k) {
      return Eigen::Matrix3d(
          Eigen::AngleAxisd(log["true_" + palm + "_yaw"][k], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(log["true_" + palm + "_pitch"][k], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(log["true_" + palm + "_roll"][k], Eigen::Vector3d::UnitX()));
    };
    const Eigen::Matrix3d start = rotation(0);
    for (std::size_t k = 0; k < log.rows(); ++k) {
      if (log[palm + "_enabled"][k] < 0.5 || log[palm + "_activation"][k] < 0.999) continue;
      const Eigen::Matrix3d r = start.transpose() * rotation(k);
      worst_turn = std::max(worst_turn, std::abs(std::atan2(r(1, 0), r(0, 0))));
    }
  }
  EXPECT_LT(worst_turn, 0.12);  // 0.08 rad (plan-time: 0.096; 2.3-2.5 rad with bounded_slack)
  const WalkMeasures m = measureWalk(log, "jvrc1.yaml");
  EXPECT_LE(palmRatioRms(log, "left_palm"), 0.023);   // 0.021 (eq. 42: 0.025, below)
  EXPECT_LE(palmRatioRms(log, "right_palm"), 0.017);  // 0.013 (eq. 42: 0.015)
  std::printf("palms turn <= %.3f rad, slips: ", worst_turn);
  for (const auto& [contact, slip] : m.slip) std::printf("%s %.4f ", contact.c_str(), slip);
  std::printf("\n");
}

// Issue 11.6's ablation on JVRC-1: the same walk with eq. 42's admittance instead of eq. 45's
// null-space form (`null_space: false` on the feet and hands), seed 1, the robot config's sensing.
// The paper found that it fails earlier and tracks the ratios worse. Measured (session 10, the
// re-plan): it does not fail earlier (the plan finishes, final CoM 1.27 cm against 1.53 cm), and
// it tracks the palms' ratios worse: the worst quadruple hold is 0.037 off sigma_z (eq. 45:
// 0.030), the left palm's RMS 0.025 against 0.021, the right's 0.015 against 0.013
// (docs/figures/jvrc1_multi_contact_forces.png).
// Before session 9's changes against the creep (docs/control.md) eq. 42's worst hold was 0.052,
// outside the 0.05, against eq. 45's 0.038.
TEST(MultiContactWalkSlow, JvrcWithEq42sAdmittanceThePalmsTrackTheirRatiosWorse) {
  const ScenarioRun run =
      runScenario("jvrc1/multi_contact_walk.yaml", "jvrc1_multi_contact_eq42",
                  "--set controller.params.tasks.feet.admittance.null_space=false"
                  " --set controller.params.tasks.hands.admittance.null_space=false");
  ASSERT_EQ(run.exit_code, 0) << run.output;  // no fall, the plan finishes, final CoM <= 3 cm
  EXPECT_FALSE(run.summary["fell"].get<bool>());
  EXPECT_LE(run.metric("plan_time_left"), 0.05);
  EXPECT_LE(run.metric("final_com_error_xy"), 0.017);  // 1.27 cm
  const RunLog log = run.log();
  const WalkMeasures m = measureWalk(log, "jvrc1.yaml");
  EXPECT_GT(m.figures.worst_palm_error, 0.032);  // 0.037 (eq. 45: 0.030)
  EXPECT_LT(m.figures.worst_palm_error, 0.045);
  EXPECT_GE(palmRatioRms(log, "left_palm"), 0.023);  // 0.025 (eq. 45: 0.021)
  std::printf("eq. 42: final CoM %.4f m, worst palm hold %.4f, palm RMS left %.4f right %.4f\n",
              run.metric("final_com_error_xy"), m.figures.worst_palm_error,
              palmRatioRms(log, "left_palm"), palmRatioRms(log, "right_palm"));
}

// Issue 11.7 on JVRC-1: the 0.1 s waist pushes of the issue, 100 N either way sideways and 80 N
// forward, at 15 s (the second cycle's LH move, one-hand support RF-LF-RH), with the robot
// config's sensing, seed 1: each finishes with the criteria and the tests' no-slip one
// (the palms within 0.029 of sigma_z, no contact moving more than 7.4 mm in a support episode).
// One test per push, so that ctest runs them in parallel.
void expectJvrcSurvivesTheWaistPush(const std::string& force, double final_com_bound) {
  const ScenarioRun run = runScenario("jvrc1/multi_contact_walk.yaml", "jvrc1_multi_contact_push",
                                      "--push base_link,15.0,0.1," + force);
  expectFiguresWithin(expectTheWalkSucceeds(run, "jvrc1.yaml"),
                      {final_com_bound, 0.032, 0.2, 0.0085});
}

TEST(MultiContactWalkSlow, JvrcSurvivesA100NewtonPushToTheLeftMidWalk) {
  expectJvrcSurvivesTheWaistPush("0,100,0", 0.015);  // final CoM 1.30 cm
}

TEST(MultiContactWalkSlow, JvrcSurvivesA100NewtonPushToTheRightMidWalk) {
  expectJvrcSurvivesTheWaistPush("0,-100,0", 0.019);  // 1.66 cm
}

TEST(MultiContactWalkSlow, JvrcSurvivesAn80NewtonForwardPushMidWalk) {
  expectJvrcSurvivesTheWaistPush("80,0,0", 0.019);  // 1.63 cm
}

// JVRC-1's drives' reflected rotor inertia (the robot config's `armature:`, AIST's values; off by
// default until every JVRC-1 scenario is re-measured with it) in the controller's model and the
// plant, on the 0.90 m plates, ideal plant, the first 18 s (docs/control.md, "JVRC-1 on the 45°
// plates with its rotor inertia"): Table 1's arm friction now acts on joints of 0.09-0.12 kg·m²
// more, and K = 20 diag(M) grows with them. The wrists no longer stick in the hands' swings (the
// RH move's wrist joints turn 1.1 rad, against <= 0.4 mrad without), the first cycle's swings end
// 2.0 / 2.5 cm off (7.4 cm without), and in every quadruple hold each palm's measured σ_z stays
// within 0.02 of the plan's (phase means; the criterion 0.05). It falls at 18.9 s (the
// disabled test above). Measured with the plan-time reference, as session 6's figures: since
// issue 10.5's centroidal re-plan reached JVRC-1's multi-contact preset (through
// ../multi_contact.yaml) the same run falls at 16.5-17.5 s (open, not yet diagnosed).
TEST(MultiContactWalkSlow,
     JvrcWithItsRotorInertiaTheWristsFollowTheSwingsAndThePalmsCarryTheirRatios) {
  const ScenarioRun run = runScenario(
      "jvrc1/multi_contact_walk_high.yaml", "jvrc1_multi_contact_armature",
      "--set duration=18.0 --set armature.enabled=true --set plant.solver_iterations=50 "
      "--set controller.params.transitions.centroidal_replan.enabled=false " +
          kIdealPlant);
  EXPECT_EQ(run.exit_code, 1) << run.output;  // the plan does not finish in 18 s
  ASSERT_FALSE(run.summary["fell"].get<bool>()) << run.output;
  const RunLog log = run.log();
  // Per plan phase with both palms held: the palms' measured σ_z against the plan's, phase means.
  struct Sums {
    double n = 0, meas[2] = {0, 0}, des[2] = {0, 0};
  };
  std::map<int, Sums> holds;
  const std::string palms[2] = {"left_palm", "right_palm"};
  for (std::size_t k = 0; k < log.rows(); ++k) {
    if (log["left_palm_enabled"][k] < 0.5 || log["right_palm_enabled"][k] < 0.5) continue;
    Sums& h = holds[static_cast<int>(log["plan_phase"][k])];
    h.n += 1;
    for (int p = 0; p < 2; ++p) {
      h.meas[p] += log[palms[p] + "_ratio_meas_z"][k];
      h.des[p] += log[palms[p] + "_ratio_des_z"][k];
    }
  }
  EXPECT_GE(holds.size(), 10u);  // phases 0-3, 5, 7-11, 13
  double worst = 0.0;
  for (const auto& [phase, h] : holds)
    for (int p = 0; p < 2; ++p) {
      const double gap = std::abs(h.meas[p] - h.des[p]) / h.n;
      worst = std::max(worst, gap);
      EXPECT_LT(gap, 0.03) << palms[p] << " in phase " << phase;  // measured <= 0.018
    }
  RecordProperty("worst_palm_sigma_z_gap", ::testing::PrintToString(worst));
  // The first cycle's hand swings: where each palm ends, and the RH move's wrist joints.
  auto swing = [&](const std::string& palm, int phase) {
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < log.rows(); ++k)
      if (log["plan_phase"][k] == phase && log[palm + "_enabled"][k] < 0.5) rows.push_back(k);
    EXPECT_GT(rows.size(), 500u) << palm << " in phase " << phase;
    if (rows.empty()) return std::pair{0.0, 1.0};
    const std::size_t k = rows.back();
    double wrist = 0.0;
    for (const std::string joint : {"R_ELBOW_Y", "R_WRIST_R", "R_WRIST_Y"})
      wrist = std::max(wrist, std::abs(log["q_" + joint][k] - log["q_" + joint][rows.front()]));
    double e2 = 0.0;
    for (const char* a : {"x", "y", "z"})
      e2 += std::pow(log["true_" + palm + "_" + a][k] - log[palm + "_pos_des_" + a][k], 2);
    return std::pair{wrist, std::sqrt(e2)};
  };
  const auto [lh_wrist, lh_end] = swing("left_palm", 4);
  const auto [rh_wrist, rh_end] = swing("right_palm", 6);
  std::printf("palms' sigma_z within %.4f; LH swing ends %.4f m off, RH %.4f m (wrist %.3f rad)\n",
              worst, lh_end, rh_end, rh_wrist);
  EXPECT_LT(lh_end, 0.03);   // 2.0 cm
  EXPECT_LT(rh_end, 0.035);  // 2.5 cm (7.4 cm without the rotors)
  EXPECT_GT(rh_wrist, 0.3);  // 1.1 rad (<= 0.4 mrad without)
  (void)lh_wrist;
}

}  // namespace
}  // namespace mcid::test
