// The CoM trajectory problem (com_trajectory_problem.hpp): its analytic cost gradient and
// constraint Jacobian against central finite differences, at a random point and at the
// optimum, with and without the height as a variable; the flat walk's plan against the one the
// x/y planner of main a92755b produced (tests/data/bipedal_walk_com_a92755b.txt); constraints
// that bind are met.
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "cli_runner.hpp"
#include "plan_builders.hpp"
#include <gtest/gtest.h>

#include "mcid/config/plan_loader.hpp"
#include "mcid/core/random.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"
#include "mcid/planning/com_trajectory_problem.hpp"
#include "mcid/planning/feasible_region.hpp"

namespace mcid::test {
namespace {

ContactPlan shippedPlan(const std::string& name) {
  return config::loadContactPlan(sourceRoot() + "/config/plans/" + name + ".yaml");
}

// A short plan with a hand whose virtual height and a CoM height that vary (so the z terms of
// the gradient matter): feet, then a hand joins with σ_x > 0, a foot lifts, all come back.
ContactPlan shortHandPlan() {
  return handPlan({"hand", {0.6, 0.5, 0.4, 0.5, 0.5, 0.6}, 0.0, {0.1, 0.1, 0.0}});
}

// One step of a walk: both soles, shift onto the right one, single support, shift back.
ContactPlan stepPlan() {
  ContactPlan plan = shortHandPlan();
  plan.contacts.pop_back();
  const auto pc = phaseContact;
  const Eigen::Vector3d L(0, 0.1, 0), R(0.05, -0.1, 0.0), half(0.5, 0.5, 0.5);
  plan.phases = {{0.6, 0.88, {pc(0, L, half), pc(1, R, half)}},
                 {0.3, 0.88, {pc(0, L, {0, 0, 0}), pc(1, R, {1, 1, 1})}},
                 {0.7, 0.88, {pc(1, R, {1, 1, 1})}},
                 {0.3, 0.88, {pc(0, L, {0, 0, 0}), pc(1, R, {1, 1, 1})}},
                 {0.3, 0.88, {pc(0, L, half), pc(1, R, half)}},
                 {0.6, 0.88, {pc(0, L, half), pc(1, R, half)}}};
  return plan;
}

// Worst |analytic − central difference| relative to the gradient's scale.
void expectGradientsMatch(const ComTrajectoryProblem& problem, const Eigen::VectorXd& x) {
  Eigen::VectorXd g;
  problem.cost(x, &g);
  const double h = 1e-6;
  double worst = 0.0;
  for (int j = 0; j < problem.variableCount(); ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const double fd = (problem.cost(xp) - problem.cost(xm)) / (2 * h);
    worst = std::max(worst, std::abs(fd - g[j]));
  }
  EXPECT_LE(worst, 1e-7 * std::max(1.0, g.cwiseAbs().maxCoeff())) << "cost gradient";
  const int m = problem.constraintCount();
  ASSERT_GT(m, 0);
  std::vector<int> all(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) all[static_cast<std::size_t>(k)] = k;
  Eigen::VectorXd c;
  std::vector<double> J(static_cast<std::size_t>(m) * problem.variableCount());
  problem.constraints(x, all, c, J.data());
  double worst_j = 0.0, scale = 0.0;
  for (int j = 0; j < problem.variableCount(); ++j) {
    Eigen::VectorXd xp = x, xm = x, cp, cm;
    xp[j] += h;
    xm[j] -= h;
    problem.constraints(xp, all, cp);
    problem.constraints(xm, all, cm);
    for (int k = 0; k < m; ++k) {
      const double a = J[static_cast<std::size_t>(k) * problem.variableCount() + j];
      worst_j = std::max(worst_j, std::abs((cp[k] - cm[k]) / (2 * h) - a));
      scale = std::max(scale, std::abs(a));
    }
  }
  EXPECT_LE(worst_j, 1e-7 * std::max(1.0, scale)) << "constraint Jacobian";
}

}  // namespace

TEST(ComTrajectoryProblem, GradientsMatchFiniteDifferences) {
  const ContactPlan plan = shortHandPlan();
  for (bool height : {true, false}) {
    ComTrajectorySettings settings;
    settings.optimise_height = height;
    settings.com_region_margin = 0.01;  // CoM-region rows too
    settings.knot_spacing = 0.05;
    const ComTrajectoryProblem problem(plan, settings);
    std::mt19937 rng(3);
    // Perturbed so that every term is non-zero, small enough in z that g + z̈ stays > 0 (mcid's
    // own normal draws: the same numbers with every standard library).
    Eigen::VectorXd x = problem.initialGuess();
    const int n_free = x.size() / (height ? 3 : 2);
    for (int j = 0; j < x.size(); ++j) x[j] += (j < 2 * n_free ? 0.01 : 2e-4) * standardNormal(rng);
    expectGradientsMatch(problem, x);
    expectGradientsMatch(problem, problem.initialGuess());
  }
}

TEST(ComTrajectoryProblem, FlatWalkWithinAMillimetreOfTheXyPlanner) {
  const ContactPlan plan = shippedPlan("bipedal_walk");
  ComTrajectoryReport report;
  const CentroidalReference ref = optimizeComTrajectory(plan, {}, &report);
  EXPECT_TRUE(report.converged) << report.stop_reason;
  EXPECT_EQ(report.constraint_rounds, 0);  // the walk's ZMP never leaves its support polygon
  EXPECT_LE(report.max_constraint_violation, 0.0);
  std::ifstream in(sourceRoot() + "/tests/data/bipedal_walk_com_a92755b.txt");
  ASSERT_TRUE(in.good());
  std::string line;
  int compared = 0;
  double worst_xy = 0.0, worst_z = 0.0;
  CentroidalState s;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    double t = 0.0, x = 0.0, y = 0.0;
    row >> t >> x >> y;
    ref.sample(t, s);
    worst_xy = std::max(worst_xy, (s.com.head<2>() - Eigen::Vector2d(x, y)).norm());
    worst_z = std::max(worst_z, std::abs(s.com.z() - comHeightAt(plan, t).value));
    ++compared;
  }
  EXPECT_GT(compared, 300);
  EXPECT_LE(worst_xy, 1e-3);
  EXPECT_LE(worst_z, 1e-3);
}

}  // namespace mcid::test

