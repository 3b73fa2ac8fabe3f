// The sampled integral loop of the torque law (eqs. 23-24 at dt): integralLoopGain() against an
// independent simulation of the loop (the constrained accelerations from a KKT solve), and its
// prediction of the closed loop on the rigid-contact plant of `mcid bench tick`: JVRC-1's
// 2-contact row, which diverged with a reflected rotor inertia J_r of 0.5 kg·m² on every joint
// (a wrist yaw spun up within 8 ticks), is stable with its preset's per-joint J_r.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "seeded_rng.hpp"
#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "mcid/config/controller_params_loader.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/control/integral_loop_gain.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/hold_plan.hpp"
#include "mcid/testing/tick_benchmark.hpp"

namespace mcid::test {
namespace {

TEST(IntegralLoopGain, OneJointIsDtKOverM) {
  const Eigen::MatrixXd M = Eigen::MatrixXd::Constant(1, 1, 0.002);
  const Eigen::MatrixXd K = Eigen::MatrixXd::Constant(1, 1, 2.0 * (0.002 + 0.5));
  const IntegralLoopGain g = integralLoopGain(M, Eigen::MatrixXd(), K, 1e-3);
  EXPECT_NEAR(g.gain, 1e-3 * 2.0 * 0.502 / 0.002, 1e-12);
  EXPECT_DOUBLE_EQ(std::abs(g.mode[0]), 1.0);
}

TEST(IntegralLoopGain, EveryMotionHeldHasNoLoop) {
  const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(3, 3);
  const IntegralLoopGain g =
      integralLoopGain(M, Eigen::MatrixXd::Identity(3, 3), Eigen::MatrixXd::Identity(3, 3), 1e-3);
  EXPECT_EQ(g.gain, 0.0);
}

// The oracle: iterate s ← s − dt a(s), a(s) the acceleration that the force K s gives the
// constrained system, from the KKT system [M Jᵀ; J 0] [a; −f] = [K s; 0] (no null-space basis).
double growthOver(const Eigen::MatrixXd& M,
                  const Eigen::MatrixXd& J,
                  const Eigen::MatrixXd& K,
                  double dt,
                  int steps) {
  const Eigen::Index nv = M.rows(), m = J.rows();
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(nv + m, nv + m);
  kkt.topLeftCorner(nv, nv) = M;
  kkt.topRightCorner(nv, m) = J.transpose();
  kkt.bottomLeftCorner(m, nv) = J;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(kkt);
  Eigen::VectorXd s = Eigen::VectorXd::Ones(nv), rhs = Eigen::VectorXd::Zero(nv + m);
  // Start inside the constraint-consistent motions (J s = 0), where the loop lives.
  s -= J.transpose() * (J * J.transpose()).ldlt().solve(J * s);
  const double s0 = s.norm();
  for (int k = 0; k < steps; ++k) {
    rhs.head(nv) = K * s;
    s -= dt * lu.solve(rhs).head(nv);
  }
  return s.norm() / s0;
}

TEST(IntegralLoopGain, PredictsWhereTheSampledLoopDiverges) {
  // A random 7-DoF inertia with 2 constraint rows and a diagonal K: dt chosen so that the
  // predicted gain is 1.9, then 2.1.
  SeededRng rng(3);
  const Eigen::MatrixXd A = rng.uniformMatrix(7, 7);
  const Eigen::MatrixXd M = A * A.transpose() + 0.05 * Eigen::MatrixXd::Identity(7, 7);
  const Eigen::MatrixXd J = rng.uniformMatrix(2, 7);
  const Eigen::MatrixXd K = rng.uniformVector(7, 0.2, 1.2).asDiagonal();
  const double per_second = integralLoopGain(M, J, K, 1.0).gain;
  ASSERT_GT(per_second, 0.0);
  EXPECT_LT(growthOver(M, J, K, 1.9 / per_second, 400), 1e-3);
  EXPECT_GT(growthOver(M, J, K, 2.1 / per_second, 400), 1e3);
}

struct RobotAtStance {
  RobotConfig robot;
  Model model;
  ControllerParams params;
  Eigen::MatrixXd M, J;
  explicit RobotAtStance(const std::string& name, const std::string& preset)
      : robot(config::loadRobotConfig(std::string(MCID_SOURCE_ROOT) + "/config/robots/" + name +
                                      ".yaml")),
        model(buildRobotModel(robot)),
        params(config::loadControllerParams(config::controllerPresetPath(preset))) {
    // The bench's 2-contact row: the default standing posture, both soles held.
    Data d(model);
    forwardKinematics(model, d, defaultStandingConfiguration(model, robot));
    computeMassMatrix(model, d);
    M = d.M;
    J.resize(12, model.nv());
    int row = 0;
    for (const char* sole : {"left_sole", "right_sole"}) {
      const FrameIndex f = model.frameIndex(robot.surfaces[robot.surfaceIndex(sole)].frame);
      frameJacobian(model, d, f, J.middleRows(row, 6));
      row += 6;
    }
  }
  IntegralLoopGain gain(const TorqueLawParams& law) const {
    return integralLoopGain(M, J, integralGain(M, law, jointRotorInertia(model, law)), 1e-3);
  }
  int benchSafetyEvents(const TorqueLawParams& law) const {
    ControllerParams p = params;
    p.torque_law = law;
    return runTickBenchmark(model, robot, p, 2, 300).safety_events;
  }
  double modeOn(const IntegralLoopGain& g, const std::string& joint) const {
    for (int j = 0; j < model.jointCount(); ++j)
      if (model.jointNames()[j] == joint) return g.mode[6 + j];
    return NAN;
  }
};

TEST(IntegralLoopGain, Jvrc1UniformRotorInertiaDivergesInTheElbowWristYawPairAndThePresetHolds) {
  const RobotAtStance jvrc1("jvrc1", "jvrc1/bipedal");
  const std::vector<std::pair<std::string, double>> yaw_pair_at = {
      {"L_ELBOW_Y", 0.0}, {"R_ELBOW_Y", 0.0}, {"L_WRIST_Y", 0.0}, {"R_WRIST_Y", 0.0}};
  auto law = [&](double everywhere, double on_yaw_pair) {
    TorqueLawParams p = jvrc1.params.torque_law;
    p.rotor_inertia = everywhere;
    p.rotor_inertia_joints = yaw_pair_at;
    for (auto& joint : p.rotor_inertia_joints) joint.second = on_yaw_pair;
    return p;
  };
  // docs/your_robot.md's table: J_r everywhere, J_r on the elbow and wrist yaw, the predicted
  // gain, and whether the bench's closed loop holds (no safe-command tick in 300).
  struct Row {
    double everywhere, on_yaw_pair, gain;
    bool holds;
  };
  for (const Row& row :
       {Row{0.0, 0.0, 0.26, true}, Row{0.1, 0.1, 0.49, true}, Row{0.5, 0.5, 2.43, false},
        Row{3.0, 0.5, 2.43, false}, Row{3.0, 3.0, 14.5, false}, Row{3.0, 0.0, 0.75, true},
        Row{3.0, 0.2, 0.99, true}}) {
    SCOPED_TRACE("J_r " + std::to_string(row.everywhere) + ", on the yaw pair " +
                 std::to_string(row.on_yaw_pair));
    const TorqueLawParams p = law(row.everywhere, row.on_yaw_pair);
    const IntegralLoopGain g = jvrc1.gain(p);
    EXPECT_NEAR(g.gain, row.gain, 0.02 * row.gain);
    EXPECT_EQ(g.gain < 2.0, row.holds);
    const int events = jvrc1.benchSafetyEvents(p);
    if (row.holds) {
      EXPECT_EQ(events, 0);
    } else {
      EXPECT_GT(events, 0);
    }
    if (row.on_yaw_pair >= 0.1) {
      // The diverging mode: the elbow and wrist yaw turning against each other (nearly
      // coaxial; only the forearm between them moves, 1/(M⁻¹)_ii 0.0006-0.0009 kg·m²),
      // elbow / wrist -0.79 to -0.82.
      EXPECT_NEAR(std::abs(jvrc1.modeOn(g, "R_WRIST_Y")), 1.0, 1e-2);
      EXPECT_NEAR(jvrc1.modeOn(g, "R_ELBOW_Y") / jvrc1.modeOn(g, "R_WRIST_Y"), -0.805, 0.03);
    }
  }
  // The preset is the last row: J_r = 3, 0.2 on the yaw pair; a margin of 2.
  EXPECT_LE(jvrc1.gain(jvrc1.params.torque_law).gain, 1.0);
  EXPECT_EQ(jvrc1.benchSafetyEvents(jvrc1.params.torque_law), 0);
}

TEST(IntegralLoopGain, Jvrc1BenchDivergesAtThePredictedRateWithAlternatingSign) {
  // J_r = 0.5 on every joint, tick by tick on the rigid-contact plant: s grows by |1 − dt μ|
  // per tick and flips sign each tick (dt μ > 2). The wrist yaw's torque stays far below its
  // 100 N·m rating until the mode has grown: the divergence, not a lack of torque.
  const RobotAtStance jvrc1("jvrc1", "jvrc1/bipedal");
  ControllerParams p = jvrc1.params;
  p.torque_law.rotor_inertia = 0.5;
  p.torque_law.rotor_inertia_joints.clear();
  p.qp_time_limit_fraction = 0.0;
  p.qp.settings.time_limit_us = 0.0;
  const double predicted = jvrc1.gain(p.torque_law).gain - 1.0;
  TickBenchSetup s = makeTickBenchSetup(jvrc1.model, jvrc1.robot, p, 2, 1.0);
  const int wrist = 6 + jvrc1.model.jointIndex("R_WRIST_Y");
  std::vector<double> v;
  double max_torque = 0.0;
  for (int k = 0; k <= 30; ++k) {
    s.tick();
    v.push_back(s.plant->velocity()[wrist]);
    max_torque = std::max(max_torque, std::abs(s.output.joint_torques[wrist - 6]));
  }
  EXPECT_NEAR(std::pow(std::abs(v[30] / v[12]), 1.0 / 18.0), predicted, 0.03);
  for (int k = 12; k < 30; ++k) EXPECT_LT(v[k] * v[k + 1], 0.0) << "tick " << k;
  EXPECT_GT(std::abs(v[30]), 0.05);
  EXPECT_LT(max_torque, 0.2);
}

TEST(IntegralLoopGain, PerJointRotorInertiaByNameOrPrefixAndAnUnknownJointIsNamed) {
  const RobotAtStance jvrc1("jvrc1", "jvrc1/bipedal");
  TorqueLawParams p;
  p.rotor_inertia = 3.0;
  p.rotor_inertia_joints = {{"R_WRIST*", 0.25}, {"L_ELBOW_Y", 0.0}};
  const Eigen::VectorXd j_r = jointRotorInertia(jvrc1.model, p);
  for (int j = 0; j < jvrc1.model.jointCount(); ++j) {
    const std::string& name = jvrc1.model.jointNames()[j];
    const double expected =
        name.rfind("R_WRIST", 0) == 0 ? 0.25 : (name == "L_ELBOW_Y" ? 0.0 : 3.0);
    EXPECT_EQ(j_r[j], expected) << name;
  }
  p.rotor_inertia_joints = {{"R_WRIST_YAW", 0.1}};
  try {
    jointRotorInertia(jvrc1.model, p);
    ADD_FAILURE() << "no error for an unknown joint";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("R_WRIST_YAW"), std::string::npos) << e.what();
  }
}

TEST(IntegralLoopGain, TalosBipedalPresetHasAMarginOfMoreThanTwo) {
  const RobotAtStance talos("talos", "bipedal");
  EXPECT_LT(talos.gain(talos.params.torque_law).gain, 1.0);
}

}  // namespace
}  // namespace mcid::test
