// The LP interface on GLPK: known solutions, infeasible and unbounded problems, warm starts, bound
// updates, bad input; random 2-D LPs against brute-force vertex enumeration.
#include <cmath>

#include "eigen_compare.hpp"
#include "seeded_rng.hpp"
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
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
  p.sense = LpSense::maximize;
  return p;
}

}  // namespace

TEST(GlpkLpSolver, SolvesTheTextbookLp) {
  GlpkLpSolver lp;
  lp.setup(textbook());
  const LpResult& r = lp.solve();
  ASSERT_EQ(r.status, LpStatus::optimal);
  EXPECT_TRUE(nearAbs(r.x, Eigen::Vector2d(1.6, 1.2), 1e-12));
  EXPECT_NEAR(r.objective_value, 2.8, 1e-12);
  // New objective, warm-started: min x − y → (0, 2).
  lp.setObjective(Eigen::Vector2d(1, -1), LpSense::minimize);
  EXPECT_EQ(lp.solve().status, LpStatus::optimal);
  EXPECT_TRUE(nearAbs(lp.solve().x, Eigen::Vector2d(0, 2), 1e-12));
  // Fix x = 1 by its bounds: max x + y → y = 1.5.
  lp.setObjective(Eigen::Vector2d(1, 1), LpSense::maximize);
  lp.setColumnBounds(0, 1.0, 1.0);
  EXPECT_TRUE(nearAbs(lp.solve().x, Eigen::Vector2d(1, 1.5), 1e-12));
  lp.setRowBounds(0, -kLpInfinity, 2.0);  // x + 2y ≤ 2
  EXPECT_TRUE(nearAbs(lp.solve().x, Eigen::Vector2d(1, 0.5), 1e-12));
}

TEST(GlpkLpSolver, ReportsInfeasibleAndUnbounded) {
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
  GlpkLpSolver lp;
  lp.setup(p);
  EXPECT_EQ(lp.solve().status, LpStatus::infeasible);
  LpProblem q = textbook();
  q.A << -1, 2, -3, 1;  // nothing bounds x from above any more
  GlpkLpSolver lp2;
  lp2.setup(q);
  EXPECT_EQ(lp2.solve().status, LpStatus::unbounded);
}

TEST(GlpkLpSolver, BadInputIsRejected) {
  GlpkLpSolver lp;
  EXPECT_EQ(lp.solve().status, LpStatus::not_set_up);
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
  EXPECT_THROW(lp.setObjective(Eigen::Vector3d(1, 1, 1), LpSense::minimize), InputError);
}

// Oracle: the optimum of a bounded 2-D LP is at a vertex, the intersection of two active
// constraint lines; enumerate them all.
TEST(GlpkLpSolver, RandomLpsMatchVertexEnumeration) {
  SeededRng rng(5);
  GlpkLpSolver warm;
  for (int trial = 0; trial < 60; ++trial) {
    const int m = 6;
    LpProblem p;
    p.A = rng.uniformMatrix(m, 2);
    p.row_lower = Eigen::VectorXd::Constant(m, -kLpInfinity);
    p.row_upper = rng.uniformVector(m, 0.1, 1.0);  // the origin is feasible
    p.col_lower = Eigen::Vector2d::Constant(-10);
    p.col_upper = Eigen::Vector2d::Constant(10);
    p.objective = rng.uniformVector(2);
    p.sense = LpSense::maximize;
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
    ASSERT_EQ(r.status, LpStatus::optimal) << trial;
    EXPECT_NEAR(r.objective_value, best, 1e-9) << trial;
    EXPECT_LE((G * r.x - h).maxCoeff(), 1e-9);
  }
}

}  // namespace mcid::test
