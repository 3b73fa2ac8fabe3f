// The LP interface on both backends (GLPK, mcid's dense simplex): known solutions, infeasible and
// unbounded problems, warm starts, bound updates, bad input; random 2-D LPs against brute-force
// vertex enumeration. The dense simplex is then held against GLPK as the oracle on seeded random
// LP classes it was not designed for (general bounds, equalities, free columns, degenerate and
// duplicated rows, infeasible and unbounded LPs), cold and warm, and its solves allocate nothing.
#include <cmath>
#include <memory>
#include <string>

#include "alloc_counter.hpp"
#include "eigen_compare.hpp"
#include "seeded_rng.hpp"
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/optimization/dense_simplex_lp_solver.hpp"
#include "mcid/optimization/glpk_lp_solver.hpp"

namespace mcid::test {
namespace {

// max x + y  s.t.  x + 2y ≤ 4,  3x + y ≤ 6,  x, y ≥ 0   → (1.6, 1.2), value 2.8.
LpProblem textbook() {
  LpProblem p;
  p.A.resize(2, 2);
  p.A << 1, 2, 3, 1;
  p.row_lower = Eigen::Vector2d::Constant(-kLpInfinity);
  p.row_upper = Eigen::Vector2d(4, 6);
  p.col_lower = Eigen::Vector2d::Zero();
  p.col_upper = Eigen::Vector2d::Constant(kLpInfinity);
  p.objective = Eigen::Vector2d(1, 1);
  p.sense = LpSense::kMaximize;
  return p;
}

class LpBackends : public ::testing::TestWithParam<LpBackend> {
 protected:
  std::unique_ptr<LpSolver> make() const { return makeLpSolver(GetParam()); }
};

}  // namespace

TEST_P(LpBackends, SolvesTheTextbookLp) {
  const auto solver = make();
  LpSolver& lp = *solver;
  lp.setup(textbook());
  const LpResult& r = lp.solve();
  ASSERT_EQ(r.status, LpStatus::kOptimal);
  EXPECT_TRUE(nearAbs(r.x, Eigen::Vector2d(1.6, 1.2), 1e-12));
  EXPECT_NEAR(r.objective_value, 2.8, 1e-12);
  // New objective, warm-started: min x − y → (0, 2).
  lp.setObjective(Eigen::Vector2d(1, -1), LpSense::kMinimize);
  EXPECT_EQ(lp.solve().status, LpStatus::kOptimal);
  EXPECT_TRUE(nearAbs(lp.solve().x, Eigen::Vector2d(0, 2), 1e-12));
  // Fix x = 1 by its bounds: max x + y → y = 1.5.
  lp.setObjective(Eigen::Vector2d(1, 1), LpSense::kMaximize);
  lp.setColumnBounds(0, 1.0, 1.0);
  EXPECT_TRUE(nearAbs(lp.solve().x, Eigen::Vector2d(1, 1.5), 1e-12));
  lp.setRowBounds(0, -kLpInfinity, 2.0);  // x + 2y ≤ 2
  EXPECT_TRUE(nearAbs(lp.solve().x, Eigen::Vector2d(1, 0.5), 1e-12));
}

TEST_P(LpBackends, ReportsInfeasibleAndUnbounded) {
  LpProblem p = textbook();
  p.row_lower[0] = 5.0;  // x + 2y ≥ 5 with 3x + y ≤ 6 and x + 2y ≤ 4: empty
  p.row_upper[0] = kLpInfinity;
  p.row_lower[1] = -kLpInfinity;
  p.A.row(0) << 1, 2;
  p.A.conservativeResize(3, 2);
  p.A.row(2) << 1, 2;
  p.row_lower.conservativeResize(3);
  p.row_upper.conservativeResize(3);
  p.row_lower[2] = -kLpInfinity;
  p.row_upper[2] = 4.0;
  const auto lp = make();
  lp->setup(p);
  EXPECT_EQ(lp->solve().status, LpStatus::kInfeasible);
  LpProblem q = textbook();
  q.A << -1, 2, -3, 1;  // nothing bounds x from above any more
  const auto lp2 = make();
  lp2->setup(q);
  EXPECT_EQ(lp2->solve().status, LpStatus::kUnbounded);
}

TEST_P(LpBackends, BadInputIsRejected) {
  const auto solver = make();
  LpSolver& lp = *solver;
  EXPECT_EQ(lp.solve().status, LpStatus::kNotSetUp);
  LpProblem p = textbook();
  p.objective.resize(3);
  EXPECT_THROW(lp.setup(p), InputError);
  p = textbook();
  p.A(0, 0) = std::nan("");
  EXPECT_THROW(lp.setup(p), InputError);
  p = textbook();
  p.col_lower[1] = 2.0;
  p.col_upper[1] = 1.0;
  try {
    lp.setup(p);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("LP column 1: expected lower <= upper, got [2, 1]"),
              std::string::npos)
        << e.what();
  }
  lp.setup(textbook());
  EXPECT_THROW(lp.setColumnBounds(5, 0, 1), InputError);
  EXPECT_THROW(lp.setObjective(Eigen::Vector3d(1, 1, 1), LpSense::kMinimize), InputError);
}

