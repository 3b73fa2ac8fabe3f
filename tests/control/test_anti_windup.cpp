// Anti-windup (eqs. 27–29): |u_c,i| ≤ ū_i always, the whole vector is scaled (its direction is
// kept), nothing changes within the bounds.
#include <cmath>

#include "eigen_compare.hpp"
#include "seeded_rng.hpp"
#include <gtest/gtest.h>

#include "mcid/control/anti_windup.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::test {

TEST(AntiWindup, LimitsFollowEq27) {
  AntiWindup aw(AntiWindupParams{}, 8);
  const Eigen::Matrix3d inertia = Eigen::Vector3d(10.0, 12.0, 3.0).asDiagonal();
  aw.updateLimits(90.0, inertia, Eigen::Vector2d(100.0, 40.0));
  const double deg = M_PI / 180.0;
  Eigen::VectorXd expected(8);
  expected << 45, 45, 900, 10 * 5 * deg, 12 * 5 * deg, 3 * 5 * deg, 10, 4;
  EXPECT_TRUE(nearAbs(aw.limits(), expected, 1e-12));
}

TEST(AntiWindup, KeepsEveryComponentWithinItsBoundAndTheDirection) {
  SeededRng rng(7);
  AntiWindup aw(AntiWindupParams{}, 36);
  aw.updateLimits(94.0, Eigen::Vector3d(12, 11, 4).asDiagonal(), rng.uniformVector(30, 4, 400));
  int scaled = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd u =
        rng.uniformVector(36, -1, 1).cwiseProduct(aw.limits()) * rng.uniform(0.1, 30.0);
    const Eigen::VectorXd before = u;
    const double eps = aw.apply(u);
    EXPECT_GE(eps, 1.0);
    for (int i = 0; i < 36; ++i) EXPECT_LE(std::abs(u[i]), aw.limits()[i] * (1 + 1e-12));
    EXPECT_TRUE(nearAbs(u * eps, before, 1e-9 * before.cwiseAbs().maxCoeff()));
    if (eps == 1.0) {
      EXPECT_EQ(u, before);
    }
    scaled += eps > 1.0;
  }
  EXPECT_GT(scaled, 100);  // the trials exercise the scaling
  EXPECT_LT(scaled, 200);  // ... and the untouched case
}

TEST(AntiWindup, DisabledLeavesTheTermAlone) {
  AntiWindupParams p;
  p.enabled = false;
  AntiWindup aw(p, 8);
  Eigen::VectorXd u = Eigen::VectorXd::Constant(8, 1e6);
  EXPECT_EQ(aw.apply(u), 1.0);
  EXPECT_EQ(u[0], 1e6);
}

TEST(AntiWindup, RejectsBadParameters) {
  AntiWindupParams p;
  p.torque_fraction = 0.0;
  EXPECT_THROW(AntiWindup(p, 8), InputError);
  AntiWindup aw(AntiWindupParams{}, 8);
  EXPECT_THROW(aw.updateLimits(1.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Ones()),
               InputError);
}

}  // namespace mcid::test
