#include "mcid/optimization/dense_qp.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "mcid/core/errors.hpp"
#include "mcid/optimization/qp_structure.hpp"

namespace mcid {

DenseQp DenseQp::zeros(Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in, Eigen::Index m_ls) {
  DenseQp qp;
  qp.H = Eigen::MatrixXd::Zero(n, n);
  qp.g = Eigen::VectorXd::Zero(n);
  qp.A_eq = Eigen::MatrixXd::Zero(m_eq, n);
  qp.b_eq = Eigen::VectorXd::Zero(m_eq);
  qp.A = Eigen::MatrixXd::Zero(m_in, n);
  qp.lb_A = Eigen::VectorXd::Constant(m_in, -kQpInfinity);
  qp.ub_A = Eigen::VectorXd::Constant(m_in, kQpInfinity);
  qp.lb = Eigen::VectorXd::Constant(n, -kQpInfinity);
  qp.ub = Eigen::VectorXd::Constant(n, kQpInfinity);
  qp.A_ls = Eigen::MatrixXd::Zero(m_ls, n);
  qp.b_ls = Eigen::VectorXd::Zero(m_ls);
  return qp;
}

double DenseQp::objective(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  // Column by column, row by row: no temporaries (this runs inside allocation-free solves).
  double quad = 0.0;
  for (Eigen::Index j = 0; j < H.cols(); ++j) quad += x[j] * H.col(j).dot(x);
  double ls = 0.0;
  for (Eigen::Index i = 0; i < A_ls.rows(); ++i) {
    const double r = A_ls.row(i).dot(x) - b_ls[i];
    ls += r * r;
  }
  return 0.5 * (quad + ls) + g.dot(x);
}

void DenseQp::gradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                       Eigen::Ref<Eigen::VectorXd> out) const {
  out.noalias() = H * x;
  out += g;
  for (Eigen::Index i = 0; i < A_ls.rows(); ++i)
    out += (A_ls.row(i).dot(x) - b_ls[i]) * A_ls.row(i).transpose();
}

Eigen::MatrixXd DenseQp::fullHessian() const {
  Eigen::MatrixXd full = H;
  if (A_ls.rows() > 0) full.noalias() += A_ls.transpose() * A_ls;
  return full;
}

QpStructure QpStructure::dense(Eigen::Index n,
                               Eigen::Index m_eq,
                               Eigen::Index m_in,
                               Eigen::Index m_ls) {
  QpStructure s;
  s.num_variables = n;
  s.num_equalities = m_eq;
  s.num_inequalities = m_in;
  s.num_ls_rows = m_ls;
  s.H_pattern = BoolMatrix::Constant(n, n, true);
  s.A_eq_pattern = BoolMatrix::Constant(m_eq, n, true);
  s.A_pattern = BoolMatrix::Constant(m_in, n, true);
  s.A_ls_pattern = BoolMatrix::Constant(m_ls, n, true);
  return s;
}

QpStructure QpStructure::of(const DenseQp& qp) {
  return dense(qp.numVariables(), qp.numEqualities(), qp.numInequalities(),
               qp.numLeastSquaresRows());
}

namespace {

void checkFinite(const Eigen::MatrixXd& m, const std::string& what, const char* name) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      MCID_THROW_UNLESS(std::isfinite(m(i, j)), InputError, what, ": ", name, "[", i, "][", j,
                        "] is not a finite number (got ", m(i, j), ")");
}

void checkFiniteVector(const Eigen::VectorXd& v, const std::string& what, const char* name) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    MCID_THROW_UNLESS(std::isfinite(v[i]), InputError, what, ": ", name, "[", i,
                      "] is not a finite number (got ", v[i], ")");
}

void checkNotNan(const Eigen::VectorXd& v, const std::string& what, const char* name) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    MCID_THROW_UNLESS(!std::isnan(v[i]), InputError, what, ": ", name, "[", i, "] is NaN");
}