// Oracle: the optimum of a bounded 2-D LP is at a vertex, the intersection of two active
// constraint lines; enumerate them all.
TEST_P(LpBackends, RandomLpsMatchVertexEnumeration) {
  SeededRng rng(5);
  const auto solver = make();
  LpSolver& warm = *solver;
  for (int trial = 0; trial < 60; ++trial) {
    const int m = 6;
    LpProblem p;
    p.A = rng.uniformMatrix(m, 2);
    p.row_lower = Eigen::VectorXd::Constant(m, -kLpInfinity);
    p.row_upper = rng.uniformVector(m, 0.1, 1.0);  // the origin is feasible
    p.col_lower = Eigen::Vector2d::Constant(-10);
    p.col_upper = Eigen::Vector2d::Constant(10);
    p.objective = rng.uniformVector(2);
    p.sense = LpSense::kMaximize;
    // All constraints as a·x ≤ b, the box included.
    Eigen::MatrixXd G(m + 4, 2);
    Eigen::VectorXd h(m + 4);
    G << p.A, Eigen::Matrix2d::Identity(), -Eigen::Matrix2d::Identity();
    h << p.row_upper, Eigen::Vector4d::Constant(10);
    double best = -1e300;
    for (int i = 0; i < G.rows(); ++i)
      for (int j = i + 1; j < G.rows(); ++j) {
        Eigen::Matrix2d M;
        M << G.row(i), G.row(j);
        if (std::abs(M.determinant()) < 1e-12) continue;
        const Eigen::Vector2d x = M.partialPivLu().solve(Eigen::Vector2d(h[i], h[j]));
        if (((G * x - h).array() <= 1e-9).all()) best = std::max(best, p.objective.dot(x));
      }
    warm.setup(p);
    const LpResult& r = warm.solve();
    ASSERT_EQ(r.status, LpStatus::kOptimal) << trial;
    EXPECT_NEAR(r.objective_value, best, 1e-9) << trial;
    EXPECT_LE((G * r.x - h).maxCoeff(), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Backends,
                         LpBackends,
                         ::testing::Values(LpBackend::kGlpk, LpBackend::kDenseSimplex),
                         [](const auto& info) {
                           return info.param == LpBackend::kGlpk ? std::string("glpk")
                                                                 : std::string("dense_simplex");
                         });

namespace {

enum class LpClass { feasible, degenerate, infeasible, unbounded };

int uniformInt(SeededRng& rng, int lo, int hi) {  // in [lo, hi]
  return std::min(hi, lo + static_cast<int>(rng.uniform(0.0, hi - lo + 1.0)));
}

// A random LP of the given class around a point x0 that satisfies its rows and columns (before
// the infeasible class adds a contradiction). Rows are scaled by 10^±2 to exercise scaling.
LpProblem randomLp(SeededRng& rng, LpClass kind) {
  const int n = uniformInt(rng, 1, 18);
  int m = uniformInt(rng, 0, 24);
  if (kind == LpClass::degenerate) m = n + uniformInt(rng, 2, 10);
  const Eigen::VectorXd x0 = rng.uniformVector(n);
  LpProblem p;
  p.A = rng.uniformMatrix(m, n);
  for (int i = 0; i < m; ++i) p.A.row(i) *= std::pow(10.0, rng.uniform(-2.0, 2.0));
  if (kind == LpClass::degenerate) {
    // Duplicated (rescaled) rows and a zero row.
    for (int i = 1; i < m; i += 3) p.A.row(i) = rng.uniform(0.5, 2.0) * p.A.row(i - 1);
    p.A.row(m - 1).setZero();
  }
  const int unseen = uniformInt(rng, 0, n - 1);
  if (kind == LpClass::unbounded) p.A.col(unseen).setZero();
  p.row_lower.resize(m);
  p.row_upper.resize(m);
  const Eigen::VectorXd ax0 = p.A * x0;
  for (int i = 0; i < m; ++i) {
    const double s = p.A.row(i).cwiseAbs().maxCoeff() + 1e-3;
    const double lo = ax0[i] - s * rng.uniform(0.0, 1.0), hi = ax0[i] + s * rng.uniform(0.0, 1.0);
    switch (kind == LpClass::degenerate ? uniformInt(rng, 5, 6) : uniformInt(rng, 0, 4)) {
      case 0:
        p.row_lower[i] = lo, p.row_upper[i] = hi;
        break;
      case 1:
        p.row_lower[i] = -kLpInfinity, p.row_upper[i] = hi;
        break;
      case 2:
        p.row_lower[i] = lo, p.row_upper[i] = kLpInfinity;
        break;
      case 3:
        p.row_lower[i] = p.row_upper[i] = ax0[i];
        break;
      case 4:
        p.row_lower[i] = -kLpInfinity, p.row_upper[i] = kLpInfinity;
        break;
      case 5:  // active at x0 from below
        p.row_lower[i] = -kLpInfinity, p.row_upper[i] = ax0[i];
        break;
      default:  // active at x0 from above
        p.row_lower[i] = ax0[i], p.row_upper[i] = kLpInfinity;
        break;
    }
  }
  p.col_lower.resize(n);
  p.col_upper.resize(n);
  for (int j = 0; j < n; ++j) {
    const double lo = x0[j] - rng.uniform(0.0, 2.0), hi = x0[j] + rng.uniform(0.0, 2.0);
    switch (uniformInt(rng, 0, kind == LpClass::unbounded ? 3 : 9)) {
      case 0:
        p.col_lower[j] = -kLpInfinity, p.col_upper[j] = kLpInfinity;  // free
        break;
      case 1:
        p.col_lower[j] = lo, p.col_upper[j] = kLpInfinity;
        break;
      case 2:
        p.col_lower[j] = -kLpInfinity, p.col_upper[j] = hi;
        break;
      case 3:
        p.col_lower[j] = p.col_upper[j] = x0[j];  // fixed
        break;
      case 4:  // active at x0
        p.col_lower[j] = x0[j], p.col_upper[j] = hi;
        break;
      default:
        p.col_lower[j] = lo, p.col_upper[j] = hi;
        break;
    }
  }
  p.objective = rng.uniformVector(n);
  p.sense = rng.uniform() < 0.0 ? LpSense::kMinimize : LpSense::kMaximize;
  if (kind == LpClass::unbounded) {
    // A free column that no row sees, priced: the objective runs away along it.
    const int j = unseen;
    p.col_lower[j] = -kLpInfinity;
    p.col_upper[j] = kLpInfinity;
    p.objective[j] = rng.uniform() < 0.0 ? -1.0 : 1.0;
  }
  if (kind == LpClass::infeasible) {
    // Two rows that contradict each other: a·x ≤ β and a·x ≥ β + δ (or a·x = β, 2a·x = 2β + δ).
    const Eigen::RowVectorXd a = rng.uniformMatrix(1, n);
    const double beta = a.dot(x0) + rng.uniform(), delta = rng.uniform(1e-3, 1.0);
    p.A.conservativeResize(m + 2, n);
    p.row_lower.conservativeResize(m + 2);
    p.row_upper.conservativeResize(m + 2);
    if (rng.uniform() < 0.0) {
      p.A.row(m) = a, p.row_lower[m] = -kLpInfinity, p.row_upper[m] = beta;
      p.A.row(m + 1) = a, p.row_lower[m + 1] = beta + delta, p.row_upper[m + 1] = kLpInfinity;
    } else {
      p.A.row(m) = a, p.row_lower[m] = p.row_upper[m] = beta;
      p.A.row(m + 1) = 2 * a, p.row_lower[m + 1] = p.row_upper[m + 1] = 2 * beta + delta;
    }
  }
  return p;
}

// How far x lies outside the LP's rows and columns (rows in units of their max-norm).
double violation(const LpProblem& p, const Eigen::VectorXd& x) {
  double v = 0.0;
  const Eigen::VectorXd ax = p.A * x;
  for (Eigen::Index i = 0; i < p.A.rows(); ++i) {
    const double s = std::max(1.0, p.A.row(i).cwiseAbs().maxCoeff());
    v = std::max({v, (ax[i] - p.row_upper[i]) / s, (p.row_lower[i] - ax[i]) / s});
  }
  for (Eigen::Index j = 0; j < x.size(); ++j)
    v = std::max({v, x[j] - p.col_upper[j], p.col_lower[j] - x[j]});
  return v;
}

// The dense simplex's answer against GLPK's on the same (possibly modified) LP `p`.
void expectAgreement(const LpResult& dense,
                     const LpResult& glpk,
                     const LpProblem& p,
                     const std::string& what) {
  ASSERT_EQ(toString(dense.status), toString(glpk.status)) << what;
  if (glpk.status != LpStatus::kOptimal) return;
  EXPECT_NEAR(dense.objective_value, glpk.objective_value,
              1e-8 * (1.0 + std::abs(glpk.objective_value)))
      << what;
  EXPECT_NEAR(dense.objective_value, p.objective.dot(dense.x), 1e-12) << what;
  EXPECT_LE(violation(p, dense.x), 1e-9) << what;
}

}  // namespace

// Oracle: GLPK, on four seeded classes, each LP solved cold and then warm along a sequence of new
// objectives, column-bound and row-bound changes (which may make it infeasible and feasible
// again), as the feasible-region code and isStaticallyFeasible use it.
TEST(DenseSimplexLpSolver, AgreesWithGlpkOnRandomLpClasses) {
  SeededRng rng(20261217);
  int counts[4][3] = {};  // class × {optimal, infeasible, unbounded}
  for (LpClass kind :
       {LpClass::feasible, LpClass::degenerate, LpClass::infeasible, LpClass::unbounded}) {
    for (int trial = 0; trial < 150; ++trial) {
      LpProblem p = randomLp(rng, kind);
      const std::string what = "class " + std::to_string(static_cast<int>(kind)) + " trial " +
                               std::to_string(trial) + " (" + std::to_string(p.A.rows()) + "x" +
                               std::to_string(p.A.cols()) + ")";
      DenseSimplexLpSolver dense;
      GlpkLpSolver glpk;
      dense.setup(p);
      glpk.setup(p);
      const LpResult& rd = dense.solve();
      const LpResult& rg = glpk.solve();
      expectAgreement(rd, rg, p, what + " cold");
      const int bucket = rg.status == LpStatus::kOptimal      ? 0
                         : rg.status == LpStatus::kInfeasible ? 1
                                                              : 2;
      ++counts[static_cast<int>(kind)][bucket];
      for (int k = 0; k < 6; ++k) {
        const int n = static_cast<int>(p.A.cols()), m = static_cast<int>(p.A.rows());
        const std::string step = what + " warm step " + std::to_string(k);
        if (k % 3 == 0 || m == 0) {
          p.objective = rng.uniformVector(n);
          p.sense = k % 2 == 0 ? LpSense::kMaximize : LpSense::kMinimize;
          dense.setObjective(p.objective, p.sense);
          glpk.setObjective(p.objective, p.sense);
        } else if (k % 3 == 1) {
          const int j = uniformInt(rng, 0, n - 1);
          const double a = rng.uniform(-1.5, 1.0), b = a + rng.uniform(0.0, 1.0);
          p.col_lower[j] = a;
          p.col_upper[j] = k == 4 ? a : b;  // sometimes fixed
          dense.setColumnBounds(j, p.col_lower[j], p.col_upper[j]);
          glpk.setColumnBounds(j, p.col_lower[j], p.col_upper[j]);
        } else {
          const int i = uniformInt(rng, 0, m - 1);
          const double s = p.A.row(i).cwiseAbs().maxCoeff();
          p.row_lower[i] = rng.uniform() < 0.0 ? -kLpInfinity : s * rng.uniform(-2.0, 0.0);
          p.row_upper[i] = s * rng.uniform(0.0, 2.0);
          dense.setRowBounds(i, p.row_lower[i], p.row_upper[i]);
          glpk.setRowBounds(i, p.row_lower[i], p.row_upper[i]);
        }
        expectAgreement(dense.solve(), glpk.solve(), p, step);
      }
    }
  }
  // Each class produced what it was made for (random bounds leave a few of the first two
  // unbounded).
  EXPECT_GT(counts[0][0], 100);
  EXPECT_GT(counts[1][0], 100);
  EXPECT_EQ(counts[2][1], 150);
  EXPECT_EQ(counts[3][2], 150);
}

// A long warm sequence on one LP (reinversions included): every answer matches GLPK's.
TEST(DenseSimplexLpSolver, LongWarmSequencesMatchGlpk) {
  SeededRng rng(7);
  LpProblem p;
  do {
    p = randomLp(rng, LpClass::feasible);
  } while (p.A.rows() < 15 || p.A.cols() < 12);
  for (Eigen::Index j = 0; j < p.A.cols(); ++j) {  // bounded, so every direction is optimal
    if (!std::isfinite(p.col_lower[j])) p.col_lower[j] = -3.0;
    if (!std::isfinite(p.col_upper[j])) p.col_upper[j] = 3.0;
  }
  DenseSimplexLpSolver dense;
  GlpkLpSolver glpk;
  dense.setup(p);
  glpk.setup(p);
  int pivots = 0;
  for (int k = 0; k < 300; ++k) {
    p.objective = rng.uniformVector(p.A.cols());
    dense.setObjective(p.objective, LpSense::kMaximize);
    glpk.setObjective(p.objective, LpSense::kMaximize);
    const LpResult& rd = dense.solve();
    pivots += rd.iterations;
    ASSERT_EQ(rd.status, LpStatus::kOptimal) << k;
    expectAgreement(rd, glpk.solve(), p, "step " + std::to_string(k));
  }
  EXPECT_GT(pivots, 300);  // enough pivots to pass several tableau rebuilds
}

// After setup, warm solves (new objectives, bound changes, an infeasible answer) allocate nothing.
TEST(DenseSimplexLpSolver, SolvesAllocateNothing) {
  SeededRng rng(11);
  LpProblem p;
  do {
    p = randomLp(rng, LpClass::feasible);
  } while (p.A.rows() < 15 || p.A.cols() < 12);
  for (Eigen::Index j = 0; j < p.A.cols(); ++j) {
    if (!std::isfinite(p.col_lower[j])) p.col_lower[j] = -3.0;
    if (!std::isfinite(p.col_upper[j])) p.col_upper[j] = 3.0;
  }
  std::vector<Eigen::VectorXd> objectives;
  for (int k = 0; k < 100; ++k) objectives.push_back(rng.uniformVector(p.A.cols()));
  DenseSimplexLpSolver dense;
  dense.setup(p);
  int optimal = 0, pivots = 0;
  AllocationCounter count;
  for (const Eigen::VectorXd& c : objectives) {
    dense.setObjective(c, LpSense::kMinimize);
    const LpResult& r = dense.solve();
    optimal += r.status == LpStatus::kOptimal;
    pivots += r.iterations;
  }
  dense.setColumnBounds(0, 5.0, 6.0);
  dense.setColumnBounds(0, 4.0, 3.0 + 2.0);
  const LpStatus moved = dense.solve().status;
  dense.setRowBounds(0, 1e9, kLpInfinity);
  const LpStatus impossible = dense.solve().status;
  EXPECT_EQ(count.allocations(), 0u);
  EXPECT_EQ(optimal, 100);
  EXPECT_GT(pivots, 100);
  EXPECT_NE(moved, LpStatus::kNumericalError);
  EXPECT_EQ(impossible, LpStatus::kInfeasible);
}

}  // namespace mcid::test
