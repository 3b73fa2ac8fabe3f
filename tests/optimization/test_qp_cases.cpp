// Hand-made QPs with known solutions, one per behaviour, run on both backends; plus the
// active-set solver's caps, input rejection and the fallback chain.
#include <cmath>
#include <limits>
#include <tuple>

#include "eigen_compare.hpp"
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/optimization/active_set_solver.hpp"
#include "mcid/optimization/fallback_solver.hpp"
#include "mcid/optimization/ipopt_solver.hpp"
#include "mcid/optimization/kkt.hpp"
#include "mcid/optimization/qp_problem.hpp"
#include "mcid/testing/controller_qp_sequence.hpp"

namespace mcid::test {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// Tolerances: the active-set solver is exact to rounding (1e-9); Ipopt to its tol (1e-6 on x).
double tolFor(const std::string& solver) { return solver == "ipopt" ? 1e-6 : 1e-9; }

class QpCases : public ::testing::TestWithParam<std::string> {
 protected:
  const QpResult& solve(const DenseQp& qp,
                        WarmStart warm = WarmStart::kNone,
                        QpSettings settings = {}) {
    if (!solver_) {
      solver_ = makeQpSolver(GetParam());
      solver_->setup(
          QpStructure::dense(qp.numVariables(), qp.numEqualities(), qp.numInequalities()),
          settings);
    }
    return solver_->solve(qp, warm);
  }
  double tol() const { return tolFor(GetParam()); }
  std::unique_ptr<QpSolver> solver_;
};

// KKT residuals of every solved case stay at rounding level.
void expectKkt(const QpResult& r, double tol) {
  EXPECT_LE(r.kkt.primal, tol);
  EXPECT_LE(r.kkt.dual, tol);
  EXPECT_LE(r.kkt.complementarity, tol);
}

TEST_P(QpCases, EqualityOnly) {
  // min ½|x|² s.t. x₀ + x₁ = 1  →  x = (½, ½), y = −½.
  DenseQp qp = DenseQp::zeros(2, 1, 0);
  qp.H.setIdentity();
  qp.A_eq << 1, 1;
  qp.b_eq << 1;
  const auto& r = solve(qp);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  EXPECT_TRUE(nearAbs(r.x, Vector2d(0.5, 0.5), tol()));
  EXPECT_NEAR(r.y_eq[0], -0.5, tol());
  EXPECT_NEAR(r.objective, 0.25, tol());
  expectKkt(r, 1e-8);
}

TEST_P(QpCases, ActiveBounds) {
  // min ½|x − (2, −3)|² s.t. 0 ≤ x ≤ 1  →  x = (1, 0), y_bounds = (+1 upper, −3 lower).
  DenseQp qp = DenseQp::zeros(2, 0, 0);
  qp.H.setIdentity();
  qp.g << -2, 3;
  qp.lb.setZero();
  qp.ub.setOnes();
  const auto& r = solve(qp);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  EXPECT_TRUE(nearAbs(r.x, Vector2d(1, 0), tol()));
  EXPECT_TRUE(nearAbs(r.y_bounds, Vector2d(1, -3), 10 * tol()));
  expectKkt(r, 1e-8);
}

TEST_P(QpCases, TwoSidedRowsActiveOnEitherSide) {
  // −1 ≤ x₀ − x₁ ≤ 1, 0 ≤ x₀ + x₁ ≤ 2. Target (3, 3): upper side of row 1, x = (1, 1), y₁ = 2.
  DenseQp qp = DenseQp::zeros(2, 0, 2);
  qp.H.setIdentity();
  qp.A << 1, -1, 1, 1;
  qp.lb_A << -1, 0;
  qp.ub_A << 1, 2;
  qp.g << -3, -3;
  const auto& up = solve(qp);
  ASSERT_EQ(up.status, QpStatus::kSolved) << up.messageView();
  EXPECT_TRUE(nearAbs(up.x, Vector2d(1, 1), tol()));
  EXPECT_NEAR(up.y_A[1], 2.0, 10 * tol());
  EXPECT_NEAR(up.y_A[0], 0.0, 10 * tol());
  expectKkt(up, 1e-8);
  // Target (−3, −3): lower side of row 1, x = (0, 0), y₁ = −3.
  qp.g << 3, 3;
  const auto& lo = solve(qp);
  ASSERT_EQ(lo.status, QpStatus::kSolved) << lo.messageView();
  EXPECT_TRUE(nearAbs(lo.x, Vector2d(0, 0), tol()));
  EXPECT_NEAR(lo.y_A[1], -3.0, 10 * tol());
  expectKkt(lo, 1e-8);
}

TEST_P(QpCases, RedundantEqualityRows) {
  // Three copies of x₀ + x₁ = 1 (one scaled) over four variables: x = (½, ½, 0, 0), and the
  // multipliers, however split, sum to −½.
  DenseQp qp = DenseQp::zeros(4, 3, 0);
  qp.H.setIdentity();
  qp.A_eq << 1, 1, 0, 0, 1, 1, 0, 0, 2, 2, 0, 0;
  qp.b_eq << 1, 1, 2;
  const auto& r = solve(qp);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  EXPECT_TRUE(nearAbs(r.x, Eigen::Vector4d(0.5, 0.5, 0, 0), tol()));
  EXPECT_NEAR(r.y_eq[0] + r.y_eq[1] + 2 * r.y_eq[2], -0.5, 10 * tol());
  expectKkt(r, 1e-8);
}

TEST_P(QpCases, MoreRedundantEqualitiesThanVariables) {
  // Three rows over two variables, rank 1: the dependent rows are skipped (active-set) or
  // dropped before Ipopt (which refused more equality rows than variables).
  DenseQp qp = DenseQp::zeros(2, 3, 0);
  qp.H.setIdentity();
  qp.A_eq << 1, 1, 1, 1, 2, 2;
  qp.b_eq << 1, 1, 2;
  const auto& r = solve(qp);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  EXPECT_TRUE(nearAbs(r.x, Vector2d(0.5, 0.5), tol()));
  EXPECT_NEAR(r.y_eq[0] + r.y_eq[1] + 2 * r.y_eq[2], -0.5, 10 * tol());
  expectKkt(r, 1e-8);
}

TEST_P(QpCases, InconsistentRedundantEqualitiesAreInfeasible) {
  DenseQp qp = DenseQp::zeros(2, 2, 0);
  qp.H.setIdentity();
  qp.A_eq << 1, 1, 1, 1;
  qp.b_eq << 1, 2;
  const auto& r = solve(qp);
  EXPECT_EQ(r.status, QpStatus::kInfeasible) << r.messageView();
}

TEST_P(QpCases, RankDeficientLeastSquaresHeldByRegularisation) {
  // One task row [1 1] x = 2 over two columns: H = AᵀA + γI is singular without γ. The
  // minimiser is the regularised minimum-norm one, x = (1, 1)·2/(2 + γ).
  QpPattern pattern(2);
  const auto t = pattern.addTask("sum", 1, QpPattern::range(0, 2));
  QpProblem problem(pattern);
  problem.taskMatrix(t) << 1, 1;
  problem.taskTarget(t) << 2;
  problem.setTaskWeight(t, 1.0);
  problem.setRegularization(1e-6);
  DenseQp qp = problem.makeDenseQp();
  problem.form(qp);
  const auto& r = solve(qp);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  const double expected = 2.0 / (2.0 + 1e-6);
  EXPECT_TRUE(nearAbs(r.x, Vector2d(expected, expected), GetParam() == "ipopt" ? 1e-6 : 1e-9));
  // eq. 14's objective: residual ½(2 − 2·expected)² plus ½γ|x|².
  const double f14 = 0.5 * std::pow(2 - 2 * expected, 2) + 0.5 * 1e-6 * 2 * expected * expected;
  EXPECT_NEAR(r.objective + problem.objectiveConstant(), f14, 1e-9);
}

TEST_P(QpCases, PrimalInfeasible) {
  // x₀ ≥ 1, x₁ ≥ 0 and x₀ + x₁ ≤ 0 cannot hold together.
  DenseQp qp = DenseQp::zeros(2, 0, 1);
  qp.H.setIdentity();
  qp.A << 1, 1;
  qp.ub_A << 0;
  qp.lb << 1, 0;
  const auto& r = solve(qp);
  // Ipopt alone may stop at its iteration cap here; its phase-1 LP then certifies infeasibility.
  EXPECT_EQ(r.status, QpStatus::kInfeasible) << toString(r.status) << ": " << r.messageView();
}

// Controller-shaped QPs (n = 68 and 100) with a fault each backend must name truly.
class ControllerFaults : public ::testing::TestWithParam<std::tuple<std::string, int>> {
 protected:
  std::unique_ptr<QpSolver> solverFor(const DenseQp& qp, QpSettings settings = {}) {
    auto s = makeQpSolver(std::get<0>(GetParam()));
    s->setup(QpStructure::of(qp), settings);
    return s;
  }
  ControllerQpSequence sequence() const { return ControllerQpSequence({std::get<1>(GetParam())}); }
};

TEST_P(ControllerFaults, RedundantEqualityRowsAreSolvedWithoutRunningToTheCap) {
  // The 6 under-actuation rows twice, plus their sum: rank 6 of 13, consistent. The answer is
  // the plain QP's, well within the iteration cap.
  const ControllerQpSequence seq = sequence();
  const DenseQp& plain = seq.qp();
  DenseQp qp = DenseQp::zeros(plain.numVariables(), 13, plain.numInequalities(),
                              plain.numLeastSquaresRows());
  qp.H = plain.H;
  qp.g = plain.g;
  qp.A = plain.A;
  qp.lb_A = plain.lb_A;
  qp.ub_A = plain.ub_A;
  qp.lb = plain.lb;
  qp.ub = plain.ub;
  qp.A_ls = plain.A_ls;
  qp.b_ls = plain.b_ls;
  qp.A_eq << plain.A_eq, plain.A_eq, plain.A_eq.colwise().sum();
  qp.b_eq << plain.b_eq, plain.b_eq, plain.b_eq.sum();
  QpSettings settings;
  auto reference = solverFor(plain, settings);
  const QpResult expected = reference->solve(plain, WarmStart::kNone);
  ASSERT_EQ(expected.status, QpStatus::kSolved) << expected.messageView();
  auto solver = solverFor(qp, settings);
  const QpResult& r = solver->solve(qp, WarmStart::kNone);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  EXPECT_LT(r.iterations, std::get<0>(GetParam()) == "ipopt" ? settings.ipopt_max_iterations / 2
                                                             : settings.max_iterations / 2);
  EXPECT_TRUE(nearRel(r.x, expected.x, 1e-7));
  EXPECT_LE(r.kkt.primal, 1e-8);
  EXPECT_LE(r.kkt.dual, 1e-8);
}

TEST_P(ControllerFaults, InconsistentDuplicateEqualityIsInfeasible) {
  const ControllerQpSequence seq = sequence();
  const DenseQp& plain = seq.qp();
  DenseQp qp =
      DenseQp::zeros(plain.numVariables(), 7, plain.numInequalities(), plain.numLeastSquaresRows());
  qp.H = plain.H;
  qp.g = plain.g;
  qp.A = plain.A;
  qp.lb_A = plain.lb_A;
  qp.ub_A = plain.ub_A;
  qp.lb = plain.lb;
  qp.ub = plain.ub;
  qp.A_ls = plain.A_ls;
  qp.b_ls = plain.b_ls;
  qp.A_eq << plain.A_eq, plain.A_eq.row(2);
  qp.b_eq << plain.b_eq, plain.b_eq[2] + 50.0;  // the same row, 50 N apart
  auto solver = solverFor(qp);
  const QpResult& r = solver->solve(qp, WarmStart::kNone);
  EXPECT_EQ(r.status, QpStatus::kInfeasible) << r.messageView();
}

TEST_P(ControllerFaults, ForceBeyondWhatTheDynamicsAllowIsInfeasible) {
  // One generator held at 1e6 N or more: no acceleration balances it within the torque rows.
  const ControllerQpSequence seq = sequence();
  DenseQp qp = seq.qp();
  qp.lb[40] = 1e6;
  qp.ub[40] = 2e6;
  auto solver = solverFor(qp);
  const QpResult& r = solver->solve(qp, WarmStart::kNone);
  EXPECT_EQ(r.status, QpStatus::kInfeasible) << r.messageView();
}

INSTANTIATE_TEST_SUITE_P(Backends,
                         ControllerFaults,
                         ::testing::Combine(::testing::Values("active-set", "ipopt"),
                                            ::testing::Values(2, 4)),
                         [](const auto& info) {
                           std::string name =
                               std::get<0>(info.param) == "ipopt" ? "Ipopt" : "ActiveSet";
                           name += std::get<1>(info.param) == 2 ? "_n68" : "_n100";
                           return name;
                         });

TEST_P(QpCases, DegenerateVertexDoesNotCycle) {
  // Twelve rows through the optimum (0, 0, 0), three of them repeated, one equality duplicating
  // a row: many active constraints, linearly dependent, with zero multipliers.
  DenseQp qp = DenseQp::zeros(3, 1, 12);
  qp.H.setIdentity();
  qp.g << -1, -1, 0;  // target (1, 1, 0)
  const double rows[9][3] = {{1, 0, 0}, {0, 1, 0},  {1, 1, 0}, {1, 2, 0}, {2, 1, 0},
                             {1, 1, 1}, {1, 1, -1}, {3, 1, 0}, {1, 3, 0}};
  for (int i = 0; i < 12; ++i) {
    const auto& a = rows[i % 9];
    qp.A.row(i) << a[0], a[1], a[2];
    qp.ub_A[i] = 0.0;
  }
  qp.A_eq << 0, 0, 1;  // x₂ = 0: also implied by rows 5 and 6 at the optimum
  qp.b_eq << 0;
  const auto& r = solve(qp);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  EXPECT_TRUE(nearAbs(r.x, Vector3d::Zero(), GetParam() == "ipopt" ? 1e-6 : 1e-12));
  expectKkt(r, 1e-8);
  if (GetParam() == "active-set") {
    EXPECT_LT(r.iterations, 30);
  }
}

TEST_P(QpCases, UpdateThenResolve) {
  // Solve, then move the target and a bound; the warm re-solve finds the new known optimum.
  DenseQp qp = DenseQp::zeros(2, 0, 1);
  qp.H.setIdentity();
  qp.A << 1, 1;
  qp.ub_A << 1;
  qp.g << -2, -2;
  const auto& first = solve(qp, WarmStart::kFromPrevious);
  ASSERT_EQ(first.status, QpStatus::kSolved);
  EXPECT_TRUE(nearAbs(first.x, Vector2d(0.5, 0.5), tol()));
  qp.g << -2, 0;  // target (2, 0): x₀ + x₁ ≤ 1 still active → x = (1.5, −0.5)...
  qp.lb << -kQpInfinity, 0;  // ...but x₁ ≥ 0 now → x = (1, 0)
  const auto& second = solve(qp, WarmStart::kFromPrevious);
  ASSERT_EQ(second.status, QpStatus::kSolved) << second.messageView();
  EXPECT_TRUE(nearAbs(second.x, Vector2d(1, 0), tol()));
  expectKkt(second, 1e-8);
}

TEST_P(QpCases, FixedVariablesAreHeldExactly) {
  // x₂ fixed at 2 (lb = ub): x = (½, ½, 2) under x₀ + x₁ = 1, its multiplier closes
  // stationarity: H x + g + y = 0 in component 2 → y₂ = −2.
  DenseQp qp = DenseQp::zeros(3, 1, 0);
  qp.H.setIdentity();
  qp.A_eq << 1, 1, 0;
  qp.b_eq << 1;
  qp.lb[2] = qp.ub[2] = 2.0;
  const auto& r = solve(qp);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  EXPECT_DOUBLE_EQ(r.x[2], 2.0);
  EXPECT_TRUE(nearAbs(r.x.head(2), Vector2d(0.5, 0.5), tol()));
  EXPECT_NEAR(r.y_bounds[2], -2.0, 10 * tol());
  expectKkt(r, 1e-8);
}

TEST_P(QpCases, NanInputIsRejectedWithTheCulpritNamed) {
  DenseQp qp = DenseQp::zeros(2, 0, 0);
  qp.H.setIdentity();
  qp.g[1] = std::numeric_limits<double>::quiet_NaN();
  const auto& r = solve(qp);
  EXPECT_EQ(r.status, QpStatus::kInvalidInput);
  EXPECT_NE(r.messageView().find("g[1]"), std::string_view::npos) << r.messageView();
}

TEST_P(QpCases, EmptyBoundsAreRejected) {
  DenseQp qp = DenseQp::zeros(2, 0, 0);
  qp.H.setIdentity();
  qp.lb[0] = 1.0;
  qp.ub[0] = 0.0;
  const auto& r = solve(qp);
  EXPECT_EQ(r.status, QpStatus::kInvalidInput);
  EXPECT_NE(r.messageView().find("x[0]"), std::string_view::npos) << r.messageView();
}

INSTANTIATE_TEST_SUITE_P(
    Backends, QpCases, ::testing::Values("active-set", "ipopt"), [](const auto& info) {
      return info.param == "ipopt" ? std::string("Ipopt") : std::string("ActiveSet");
    });

TEST(ActiveSet, EveryVariableFixed) {
  // Nothing left to optimise: x is the fixed point, feasibility is checked, multipliers close
  // stationarity.
  DenseQp qp = DenseQp::zeros(2, 1, 1);
  qp.H.setIdentity();
  qp.A_eq << 1, 1;
  qp.b_eq << 3;
  qp.A << 1, -1;
  qp.ub_A << 0;
  qp.lb << 1, 2;
  qp.ub << 1, 2;
  ActiveSetSolver solver;
  solver.setup(QpStructure::dense(2, 1, 1), QpSettings{});
  const auto& r = solver.solve(qp, WarmStart::kNone);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  EXPECT_TRUE(nearAbs(r.x, Vector2d(1, 2), 0.0));
  EXPECT_TRUE(nearAbs(r.y_bounds, Vector2d(-1, -2), 1e-15));
  qp.b_eq << 4;  // 1 + 2 ≠ 4
  EXPECT_EQ(solver.solve(qp, WarmStart::kNone).status, QpStatus::kInfeasible);
  qp.b_eq << 3;
  qp.ub_A << -2;  // 1 − 2 = −1 > −2
  EXPECT_EQ(solver.solve(qp, WarmStart::kNone).status, QpStatus::kInfeasible);
}

TEST(ActiveSet, HonoursTheIterationCap) {
  ControllerQpSequence seq({2, false, 0.01, 3});
  ActiveSetSolver solver;
  QpSettings settings;
  settings.max_iterations = 3;
  solver.setup(seq.structure(), settings);
  const auto& r = solver.solve(seq.qp(), WarmStart::kNone);
  EXPECT_EQ(r.status, QpStatus::kMaxIterations);
  EXPECT_LE(r.iterations, 3);
}

TEST(ActiveSet, HonoursTheTimeLimit) {
  ControllerQpSequence seq({4, false, 0.01, 3});
  ActiveSetSolver solver;
  QpSettings settings;
  settings.time_limit_us = 1e-3;  // expires before the first active-set change
  solver.setup(seq.structure(), settings);
  EXPECT_EQ(solver.solve(seq.qp(), WarmStart::kNone).status, QpStatus::kTimeLimit);
}

TEST(ActiveSet, SingularHessianIsANumericalErrorNotACrash) {
  DenseQp qp = DenseQp::zeros(2, 0, 0);  // H = 0: an LP over a box
  qp.g << 1, -1;
  qp.lb.setZero();
  qp.ub.setOnes();
  ActiveSetSolver solver;
  solver.setup(QpStructure::dense(2, 0, 0), QpSettings{});
  const auto& r = solver.solve(qp, WarmStart::kNone);
  EXPECT_EQ(r.status, QpStatus::kNumericalError);
  EXPECT_NE(r.messageView().find("positive definite"), std::string_view::npos);
}

TEST(Fallback, SecondaryAnswersWhenThePrimaryFails) {
  DenseQp qp = DenseQp::zeros(2, 0, 0);  // singular H: the active-set solver gives up
  qp.g << 1, -1;
  qp.lb.setZero();
  qp.ub.setOnes();
  auto solver = makeQpSolver("auto");
  solver->setup(QpStructure::dense(2, 0, 0), QpSettings{});
  const auto& r = solver->solve(qp, WarmStart::kNone);
  ASSERT_EQ(r.status, QpStatus::kSolved) << r.messageView();
  EXPECT_EQ(r.backend, QpBackend::kIpopt);
  EXPECT_TRUE(r.used_fallback);
  EXPECT_EQ(r.primary_status, QpStatus::kNumericalError);
  EXPECT_TRUE(nearAbs(r.x, Vector2d(0, 1), 1e-6));
}

TEST(Fallback, PrimaryAnswersWhenItCan) {
  DenseQp qp = DenseQp::zeros(2, 0, 0);
  qp.H.setIdentity();
  qp.g << -1, -1;
  auto solver = makeQpSolver("auto");
  solver->setup(QpStructure::dense(2, 0, 0), QpSettings{});
  const auto& r = solver->solve(qp, WarmStart::kNone);
  EXPECT_EQ(r.backend, QpBackend::kActiveSet);
  EXPECT_FALSE(r.used_fallback);
}

TEST(Fallback, EitherWayRound) {
  DenseQp qp = DenseQp::zeros(1, 0, 0);
  qp.H << 2;
  qp.g << -2;
  FallbackSolver solver(std::make_unique<IpoptSolver>(), std::make_unique<ActiveSetSolver>());
  solver.setup(QpStructure::dense(1, 0, 0), QpSettings{});
  const auto& r = solver.solve(qp, WarmStart::kNone);
  EXPECT_EQ(r.backend, QpBackend::kIpopt);
  EXPECT_NEAR(r.x[0], 1.0, 1e-8);
}

TEST(Fallback, BothFailingSaysSo) {
  DenseQp qp = DenseQp::zeros(2, 0, 1);
  qp.H.setIdentity();
  qp.A << 1, 1;
  qp.ub_A << 0;
  qp.lb << 1, 0;
  auto solver = makeQpSolver("auto");
  solver->setup(QpStructure::dense(2, 0, 1), QpSettings{});
  const auto& r = solver->solve(qp, WarmStart::kNone);
  EXPECT_EQ(r.status, QpStatus::kInfeasible);
  EXPECT_EQ(r.backend, QpBackend::kNone);
  EXPECT_TRUE(r.used_fallback);
  EXPECT_EQ(r.primary_status, QpStatus::kInfeasible);
}

TEST(MakeQpSolver, UnknownNameIsAnInputError) { EXPECT_THROW(makeQpSolver("osqp"), InputError); }

}  // namespace
}  // namespace mcid::test
