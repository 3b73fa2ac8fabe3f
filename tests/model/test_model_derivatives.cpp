// Velocity-dependent terms against finite differences along the flow q ⊕ α t (central
// differences with Richardson extrapolation, step 1e-3, error O(step⁴)), and the invariants of
// the dynamics: Ṁ = C + Cᵀ, Ṁ − 2C skew-symmetric, C α = h − g, A_c α = the sum of the links'
// momenta, 𝓘 = the sum of the links' inertias about the CoM.
#include "eigen_compare.hpp"
#include "model_test_utils.hpp"
#include <gtest/gtest.h>

#include "mcid/model/all_terms.hpp"
#include "mcid/model/centroidal.hpp"
#include "mcid/model/com.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

constexpr int kStates = 20;
constexpr double kFdTol = 1e-8;      // relative, finite differences (Richardson)
constexpr double kExactTol = 1e-12;  // relative, identities that hold to round-off

struct Robot {
  std::string file;
  bool floating_base;
};
std::string robotName(const ::testing::TestParamInfo<Robot>& info) {
  return info.param.file.substr(0, info.param.file.find('.')) +
         (info.param.floating_base ? "" : "_fixed_base");
}

class Derivatives : public ::testing::TestWithParam<Robot> {
 protected:
  Derivatives()
      : model_(buildModelFromUrdf(robotPath(GetParam().file), {GetParam().floating_base})),
        data_(model_) {}
  std::string label(const std::string& what) const {
    return robotName({GetParam(), 0}) + " " + what;
  }
  Model model_;
  Data data_;
};

TEST_P(Derivatives, FrameJdotTimesV) {
  SeededRng rng(31);
  MaxError e(label("J̇α (all frames) vs FD")), ev(label("frame velocity vs J α"));
  Eigen::MatrixXd J(6, model_.nv());
  for (int k = 0; k < kStates; ++k) {
    const State s = randomState(model_, rng);
    for (FrameIndex f = 0; f < model_.frameCount(); ++f) {
      const auto Jv = [&](const Eigen::VectorXd& q) -> Vector6d {
        forwardKinematics(model_, data_, q);
        frameJacobian(model_, data_, f, J);
        return J * s.v;
      };
      const Vector6d fd = flowDerivativeRichardson(model_, s.q, s.v, Jv);
      forwardKinematics(model_, data_, s.q, s.v);
      EXPECT_LE(e.relative(frameJdotTimesV(model_, data_, f), fd), kFdTol)
          << model_.frame(f).name << " state " << k;
      frameJacobian(model_, data_, f, J);
      EXPECT_LE(ev.relative(frameVelocity(model_, data_, f), Vector6d(J * s.v)), kExactTol);
    }
  }
}

TEST_P(Derivatives, FrameJacobianIsTheDerivativeOfThePose) {
  // Independent of MuJoCo: d/dt p_F = J_v α, and ω from d/dt R_F.
  SeededRng rng(32);
  MaxError e(label("J vs FD of frame poses"));
  Eigen::MatrixXd J(6, model_.nv());
  for (int k = 0; k < 5; ++k) {
    const State s = randomState(model_, rng);
    forwardKinematics(model_, data_, s.q);
    for (FrameIndex f = 0; f < model_.frameCount(); ++f) {
      frameJacobian(model_, data_, f, J);
      const Vector6d Jv = J * s.v;
      const auto pose = [&](const Eigen::VectorXd& q) -> Eigen::Matrix<double, 12, 1> {
        forwardKinematics(model_, data_, q);
        const Transform X = framePose(model_, data_, f);
        Eigen::Matrix<double, 12, 1> out;
        out << X.translation, Eigen::Map<const Eigen::Matrix<double, 9, 1>>(X.rotation.data());
        return out;
      };
      const Eigen::Matrix<double, 12, 1> d = flowDerivativeRichardson(model_, s.q, s.v, pose);
      forwardKinematics(model_, data_, s.q);
      const Eigen::Matrix3d R = framePose(model_, data_, f).rotation;
      const Eigen::Matrix3d R_dot = Eigen::Map<const Eigen::Matrix3d>(d.data() + 3);
      const Eigen::Matrix3d W = R_dot * R.transpose();  // [ω]×
      Vector6d fd;
      fd << d.head<3>(), W(2, 1), W(0, 2), W(1, 0);
      EXPECT_LE(e.relative(Jv, fd), kFdTol) << model_.frame(f).name;
    }
  }
}

