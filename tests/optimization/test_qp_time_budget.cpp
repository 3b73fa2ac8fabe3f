// The fallback chain's time budget (QpSettings::time_limit_us): primary warm solve, bounded cold
// retry, secondary with what is left. Scripted backends on a fake clock make every case
// deterministic; no test asserts a measured duration.
#include <vector>

#include <gtest/gtest.h>

#include "mcid/optimization/active_set_solver.hpp"
#include "mcid/optimization/fallback_solver.hpp"
#include "mcid/optimization/ipopt_solver.hpp"
#include "mcid/testing/controller_qp_sequence.hpp"

namespace mcid::test {
namespace {

/// A backend that answers each solve with the next scripted status after advancing the fake
/// clock by the scripted cost, and records what it was given.
class ScriptedSolver final : public QpSolver {
 public:
  struct Step {
    QpStatus status;
    double cost_us;
  };
  ScriptedSolver(QpBackend backend, double& clock_us, std::vector<Step> steps)
      : backend_(backend), clock_us_(clock_us), steps_(std::move(steps)) {}

  std::string_view name() const override {
    return backend_ == QpBackend::kIpopt ? "scripted-ipopt" : "scripted-active-set";
  }
  QpBackend backend() const override { return backend_; }
  void setup(const QpStructure& s, const QpSettings& settings) override {
    limit_us_ = settings.time_limit_us;
    result_.x.setZero(s.num_variables);
    result_.y_eq.setZero(s.num_equalities);
    result_.y_A.setZero(s.num_inequalities);
    result_.y_bounds.setZero(s.num_variables);
  }
  void setTimeLimit(double us) override { limit_us_ = us; }
  const QpResult& solve(const DenseQp&, WarmStart warm) override {
    const Step step = steps_.at(static_cast<std::size_t>(calls));
    ++calls;
    limits.push_back(limit_us_);
    warm_starts.push_back(warm);
    // A budgeted backend stops at its limit, as the real ones do.
    const bool cut = limit_us_ > 0.0 && step.cost_us > limit_us_;
    clock_us_ += cut ? limit_us_ : step.cost_us;
    result_.status = cut ? QpStatus::kTimeLimit : step.status;
    result_.backend = backend_;
    return result_;
  }

  int calls = 0;
  std::vector<double> limits;
  std::vector<WarmStart> warm_starts;

 private:
  QpBackend backend_;
  double& clock_us_;
  std::vector<Step> steps_;
  double limit_us_ = 0.0;
  QpResult result_;
};

struct Chain {
  double clock_us = 1000.0;
  ScriptedSolver* primary = nullptr;
  ScriptedSolver* secondary = nullptr;
  std::unique_ptr<FallbackSolver> solver;

