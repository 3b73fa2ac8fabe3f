// Per-phase feasibility of section 5.2's plans for TALOS (analysePlanFeasibility): the best
// wrenches are static equilibria with the plan's vertical shares inside the friction pyramids
// (checked here independently of the LP), and the figures docs/control.md states: on the paper's
// 45° plates no internal force lets TALOS's 8 N·m wrists carry Table 3's ratios, on the level
// plates of multi_contact_level.yaml even the force-distribution task's own wrenches fit.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/com.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/spatial.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"
#include "mcid/planning/plan_feasibility.hpp"

namespace mcid::test {
namespace {

std::string robotPath(const std::string& file) {
  return file.empty() ? config::defaultRobotConfigPath()
                      : config::dataRoot() + "/config/robots/" + file;
}

struct Analysis {
  RobotConfig robot;
  Model model;
  ContactPlan plan;
  std::vector<PhaseFeasibility> phases;

  // The first `n_phases` phases: the hands' placement and one move of each kind (LF, LH).
  Analysis(const std::string& plan_file, int n_phases, const std::string& robot_file = "")
      : robot(config::loadRobotConfig(robotPath(robot_file))), model(buildRobotModel(robot)) {
    plan = config::loadContactPlan(config::dataRoot() + "/config/plans/" + plan_file);
    plan.phases.resize(static_cast<std::size_t>(n_phases));
    PlanFeasibilitySettings settings;
    settings.ik.tolerance = 1e-5;
    settings.ik.limit_margin = 0.1;
    phases = analysePlanFeasibility(model, robot, plan, optimizeComTrajectory(plan), settings);
  }
};

// Σ F about the CoM = [m (c̈ + g ẑ); 0], vertical shares = σ_z, each force in its pyramid.
void expectEquilibriumWithTheShares(const Analysis& a, const PhaseFeasibility& p) {
  ASSERT_TRUE(p.best.valid) << "phase " << p.phase;
  const double m = a.model.totalMass();
  const Eigen::Vector3d f0 = m * (p.com_acceleration + Eigen::Vector3d(0, 0, a.plan.gravity));
  Vector6d total = Vector6d::Zero();
  const ContactPhase& phase = a.plan.phases[static_cast<std::size_t>(p.phase)];
  ASSERT_EQ(p.best.wrenches.size(), phase.contacts.size());
  for (std::size_t l = 0; l < phase.contacts.size(); ++l) {
    const Vector6d& F = p.best.wrenches[l];
    const ContactSurface s = a.plan.surface(p.phase, static_cast<int>(l));
    total.head<3>() += F.head<3>();
    total.tail<3>() += F.tail<3>() + (s.p_WS - p.com).cross(Eigen::Vector3d(F.head<3>()));
    EXPECT_NEAR(F.z(), phase.contacts[l].ratio.z() * f0.z(), 1e-6 * f0.z());
    const Eigen::Vector3d f = F.head<3>();
    const double fn = s.R_WS.col(2).dot(f);
    EXPECT_LE(std::abs(s.R_WS.col(0).dot(f)) + std::abs(s.R_WS.col(1).dot(f)),
              s.friction * fn + 1e-6);
  }
  EXPECT_LE((total.head<3>() - f0).norm(), 1e-6 * f0.norm());
  EXPECT_LE(total.tail<3>().norm(), 1e-6 * f0.norm());
}

}  // namespace

TEST(PlanFeasibility, PaperPlatesOverloadTheWristsWhateverTheInternalForces) {
  const Analysis a("multi_contact.yaml", 6);
  ASSERT_EQ(a.phases.size(), 6u);
  for (const auto& p : a.phases) {
    EXPECT_TRUE(p.reached) << "phase " << p.phase << ": " << p.ik_error;
    EXPECT_GE(p.joint_range_margin, 0.1 - 1e-9);
    expectEquilibriumWithTheShares(a, p);
    // The CoM itself is inside the torque-limited region (≥ 4 cm): the region lets the hands
    // carry less; it is the plan's hand ratios that the wrists cannot hold.
    EXPECT_GE(p.com_margin, 0.035) << "phase " << p.phase;
  }
  const auto wrist = [&](int j) { return a.model.jointNames()[j].find("arm_") == 0; };
  // Phase 3: RF-RH-LH, hands at 0.15 each; phase 5: RF-LF-RH, one hand at 0.3.
  for (int k : {3, 5}) {
    const PhaseFeasibility& p = a.phases[static_cast<std::size_t>(k)];
    EXPECT_FALSE(p.planned_in_pyramids);  // a vertical palm force on a 45° plate with μ 0.7
    EXPECT_GT(p.planned.worst_ratio, 2.5) << "phase " << k;
    EXPECT_TRUE(wrist(p.best.worst_joint)) << a.model.jointNames()[p.best.worst_joint];
  }
  EXPECT_GT(a.phases[3].best.worst_ratio, 1.2);
  EXPECT_GT(a.phases[5].best.worst_ratio, 2.5);
}

// The 45° plates with TALOS's hands turned 90° about the plate normal (multi_contact_turned.yaml:
// plates at 0.95 m, 0.45 m ahead, mu 1.2): some internal forces let the wrists carry Table 3's
// ratios (best 0.41 of a rating with both hands at 0.15, 0.87 with one hand at 0.3), but the
// force-distribution task's own wrenches, a vertical palm force (inside the mu 1.2 pyramid),
// still need 2.8x and 5.1x the 8 N·m of arm_*_6: eq. 11's ratios cannot ask for the horizontal
// internal force that relieves the wrists (docs/control.md, "Section 5.2 on the 45° plates").
TEST(PlanFeasibility, TurnedHandsOnThe45DegreePlatesFitOnlyWithInternalForces) {
  const Analysis a("multi_contact_turned.yaml", 6);
  ASSERT_EQ(a.phases.size(), 6u);
  const auto wrist = [&](int j) {
    const std::string& n = a.model.jointNames()[j];
    return n.find("arm_left_6") == 0 || n.find("arm_right_6") == 0;
  };
  for (const auto& p : a.phases) {
    EXPECT_TRUE(p.reached) << "phase " << p.phase << ": " << p.ik_error;
    EXPECT_GE(p.joint_range_margin, 0.1 - 1e-9);
    expectEquilibriumWithTheShares(a, p);
    EXPECT_TRUE(p.planned_in_pyramids) << "phase " << p.phase;
    EXPECT_GE(p.com_margin, 0.08) << "phase " << p.phase;
    if (p.phase == 0) continue;  // feet only
    EXPECT_GT(p.planned.worst_ratio, 1.5) << "phase " << p.phase;
    EXPECT_TRUE(wrist(p.planned.worst_joint)) << a.model.jointNames()[p.planned.worst_joint];
  }
  // Phase 3: RF-RH-LH, hands at 0.15 each; phase 5: RF-LF-RH, one hand at 0.3.
  EXPECT_GT(a.phases[3].planned.worst_ratio, 2.5);
  EXPECT_GT(a.phases[5].planned.worst_ratio, 4.5);
  EXPECT_LT(a.phases[3].best.worst_ratio, 0.5);
  EXPECT_GT(a.phases[3].best.worst_ratio, 0.3);
  EXPECT_LT(a.phases[5].best.worst_ratio, 1.0);
  EXPECT_GT(a.phases[5].best.worst_ratio, 0.75);
}

TEST(PlanFeasibility, LevelPlatesFitEvenTheForceDistributionTasksWrenches) {
  const Analysis a("multi_contact_level.yaml", 6);
  for (const auto& p : a.phases) {
    EXPECT_TRUE(p.reached) << "phase " << p.phase << ": " << p.ik_error;
    EXPECT_GE(p.joint_range_margin, 0.1 - 1e-9);
    expectEquilibriumWithTheShares(a, p);
    EXPECT_TRUE(p.planned_in_pyramids) << "phase " << p.phase;
    EXPECT_LT(p.planned.worst_ratio, 0.9) << "phase " << p.phase;
    EXPECT_LT(p.best.worst_ratio, 0.6) << "phase " << p.phase;
    EXPECT_GE(p.com_margin, 0.05) << "phase " << p.phase;
  }
}

// JVRC-1 (wrists rated 100 N·m) on the paper's 45° plates: the best wrenches keeping Table 3's
// ratios load no joint beyond 70 % of its rating and no wrist beyond 15 %.
TEST(PlanFeasibility, JvrcWristsCarryTheRatiosOnThePaperPlates) {
  const Analysis a("jvrc1_multi_contact.yaml", 6, "jvrc1.yaml");
  for (const auto& p : a.phases) {
    EXPECT_TRUE(p.reached) << "phase " << p.phase << ": " << p.ik_error;
    expectEquilibriumWithTheShares(a, p);
    EXPECT_LT(p.best.worst_ratio, 0.7) << "phase " << p.phase;
    for (int j = 0; j < a.model.jointCount(); ++j) {
      if (a.model.jointNames()[j].find("WRIST") != std::string::npos) {
        EXPECT_LT(std::abs(p.best.torque[j]) / a.model.effortLimits()[j], 0.15)
            << a.model.jointNames()[j] << ", phase " << p.phase;
      }
    }
    EXPECT_GE(p.com_margin, 0.08) << "phase " << p.phase;
  }
}

// The closed chain's CoM mobility against an independent computation: the least-norm generalised
// velocity v* that holds every contact frame still and moves the CoM at 1 m/s along x (a complete
// orthogonal decomposition of the stacked constraints, not the analysis's null-space basis), so
// that the mobility is 1 / |v*|; and v* stepped through the forward kinematics moves the CoM by
// the step while the contacts stay put to second order.
TEST(PlanFeasibility, ComMobilityIsTheInverseOfTheLeastNormVelocityThatHoldsTheContacts) {
  const Analysis a("jvrc1_multi_contact.yaml", 3, "jvrc1.yaml");
  const Model& model = a.model;
  Data data(model);
  for (const PhaseFeasibility& p : a.phases) {
    std::vector<FrameIndex> frames;
    for (int c : p.contacts) {
      const int s = a.robot.surfaceIndex(a.plan.contacts[static_cast<std::size_t>(c)].name);
      frames.push_back(model.frameIndex(a.robot.surfaces[static_cast<std::size_t>(s)].frame));
    }
    forwardKinematics(model, data, p.q);
    computeComJacobian(model, data);
    computeCenterOfMass(model, data);
    const int rows = 6 * static_cast<int>(frames.size());
    Eigen::MatrixXd A(rows + 1, model.nv());
    for (std::size_t l = 0; l < frames.size(); ++l)
      frameJacobian(model, data, frames[l], A.middleRows(6 * static_cast<int>(l), 6));
    A.row(rows) = data.J_com.row(0);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(rows + 1);
    b[rows] = 1.0;
    const Eigen::VectorXd v = A.completeOrthogonalDecomposition().solve(b);
    ASSERT_LE((A * v - b).norm(), 1e-8) << "phase " << p.phase;
    EXPECT_NEAR(1.0 / v.norm(), p.com_mobility.x(), 1e-6 * p.com_mobility.x())
        << "phase " << p.phase;
    const double step = 1e-5 / v.norm();  // 10 µm of generalised motion
    std::vector<Eigen::Vector3d> before;
    for (FrameIndex f : frames) before.push_back(framePose(model, data, f).translation);
    const Eigen::Vector3d com_before = data.com_position;
    Eigen::VectorXd q = p.q;
    integrate(model, p.q, v, step, q);
    forwardKinematics(model, data, q);
    computeCenterOfMass(model, data);
    EXPECT_NEAR(data.com_position.x() - com_before.x(), step, 1e-3 * step);
    for (std::size_t l = 0; l < frames.size(); ++l)
      EXPECT_LE((framePose(model, data, frames[l]).translation - before[l]).norm(), 1e-3 * step);
  }
}

// Why JVRC-1's CoM does not follow the plan's lean onto the hands on the plates at 0.8 m
// (docs/control.md, "JVRC-1 on the 45° plates: the closed chain's CoM mobility"): with its
// fingertip palms on the 45° plates its arms reach them almost straight, and the four-contact
// chain moves the CoM forward at 0.041 m/s per unit generalised velocity with the hands placed
// (0.071 in the first one-foot phase), against 0.105 / 0.099 for TALOS on its level plates, where
// the walk succeeds; sideways (the walking direction) it keeps 0.13-0.14. The plates 0.10 m
// higher (jvrc1_multi_contact_high.yaml) double it to 0.082 / 0.083. Feet only, 0.43.
TEST(PlanFeasibility, JvrcFingertipPalmsOnThe80CentimetrePlatesLockTheForwardLean) {
  const Analysis low("jvrc1_multi_contact.yaml", 3, "jvrc1.yaml");
  const Analysis high("jvrc1_multi_contact_high.yaml", 3, "jvrc1.yaml");
  const Analysis talos("multi_contact_level.yaml", 3);
  for (const Analysis* a : {&low, &high, &talos}) {
    EXPECT_GT(a->phases[0].com_mobility.x(), 0.4);  // feet only
    EXPECT_GT(a->phases[0].com_mobility.y(), 0.3);
  }
  EXPECT_LT(low.phases[1].com_mobility.x(), 0.05);
  EXPECT_GT(low.phases[1].com_mobility.x(), 0.035);
  EXPECT_GT(low.phases[1].com_mobility.y(), 3.0 * low.phases[1].com_mobility.x());
  EXPECT_LT(low.phases[2].com_mobility.x(), 0.075);
  for (int k : {1, 2}) {
    EXPECT_GT(high.phases[static_cast<std::size_t>(k)].com_mobility.x(), 0.078) << k;
    EXPECT_GT(talos.phases[static_cast<std::size_t>(k)].com_mobility.x(), 0.095) << k;
  }
}

// Issue 11.2's per-phase feasibility of the shipped JVRC-1 45° walk
// (config/scenarios/jvrc1/multi_contact_walk.yaml, since session 9 plan
// jvrc1_multi_contact_high_walk075.yaml: jvrc1_multi_contact_high.yaml walking with the CoM 5 cm
// lower; Figure 10: docs/figures/jvrc1_plan_feasibility.png from `mcid cfr --plan … --robot
// config/robots/jvrc1.yaml --limit-margin 0.1 --png F`): the stance IK reaches every one of its 28
// phases; at the plan's own wrenches (eq. 11's sigma ⊙ f_0) no joint needs more than 0.63 of its
// rating (the knees, in the one-foot phases; 0.62 at the stance's height), the wrists at most
// 0.153; and the planned CoM stays >= 0.09 m inside the torque-limited feasible region in every
// phase.
TEST(PlanFeasibility, JvrcShipped45DegreeWalkIsFeasibleInEveryPhase) {
  const Analysis a("jvrc1_multi_contact_high_walk075.yaml", 28, "jvrc1.yaml");
  ASSERT_EQ(a.phases.size(), 28u);
  double worst_planned = 0.0, worst_wrist = 0.0, smallest_margin = 1.0;
  for (const auto& p : a.phases) {
    EXPECT_TRUE(p.reached) << "phase " << p.phase << ": " << p.ik_error;
    EXPECT_TRUE(p.planned_in_pyramids) << "phase " << p.phase;
    worst_planned = std::max(worst_planned, p.planned.worst_ratio);
    smallest_margin = std::min(smallest_margin, p.com_margin);
    for (int j = 0; j < a.model.jointCount(); ++j)
      if (a.model.jointNames()[j].find("WRIST") != std::string::npos)
        worst_wrist =
            std::max(worst_wrist, std::abs(p.planned.torque[j]) / a.model.effortLimits()[j]);
  }
  EXPECT_LT(worst_planned, 0.66);  // 0.63, L_KNEE
  EXPECT_GT(worst_planned, 0.55);
  EXPECT_LT(worst_wrist, 0.17);       // 0.153
  EXPECT_GT(smallest_margin, 0.085);  // 0.091 (phase 0, feet only)
  std::printf("worst planned %.3f, wrists %.3f, CoM margin %.3f m\n", worst_planned, worst_wrist,
              smallest_margin);
}

TEST(PlanFeasibility, RejectsAPlanContactTheRobotDoesNotHave) {
  Analysis a("multi_contact.yaml", 2);
  a.plan.contacts[2].name = "left_glove";
  EXPECT_THROW(analysePlanFeasibility(a.model, a.robot, a.plan, optimizeComTrajectory(a.plan)),
               InputError);
}

}  // namespace mcid::test