TEST_P(Derivatives, MassMatrixDerivativeAndCoriolis) {
  SeededRng rng(33);
  MaxError e_dot(label("Ṁ (FD) vs C + Cᵀ")), e_skew(label("skew(Ṁ − 2C) residual")),
      e_ca(label("C α vs h − g"));
  for (int k = 0; k < kStates; ++k) {
    const State s = randomState(model_, rng);
    const auto mass = [&](const Eigen::VectorXd& q) -> Eigen::MatrixXd {
      forwardKinematics(model_, data_, q);
      computeMassMatrix(model_, data_);
      return data_.M;
    };
    const Eigen::MatrixXd M_dot = flowDerivativeRichardson(model_, s.q, s.v, mass);
    forwardKinematics(model_, data_, s.q, s.v);
    computeCoriolisMatrix(model_, data_);
    computeBias(model_, data_);
    computeGravity(model_, data_);
    const Eigen::MatrixXd& C = data_.C;
    EXPECT_LE(e_dot.relative(Eigen::MatrixXd(C + C.transpose()), M_dot), kFdTol) << "state " << k;
    // N = Ṁ − 2C skew-symmetric: N + Nᵀ = 0 (relative to max(1, max|Ṁ|)), to 1e-9.
    const Eigen::MatrixXd N = M_dot - 2.0 * C;
    const double scale = std::max(1.0, M_dot.cwiseAbs().maxCoeff());
    const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(N.rows(), N.cols());
    EXPECT_LE(e_skew.relative(Eigen::MatrixXd((N + N.transpose()) / scale), zero), 1e-9);
    EXPECT_LE(e_ca.relative(Eigen::VectorXd(C * s.v), Eigen::VectorXd(data_.h - data_.g)),
              kExactTol)
        << "state " << k;
  }
}

TEST_P(Derivatives, ComAndCentroidalRates) {
  SeededRng rng(34);
  MaxError e_jg(label("J̇_G α vs FD")), e_ac(label("Ȧ_c α vs FD")), e_v(label("ṗ_G vs J_G α")),
      e_same(label("com.hpp vs centroidal.hpp"));
  for (int k = 0; k < kStates; ++k) {
    const State s = randomState(model_, rng);
    const auto JGv = [&](const Eigen::VectorXd& q) -> Eigen::Vector3d {
      forwardKinematics(model_, data_, q);
      computeComJacobian(model_, data_);
      return data_.J_com * s.v;
    };
    const auto Acv = [&](const Eigen::VectorXd& q) -> Vector6d {
      forwardKinematics(model_, data_, q);
      computeCentroidalMomentum(model_, data_);
      return data_.A_c * s.v;
    };
    const Eigen::Vector3d fd_jg = flowDerivativeRichardson(model_, s.q, s.v, JGv);
    const Vector6d fd_ac = flowDerivativeRichardson(model_, s.q, s.v, Acv);
    forwardKinematics(model_, data_, s.q, s.v);
    computeCenterOfMass(model_, data_);
    computeComJacobian(model_, data_);
    computeComJdotTimesV(model_, data_);
    const Eigen::Vector3d com = data_.com_position, com_velocity = data_.com_velocity,
                          jdot = data_.Jdot_com_v;
    const Matrix3Xd J_com = data_.J_com;
    EXPECT_LE(e_jg.relative(jdot, fd_jg), kFdTol) << "state " << k;
    EXPECT_LE(e_v.relative(com_velocity, Eigen::Vector3d(J_com * s.v)), kExactTol);
    computeCentroidalMomentum(model_, data_);
    EXPECT_LE(e_ac.relative(data_.Adot_c_v, fd_ac), kFdTol) << "state " << k;
    EXPECT_LE(e_same.relative(data_.com_position, com), kExactTol);
    EXPECT_LE(e_same.relative(data_.com_velocity, com_velocity), kExactTol);
    EXPECT_LE(e_same.relative(data_.J_com, J_com), kExactTol);
    EXPECT_LE(e_same.relative(data_.Jdot_com_v, jdot), kExactTol);
  }
}

