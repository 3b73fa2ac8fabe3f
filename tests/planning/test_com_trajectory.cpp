// The NLopt CoM trajectory against independent LIP solutions (preview control, exact bounded
// solution) and against eq. 12 itself, on the shipped plans and on a plan with a varying CoM
// height and virtual height.
#include <cmath>

#include "alloc_counter.hpp"
#include "cli_runner.hpp"
#include "eigen_compare.hpp"
#include "lip_oracles.hpp"
#include "plan_builders.hpp"
#include "stance_fixtures.hpp"
#include <gtest/gtest.h>

#include "mcid/config/plan_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"

namespace mcid::test {
namespace {

ContactPlan shippedPlan(const std::string& name) {
  return config::loadContactPlan(sourceRoot() + "/config/plans/" + name + ".yaml");
}

// max |p(c) − p_d| with c̈ from central differences of the sampled CoM (independent of the
// optimiser's analytic derivatives), eq. 12 with the sampled height and virtual height.
double impliedZmpError(const CentroidalReference& ref, double g) {
  const auto& s = ref.samples();
  const double dt = ref.samplePeriod();
  double worst = 0.0;
  for (std::size_t k = 1; k + 1 < s.size(); ++k) {
    const Eigen::Vector3d acc = (s[k + 1].com - 2 * s[k].com + s[k - 1].com) / (dt * dt);
    for (int a = 0; a < 2; ++a) {
      const double zmp =
          s[k].com[a] - (s[k].com.z() - s[k].virtual_height[a]) / (g + acc.z()) * acc[a];
      worst = std::max(worst, std::abs(zmp - s[k].zmp[a]));
    }
  }
  return worst;
}

struct OracleErrors {
  double preview_com = 0.0, exact_com = 0.0, preview_zmp = 0.0;
};

// Constant-ω plans: compare with both LIP oracles, per axis.
OracleErrors compareWithOracles(const CentroidalReference& ref) {
  const auto& s = ref.samples();
  const double omega = s.front().omega.x();
  OracleErrors e;
  for (int a = 0; a < 2; ++a) {
    std::vector<double> p(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) p[k] = s[k].zmp[a];
    const std::vector<double> preview = previewControlCom(p, ref.samplePeriod(), omega);
    const std::vector<double> exact = exactLipCom(p, ref.samplePeriod(), omega);
    const double dt = ref.samplePeriod();
    for (std::size_t k = 0; k < s.size(); ++k) {
      e.preview_com = std::max(e.preview_com, std::abs(preview[k] - s[k].com[a]));
      e.exact_com = std::max(e.exact_com, std::abs(exact[k] - s[k].com[a]));
      if (k > 0 && k + 1 < s.size()) {
        const double acc = (preview[k + 1] - 2 * preview[k] + preview[k - 1]) / (dt * dt);
        e.preview_zmp =
            std::max(e.preview_zmp, std::abs(preview[k] - acc / (omega * omega) - p[k]));
      }
    }
  }
  return e;
}

}  // namespace

class ShippedPlanCom : public ::testing::TestWithParam<std::string> {};

// Measured (bipedal_walk / multi_contact): implied ZMP error 1.16 / 0.35 mm, CoM vs the exact
// LIP solution 0.25 / 0.09 mm, vs preview control 0.88 / 0.50 mm (preview control lags slightly).
TEST_P(ShippedPlanCom, RealisesTheDesiredZmp) {
  const ContactPlan plan = shippedPlan(GetParam());
  ComTrajectoryReport report;
  const CentroidalReference ref = optimizeComTrajectory(plan, {}, &report);
  EXPECT_TRUE(report.converged) << report.stop_reason;
  EXPECT_LE(report.max_zmp_error, 5e-3);
  EXPECT_LE(impliedZmpError(ref, plan.gravity), 5e-3);
  const OracleErrors e = compareWithOracles(ref);
  EXPECT_LE(e.exact_com, 1e-3);
  EXPECT_LE(e.preview_com, 2.5e-3);
  EXPECT_LE(e.preview_zmp, 5e-3);  // the oracle itself tracks the same ZMP
}

INSTANTIATE_TEST_SUITE_P(Plans, ShippedPlanCom, ::testing::Values("bipedal_walk", "multi_contact"));

// A plan whose CoM height and virtual height (a hand with σ_x > 0, a foot on a step) vary, so
// that ω changes over time: checked against eq. 12 directly.
ContactPlan varyingHeightPlan() {
  return handPlan({"varying", {1.5, 1.0, 0.8, 1.2, 1.0, 1.5}, 0.15, {0.3, 0.1, 0.05}});
}

TEST(ComTrajectory, VaryingHeightsFollowEq12) {
  const ContactPlan plan = varyingHeightPlan();
  ComTrajectoryReport report;
  const CentroidalReference ref = optimizeComTrajectory(plan, {}, &report);
  EXPECT_TRUE(report.converged) << report.stop_reason;
  EXPECT_LE(report.max_zmp_error, 5e-3);
  EXPECT_LE(impliedZmpError(ref, plan.gravity), 5e-3);
  // ω really varies here, and follows eq. 31 with the sampled height and virtual height.
  double omega_min = 1e9, omega_max = 0.0;
  for (const auto& s : ref.samples()) {
    for (int a = 0; a < 2; ++a) {
      const double w =
          std::sqrt((plan.gravity + s.com_acceleration.z()) / (s.com.z() - s.virtual_height[a]));
      EXPECT_NEAR(s.omega[a], w, 1e-12);
      omega_min = std::min(omega_min, w);
      omega_max = std::max(omega_max, w);
    }
  }
  EXPECT_GT(omega_max - omega_min, 0.3);
}

// The sampled derivatives agree with finite differences of the samples, the DCM is c + ċ/ω, and
// the trajectory starts and ends at rest above the desired ZMP.
TEST(ComTrajectory, ReferenceIsConsistent) {
  const ContactPlan plan = varyingHeightPlan();
  const CentroidalReference ref = optimizeComTrajectory(plan);
  const auto& s = ref.samples();
  const double dt = ref.samplePeriod();
  for (std::size_t k = 1; k + 1 < s.size(); ++k) {
    // Central differences: O(dt²), plus O(dt · jerk jump) where the jerk jumps (spline knots,
    // phase boundaries of the height profile; jerk jumps here are below 10 m/s³).
    EXPECT_TRUE(nearAbs((s[k + 1].com - s[k - 1].com) / (2 * dt), s[k].com_velocity, 1e-4)) << k;
    EXPECT_TRUE(nearAbs((s[k + 1].com_velocity - s[k - 1].com_velocity) / (2 * dt),
                        s[k].com_acceleration, 2e-2))
        << k;
    EXPECT_TRUE(nearAbs((s[k + 1].dcm - s[k - 1].dcm) / (2 * dt), s[k].dcm_velocity, 1e-12));
    const Eigen::Vector2d dcm =
        s[k].com.head<2>() + s[k].com_velocity.head<2>().cwiseQuotient(s[k].omega);
    EXPECT_TRUE(nearAbs(dcm, s[k].dcm, 1e-12));
  }
  for (const CentroidalState* end : {&s.front(), &s.back()}) {
    EXPECT_TRUE(nearAbs(end->com.head<2>(), end->zmp, 1e-12));
    EXPECT_TRUE(nearAbs(end->com_velocity, Eigen::Vector3d::Zero(), 1e-12));
    EXPECT_TRUE(nearAbs(end->com_acceleration, Eigen::Vector3d::Zero(), 1e-9));
  }
  EXPECT_NEAR(ref.duration(), plan.duration(), 1e-12);
}

TEST(CentroidalReference, InterpolatesWithoutAllocating) {
  const CentroidalReference ref = optimizeComTrajectory(varyingHeightPlan());
  CentroidalState out;
  const auto& s = ref.samples();
  ref.sample(10 * ref.samplePeriod(), out);
  EXPECT_TRUE(nearAbs(out.com, s[10].com, 1e-12));
  ref.sample(10.5 * ref.samplePeriod(), out);
  EXPECT_TRUE(nearAbs(out.com, 0.5 * (s[10].com + s[11].com), 1e-12));
  EXPECT_TRUE(nearAbs(out.dcm, 0.5 * (s[10].dcm + s[11].dcm), 1e-12));
  ref.sample(-1.0, out);
  EXPECT_TRUE(nearAbs(out.com, s.front().com, 0.0));
  ref.sample(1e6, out);
  EXPECT_TRUE(nearAbs(out.com, s.back().com, 0.0));
  AllocationCounter count;
  double checksum = 0.0;
  for (int i = 0; i < 10000; ++i) {
    ref.sample(i * 1e-3, out);
    checksum += out.com.x();
  }
  EXPECT_EQ(count.allocations(), 0u);
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(ComTrajectory, BadSettingsAndPlansAreRejected) {
  ComTrajectorySettings bad;
  bad.knot_spacing = 0.001;  // below the sample period
  EXPECT_THROW(optimizeComTrajectory(varyingHeightPlan(), bad), InputError);
  ContactPlan plan = varyingHeightPlan();
  plan.phases[1].com_height = 0.4;  // virtual height 0.33 m (hand at 0.9 m with σ_x = 0.3)
  try {
    optimizeComTrajectory(plan);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("phases[1]: com_height must exceed the virtual height"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace mcid::test