void checkOrdered(const Eigen::VectorXd& lo,
                  const Eigen::VectorXd& hi,
                  const std::string& what,
                  const char* lo_name,
                  const char* hi_name) {
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    MCID_THROW_UNLESS(lo[i] <= hi[i], InputError, what, ": ", lo_name, "[", i, "] > ", hi_name, "[",
                      i, "] (", lo[i], " > ", hi[i], ")");
    MCID_THROW_UNLESS(lo[i] < kQpInfinity && hi[i] > -kQpInfinity, InputError, what, ": ", lo_name,
                      "/", hi_name, "[", i, "] leaves no feasible value (", lo[i], ", ", hi[i],
                      ")");
  }
}

}  // namespace

void validateDenseQp(const DenseQp& qp, const std::string& what) {
  const Eigen::Index n = qp.H.rows();
  MCID_THROW_UNLESS(qp.H.cols() == n, InputError, what, ": H must be square, got ", qp.H.rows(),
                    " x ", qp.H.cols());
  MCID_THROW_UNLESS(n > 0, InputError, what, ": H is empty, expected at least one variable");
  MCID_CHECK_SIZE(what + ": g", qp.g.size(), n);
  MCID_THROW_UNLESS(qp.A_eq.cols() == n || qp.A_eq.rows() == 0, InputError, what,
                    ": A_eq must have ", n, " columns, got ", qp.A_eq.cols());
  MCID_CHECK_SIZE(what + ": b_eq", qp.b_eq.size(), qp.A_eq.rows());
  MCID_THROW_UNLESS(qp.A.cols() == n || qp.A.rows() == 0, InputError, what, ": A must have ", n,
                    " columns, got ", qp.A.cols());
  MCID_CHECK_SIZE(what + ": lb_A", qp.lb_A.size(), qp.A.rows());
  MCID_CHECK_SIZE(what + ": ub_A", qp.ub_A.size(), qp.A.rows());
  MCID_CHECK_SIZE(what + ": lb", qp.lb.size(), n);
  MCID_CHECK_SIZE(what + ": ub", qp.ub.size(), n);
  MCID_THROW_UNLESS(qp.A_ls.cols() == n || qp.A_ls.rows() == 0, InputError, what,
                    ": A_ls must have ", n, " columns, got ", qp.A_ls.cols());
  MCID_CHECK_SIZE(what + ": b_ls", qp.b_ls.size(), qp.A_ls.rows());

  checkFinite(qp.H, what, "H");
  checkFiniteVector(qp.g, what, "g");
  checkFinite(qp.A_eq, what, "A_eq");
  checkFiniteVector(qp.b_eq, what, "b_eq");
  checkFinite(qp.A, what, "A");
  checkFinite(qp.A_ls, what, "A_ls");
  checkFiniteVector(qp.b_ls, what, "b_ls");
  checkNotNan(qp.lb_A, what, "lb_A");
  checkNotNan(qp.ub_A, what, "ub_A");
  checkNotNan(qp.lb, what, "lb");
  checkNotNan(qp.ub, what, "ub");
  checkOrdered(qp.lb_A, qp.ub_A, what, "lb_A", "ub_A");
  checkOrdered(qp.lb, qp.ub, what, "lb", "ub");

  const double scale = std::max(1.0, qp.H.cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 1; i < n; ++i)
      MCID_THROW_UNLESS(std::abs(qp.H(i, j) - qp.H(j, i)) <= 1e-12 * scale, InputError, what,
                        ": H is not symmetric: H[", i, "][", j, "] = ", qp.H(i, j), " but H[", j,
                        "][", i, "] = ", qp.H(j, i));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(qp.H, Eigen::EigenvaluesOnly);
  const double min_eig = eig.eigenvalues().minCoeff();
  MCID_THROW_UNLESS(min_eig >= -1e-10 * scale, InputError, what,
                    ": H is indefinite (smallest eigenvalue ", min_eig,
                    "), expected positive semidefinite");
}

}  // namespace mcid