  Chain(std::vector<ScriptedSolver::Step> primary_steps,
        std::vector<ScriptedSolver::Step> secondary_steps,
        QpSettings settings) {
    auto p =
        std::make_unique<ScriptedSolver>(QpBackend::kActiveSet, clock_us, std::move(primary_steps));
    auto s =
        std::make_unique<ScriptedSolver>(QpBackend::kIpopt, clock_us, std::move(secondary_steps));
    primary = p.get();
    secondary = s.get();
    solver =
        std::make_unique<FallbackSolver>(std::move(p), std::move(s), [this] { return clock_us; });
    solver->setup(QpStructure::dense(2, 0, 0), settings);
  }
  const QpResult& solve(WarmStart warm) { return solver->solve(DenseQp::zeros(2, 0, 0), warm); }
};

QpSettings budget(double us, double secondary_min_us = 0.0) {
  QpSettings s;
  s.time_limit_us = us;
  s.secondary_min_us = secondary_min_us;
  return s;
}

TEST(TimeBudget, ColdRetryAnswersAWarmFailure) {
  Chain c({{QpStatus::kMaxIterations, 100}, {QpStatus::kSolved, 100}}, {}, budget(1000));
  const QpResult& r = c.solve(WarmStart::kFromPrevious);
  EXPECT_EQ(r.status, QpStatus::kSolved);
  EXPECT_EQ(r.backend, QpBackend::kActiveSet);
  EXPECT_TRUE(r.cold_retry);
  EXPECT_FALSE(r.used_fallback);
  EXPECT_EQ(r.primary_status, QpStatus::kMaxIterations);
  ASSERT_EQ(c.primary->calls, 2);
  EXPECT_EQ(c.primary->warm_starts[1], WarmStart::kNone);
  // Each attempt gets what is left: the whole budget, then 1000 − 100.
  EXPECT_DOUBLE_EQ(c.primary->limits[0], 1000.0);
  EXPECT_DOUBLE_EQ(c.primary->limits[1], 900.0);
  EXPECT_EQ(c.secondary->calls, 0);
}

TEST(TimeBudget, SecondaryGetsWhatIsLeftAndAnswers) {
  Chain c({{QpStatus::kNumericalError, 200}, {QpStatus::kNumericalError, 300}},
          {{QpStatus::kSolved, 400}}, budget(1000));
  const QpResult& r = c.solve(WarmStart::kFromPrevious);
  EXPECT_EQ(r.status, QpStatus::kSolved);
  EXPECT_EQ(r.backend, QpBackend::kIpopt);
  EXPECT_TRUE(r.used_fallback);
  EXPECT_TRUE(r.cold_retry);
  EXPECT_EQ(r.primary_status, QpStatus::kNumericalError);
  ASSERT_EQ(c.secondary->calls, 1);
  EXPECT_DOUBLE_EQ(c.secondary->limits[0], 500.0);
  EXPECT_DOUBLE_EQ(r.solve_us, 900.0);
}

TEST(TimeBudget, OverBudgetChainReturnsTheTimeLimitStatusWithinTheBudget) {
  // The primary's warm and cold attempts fail slowly; the secondary would need more than what
  // is left, and is cut at its limit: the chain ends at the budget with `time_limit`.
  Chain c({{QpStatus::kNumericalError, 300}, {QpStatus::kNumericalError, 300}},
          {{QpStatus::kSolved, 5000}}, budget(1000));
  const QpResult& r = c.solve(WarmStart::kFromPrevious);
  EXPECT_EQ(r.status, QpStatus::kTimeLimit);
  EXPECT_EQ(r.backend, QpBackend::kNone);
  EXPECT_TRUE(r.used_fallback);
  EXPECT_EQ(r.primary_status, QpStatus::kNumericalError);
  EXPECT_LE(r.solve_us, 1000.0);  // fake clock: exact
  EXPECT_NE(r.messageView().find("time budget"), std::string_view::npos) << r.messageView();
}

TEST(TimeBudget, PrimaryUsingTheWholeBudgetEndsTheChain) {
  Chain c({{QpStatus::kSolved, 2000}}, {{QpStatus::kSolved, 1}}, budget(1000));
  const QpResult& r = c.solve(WarmStart::kFromPrevious);
  EXPECT_EQ(r.status, QpStatus::kTimeLimit);
  EXPECT_EQ(c.primary->calls, 1);  // no cold retry without time
  EXPECT_EQ(c.secondary->calls, 0);
  EXPECT_LE(r.solve_us, 1000.0);
}

// A budget spent before the primary starts (here every clock read costs 1 µs of a 1 µs budget)
// still bounds the primary: it gets a positive limit, not 0, which a backend reads as "no limit"
// (seen under ASan: a 1 µs budget let the primary run unbounded on about half of the runs).
TEST(TimeBudget, ABudgetSpentBeforeThePrimaryStillBoundsIt) {
  double clock_us = 1000.0;
  auto p = std::make_unique<ScriptedSolver>(
      QpBackend::kActiveSet, clock_us, std::vector<ScriptedSolver::Step>{{QpStatus::kSolved, 50}});
  auto s = std::make_unique<ScriptedSolver>(
      QpBackend::kIpopt, clock_us, std::vector<ScriptedSolver::Step>{{QpStatus::kSolved, 1}});
  ScriptedSolver* primary = p.get();
  FallbackSolver solver(std::move(p), std::move(s), [&clock_us] { return clock_us += 1.0; });
  solver.setup(QpStructure::dense(2, 0, 0), budget(1.0));
  const QpResult& r = solver.solve(DenseQp::zeros(2, 0, 0), WarmStart::kNone);
  ASSERT_EQ(primary->calls, 1);
  EXPECT_GT(primary->limits[0], 0.0);
  EXPECT_EQ(r.status, QpStatus::kTimeLimit);
}

TEST(TimeBudget, SecondaryIsNotStartedWithLessThanItsMinimumLeft) {
  // 800 µs of budget, Ipopt-like minimum 1000 µs: never started.
  Chain c({{QpStatus::kNumericalError, 10}}, {{QpStatus::kSolved, 1}}, budget(800, 1000));
  const QpResult& r = c.solve(WarmStart::kNone);
  EXPECT_EQ(r.status, QpStatus::kTimeLimit);
  EXPECT_EQ(c.secondary->calls, 0);
  EXPECT_FALSE(r.cold_retry);  // a cold solve is not retried cold
}

TEST(TimeBudget, SecondarysFastestSolveRaisesTheBar) {
  // The first fallback takes 600 µs; with 500 µs left the next one is not started.
  Chain c({{QpStatus::kNumericalError, 0}, {QpStatus::kNumericalError, 500}},
          {{QpStatus::kSolved, 600}, {QpStatus::kSolved, 1}}, budget(1000));
  EXPECT_EQ(c.solve(WarmStart::kNone).status, QpStatus::kSolved);
  const QpResult& r = c.solve(WarmStart::kNone);
  EXPECT_EQ(r.status, QpStatus::kTimeLimit);
  EXPECT_EQ(c.secondary->calls, 1);
}

TEST(TimeBudget, WithoutABudgetEveryStageRuns) {
  Chain c({{QpStatus::kMaxIterations, 1e6}, {QpStatus::kMaxIterations, 1e6}},
          {{QpStatus::kSolved, 1e6}}, budget(0));
  const QpResult& r = c.solve(WarmStart::kFromPrevious);
  EXPECT_EQ(r.status, QpStatus::kSolved);
  EXPECT_EQ(r.backend, QpBackend::kIpopt);
  for (double limit : c.primary->limits) EXPECT_EQ(limit, 0.0);
  EXPECT_EQ(c.secondary->limits[0], 0.0);
}

TEST(TimeBudget, InjectedPrimaryFailureIsAnsweredByIpoptWithinABudget) {
  // A real Ipopt behind a primary that always fails, on a controller-shaped QP (n = 68), with a
  // generous budget.
  double fake = 0.0;
  ControllerQpSequence seq({2, false, 0.01, 5});
  auto primary = std::make_unique<ScriptedSolver>(
      QpBackend::kActiveSet, fake,
      std::vector<ScriptedSolver::Step>{{QpStatus::kNumericalError, 0},
                                        {QpStatus::kNumericalError, 0}});
  FallbackSolver chain(std::move(primary), std::make_unique<IpoptSolver>());
  QpSettings settings;
  settings.time_limit_us = 60e6;
  chain.setup(seq.structure(), settings);
  const QpResult& r = chain.solve(seq.qp(), WarmStart::kFromPrevious);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  EXPECT_EQ(r.backend, QpBackend::kIpopt);
  EXPECT_TRUE(r.used_fallback);
  EXPECT_EQ(r.primary_status, QpStatus::kNumericalError);
}

TEST(TimeBudget, IpoptStopsAtATinyBudget) {
  ControllerQpSequence seq({4, false, 0.01, 5});
  IpoptSolver ipopt;
  ipopt.setup(seq.structure(), QpSettings{});
  ipopt.setTimeLimit(1.0);  // 1 µs: spent before the first iteration ends
  const QpResult& r = ipopt.solve(seq.qp(), WarmStart::kNone);
  EXPECT_EQ(r.status, QpStatus::kTimeLimit) << r.messageView();
  ipopt.setTimeLimit(0.0);  // and without a budget it solves
  EXPECT_EQ(ipopt.solve(seq.qp(), WarmStart::kNone).status, QpStatus::kSolved);
}

TEST(TimeBudget, RealChainOverBudgetEndsInTimeLimit) {
  // Singular H: the active-set solver gives up at once; Ipopt is started (no minimum) but the
  // 1 µs budget is already gone: the chain says time_limit, not a stale answer.
  DenseQp qp = DenseQp::zeros(2, 0, 0);
  qp.g << 1, -1;
  qp.lb.setZero();
  qp.ub.setOnes();
  auto chain = makeQpSolver("auto");
  QpSettings settings;
  settings.time_limit_us = 1.0;
  settings.secondary_min_us = 0.0;
  chain->setup(QpStructure::dense(2, 0, 0), settings);
  const QpResult& r = chain->solve(qp, WarmStart::kNone);
  EXPECT_EQ(r.status, QpStatus::kTimeLimit) << r.messageView();
  EXPECT_EQ(r.backend, QpBackend::kNone);
}

TEST(TimeBudget, ActiveSetHonoursSetTimeLimit) {
  ControllerQpSequence seq({4, false, 0.01, 3});
  ActiveSetSolver solver;
  solver.setup(seq.structure(), QpSettings{});
  solver.setTimeLimit(1e-3);
  EXPECT_EQ(solver.solve(seq.qp(), WarmStart::kNone).status, QpStatus::kTimeLimit);
  solver.setTimeLimit(0.0);
  EXPECT_EQ(solver.solve(seq.qp(), WarmStart::kNone).status, QpStatus::kSolved);
}

}  // namespace
}  // namespace mcid::test
