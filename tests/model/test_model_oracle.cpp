// mcid's rigid-body algorithms against MuJoCo 2.2.2 on TALOS, JVRC-1 and the synthetic URDFs:
// M, h, g, inverse and forward dynamics, every frame pose and Jacobian, total mass, CoM and J_G
// over 20 seeded random states, to 1e-8 relative (max |a − b| / max(1, max |b|)); the `armature`
// cases give every joint a seeded reflected rotor inertia (MuJoCo's dof_armature).
#include "eigen_compare.hpp"
#include "model_test_utils.hpp"
#include "mujoco_oracle.hpp"
#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "mcid/model/centroidal.hpp"
#include "mcid/model/com.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

constexpr double kTol = 1e-8;
constexpr int kStates = 20;

struct OracleCase {
  std::string robot;
  bool floating_base;
  Eigen::Vector3d gravity;
  bool armature = false;  ///< every joint a seeded armature in [0.05, 0.2] (JVRC-1's range)
};

Model oracleModel(const OracleCase& c) {
  const Model model = buildModelFromUrdf(robotPath(c.robot), {c.floating_base, c.gravity});
  if (!c.armature) return model;
  SeededRng rng(5);
  Eigen::VectorXd armature(model.jointCount());
  for (int j = 0; j < armature.size(); ++j) armature[j] = rng.uniform(0.05, 0.2);
  return model.withArmature(armature);
}

std::string caseName(const ::testing::TestParamInfo<OracleCase>& info) {
  std::string name = info.param.robot.substr(0, info.param.robot.find('.'));
  if (!info.param.floating_base) name += "_fixed_base";
  if (info.param.gravity != Eigen::Vector3d(0, 0, -9.81)) name += "_tilted_gravity";
  if (info.param.armature) name += "_armature";
  return name;
}

class Oracle : public ::testing::TestWithParam<OracleCase> {
 protected:
  Oracle()
      : model_(oracleModel(GetParam())),
        data_(model_),
        oracle_(robotPath(GetParam().robot), model_) {}
  std::string label(const std::string& what) const {
    return caseName({GetParam(), 0}) + " " + what;
  }
  /// Both sides at a random state: MuJoCo's, and ours with M and h computed.
  State setDynamicState(SeededRng& rng) {
    const State s = randomState(model_, rng);
    oracle_.setState(s.q, s.v);
    forwardKinematics(model_, data_, s.q, s.v);
    computeMassMatrix(model_, data_);
    computeBias(model_, data_);
    return s;
  }
  Model model_;
  Data data_;
  MujocoOracle oracle_;
};

TEST_P(Oracle, TotalMass) {
  EXPECT_NEAR(model_.totalMass(), oracle_.totalMass(), 1e-12 * oracle_.totalMass());
}

TEST_P(Oracle, MassMatrixBiasAndGravity) {
  SeededRng rng(11);
  MaxError eM(label("M")), eh(label("h")), eg(label("g"));
  for (int k = 0; k < kStates; ++k) {
    setDynamicState(rng);
    computeGravity(model_, data_);
    const Eigen::MatrixXd M = oracle_.massMatrix();
    const Eigen::VectorXd h = oracle_.bias(), g = oracle_.gravity();
    EXPECT_LE(eM.relative(data_.M, M), kTol) << "state " << k;
    EXPECT_LE(eh.relative(data_.h, h), kTol) << "state " << k;
    EXPECT_LE(eg.relative(data_.g, g), kTol) << "state " << k;
  }
}

