// Configuration helpers on the floating-base manifold, and state validation messages.
#include <cmath>
#include <limits>

#include "eigen_compare.hpp"
#include "model_test_utils.hpp"
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

Eigen::Matrix3d baseRotation(const Eigen::VectorXd& q) {
  return Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no exception)";
}

class Configuration : public ::testing::Test {
 protected:
  Model model_ = buildModelFromUrdf(testUrdf("mixed_chain.urdf"));
};

TEST_F(Configuration, NeutralIsIdentityBaseAndZeroJoints) {
  const Eigen::VectorXd q = neutralConfiguration(model_);
  ASSERT_EQ(q.size(), model_.nq());
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(model_.nq());
  expected[6] = 1.0;
  EXPECT_TRUE(nearAbs(q, expected, 0.0));
}

TEST_F(Configuration, IntegrateFollowsConstantWorldFrameVelocities) {
  // For constant α: p_B(t) = p_B + v_B t and R_B(t) = exp([ω t]×) R_B (ω in the world frame).
  SeededRng rng(21);
  for (int k = 0; k < 20; ++k) {
    const State s = randomState(model_, rng);
    const double dt = 0.7;
    const Eigen::VectorXd q1 = integrate(model_, s.q, s.v, dt);
    EXPECT_TRUE(nearAbs(q1.head<3>(), s.q.head<3>() + s.v.head<3>() * dt, 1e-15));
    const Eigen::Vector3d w = s.v.segment<3>(3);
    const Eigen::Matrix3d R1 =
        Eigen::AngleAxisd(w.norm() * dt, w.normalized()).toRotationMatrix() * baseRotation(s.q);
    EXPECT_TRUE(nearAbs(baseRotation(q1), R1, 1e-14));
    EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-15);
    EXPECT_TRUE(nearAbs(q1.tail(5), s.q.tail(5) + s.v.tail(5) * dt, 1e-15));
    // Differencing undoes integrating.
    EXPECT_TRUE(nearAbs(difference(model_, s.q, integrate(model_, s.q, s.v, 1.0)), s.v, 1e-12));
    // In place (q_out aliasing q).
    Eigen::VectorXd q_inplace = s.q;
    integrate(model_, q_inplace, s.v, dt, q_inplace);
    EXPECT_TRUE(nearAbs(q_inplace, q1, 1e-15));
  }
}

TEST_F(Configuration, BaseVelocityIsThatOfTheBaseOriginInTheWorld) {
  // d/dt of the base frame's pose along q ⊕ α t is [v_B; ω_B] (finite differences).
  SeededRng rng(22);
  Data data(model_);
  const FrameIndex base = model_.frameIndex(model_.body(0).name);
  for (int k = 0; k < 10; ++k) {
    const State s = randomState(model_, rng);
    const auto position = [&](const Eigen::VectorXd& q) -> Eigen::Vector3d {
      forwardKinematics(model_, data, q);
      return framePose(model_, data, base).translation;
    };
    const Eigen::Vector3d v_fd = flowDerivative(model_, s.q, s.v, position);
    EXPECT_TRUE(nearRel(v_fd, s.v.head<3>(), 1e-8));
    forwardKinematics(model_, data, s.q, s.v);
    EXPECT_TRUE(nearRel(frameVelocity(model_, data, base), s.v.head<6>(), 1e-14));
  }
}

TEST_F(Configuration, RandomConfigurationsAreValidAndDeterministic) {
  std::mt19937 a(5), b(5);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model_, a);
    EXPECT_TRUE(nearAbs(q, randomConfiguration(model_, b), 0.0));
    EXPECT_NO_THROW(checkConfiguration(model_, q));
    for (JointIndex j = 0; j < model_.jointCount(); ++j) {
      const Joint& joint = model_.joint(j);
      const double x = q[joint.q_index];
      if (joint.continuous) {
        EXPECT_LE(std::abs(x), M_PI);
      } else {
        EXPECT_GE(x, joint.lower);
        EXPECT_LE(x, joint.upper);
      }
    }
  }
}

TEST_F(Configuration, ChecksNameTheCulprit) {
  Eigen::VectorXd q = neutralConfiguration(model_);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model_.nv());
  EXPECT_EQ(messageOf([&] { checkConfiguration(model_, q.head(11)); }),
            "q: expected 12 numbers, got 11");
  q[3] = 0.6633249580710799;  // norm sqrt(1 + 0.44) = 1.2
  EXPECT_EQ(messageOf([&] { checkConfiguration(model_, q); }),
            "q[3..6]: quaternion norm 1.2, expected 1");
  q = neutralConfiguration(model_);
  q[9] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(messageOf([&] { checkConfiguration(model_, q, "state.q"); }),
            "state.q[9]: expected a finite number, got nan");
  v[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(messageOf([&] { checkVelocity(model_, v); }),
            "v[2]: expected a finite number, got inf");
  EXPECT_EQ(messageOf([&] { checkVelocity(model_, Eigen::VectorXd::Zero(3)); }),
            "v: expected 11 numbers, got 3");
  Data data(model_);
  EXPECT_THROW(forwardKinematics(model_, data, Eigen::VectorXd::Zero(3)), InputError);
}

TEST(FixedBaseConfiguration, JointsOnly) {
  const Model model = buildModelFromUrdf(testUrdf("mixed_chain.urdf"), {.floating_base = false});
  EXPECT_TRUE(nearAbs(neutralConfiguration(model), Eigen::VectorXd::Zero(5), 0.0));
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(5, 0.1, 0.5);
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(5, 2.0);
  EXPECT_TRUE(nearAbs(integrate(model, q, v, 0.5), q + v * 0.5, 1e-15));
  EXPECT_TRUE(nearAbs(difference(model, q, q + v), v, 1e-15));
}

}  // namespace
}  // namespace mcid::test
