// DCM balance (eqs. 30–34): the gains of eq. 33 place the closed-loop poles where asked, and the
// closed loop with a first-order ZMP response recovers from a push exponentially.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "mcid/control/dcm_balance.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::test {

namespace {
// Error dynamics of one axis with state (∫e, e, z), e = ξ_d − ξ, z = p − p_d (ZMP error):
// ė = ω(e + z) (from ξ̇ = ω(ξ − p)), ż = g_p(p_mod − z), p_mod = κ1∫e + κ2 e + κ3 ė (eq. 32).
Eigen::Matrix3d closedLoop(double w, double gp, const DcmGains& k) {
  Eigen::Matrix3d A;
  A << 0, 1, 0,  //
      0, w, w,   //
      gp * k.k1, gp * (k.k2 + k.k3 * w), gp * (k.k3 * w - 1.0);
  return A;
}
}  // namespace

TEST(DcmGains, PlaceThePolesOfEq33) {
  for (double w : {2.5, 3.13, 4.0}) {
    for (const Eigen::Vector3d& poles :
         {Eigen::Vector3d(3, 4, 20), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 6, 15)}) {
      const double gp = 25.0;
      const DcmGains k = dcmGains(w, gp, poles);
      Eigen::EigenSolver<Eigen::Matrix3d> es(closedLoop(w, gp, k));
      std::vector<double> re;
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(es.eigenvalues()[i].imag(), 0.0, 1e-4);
        re.push_back(-es.eigenvalues()[i].real());
      }
      std::sort(re.begin(), re.end());
      std::vector<double> want(poles.data(), poles.data() + 3);
      std::sort(want.begin(), want.end());
      // Repeated poles are ill-conditioned eigenvalues: tolerance ~ cbrt(machine eps).
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(re[i], want[i], 1e-4 * want[i] + 1e-4);
    }
  }
}

TEST(DcmGains, RejectBadArguments) {
  EXPECT_THROW(dcmGains(0.0, 25.0, Eigen::Vector3d(1, 2, 3)), InputError);
  DcmBalanceParams bad;
  bad.poles = Eigen::Vector3d(-1, 2, 3);
  EXPECT_THROW(DcmBalance{bad}, InputError);
}

TEST(DcmBalance, ClosedLoopLipRecoversFromAPush) {
  // LIP with ω = 3.13 and a ZMP that follows the reference with rate g_p; a push gives the CoM
  // 0.2 m/s. The error must decay at least as fast as the slowest pole allows.
  DcmBalanceParams params;
  params.integral_limit = 1.0;
  params.max_zmp_modification = 1.0;
  DcmBalance balance(params);
  const double w = 3.13, dt = 1e-3;
  Eigen::Vector2d c(0, 0), cd(0.2, -0.1), p(0, 0);
  DcmBalanceInput in;
  in.omega.setConstant(w);
  double e0 = 0.0, e1 = 0.0;
  for (int i = 0; i < 4000; ++i) {
    in.com = c;
    in.com_velocity = cd;
    in.zmp_measured = p;
    balance.update(in, dt);
    if (i == 0) e0 = balance.dcm().norm();
    // Plant: ZMP first-order response to the reference, LIP CoM (semi-implicit Euler).
    p += dt * params.zmp_response_rate * (balance.zmpReference() - p);
    cd += dt * w * w * (c - p);
    c += dt * cd;
    if (i == 3999) e1 = balance.dcm().norm();
  }
  EXPECT_GT(e0, 0.05);
  EXPECT_LT(e1, 1e-3 * e0);  // slowest pole 3/s over 4 s: e^-12 ≈ 6e-6, with margin
  EXPECT_LT(c.norm(), 0.01);
}

TEST(DcmBalance, DisabledPassesTheDesiredZmpThrough) {
  DcmBalanceParams params;
  params.enabled = false;
  DcmBalance balance(params);
  DcmBalanceInput in;
  in.zmp_desired = Eigen::Vector2d(0.1, -0.02);
  in.com_velocity = Eigen::Vector2d(0.3, 0.3);
  balance.update(in, 1e-3);
  EXPECT_EQ(balance.zmpReference(), in.zmp_desired);
  EXPECT_EQ(balance.zmpModification(), Eigen::Vector2d::Zero());
}

TEST(DcmBalance, ModificationIsBoundedAndLeadsTheDcm) {
  DcmBalanceParams params;
  params.max_zmp_modification = 0.05;
  DcmBalance balance(params);
  DcmBalanceInput in;
  in.com_velocity = Eigen::Vector2d(5.0, -5.0);  // absurd push
  balance.update(in, 1e-3);
  EXPECT_LE(balance.zmpModification().cwiseAbs().maxCoeff(), 0.05 + 1e-15);
  EXPECT_GT(balance.zmpModification().x(), 0.0);  // the ZMP moves ahead of the DCM
  EXPECT_LT(balance.zmpModification().y(), 0.0);
}

}  // namespace mcid::test
