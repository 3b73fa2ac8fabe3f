// setup() is the only allocating call: solve() (cold, warm, with fixed variables, failing) and
// QpProblem::form() allocate nothing afterwards (counted with AllocationCounter).
#include <limits>

#include "alloc_counter.hpp"
#include <gtest/gtest.h>

#include "mcid/optimization/active_set_solver.hpp"
#include "mcid/optimization/fallback_solver.hpp"
#include "mcid/optimization/kkt.hpp"
#include "mcid/testing/controller_qp_sequence.hpp"

namespace mcid::test {
namespace {

class NoAlloc : public ::testing::TestWithParam<ControllerQpOptions> {};

TEST_P(NoAlloc, SolveAllocatesNothingAfterSetup) {
  // Pre-generate the ticks (the generator itself may allocate), then count only the solves.
  ControllerQpSequence seq(GetParam());
  std::vector<DenseQp> ticks;
  for (int k = 0; k < 40; ++k, seq.advance()) ticks.push_back(seq.qp());
  ActiveSetSolver solver;
  solver.setup(seq.structure(), QpSettings{});
  int solved = 0, iterations = 0;
  {
    AllocationCounter count;
    for (const DenseQp& qp : ticks) {
      const int cold_iterations = solver.solve(qp, WarmStart::kNone).iterations;
      const bool cold_solved = solver.solve(qp, WarmStart::kNone).solved();
      const QpResult& warm = solver.solve(qp, WarmStart::kFromPrevious);
      if (!warm.solved()) ADD_FAILURE() << toString(warm.status) << ": " << warm.messageView();
      solved += cold_solved + warm.solved();
      iterations += cold_iterations;
    }
    EXPECT_EQ(count.allocations(), 0u);
  }
  EXPECT_EQ(solved, 80);
  EXPECT_GT(iterations, 40);  // the solves did real work
}

INSTANTIATE_TEST_SUITE_P(Shapes,
                         NoAlloc,
                         ::testing::Values(ControllerQpOptions{2, false, 0.01, 5},
                                           ControllerQpOptions{4, false, 0.01, 5},
                                           ControllerQpOptions{4, true, 0.01, 5}));

TEST(NoAllocation, FailingSolvesAllocateNothing) {
  ControllerQpSequence seq({2, false, 0.01, 9});
  DenseQp bad = seq.qp();
  bad.g[3] = std::numeric_limits<double>::quiet_NaN();
  DenseQp infeasible = seq.qp();
  infeasible.lb[40] = 1e6;  // one generator far beyond what the equality rows allow
  infeasible.ub[40] = 2e6;
  ActiveSetSolver solver;
  QpSettings settings;
  settings.max_iterations = 2;
  solver.setup(seq.structure(), settings);
  ActiveSetSolver capped;
  capped.setup(seq.structure(), settings);
  AllocationCounter count;
  EXPECT_EQ(solver.solve(bad, WarmStart::kNone).status, QpStatus::kInvalidInput);
  EXPECT_NE(capped.solve(seq.qp(), WarmStart::kNone).status, QpStatus::kSolved);
  solver.solve(infeasible, WarmStart::kFromPrevious);
  EXPECT_EQ(count.allocations(), 0u);
}

TEST(NoAllocation, BudgetedChainThatCannotAffordItsFallbackAllocatesNothing) {
  // The tick's fallback chain with a budget Ipopt cannot answer in (its minimum set above the
  // budget, so that the load on the machine cannot change the path): the active-set solver
  // fails (warm, then its cold retry), Ipopt (which allocates) is not started, and the
  // time_limit answer allocates nothing.
  ControllerQpSequence seq({2, false, 0.01, 9});
  DenseQp infeasible = seq.qp();
  infeasible.lb[40] = 1e6;
  infeasible.ub[40] = 2e6;
  auto chain = makeQpSolver("auto");
  QpSettings settings;
  settings.time_limit_us = 1e9;
  settings.secondary_min_us = 2e9;
  chain->setup(seq.structure(), settings);
  ASSERT_EQ(chain->solve(seq.qp(), WarmStart::kFromPrevious).status, QpStatus::kSolved);
  AllocationCounter count;
  const QpResult& r = chain->solve(infeasible, WarmStart::kFromPrevious);
  EXPECT_EQ(count.allocations(), 0u);
  EXPECT_EQ(r.status, QpStatus::kTimeLimit) << r.messageView();
  EXPECT_FALSE(r.used_fallback);
  EXPECT_TRUE(r.cold_retry);
}

TEST(NoAllocation, FormingTheQpAllocatesNothing) {
  ControllerQpSequence seq({4, false, 0.01, 2});
  QpProblem problem = seq.problem();
  DenseQp qp = problem.makeDenseQp();
  AllocationCounter count;
  for (int k = 0; k < 10; ++k) {
    problem.setTaskWeight(0, 10.0 + k);  // weights are values: ramps cost nothing
    problem.form(qp);
  }
  EXPECT_EQ(count.allocations(), 0u);
}

TEST(NoAllocation, KktResidualsAllocateNothing) {
  ControllerQpSequence seq({2, false, 0.01, 4});
  ActiveSetSolver solver;
  solver.setup(seq.structure(), QpSettings{});
  const QpResult r = solver.solve(seq.qp(), WarmStart::kNone);
  AllocationCounter count;
  const KktResiduals k = computeKktResiduals(seq.qp(), r);
  EXPECT_EQ(count.allocations(), 0u);
  EXPECT_LE(k.dual, 1e-8);
}

}  // namespace
}  // namespace mcid::test
