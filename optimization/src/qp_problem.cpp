#include "mcid/optimization/qp_problem.hpp"

#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

using Eigen::Index;

namespace {

void checkId(Index id, std::size_t count, const char* kind) {
  MCID_THROW_UNLESS(id >= 0 && id < static_cast<Index>(count), InputError, "QpProblem: ", kind,
                    " id ", id, " out of range [0, ", count, ")");
}

bool contiguous(const std::vector<Index>& c) {
  return c.back() - c.front() + 1 == static_cast<Index>(c.size());
}

// True if every row of A is a single 1 among zeros (a column selection); `selected[r]` is then
// the (task-local) column row r picks. Stops at the first entry that rules it out, so a dense
// task costs a few comparisons.
bool selectsColumns(const Eigen::MatrixXd& A, std::vector<Index>& selected) {
  for (Index r = 0; r < A.rows(); ++r) {
    Index picked = -1;
    for (Index c = 0; c < A.cols(); ++c) {
      const double a = A(r, c);
      if (a == 0.0) continue;
      if (a != 1.0 || picked >= 0) return false;
      picked = c;
    }
    if (picked < 0) return false;
    selected[static_cast<std::size_t>(r)] = picked;
  }
  return true;
}

}  // namespace

QpProblem::QpProblem(QpPattern pattern) : pattern_(std::move(pattern)) {
  for (const auto& b : pattern_.tasks()) {
    const Index k = static_cast<Index>(b.columns.size());
    task_A_.push_back(Eigen::MatrixXd::Zero(b.rows, k));
    task_b_.push_back(Eigen::VectorXd::Zero(b.rows));
    task_w_.push_back(Eigen::VectorXd::Ones(b.rows));
    scratch_WA_.push_back(Eigen::MatrixXd::Zero(b.rows, k));
    scratch_H_.push_back(Eigen::MatrixXd::Zero(k, k));
    scratch_Wb_.push_back(Eigen::VectorXd::Zero(b.rows));
    scratch_selected_.emplace_back(static_cast<std::size_t>(b.rows), Index{0});
  }
  for (const auto& b : pattern_.equalities()) {
    eq_A_.push_back(Eigen::MatrixXd::Zero(b.rows, static_cast<Index>(b.columns.size())));
    eq_b_.push_back(Eigen::VectorXd::Zero(b.rows));
  }
  for (const auto& b : pattern_.inequalities()) {
    in_A_.push_back(Eigen::MatrixXd::Zero(b.rows, static_cast<Index>(b.columns.size())));
    in_lo_.push_back(Eigen::VectorXd::Constant(b.rows, -kQpInfinity));
    in_hi_.push_back(Eigen::VectorXd::Constant(b.rows, kQpInfinity));
  }
  lb_ = Eigen::VectorXd::Constant(pattern_.numVariables(), -kQpInfinity);
  ub_ = Eigen::VectorXd::Constant(pattern_.numVariables(), kQpInfinity);
}

Eigen::Ref<Eigen::MatrixXd> QpProblem::taskMatrix(Index t) {
  checkId(t, task_A_.size(), "task");
  return task_A_[t];
}
Eigen::Ref<Eigen::VectorXd> QpProblem::taskTarget(Index t) {
  checkId(t, task_b_.size(), "task");
  return task_b_[t];
}
Eigen::Ref<Eigen::VectorXd> QpProblem::taskWeights(Index t) {
  checkId(t, task_w_.size(), "task");
  return task_w_[t];
}
void QpProblem::setTaskWeight(Index t, double weight) {
  checkId(t, task_w_.size(), "task");
  task_w_[t].setConstant(weight);
}
Eigen::Ref<Eigen::MatrixXd> QpProblem::equalityMatrix(Index b) {
  checkId(b, eq_A_.size(), "equality block");
  return eq_A_[b];
}
Eigen::Ref<Eigen::VectorXd> QpProblem::equalityTarget(Index b) {
  checkId(b, eq_b_.size(), "equality block");
  return eq_b_[b];
}
Eigen::Ref<Eigen::MatrixXd> QpProblem::inequalityMatrix(Index b) {
  checkId(b, in_A_.size(), "inequality block");
  return in_A_[b];
}
Eigen::Ref<Eigen::VectorXd> QpProblem::inequalityLower(Index b) {
  checkId(b, in_lo_.size(), "inequality block");
  return in_lo_[b];
}
Eigen::Ref<Eigen::VectorXd> QpProblem::inequalityUpper(Index b) {
  checkId(b, in_hi_.size(), "inequality block");
  return in_hi_[b];
}

DenseQp QpProblem::makeDenseQp() const {
  return DenseQp::zeros(pattern_.numVariables(), pattern_.numEqualities(),
                        pattern_.numInequalities(), pattern_.numFactoredRows());
}

