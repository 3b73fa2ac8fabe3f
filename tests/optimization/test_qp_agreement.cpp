// The in-house active-set solver against Ipopt (a second solver, interior point) on seeded
// random QPs, on the controller-shaped sequence and on issue 10.1's ill-conditioned class (also
// against its exact optimum in quad precision); warm-started sequences against cold solves.
#include <cmath>
#include <cstdio>

#include "eigen_compare.hpp"
#include "qp_test_helpers.hpp"
#include "quad_kkt_oracle.hpp"
#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "mcid/optimization/active_set_solver.hpp"
#include "mcid/optimization/ipopt_solver.hpp"
#include "mcid/optimization/kkt.hpp"
#include "mcid/testing/controller_qp_sequence.hpp"

namespace mcid::test {
namespace {

double relativeGap(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

TEST(QpAgreement, RandomQpsBothBackendsAgreeAndSatisfyKkt) {
  SeededRng rng(20240601);
  double worst_gap = 0.0, worst_kkt_as = 0.0, worst_kkt_ip = 0.0, worst_x = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Index n = 5 + trial % 20;
    const Eigen::Index m_eq = trial % 3;
    const Eigen::Index m_in = (trial * 7) % 15;
    const DenseQp qp = randomQp(rng, n, m_eq, m_in);
    ActiveSetSolver as;
    IpoptSolver ip;
    const auto s = QpStructure::dense(n, m_eq, m_in);
    as.setup(s, QpSettings{});
    ip.setup(s, QpSettings{});
    const QpResult& ra = as.solve(qp, WarmStart::kNone);
    const QpResult& ri = ip.solve(qp, WarmStart::kNone);
    ASSERT_EQ(ra.status, QpStatus::kSolved) << "trial " << trial << ": " << ra.messageView();
    ASSERT_EQ(ri.status, QpStatus::kSolved) << "trial " << trial << ": " << ri.messageView();
    const double gap = relativeGap(ra.objective, ri.objective);
    worst_gap = std::max(worst_gap, gap);
    worst_kkt_as = std::max({worst_kkt_as, ra.kkt.primal, ra.kkt.dual, ra.kkt.complementarity});
    worst_kkt_ip = std::max({worst_kkt_ip, ri.kkt.primal, ri.kkt.dual, ri.kkt.complementarity});
    // Tolerances: objectives within 1e-6 (relative to max(1, |f|)), KKT residuals ≤ 1e-8.
    EXPECT_LE(gap, 1e-6) << "trial " << trial << ": " << ra.objective << " vs " << ri.objective;
    EXPECT_LE(ra.kkt.primal, 1e-8) << "trial " << trial;
    EXPECT_LE(ra.kkt.dual, 1e-8) << "trial " << trial;
    EXPECT_LE(ra.kkt.complementarity, 1e-8) << "trial " << trial;
    EXPECT_LE(ri.kkt.primal, 1e-8) << "trial " << trial;
    EXPECT_LE(ri.kkt.dual, 1e-8) << "trial " << trial;
    EXPECT_LE(ri.kkt.complementarity, 1e-8) << "trial " << trial;
    EXPECT_TRUE(nearRel(ra.x, ri.x, 1e-4)) << "trial " << trial;
    worst_x = std::max(
        worst_x, (ra.x - ri.x).cwiseAbs().maxCoeff() / std::max(1.0, ri.x.cwiseAbs().maxCoeff()));
  }
  std::printf(
      "[qp agreement] random: largest objective gap %.3g, largest x gap %.3g, worst KKT "
      "active-set %.3g, ipopt %.3g\n",
      worst_gap, worst_x, worst_kkt_as, worst_kkt_ip);
}

struct SequenceCase {
  int contacts;
  bool hands_fixed;
};

class ControllerSequence : public ::testing::TestWithParam<SequenceCase> {};

TEST_P(ControllerSequence, BackendsAgreeAndWarmStartGivesColdAnswers) {
  const auto param = GetParam();
  ControllerQpSequence seq({param.contacts, param.hands_fixed, 0.01, 7});
  const auto structure = seq.structure();
  ActiveSetSolver warm, cold;
  IpoptSolver ipopt;
  warm.setup(structure, QpSettings{});
  cold.setup(structure, QpSettings{});
  ipopt.setup(structure, QpSettings{});
  double worst_gap = 0.0, worst_warm_cold = 0.0, worst_kkt = 0.0, worst_x = 0.0;
  for (int tick = 0; tick < 30; ++tick, seq.advance()) {
    const DenseQp& qp = seq.qp();
    const QpResult& rw = warm.solve(qp, WarmStart::kFromPrevious);
    const QpResult& rc = cold.solve(qp, WarmStart::kNone);
    ASSERT_EQ(rw.status, QpStatus::kSolved) << "tick " << tick << ": " << rw.messageView();
    ASSERT_EQ(rc.status, QpStatus::kSolved) << "tick " << tick << ": " << rc.messageView();
    // Warm-started answers are the cold ones: x to 1e-7 relative, objective to 1e-9.
    EXPECT_TRUE(nearRel(rw.x, rc.x, 1e-7)) << "tick " << tick;
    worst_warm_cold = std::max(worst_warm_cold, relativeGap(rw.objective, rc.objective));
    EXPECT_LE(relativeGap(rw.objective, rc.objective), 1e-9) << "tick " << tick;
    worst_kkt = std::max({worst_kkt, rw.kkt.primal, rw.kkt.dual, rw.kkt.complementarity});
    EXPECT_LE(rw.kkt.primal, 1e-8) << "tick " << tick;
    EXPECT_LE(rw.kkt.dual, 1e-8) << "tick " << tick;
    EXPECT_LE(rw.kkt.complementarity, 1e-8) << "tick " << tick;
    if (tick % 10 == 0) {
      const QpResult& ri = ipopt.solve(qp, WarmStart::kNone);
      ASSERT_EQ(ri.status, QpStatus::kSolved) << "tick " << tick << ": " << ri.messageView();
      const double gap = relativeGap(rw.objective, ri.objective);
      worst_gap = std::max(worst_gap, gap);
      worst_x = std::max(
          worst_x, (rw.x - ri.x).cwiseAbs().maxCoeff() / std::max(1.0, ri.x.cwiseAbs().maxCoeff()));
      EXPECT_LE(gap, 1e-6) << "tick " << tick << ": " << rw.objective << " vs " << ri.objective;
      EXPECT_LE(ri.kkt.primal, 1e-8) << "tick " << tick;
      EXPECT_LE(ri.kkt.dual, 1e-8) << "tick " << tick;
      EXPECT_LE(ri.kkt.complementarity, 1e-8) << "tick " << tick;
      // x agrees to 1e-5 of its scale, also along the ρ directions held only by γ = 1e-6.
      EXPECT_TRUE(nearRel(rw.x, ri.x, 1e-5)) << "tick " << tick;
      // The active-set optimum is no worse than Ipopt's (up to Ipopt's own accuracy).
      EXPECT_LE(rw.objective, ri.objective + 1e-6 * std::max(1.0, std::abs(ri.objective)));
    }
  }
  if (param.hands_fixed) {
    // A cold solve eliminates exactly the 32 fixed hand generators: n_effective = 68.
    cold.solve(seq.qp(), WarmStart::kNone);
    EXPECT_EQ(cold.lastFreeVariables(), 68);
  }
  std::printf(
      "[qp agreement] controller L=%d%s: largest objective gap vs ipopt %.3g, x gap "
      "%.3g, warm vs cold %.3g, worst KKT %.3g\n",
      param.contacts, param.hands_fixed ? " (hands fixed)" : "", worst_gap, worst_x,
      worst_warm_cold, worst_kkt);
}

TEST(QpAgreement, WarmStartSurvivesContactsComingAndGoing) {
  // Hands switched in and out every 7 ticks by fixing their generators (lb = ub = 0): the warm
  // solver follows the cold one through every switch.
  ControllerQpSequence seq({4, false, 0.01, 21});
  ActiveSetSolver warm, cold;
  warm.setup(seq.structure(), QpSettings{});
  cold.setup(seq.structure(), QpSettings{});
  int compared = 0, compared_hands_off = 0;
  for (int tick = 0; tick < 42; ++tick, seq.advance()) {
    DenseQp qp = seq.qp();
    const bool hands_off = (tick / 7) % 2 == 1;
    if (hands_off) {
      qp.lb.tail(32).setZero();
      qp.ub.tail(32).setZero();
    }
    const QpResult& rw = warm.solve(qp, WarmStart::kFromPrevious);
    const QpResult& rc = cold.solve(qp, WarmStart::kNone);
    if (!rc.solved()) continue;  // fixing the hands can make a tick infeasible; then so is warm
    ASSERT_EQ(rw.status, QpStatus::kSolved) << "tick " << tick << ": " << rw.messageView();
    EXPECT_TRUE(nearRel(rw.x, rc.x, 1e-7)) << "tick " << tick;
    if (hands_off) {
      EXPECT_EQ(rw.x.tail(32).cwiseAbs().maxCoeff(), 0.0);
    }
    ++compared;
    compared_hands_off += hands_off;
  }
  EXPECT_GE(compared, 35);
  EXPECT_GE(compared_hands_off, 14);
}

// --- Issue 10.1's class: cond(H) 1e16–1e17 ----------------------------------------------------

double relativeTo(const Eigen::VectorXd& a, const Eigen::VectorXd& reference) {
  return (a - reference).cwiseAbs().maxCoeff() / std::max(1.0, reference.cwiseAbs().maxCoeff());
}

/// cond(H + A_lsᵀA_ls) from the singular values of the stacked factor [Lᵀ; A_ls] (H = LLᵀ):
/// accurate where an eigen-decomposition of the formed matrix would not be.
double hessianCondition(const DenseQp& qp) {
  const Eigen::MatrixXd L = qp.H.llt().matrixL();
  Eigen::MatrixXd stacked(qp.numVariables() + qp.numLeastSquaresRows(), qp.numVariables());
  stacked << L.transpose(), qp.A_ls;
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(stacked).singularValues();
  return std::pow(sv[0] / sv[sv.size() - 1], 2);
}

ControllerQpOptions illConditioned(int contacts, unsigned seed, double factored_weight = 1e6) {
  ControllerQpOptions o;
  o.contacts = contacts;
  o.seed = seed;
  o.tasks = ControllerQpTasks::kRandomSparse;
  o.factored_weight = factored_weight;
  return o;
}

class IllConditioned : public ::testing::TestWithParam<int> {};

TEST_P(IllConditioned, InHouseSolverAgreesWithIpoptAndWithTheQuadPrecisionOptimum) {
  const int contacts = GetParam();
  double worst_cond = kQpInfinity, worst_as = 0.0, worst_ip = 0.0, worst_gap = 0.0, worst_kkt = 0.0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    ControllerQpSequence seq(illConditioned(contacts, seed));
    const DenseQp& qp = seq.qp();
    // The class: the task rows span fewer than n directions, γ holds the rest.
    const double cond = hessianCondition(qp);
    worst_cond = std::min(worst_cond, cond);
    EXPECT_GE(cond, 1e16) << "seed " << seed;
    ActiveSetSolver as;
    IpoptSolver ipopt;
    as.setup(seq.structure(), QpSettings{});
    ipopt.setup(seq.structure(), QpSettings{});
    const QpResult ra = as.solve(qp, WarmStart::kNone);
    const QpResult& ri = ipopt.solve(qp, WarmStart::kNone);
    ASSERT_EQ(ra.status, QpStatus::kSolved) << "seed " << seed << ": " << ra.messageView();
    ASSERT_EQ(ri.status, QpStatus::kSolved) << "seed " << seed << ": " << ri.messageView();
    // The exact optimum at the active set the in-house solver found, in quad precision: it is
    // optimal there (so the active set is right), and both backends are near it.
    const QuadOracle exact = quadOptimumAtActiveSet(qp, ra);
    ASSERT_TRUE(exact.optimal) << "seed " << seed << ": " << exact.why;
    worst_as = std::max(worst_as, relativeTo(ra.x, exact.x));
    worst_ip = std::max(worst_ip, relativeTo(ri.x, exact.x));
    EXPECT_LE(relativeTo(ra.x, exact.x), 1e-6) << "seed " << seed;
    // The tolerances of the other agreement tests: x to 1e-5 of its scale, objective to 1e-6.
    EXPECT_LE(relativeTo(ri.x, exact.x), 1e-5) << "seed " << seed;
    EXPECT_TRUE(nearRel(ra.x, ri.x, 1e-5)) << "seed " << seed;
    const double gap = relativeGap(ra.objective, ri.objective);
    worst_gap = std::max(worst_gap, gap);
    EXPECT_LE(gap, 1e-6) << "seed " << seed;
    worst_kkt = std::max({worst_kkt, ra.kkt.primal, ra.kkt.dual, ra.kkt.complementarity});
    EXPECT_LE(ra.kkt.primal, 1e-8) << "seed " << seed;
    EXPECT_LE(ra.kkt.dual, 1e-8) << "seed " << seed;
    EXPECT_LE(ra.kkt.complementarity, 1e-8) << "seed " << seed;
  }
  std::printf(
      "[qp agreement] ill-conditioned L=%d (12 seeds, cond(H) >= %.2g): x vs quad optimum "
      "active-set %.3g, ipopt %.3g; objective gap %.3g; worst KKT %.3g\n",
      contacts, worst_cond, worst_as, worst_ip, worst_gap, worst_kkt);
}

TEST_P(IllConditioned, WarmStartedSequenceGivesTheColdAnswers) {
  ControllerQpSequence seq(illConditioned(GetParam(), 31));
  ActiveSetSolver warm, cold;
  warm.setup(seq.structure(), QpSettings{});
  cold.setup(seq.structure(), QpSettings{});
  double worst = 0.0;
  for (int tick = 0; tick < 25; ++tick, seq.advance()) {
    const QpResult& rw = warm.solve(seq.qp(), WarmStart::kFromPrevious);
    const QpResult& rc = cold.solve(seq.qp(), WarmStart::kNone);
    ASSERT_EQ(rw.status, QpStatus::kSolved) << "tick " << tick << ": " << rw.messageView();
    ASSERT_EQ(rc.status, QpStatus::kSolved) << "tick " << tick << ": " << rc.messageView();
    EXPECT_TRUE(nearRel(rw.x, rc.x, 1e-7)) << "tick " << tick;
    EXPECT_LE(relativeGap(rw.objective, rc.objective), 1e-9) << "tick " << tick;
    worst = std::max(worst, relativeTo(rw.x, rc.x));
  }
  std::printf("[qp agreement] ill-conditioned L=%d warm vs cold over 25 ticks: x %.3g\n",
              GetParam(), worst);
}

TEST_P(IllConditioned, RoutesComparedOnTheExactProblem) {
  // The same tasks through the three routes of docs/optimization.md, each against the exact
  // optimum of the exact problem (quad precision on the all-factored QP, whose data are the
  // task rows themselves): the formed Hessian (today's route before issue 10.1), the light rows
  // formed with the 1e10 rows rotated into the factor, and every row factored (a QR of the
  // stacked least-squares matrix, by Givens rows).
  const int contacts = GetParam();
  struct Route {
    const char* name;
    double factored_weight;
    int failures = 0;
    double worst = 0.0;
  };
  Route routes[] = {{"formed H", kQpInfinity}, {"light H + heavy rows", 1e6}, {"all rows", 0.0}};
  for (unsigned seed = 1; seed <= 12; ++seed) {
    ControllerQpSequence exact_seq(illConditioned(contacts, seed, 0.0));
    ActiveSetSolver reference;
    reference.setup(exact_seq.structure(), QpSettings{});
    const QpResult r0 = reference.solve(exact_seq.qp(), WarmStart::kNone);
    ASSERT_EQ(r0.status, QpStatus::kSolved) << r0.messageView();
    const QuadOracle exact = quadOptimumAtActiveSet(exact_seq.qp(), r0);
    ASSERT_TRUE(exact.optimal) << "seed " << seed << ": " << exact.why;
    for (Route& route : routes) {
      ControllerQpSequence seq(illConditioned(contacts, seed, route.factored_weight));
      ActiveSetSolver solver;
      solver.setup(seq.structure(), QpSettings{});
      const QpResult& r = solver.solve(seq.qp(), WarmStart::kNone);
      if (!r.solved()) {
        ++route.failures;
        continue;
      }
      route.worst = std::max(route.worst, relativeTo(r.x, exact.x));
    }
  }
  for (const Route& route : routes)
    std::printf(
        "[qp agreement] ill-conditioned L=%d route '%s': %d of 12 not solved, worst x "
        "error vs the exact optimum %.3g\n",
        contacts, route.name, route.failures, route.worst);
  EXPECT_EQ(routes[1].failures, 0);
  EXPECT_LE(routes[1].worst, 1e-6);
  EXPECT_EQ(routes[2].failures, 0);
  EXPECT_LE(routes[2].worst, 1e-6);
  // The formed Hessian loses the γ-held directions: failures or errors far beyond 1e-6.
  EXPECT_TRUE(routes[0].failures > 0 || routes[0].worst > 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Sizes, IllConditioned, ::testing::Values(2, 4), [](const auto& info) {
  return info.param == 2 ? std::string("n68") : std::string("n100");
});

INSTANTIATE_TEST_SUITE_P(Shapes,
                         ControllerSequence,
                         ::testing::Values(SequenceCase{2, false},
                                           SequenceCase{4, false},
                                           SequenceCase{4, true}));

}  // namespace
}  // namespace mcid::test
