// JointLimits (control/joint_limits.hpp): the joint-range and speed limits as acceleration bounds.
// The oracle is the closed loop the bounds are for: a joint driven at 1 kHz at its upper (or
// lower) bound, from rest anywhere in its range, never leaves the range shrunk by the margin and
// never exceeds its speed limit, on every joint of TALOS and JVRC-1; and it gets there (the bounds
// are not so conservative that a joint cannot approach its limit). Plus the per-state promises:
// lower ≤ upper in every state, and a joint beyond a limit is pushed back.
#include <cmath>
#include <string>

#include "seeded_rng.hpp"
#include <gtest/gtest.h>

#include "mcid/control/joint_limits.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

constexpr double kDt = 1e-3;         // the control period
constexpr double kSeconds = 3.0;     // long enough to reach any limit from rest
constexpr double kTolerance = 1e-9;  // rad, rad/s: the discrete loop stays inside to rounding

std::string urdf(const std::string& robot) {
  return robot == "talos"
             ? std::string(MCID_SOURCE_ROOT) + "/data/robots/talos/talos_wbc.urdf"
             : std::string(MCID_SOURCE_ROOT) + "/data/robots/jvrc1/urdf/jvrc1_wbc.urdf";
}

class JointLimitsOnRobot : public ::testing::TestWithParam<std::string> {
 protected:
  JointLimitsOnRobot() : model_(buildModelFromUrdf(urdf(GetParam()))) {}
  Model model_;
};

// Semi-implicit Euler at the bound, every joint at once (they are independent).
TEST_P(JointLimitsOnRobot, DrivenAtTheBoundAJointStaysInsideItsRangeAndSpeed) {
  const JointLimitParams params;
  const JointLimits limits(model_, params);
  const int nj = model_.jointCount();
  const Eigen::VectorXd lo = model_.lowerPositionLimits().array() + params.position_margin;
  const Eigen::VectorXd hi = model_.upperPositionLimits().array() - params.position_margin;
  const Eigen::VectorXd v_max = model_.velocityLimits() * params.velocity_fraction;
  Eigen::VectorXd lower(nj), upper(nj);
  for (const double start : {0.02, 0.3, 0.5, 0.7, 0.98}) {
    for (const int direction : {+1, -1}) {
      Eigen::VectorXd q = lo + start * (hi - lo), v = Eigen::VectorXd::Zero(nj);
      Eigen::VectorXd q_min = q, q_max = q;
      for (int k = 0; k < static_cast<int>(kSeconds / kDt); ++k) {
        limits.compute(q, v, lower, upper);
        ASSERT_TRUE((lower.array() <= upper.array()).all());
        v += (direction > 0 ? upper : lower) * kDt;
        q += v * kDt;
        q_min = q_min.cwiseMin(q);
        q_max = q_max.cwiseMax(q);
        for (int j = 0; j < nj; ++j)
          ASSERT_LE(std::abs(v[j]), v_max[j] + kTolerance)
              << model_.jointNames()[static_cast<std::size_t>(j)]
              << " exceeds its speed limit, start " << start;
      }
      for (int j = 0; j < nj; ++j) {
        const std::string at = model_.jointNames()[static_cast<std::size_t>(j)] + " from " +
                               std::to_string(start) +
                               (direction > 0 ? " of its range, driven up" : ", driven down");
        EXPECT_LE(q_max[j], hi[j] + kTolerance) << at;
        EXPECT_GE(q_min[j], lo[j] - kTolerance) << at;
        // ... and reaches the limit it is driven to (within 1 mm·rad of it).
        EXPECT_NEAR(q[j], direction > 0 ? hi[j] : lo[j], 1e-3) << at;
      }
    }
  }
}

TEST_P(JointLimitsOnRobot, BoundsAreOrderedAndPushBackFromOutside) {
  const JointLimitParams params;
  const JointLimits limits(model_, params);
  const int nj = model_.jointCount();
  const Eigen::VectorXd q_lo = model_.lowerPositionLimits(), q_hi = model_.upperPositionLimits();
  const Eigen::VectorXd v_max = model_.velocityLimits();
  SeededRng rng(17);
  Eigen::VectorXd q(nj), v(nj), lower(nj), upper(nj);
  for (int k = 0; k < 2000; ++k) {
    // Anywhere, including well outside the range and above the speed limit.
    for (int j = 0; j < nj; ++j) {
      const double span = q_hi[j] - q_lo[j];
      q[j] = rng.uniform(q_lo[j] - 0.5 * span, q_hi[j] + 0.5 * span);
      v[j] = rng.uniform(-2.0, 2.0) * v_max[j];
    }
    limits.compute(q, v, lower, upper);
    for (int j = 0; j < nj; ++j) {
      ASSERT_LE(lower[j], upper[j]) << model_.jointNames()[static_cast<std::size_t>(j)];
      // Beyond the upper limit and not moving down: the joint must accelerate down.
      if (q[j] > q_hi[j] && v[j] >= 0.0) {
        EXPECT_LT(upper[j], 0.0) << model_.jointNames()[static_cast<std::size_t>(j)];
      }
      if (q[j] < q_lo[j] && v[j] <= 0.0) {
        EXPECT_GT(lower[j], 0.0) << model_.jointNames()[static_cast<std::size_t>(j)];
      }
      // Inside the range and faster than the speed limit: decelerate.
      const bool inside = q_lo[j] <= q[j] && q[j] <= q_hi[j];
      if (inside && v[j] > v_max[j]) {
        EXPECT_LT(upper[j], 0.0) << model_.jointNames()[static_cast<std::size_t>(j)];
      }
      if (inside && v[j] < -v_max[j]) {
        EXPECT_GT(lower[j], 0.0) << model_.jointNames()[static_cast<std::size_t>(j)];
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, JointLimitsOnRobot, ::testing::Values("talos", "jvrc1"));

TEST(JointLimits, RejectsNonPositiveHorizons) {
  const Model model = buildModelFromUrdf(urdf("talos"));
  JointLimitParams params;
  params.position_horizon = 0.0;
  EXPECT_THROW(JointLimits(model, params), InputError);
  params = {};
  params.velocity_horizon = -1.0;
  EXPECT_THROW(JointLimits(model, params), InputError);
}

}  // namespace
}  // namespace mcid::test
