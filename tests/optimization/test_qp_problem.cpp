// The eq. 14 description: H = Σ AᵀW²A + γI and g = −Σ AᵀW²b formed in place, checked against
// CSparse's own sparse products of the stacked weighted task matrix; symbolic patterns; bad
// blocks and malformed dense QPs named in the error.
#include <functional>
#include <limits>

#include "eigen_compare.hpp"
#include <cs.h>  // CXSparse: declares its own C linkage
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/optimization/dense_qp.hpp"
#include "mcid/optimization/qp_problem.hpp"
#include "mcid/testing/controller_qp_sequence.hpp"

namespace mcid::test {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// W A stacked over all tasks as a CSparse matrix (the independent oracle).
cs_di* stackedWeightedTasks(QpProblem& problem, VectorXd& Wb) {
  const QpPattern& pattern = problem.pattern();
  cs_di* T = cs_di_spalloc(static_cast<int>(pattern.numTaskRows()),
                           static_cast<int>(pattern.numVariables()), 1, 1, 1);
  Wb.resize(pattern.numTaskRows());
  for (std::size_t t = 0; t < pattern.tasks().size(); ++t) {
    const auto& block = pattern.tasks()[t];
    const auto A = problem.taskMatrix(static_cast<Eigen::Index>(t));
    const auto w = problem.taskWeights(static_cast<Eigen::Index>(t));
    const auto b = problem.taskTarget(static_cast<Eigen::Index>(t));
    for (Eigen::Index r = 0; r < block.rows; ++r) {
      Wb[block.first_row + r] = std::sqrt(w[r]) * b[r];
      for (std::size_t c = 0; c < block.columns.size(); ++c)
        cs_di_entry(T, static_cast<int>(block.first_row + r), static_cast<int>(block.columns[c]),
                    std::sqrt(w[r]) * A(r, static_cast<Eigen::Index>(c)));
    }
  }
  cs_di* C = cs_di_compress(T);
  cs_di_spfree(T);
  return C;
}

MatrixXd toDense(const cs_di* A) {
  MatrixXd D = MatrixXd::Zero(A->m, A->n);
  for (int j = 0; j < A->n; ++j)
    for (int k = A->p[j]; k < A->p[j + 1]; ++k) D(A->i[k], j) += A->x[k];
  return D;
}

TEST(QpProblem, FormedHessianAndGradientMatchCSparseProducts) {
  ControllerQpSequence seq({4, false, 0.01, 11});
  QpProblem problem = seq.problem();
  problem.setTaskWeight(3, 0.0);  // a masked-off task
  DenseQp qp = problem.makeDenseQp();
  problem.form(qp);
  VectorXd Wb;
  cs_di* WA = stackedWeightedTasks(problem, Wb);
  cs_di* WAt = cs_di_transpose(WA, 1);
  cs_di* AtA = cs_di_multiply(WAt, WA);
  MatrixXd H_ref = toDense(AtA);
  H_ref.diagonal().array() += problem.regularization();
  VectorXd g_ref = VectorXd::Zero(qp.numVariables());
  cs_di_gaxpy(WAt, Wb.data(), g_ref.data());  // g_ref = (WA)ᵀ W b
  g_ref = -g_ref;
  for (cs_di* m : {WA, WAt, AtA}) cs_di_spfree(m);
  // The factored CoM rows enter as A_ls: H + A_lsᵀA_ls and g − A_lsᵀb_ls are the full products,
  // relative to the largest entry (weights up to 1e10): rounding only.
  ASSERT_EQ(qp.numLeastSquaresRows(), 3);
  EXPECT_TRUE(nearRel(qp.fullHessian(), H_ref, 1e-14));
  const VectorXd g_full = qp.g - qp.A_ls.transpose() * qp.b_ls;
  EXPECT_TRUE(nearRel(g_full, g_ref, 1e-14));
  EXPECT_TRUE(nearAbs(qp.H, qp.H.transpose(), 0.0));
  // H itself holds no 1e10 products: its largest entry is the 1e4-weighted tasks'.
  EXPECT_LT(qp.H.cwiseAbs().maxCoeff(), 1e7);
}

// form()'s shortcuts (issue 15.5) give the oracle's sums: a column-selection task (the
// posture's [0 I], with a repeated column), a task with zero leading and trailing columns (one
// contact's generators in a task over all of them), an all-zero task, a non-contiguous task,
// and a task whose zeros come and go between ticks.
TEST(QpProblem, SelectionAndZeroColumnShortcutsMatchCSparseProducts) {
  QpPattern pattern(9);
  const auto sel = pattern.addTask("selection", 4, QpPattern::range(1, 6));
  const auto banded = pattern.addTask("banded", 3, QpPattern::range(0, 9));
  const auto zero = pattern.addTask("zero", 2, QpPattern::range(3, 4));
  const auto scattered = pattern.addTask("scattered", 2, {0, 2, 5, 8});
  QpProblem problem(pattern);
  problem.setRegularization(1e-6);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(4, 6);
  S(0, 0) = S(1, 2) = S(2, 5) = S(3, 2) = 1.0;  // column 2 selected twice
  problem.taskMatrix(sel) = S;
  problem.taskTarget(sel) << 1.0, -2.0, 3.0, 0.5;
  problem.taskWeights(sel) << 10.0, 20.0, 30.0, 40.0;
  problem.taskMatrix(zero).setZero();
  problem.taskTarget(zero) << 4.0, 5.0;
  problem.taskMatrix(scattered) << 1.0, 0.0, 2.0, -1.0, 0.0, 0.0, 3.0, 1.0;
  problem.taskTarget(scattered) << 0.3, -0.7;
  problem.setTaskWeight(scattered, 1e4);
  DenseQp qp = problem.makeDenseQp();
  for (int tick = 0; tick < 3; ++tick) {
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(3, 9);
    // Nonzero columns [2, 6) at tick 0, [0, 9) at tick 1, {4} at tick 2.
    const int lo[] = {2, 0, 4}, hi[] = {6, 9, 5};
    for (int c = lo[tick]; c < hi[tick]; ++c)
      for (int r = 0; r < 3; ++r) B(r, c) = 0.1 * (r + 1) - 0.05 * c + 0.3 * tick;
    problem.taskMatrix(banded) = B;
    problem.taskTarget(banded) << 1.0, 2.0, -1.0;
    problem.setTaskWeight(banded, 3000.0);
    problem.form(qp);
    VectorXd Wb;
    cs_di* WA = stackedWeightedTasks(problem, Wb);
    cs_di* WAt = cs_di_transpose(WA, 1);
    cs_di* AtA = cs_di_multiply(WAt, WA);
    MatrixXd H_ref = toDense(AtA);
    H_ref.diagonal().array() += problem.regularization();
    VectorXd g_ref = VectorXd::Zero(9);
    cs_di_gaxpy(WAt, Wb.data(), g_ref.data());
    g_ref = -g_ref;
    for (cs_di* m : {WA, WAt, AtA}) cs_di_spfree(m);
    EXPECT_TRUE(nearRel(qp.H, H_ref, 1e-14)) << "tick " << tick << "\n" << qp.H << "\n" << H_ref;
    EXPECT_TRUE(nearRel(qp.g, g_ref, 1e-14)) << "tick " << tick;
    EXPECT_TRUE(nearAbs(qp.H, qp.H.transpose(), 0.0)) << "tick " << tick;
  }
}

TEST(QpProblem, FactoredTasksAreTheirWeightedRowsAndTheObjectiveIsEq14s) {
  // Two tasks on three columns, one of them factored: A_ls = √w A scattered, b_ls = √w b, and
  // qp.objective(x) + objectiveConstant() is ½ Σ_t ‖W_t(A_t x − b_t)‖² + ½γ‖x‖².
  QpPattern pattern(3);
  const auto light = pattern.addTask("light", 2, {0, 1});
  const auto heavy = pattern.addTask("heavy", 1, {0, 2}, TaskForm::kFactored);
  QpProblem problem(pattern);
  problem.taskMatrix(light) << 1, 2, 3, 4;
  problem.taskTarget(light) << 1, -1;
  problem.taskWeights(light) << 10, 20;
  problem.taskMatrix(heavy) << 5, -6;
  problem.taskTarget(heavy) << 7;
  problem.setTaskWeight(heavy, 1e10);
  problem.setRegularization(1e-6);
  DenseQp qp = problem.makeDenseQp();
  problem.form(qp);
  ASSERT_EQ(qp.A_ls.rows(), 1);
  EXPECT_EQ(qp.A_ls(0, 0), 1e5 * 5);
  EXPECT_EQ(qp.A_ls(0, 1), 0.0);
  EXPECT_EQ(qp.A_ls(0, 2), -1e5 * 6);
  EXPECT_EQ(qp.b_ls[0], 1e5 * 7);
  EXPECT_EQ(qp.H(2, 2), 1e-6);  // column 2 is touched by the factored task only
  const Eigen::Vector3d x(0.3, -0.2, 0.5);
  const double r0 = x[0] + 2 * x[1] - 1, r1 = 3 * x[0] + 4 * x[1] + 1, r2 = 5 * x[0] - 6 * x[2] - 7;
  const double eq14 =
      0.5 * (10 * r0 * r0 + 20 * r1 * r1 + 1e10 * r2 * r2) + 0.5e-6 * x.squaredNorm();
  EXPECT_NEAR(qp.objective(x) + problem.objectiveConstant(), eq14, 1e-15 * eq14);
  // The gradient never passes through A_lsᵀA_ls, and matches the formed one.
  Eigen::Vector3d grad;
  qp.gradient(x, grad);
  const Eigen::Vector3d formed = qp.fullHessian() * x + qp.g - qp.A_ls.transpose() * qp.b_ls;
  EXPECT_TRUE(nearRel(grad, formed, 1e-12));
}

TEST(QpProblem, ConstraintRowsAndBoundsAreScatteredByBlock) {
  QpPattern pattern(4);
  pattern.addTask("t", 1, {0, 2});
  const auto e = pattern.addEqualities("eq", 1, {1, 3});
  pattern.addInequalities("in0", 1, {0});
  const auto i1 = pattern.addInequalities("in1", 2, {2, 3});
  QpProblem problem(pattern);
  problem.equalityMatrix(e) << 5, 6;
  problem.equalityTarget(e) << 7;
  problem.inequalityMatrix(i1) << 1, 2, 3, 4;
  problem.inequalityLower(i1) << -1, -2;
  problem.inequalityUpper(i1) << 1, 2;
  problem.lowerBounds()[1] = 0.0;
  DenseQp qp = problem.makeDenseQp();
  problem.form(qp);
  Eigen::RowVector4d eq_row(0, 5, 0, 6);
  EXPECT_TRUE(nearAbs(qp.A_eq.row(0), eq_row, 0.0));
  EXPECT_EQ(qp.b_eq[0], 7.0);
  EXPECT_TRUE(nearAbs(qp.A.row(1), Eigen::RowVector4d(0, 0, 1, 2), 0.0));
  EXPECT_TRUE(nearAbs(qp.A.row(2), Eigen::RowVector4d(0, 0, 3, 4), 0.0));
  EXPECT_EQ(qp.lb_A[2], -2.0);
  EXPECT_EQ(qp.ub_A[1], 1.0);
  EXPECT_EQ(qp.lb_A[0], -kQpInfinity);  // untouched rows stay unbounded
  EXPECT_EQ(qp.lb[1], 0.0);
}

TEST(QpPattern, SymbolicHessianCoversExactlyTheCoupledColumns) {
  QpPattern pattern(5);
  pattern.addTask("a", 2, {0, 1});
  pattern.addTask("b", 1, {3, 4});
  const QpStructure s = pattern.structure();
  EXPECT_TRUE(s.H_pattern(0, 1));
  EXPECT_TRUE(s.H_pattern(4, 3));
  EXPECT_FALSE(s.H_pattern(0, 3));  // α̇-only and ρ-only tasks do not couple
  EXPECT_TRUE(s.H_pattern(2, 2));   // γ keeps the diagonal
  EXPECT_FALSE(s.H_pattern(2, 0));
}

TEST(QpPattern, ControllerShapeHasTheIssueSizes) {
  EXPECT_EQ(ControllerQpSequence({2}).qp().numVariables(), 68);
  EXPECT_EQ(ControllerQpSequence({4}).qp().numVariables(), 100);
  EXPECT_EQ(ControllerQpSequence({4}).qp().numEqualities(), 6);
  EXPECT_EQ(ControllerQpSequence({4}).qp().numInequalities(), 30);
}

void expectInputError(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "expected InputError mentioning '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(QpPattern, BadBlocksAreNamed) {
  QpPattern pattern(3);
  expectInputError([&] { pattern.addTask("posture", 2, {0, 5}); }, "'posture': column 5");
  expectInputError([&] { pattern.addTask("zmp", 2, {2, 1}); }, "'zmp': columns must be sorted");
  expectInputError([&] { pattern.addEqualities("eq", 0, {0}); }, "'eq': expected at least one");
  QpProblem problem(pattern);
  expectInputError([&] { problem.taskMatrix(0); }, "task id 0 out of range");
}

DenseQp goodQp() {
  DenseQp qp = DenseQp::zeros(2, 1, 1);
  qp.H.setIdentity();
  qp.A_eq << 1, 1;
  qp.A << 1, -1;
  return qp;
}

TEST(ValidateDenseQp, AcceptsAGoodQp) { EXPECT_NO_THROW(validateDenseQp(goodQp())); }

TEST(ValidateDenseQp, NamesTheCulprit) {
  expectInputError(
      [] {
        auto q = goodQp();
        q.g.resize(3);
        validateDenseQp(q, "f.json");
      },
      "f.json: g: expected size 2, got 3");
  expectInputError(
      [] {
        auto q = goodQp();
        q.H(0, 1) = 1.0;
        validateDenseQp(q);
      },
      "H is not symmetric");
  expectInputError(
      [] {
        auto q = goodQp();
        q.H(1, 1) = -1.0;
        validateDenseQp(q);
      },
      "H is indefinite");
  expectInputError(
      [] {
        auto q = goodQp();
        q.lb << 1, 0;
        q.ub << 0, 0;
        validateDenseQp(q);
      },
      "lb[0] > ub[0]");
  expectInputError(
      [] {
        auto q = goodQp();
        q.lb_A << 2;
        q.ub_A << 1;
        validateDenseQp(q);
      },
      "lb_A[0] > ub_A[0]");
  expectInputError(
      [] {
        auto q = goodQp();
        q.A(0, 1) = std::numeric_limits<double>::quiet_NaN();
        validateDenseQp(q);
      },
      "A[0][1] is not a finite number");
}

}  // namespace
}  // namespace mcid::test