void QpProblem::form(DenseQp& qp) {
  const Index n = pattern_.numVariables();
  MCID_CHECK_SIZE("QpProblem::form: H", qp.H.rows(), n);
  qp.H.setZero();
  qp.g.setZero();
  qp.H.diagonal().setConstant(gamma_);
  qp.A_ls.setZero();
  const auto& tasks = pattern_.tasks();
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const auto& cols = tasks[t].columns;
    const Index k = static_cast<Index>(cols.size());
    if (tasks[t].form == TaskForm::kFactored) {
      // The rows W A, W b themselves (DenseQp::A_ls): never multiplied out.
      for (Index r = 0; r < tasks[t].rows; ++r) {
        const double s = std::sqrt(task_w_[t][r]);
        const Index row = tasks[t].first_ls_row + r;
        for (Index c = 0; c < k; ++c) qp.A_ls(row, cols[c]) = s * task_A_[t](r, c);
        qp.b_ls[row] = s * task_b_[t][r];
      }
      continue;
    }
    if (selectsColumns(task_A_[t], scratch_selected_[t])) {
      // ‖W (x_sel − b)‖²: w on the diagonal, −w b in g; no product.
      for (Index r = 0; r < tasks[t].rows; ++r) {
        const Index col = cols[static_cast<std::size_t>(scratch_selected_[t][r])];
        qp.H(col, col) += task_w_[t][r];
        qp.g[col] -= task_w_[t][r] * task_b_[t][r];
      }
      continue;
    }
    // Only the task's nonzero columns [c0, c1) contribute (e.g. one contact's generators of a
    // wrench task declared over all of them): exact zeros are skipped, not multiplied.
    const auto& A = task_A_[t];
    Index c0 = 0, c1 = k;
    while (c0 < k && (A.col(c0).array() == 0.0).all()) ++c0;
    if (c0 == k) continue;  // an all-zero task adds nothing
    while ((A.col(c1 - 1).array() == 0.0).all()) --c1;
    const Index m = c1 - c0;
    auto WA = scratch_WA_[t].middleCols(c0, m);
    auto Ht = scratch_H_[t].topLeftCorner(m, m);
    auto& Wb = scratch_Wb_[t];
    // W A with W = diag(√w): H_t = (WA)ᵀ(WA) (lower triangle only), g_t = −(WA)ᵀ(W b).
    for (Index r = 0; r < tasks[t].rows; ++r) {
      const double s = std::sqrt(task_w_[t][r]);
      WA.row(r) = s * A.row(r).segment(c0, m);
      Wb[r] = s * task_b_[t][r];
    }
    Ht.setZero();
    Ht.selfadjointView<Eigen::Lower>().rankUpdate(WA.transpose());
    // Columns are sorted, so Ht's lower triangle lands in H's lower triangle.
    if (contiguous(cols)) {
      const Index first = cols[static_cast<std::size_t>(c0)];
      qp.H.block(first, first, m, m).triangularView<Eigen::Lower>() += Ht;
      qp.g.segment(first, m).noalias() -= WA.transpose() * Wb;
    } else {
      for (Index b = 0; b < m; ++b) {
        for (Index a = b; a < m; ++a) qp.H(cols[c0 + a], cols[c0 + b]) += Ht(a, b);
        qp.g[cols[c0 + b]] -= WA.col(b).dot(Wb);
      }
    }
  }
  // H's upper triangle from its lower one.
  for (Index j = 1; j < n; ++j)
    for (Index i = 0; i < j; ++i) qp.H(i, j) = qp.H(j, i);
  auto scatterRows = [](const std::vector<QpBlock>& blocks,
                        const std::vector<Eigen::MatrixXd>& vals, Eigen::MatrixXd& A) {
    A.setZero();
    for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
      const auto& cols = blocks[bi].columns;
      for (std::size_t c = 0; c < cols.size(); ++c)
        A.col(cols[c]).segment(blocks[bi].first_row, blocks[bi].rows) =
            vals[bi].col(static_cast<Index>(c));
    }
  };
  scatterRows(pattern_.equalities(), eq_A_, qp.A_eq);
  scatterRows(pattern_.inequalities(), in_A_, qp.A);
  for (std::size_t bi = 0; bi < eq_b_.size(); ++bi)
    qp.b_eq.segment(pattern_.equalities()[bi].first_row, eq_b_[bi].size()) = eq_b_[bi];
  for (std::size_t bi = 0; bi < in_lo_.size(); ++bi) {
    const Index r0 = pattern_.inequalities()[bi].first_row;
    qp.lb_A.segment(r0, in_lo_[bi].size()) = in_lo_[bi];
    qp.ub_A.segment(r0, in_hi_[bi].size()) = in_hi_[bi];
  }
  qp.lb = lb_;
  qp.ub = ub_;
}

double QpProblem::objectiveConstant() const {
  // Factored tasks carry their ½‖W b‖² inside the DenseQp objective already.
  double c = 0.0;
  for (std::size_t t = 0; t < task_b_.size(); ++t)
    if (pattern_.tasks()[t].form == TaskForm::kSummed)
      c += 0.5 * task_w_[t].dot(task_b_[t].cwiseProduct(task_b_[t]));
  return c;
}

}  // namespace mcid
