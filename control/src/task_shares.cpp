#include "mcid/control/task_shares.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {
using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using LongVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

/// The active constraints of a solution: rows a_iᵀ x = d_i.
struct ActiveSet {
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> rhs;
  void add(const Eigen::VectorXd& row, double d) {
    rows.push_back(row);
    rhs.push_back(d);
  }
};

ActiveSet activeSet(const DenseQp& qp, const Eigen::VectorXd& x) {
  ActiveSet s;
  for (Eigen::Index i = 0; i < qp.A_eq.rows(); ++i) s.add(qp.A_eq.row(i).transpose(), qp.b_eq[i]);
  const Eigen::VectorXd Ax = qp.A * x;
  for (Eigen::Index i = 0; i < qp.A.rows(); ++i) {
    const double tol = 1e-7 * (1.0 + std::abs(Ax[i]));
    if (std::isfinite(qp.lb_A[i]) && Ax[i] - qp.lb_A[i] < tol)
      s.add(qp.A.row(i).transpose(), qp.lb_A[i]);
    else if (std::isfinite(qp.ub_A[i]) && qp.ub_A[i] - Ax[i] < tol)
      s.add(qp.A.row(i).transpose(), qp.ub_A[i]);
  }
  const Eigen::Index n = x.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double tol = 1e-9 * (1.0 + std::abs(x[i]));
    const bool at_lower = std::isfinite(qp.lb[i]) && x[i] - qp.lb[i] < tol;
    const bool at_upper = !at_lower && std::isfinite(qp.ub[i]) && qp.ub[i] - x[i] < tol;
    if (!at_lower && !at_upper) continue;
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e[i] = 1.0;
    s.add(e, at_lower ? qp.lb[i] : qp.ub[i]);
  }
  return s;
}
}  // namespace

TaskShares::TaskShares(const Model& model,
                       const std::vector<std::string>& joints,
                       std::vector<std::string> task_names)
    : joints_(joints), labels_(std::move(task_names)) {
  task_count_ = static_cast<int>(labels_.size());
  for (const std::string& j : joints_)
    v_index_.push_back(model.joint(model.jointIndex(j, "diagnostics.task_shares")).v_index);
  for (const char* extra : {"constraints", "h", "tau_ref", "residual"}) labels_.push_back(extra);
  values_ = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(joints_.size() * labels_.size()),
                                      std::numeric_limits<double>::quiet_NaN());
}

void TaskShares::invalidate() { values_.setConstant(std::numeric_limits<double>::quiet_NaN()); }

void TaskShares::compute(const DenseQp& qp,
                         const QpResult& result,
                         const std::vector<const TaskBlock*>& blocks,
                         const std::vector<TaskSpace>& spaces,
                         const Eigen::MatrixXd& M,
                         const Eigen::MatrixXd& D,
                         const Eigen::VectorXd& h) {
  invalidate();
  if (!result.solved()) return;
  MCID_THROW_UNLESS(
      static_cast<int>(blocks.size()) == task_count_ && spaces.size() == blocks.size(), InputError,
      "task shares: ", blocks.size(), " task blocks, expected ", task_count_);
  const Eigen::VectorXd& x = result.x;
  const Eigen::Index n = qp.numVariables(), nv = M.rows();
  const ActiveSet active = activeSet(qp, x);
  const auto m = static_cast<Eigen::Index>(active.rows.size());
  LongMatrix K = LongMatrix::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = qp.fullHessian().cast<long double>();
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto row = active.rows[static_cast<std::size_t>(i)].cast<long double>();
    K.block(n + i, 0, 1, n) = row.transpose();
    K.block(0, n + i, n, 1) = row;
  }
  const Eigen::FullPivLU<LongMatrix> lu(K);
  auto solve = [&](const LongVector& top, const LongVector& bottom) {
    LongVector z(n + m);
    z << top, bottom;
    return Eigen::VectorXd(lu.solve(z).head(n).cast<double>());
  };
  std::vector<Eigen::VectorXd> parts;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n);
  for (std::size_t t = 0; t < blocks.size(); ++t) {
    const TaskBlock& b = *blocks[t];
    LongVector top = LongVector::Zero(n);
    const Eigen::Index first = spaces[t] == TaskSpace::kAcceleration ? 0 : nv;
    top.segment(first, b.A.cols()) =
        (b.A.transpose() * b.weights.cwiseProduct(b.b)).cast<long double>();
    parts.push_back(solve(top, LongVector::Zero(m)));
    sum += parts.back();
  }
  LongVector d(m);
  for (Eigen::Index i = 0; i < m; ++i) d[i] = active.rhs[static_cast<std::size_t>(i)];
  parts.push_back(solve(LongVector::Zero(n), d));
  sum += parts.back();
  const double residual = (sum - x).norm();
  const auto width = static_cast<Eigen::Index>(labels_.size());
  for (std::size_t k = 0; k < v_index_.size(); ++k) {
    const int j = v_index_[k];
    Eigen::VectorXd row(n);  // τ_j = row · x + h_j
    row.head(nv) = M.row(j).transpose();
    row.tail(n - nv) = -D.row(j).transpose();
    auto out = values_.segment(static_cast<Eigen::Index>(k) * width, width);
    for (std::size_t p = 0; p < parts.size(); ++p)
      out[static_cast<Eigen::Index>(p)] = row.dot(parts[p]);
    out[width - 3] = h[j];
    out[width - 2] = row.dot(x) + h[j];
    out[width - 1] = residual;
  }
}

}  // namespace mcid