TEST_P(Oracle, InverseAndForwardDynamics) {
  // τ = M α̇ + h (eq. 2 without contacts) against mj_inverse, to 1e-8; α̇ = M⁻¹ (τ − h) against
  // mj_forward's qacc under τ, to 1e-6: α̇ carries M's condition number (~1e8 with TALOS's light
  // wrists; measured 9e-8). With an armature both sides include Ia α̇ on the joints.
  SeededRng rng(13);
  MaxError eid(label("inverse dynamics")), efd(label("forward dynamics"));
  for (int k = 0; k < kStates; ++k) {
    setDynamicState(rng);
    Eigen::VectorXd a(model_.nv()), tau(model_.nv());
    for (int i = 0; i < model_.nv(); ++i) a[i] = rng.uniform(-3.0, 3.0);
    for (int i = 0; i < model_.nv(); ++i) tau[i] = rng.uniform(-50.0, 50.0);
    const Eigen::VectorXd tau_mcid = data_.M * a + data_.h;
    const Eigen::VectorXd a_mcid = data_.M.llt().solve(tau - data_.h);
    const Eigen::VectorXd a_mujoco = oracle_.forwardDynamics(tau);
    EXPECT_LE(eid.relative(tau_mcid, oracle_.inverseDynamics(a)), kTol) << "state " << k;
    EXPECT_LE(efd.relative(a_mcid, a_mujoco), 1e-6) << "state " << k;
  }
}

TEST_P(Oracle, FramePosesAndJacobians) {
  SeededRng rng(12);
  MaxError ep(label("frame poses")), eJ(label("frame J"));
  Eigen::MatrixXd J(6, model_.nv());
  for (int k = 0; k < kStates; ++k) {
    const State s = randomState(model_, rng);
    oracle_.setState(s.q, s.v);
    forwardKinematics(model_, data_, s.q);
    for (FrameIndex f = 0; f < model_.frameCount(); ++f) {
      const std::string& name = model_.frame(f).name;
      const Transform X = framePose(model_, data_, f), X_mj = oracle_.linkPose(name);
      EXPECT_LE(ep.relative(X.translation, X_mj.translation), kTol) << name << " state " << k;
      EXPECT_LE(ep.relative(X.rotation, X_mj.rotation), kTol) << name << " state " << k;
      frameJacobian(model_, data_, f, J);
      EXPECT_LE(eJ.relative(J, oracle_.linkJacobian(name)), kTol) << name << " state " << k;
    }
  }
}

TEST_P(Oracle, CenterOfMassAndItsJacobian) {
  SeededRng rng(13);
  MaxError ec(label("CoM")), eJ(label("J_G")), eJc(label("J_G (centroidal)"));
  for (int k = 0; k < kStates; ++k) {
    const State s = randomState(model_, rng);
    oracle_.setState(s.q, s.v);
    forwardKinematics(model_, data_, s.q, s.v);
    computeCenterOfMass(model_, data_);
    computeComJacobian(model_, data_);
    const Eigen::Vector3d com = oracle_.com();
    const Eigen::MatrixXd J_com = oracle_.comJacobian();
    EXPECT_LE(ec.relative(data_.com_position, com), kTol) << "state " << k;
    EXPECT_LE(eJ.relative(data_.J_com, J_com), kTol) << "state " << k;
    // The centroidal pass computes the same quantities on its own.
    data_.com_position.setZero();
    data_.J_com.setZero();
    computeCentroidalMomentum(model_, data_);
    EXPECT_LE(ec.relative(data_.com_position, com), kTol) << "state " << k;
    EXPECT_LE(eJc.relative(data_.J_com, J_com), kTol) << "state " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots,
    Oracle,
    ::testing::Values(OracleCase{"talos", true, {0, 0, -9.81}},
                      OracleCase{"jvrc1", true, {0, 0, -9.81}},
                      OracleCase{"mixed_chain.urdf", true, {0, 0, -9.81}},
                      OracleCase{"branching_tree.urdf", true, {0, 0, -9.81}},
                      OracleCase{"mixed_chain.urdf", false, {0, 0, -9.81}},
                      OracleCase{"branching_tree.urdf", true, {1.5, -2.0, -9.0}},
                      OracleCase{"jvrc1", true, {0, 0, -9.81}, true},
                      OracleCase{"talos", true, {0, 0, -9.81}, true},
                      OracleCase{"mixed_chain.urdf", false, {0, 0, -9.81}, true}),
    caseName);

}  // namespace
}  // namespace mcid::test