namespace mcid::test {

// A CoM region margin the unconstrained optimum violates (the multi-contact plan's CoM comes
// within 9 cm of its first phase's region, the soles' hull): the default algorithm (AUGLAG)
// meets every constraint sample, and the ZMP leaves the desired one only as far as it must.
TEST(ComTrajectoryProblem, BindingCoMRegionIsMet) {
  const ContactPlan plan = shippedPlan("multi_contact");
  ComTrajectorySettings settings;
  settings.com_region_margin = 0.0;
  ComTrajectoryReport free_report;
  optimizeComTrajectory(plan, settings, &free_report);
  EXPECT_EQ(free_report.constraint_rounds, 0);  // the plan's CoM stays inside its regions
  settings.com_region_margin = 0.095;
  ComTrajectoryReport report;
  optimizeComTrajectory(plan, settings, &report);
  EXPECT_GE(report.constraint_rounds, 1) << report.stop_reason;
  EXPECT_GT(report.active_constraints, 0);
  EXPECT_TRUE(report.converged) << report.stop_reason;
  EXPECT_LE(report.max_constraint_violation, settings.constraint_tolerance);
  EXPECT_GT(report.max_zmp_error, free_report.max_zmp_error);
}

// Each of the selectable constrained algorithms on the short hand plan.
class BindingConstraints
    : public ::testing::TestWithParam<ComTrajectorySettings::ConstrainedAlgorithm> {};

TEST_P(BindingConstraints, CoMRegionIsMet) {
  ComTrajectorySettings settings;
  settings.constrained_algorithm = GetParam();
  settings.com_region_margin = 0.1;  // the unconstrained CoM comes within 8.7 cm of a region edge
  ComTrajectoryReport report;
  optimizeComTrajectory(shortHandPlan(), settings, &report);
  EXPECT_GE(report.constraint_rounds, 1) << report.stop_reason;
  EXPECT_TRUE(report.converged) << report.stop_reason;
  EXPECT_LE(report.max_constraint_violation, settings.constraint_tolerance);
}

// The soles' desired CoPs 1 cm off their centre lines with a ZMP margin of 4.5 cm (the ZMP
// may come no closer than that to a sole's 5 cm side edge): the desired ZMP violates the margin
// by 5 mm in single support, and the constrained optimum keeps the ZMP inside. (AUGLAG only:
// MMA and CCSAQ need minutes here, the ZMP rows carry the pendulum's c̈ terms.)
TEST(ComTrajectoryProblem, ZmpStaysInsideTheSupportMargin) {
  ContactPlan plan = stepPlan();
  for (auto& phase : plan.phases)
    for (auto& c : phase.contacts) c.local_cop.y() = 0.01;
  ComTrajectorySettings settings;
  settings.zmp_margin = 0.045;
  ComTrajectoryReport report;
  optimizeComTrajectory(plan, settings, &report);
  EXPECT_GE(report.constraint_rounds, 1) << report.stop_reason;
  EXPECT_TRUE(report.converged) << report.stop_reason;
  EXPECT_LE(report.max_constraint_violation, settings.constraint_tolerance);
}

INSTANTIATE_TEST_SUITE_P(
    Algorithms,
    BindingConstraints,
    ::testing::Values(ComTrajectorySettings::ConstrainedAlgorithm::kAugmentedLagrangian,
                      ComTrajectorySettings::ConstrainedAlgorithm::kMma,
                      ComTrajectorySettings::ConstrainedAlgorithm::kCcsaq));

}  // namespace mcid::test