TEST_P(Derivatives, CentroidalMomentumIsTheSumOfTheLinksMomenta) {
  SeededRng rng(35);
  MaxError e_h(label("A_c α vs Σ link momenta")), e_i(label("𝓘 vs Σ link inertias about CoM"));
  for (int k = 0; k < kStates; ++k) {
    const State s = randomState(model_, rng);
    forwardKinematics(model_, data_, s.q, s.v);
    computeCentroidalMomentum(model_, data_);
    // Independently, from each body's pose and its frame velocity.
    double m = 0.0;
    Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
    for (BodyIndex b = 0; b < model_.bodyCount(); ++b) {
      const Transform X = framePose(model_, data_, model_.frameIndex(model_.body(b).name));
      m += model_.body(b).inertia.mass;
      first_moment += model_.body(b).inertia.mass * X.apply(model_.body(b).inertia.com);
    }
    const Eigen::Vector3d p_G = first_moment / m;
    Vector6d h = Vector6d::Zero();
    Eigen::Matrix3d I_G = Eigen::Matrix3d::Zero();
    for (BodyIndex b = 0; b < model_.bodyCount(); ++b) {
      const SpatialInertia& in = model_.body(b).inertia;
      const FrameIndex f = model_.frameIndex(model_.body(b).name);
      const Transform X = framePose(model_, data_, f);
      const Vector6d V = frameVelocity(model_, data_, f);  // body origin velocity, ω
      const Eigen::Vector3d c = X.apply(in.com), w = V.tail<3>();
      const Eigen::Vector3d c_dot = V.head<3>() + w.cross(c - X.translation);
      const Eigen::Matrix3d I_c = X.rotation * in.inertia * X.rotation.transpose();
      h.head<3>() += in.mass * c_dot;
      h.tail<3>() += I_c * w + (c - p_G).cross(in.mass * c_dot);
      I_G += I_c - in.mass * skew(c - p_G) * skew(c - p_G);
    }
    EXPECT_LE(e_h.relative(Vector6d(data_.A_c * s.v), h), kExactTol) << "state " << k;
    EXPECT_LE(e_h.relative(data_.centroidal_momentum, h), kExactTol) << "state " << k;
    EXPECT_LE(e_i.relative(data_.com_inertia, I_G), kExactTol) << "state " << k;
  }
}

TEST_P(Derivatives, AllTermsMatchesTheIndividualAlgorithms) {
  SeededRng rng(36);
  std::vector<FrameIndex> tracked;
  for (FrameIndex f = 0; f < model_.frameCount(); f += 3) tracked.push_back(f);
  Data all(model_, tracked);
  Eigen::MatrixXd J(6, model_.nv());
  for (int k = 0; k < 5; ++k) {
    const State s = randomState(model_, rng);
    computeAllTerms(model_, all, s.q, s.v);
    forwardKinematics(model_, data_, s.q, s.v);
    computeMassMatrix(model_, data_);
    computeCoriolisMatrix(model_, data_);
    computeBias(model_, data_);
    computeGravity(model_, data_);
    computeCentroidalMomentum(model_, data_);
    EXPECT_TRUE(nearAbs(all.M, data_.M, 0.0));
    EXPECT_TRUE(nearAbs(all.C, data_.C, 0.0));
    EXPECT_TRUE(nearAbs(all.h, data_.h, 0.0));
    EXPECT_TRUE(nearAbs(all.g, data_.g, 0.0));
    EXPECT_TRUE(nearAbs(all.A_c, data_.A_c, 0.0));
    EXPECT_TRUE(nearAbs(all.Adot_c_v, data_.Adot_c_v, 0.0));
    EXPECT_TRUE(nearAbs(all.J_com, data_.J_com, 0.0));
    EXPECT_TRUE(nearAbs(all.Jdot_com_v, data_.Jdot_com_v, 0.0));
    EXPECT_TRUE(nearAbs(all.com_position, data_.com_position, 0.0));
    EXPECT_TRUE(nearAbs(all.com_inertia, data_.com_inertia, 0.0));
    ASSERT_EQ(all.frames.size(), tracked.size());
    for (const FrameKinematics& fk : all.frames) {
      frameJacobian(model_, data_, fk.frame, J);
      EXPECT_TRUE(nearAbs(fk.J, J, 0.0));
      EXPECT_TRUE(nearAbs(fk.Jdot_v, frameJdotTimesV(model_, data_, fk.frame), 0.0));
      EXPECT_TRUE(nearAbs(fk.velocity, frameVelocity(model_, data_, fk.frame), 0.0));
      EXPECT_TRUE(
          nearAbs(fk.pose.translation, framePose(model_, data_, fk.frame).translation, 0.0));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots,
                         Derivatives,
                         ::testing::Values(Robot{"talos", true},
                                           Robot{"mixed_chain.urdf", true},
                                           Robot{"branching_tree.urdf", true},
                                           Robot{"mixed_chain.urdf", false}),
                         robotName);

}  // namespace
}  // namespace mcid::test
