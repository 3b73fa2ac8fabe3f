// The QP's planned contact forces against the measured ones while TALOS stands (docs/control.md,
// "The QP's vertical force against the measured one"). The QP's under-actuation rows (eq. 26)
// make its total vertical force m (g + c̈_z) + u_c,z, with c̈_z the CoM acceleration it plans and
// u_c,z the integral term's base share; the soles measure the plant's weight. Where the two part
// is the acceleration the QP plans but the robot never performs: with joint friction (eq. 50)
// the stance settles off the task targets, and while eq. 27's base bound (the paper's 5 deg/s²)
// scales the whole integral term down (eq. 28) the stiction is never overcome, so the tasks keep
// asking for an acceleration whose compromise lowers the CoM. Measured: the QP plans c̈_z −0.36
// m/s² and 39 N less than the soles carry; without joint friction +0.05 m/s² and 5.5 N more.
#include <string>
#include <vector>

#include "scenario_runs.hpp"
#include <gtest/gtest.h>

namespace mcid::test {
namespace {

double totalMass() {
  const CliResult r =
      runMcid("inspect " + sourceRoot() + "/data/robots/talos/talos_wbc.urdf --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out)["total_mass"].get<double>();
}

/// Means over the last second of a stand: the QP's total vertical force, the measured one, the
/// planned CoM acceleration and the integral term's base z share.
struct ForceGap {
  double qp = 0.0, measured = 0.0, com_acc = 0.0, integral_z = 0.0;
};

ForceGap standingGap(const std::string& tag, const std::string& extra) {
  const ScenarioRun run = runScenario("stand.yaml", tag, "--duration 4 " + extra);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const RunLog log = run.log();
  const auto& time = log["time"];
  ForceGap g;
  int n = 0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    if (time[i] < 3.0) continue;
    g.qp += log["force_qp_z"][i];
    g.measured += log["force_meas_z"][i];
    g.com_acc += log["com_acc_qp_z"][i];
    g.integral_z += log["integral_term_2"][i];
    ++n;
  }
  EXPECT_GT(n, 900);
  g.qp /= n;
  g.measured /= n;
  g.com_acc /= n;
  g.integral_z /= n;
  return g;
}

}  // namespace

TEST(VerticalForceGap, IsTheCoMAccelerationTheQpPlansAndFrictionHoldsBack) {
  const double m = totalMass();
  const double g0 = 9.81;
  // As shipped (realistic sensing, latency, model error; joint friction on).
  const ForceGap on = standingGap("gap_friction", "");
  // The under-actuation rows: the planned force is m (g + c̈_z) + u_c,z.
  EXPECT_NEAR(on.qp, m * (g0 + on.com_acc) + on.integral_z, 1.0);
  // The soles carry the plant's weight (its masses drawn within ±5 % per link).
  EXPECT_NEAR(on.measured, m * g0, 0.02 * m * g0);
  // The QP plans 28-45 N less (39 measured), a downward CoM acceleration of 0.03-0.05 g.
  EXPECT_LT(on.qp - on.measured, -25.0);
  EXPECT_GT(on.qp - on.measured, -50.0);
  EXPECT_LT(on.com_acc, -0.25);
  RecordProperty("gap_n", ::testing::PrintToString(on.qp - on.measured));
  RecordProperty("com_acc", ::testing::PrintToString(on.com_acc));

  // Without joint friction the robot realises what the QP plans: the gap is a few newtons.
  const ForceGap off = standingGap("gap_frictionless", "--set plant.joint_friction.enabled=false");
  EXPECT_NEAR(off.qp, m * (g0 + off.com_acc) + off.integral_z, 1.0);
  EXPECT_LT(std::abs(off.qp - off.measured), 10.0);
  EXPECT_LT(std::abs(off.com_acc), 0.1);
}

}  // namespace mcid::test
