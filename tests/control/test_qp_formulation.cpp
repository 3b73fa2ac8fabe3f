// QpFormulation (control/qp_formulation.hpp): the QP of eq. 14 keeps the torque law's promises
// whatever the integral term u_c (eqs. 22–26):
// - the generalised forces on the floating base vanish: M_b α̇ − D_b ρ + h_b + u_c,b = 0 (eq. 26,
//   the under-actuation rows carry u_c, so the base is never asked for a torque);
// - the torque rows include u_c: the torque finally sent, τ = M_j α̇ − D_j ρ + h_j + u_c,j,
//   stays within [τ_lo, τ_hi]: the limit binds on u_r + u_c, not on u_r alone.
// TALOS on both soles at a seeded configuration, with a posture-like task pulling α̇ to a seeded
// target, solved by the in-house solver; each check is measured against the solution.
#include <algorithm>
#include <memory>
#include <vector>

#include "seeded_rng.hpp"
#include "two_soles_fixture.hpp"
#include <gtest/gtest.h>

#include "mcid/control/qp_formulation.hpp"

namespace mcid::test {
namespace {

class QpFormulationTest : public TwoSolesFixture {
 protected:
  QpFormulationTest() : TwoSolesFixture(23, 1.0) {
    QpFormulationParams params;
    params.solver = "active-set";
    formulation_ = std::make_unique<QpFormulation>(
        model_, contacts_, std::vector<const Task*>{task_.get()}, 0, params);
    formulation_->writeTasks();
    formulation_->writeBounds(contacts_, Eigen::VectorXd::Constant(nj_, -1e3),
                              Eigen::VectorXd::Constant(nj_, 1e3));
  }

  /// Solves with integral term u_c and torque limits [lo, hi]; the generalised forces the torque
  /// law then applies, M α̇ − D ρ + h + u_c (nv: base rows first).
  Eigen::VectorXd solve(const Eigen::VectorXd& u_c,
                        const Eigen::VectorXd& lo,
                        const Eigen::VectorXd& hi) {
    formulation_->writeDynamics(*data_, contacts_, u_c, lo, hi);
    formulation_->resetWarmStart();
    const QpResult& r = formulation_->solve();
    EXPECT_TRUE(r.solved()) << toString(r.status);
    return data_->M * formulation_->acceleration() - formulation_->contactGeneralizedForce() +
           data_->h + u_c;
  }

  std::unique_ptr<QpFormulation> formulation_;
};

TEST_F(QpFormulationTest, BaseGeneralisedForcesVanishWithANonZeroIntegralTerm) {
  SeededRng rng(29);
  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(nj_, 1e4);
  for (int k = 0; k < 5; ++k) {
    // u_c on every coordinate, base rows included (its base part is what eq. 26 must absorb).
    const Eigen::VectorXd u_c = rng.uniformVector(model_.nv(), -20.0, 20.0);
    const Eigen::VectorXd tau = solve(u_c, -wide, wide);
    const double scale = data_->h.head<6>().cwiseAbs().maxCoeff();
    EXPECT_LT(tau.head<6>().cwiseAbs().maxCoeff(), 1e-8 * scale) << "trial " << k;
    // The check is sensitive: the same solution without u_c leaves the base with −u_c,b.
    EXPECT_GT((tau - u_c).head<6>().cwiseAbs().maxCoeff(), 1.0);
  }
}

TEST_F(QpFormulationTest, TorqueRowsIncludeTheIntegralTerm) {
  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(nj_, 1e4);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model_.nv());
  // Unconstrained joint torques, then a limit on the most loaded joint, 10 N·m inside them.
  const Eigen::VectorXd free_tau = solve(zero, -wide, wide).tail(nj_);
  Eigen::Index k = 0;
  free_tau.cwiseAbs().maxCoeff(&k);
  Eigen::VectorXd lo = -wide, hi = wide;
  const double limit = free_tau[k] - (free_tau[k] > 0 ? 10.0 : -10.0);
  (free_tau[k] > 0 ? hi : lo)[k] = limit;
  for (const double u : {0.0, 7.0, -7.0, 25.0, -25.0}) {
    // u_c on joint k shifts the torque sent (u_r + u_c) by u where no limit binds; the limit
    // holds the sent torque, not u_r: within 10 N·m of it the limit stays active and the torque
    // sent is the limit whatever u_c's share; a u_c of 25 N·m away from it frees the joint.
    Eigen::VectorXd u_c = zero;
    u_c[6 + k] = u;
    const Eigen::VectorXd tau = solve(u_c, lo, hi).tail(nj_);
    const double expected = std::clamp(free_tau[k] + u, lo[k], hi[k]);
    EXPECT_NEAR(tau[k], expected, 1e-6) << "u_c = " << u;
    EXPECT_TRUE(((tau.array() >= lo.array() - 1e-6) && (tau.array() <= hi.array() + 1e-6)).all())
        << "u_c = " << u;
  }
}

}  // namespace
}  // namespace mcid::test
