#pragma once
// Seeded random QPs for the optimization tests.

#include "seeded_rng.hpp"

#include "mcid/optimization/dense_qp.hpp"

namespace mcid::test {

/// Random strictly convex QP: H = BᵀB + μI, m_eq equalities and m_in two-sided rows around a
/// known feasible point, box bounds on every variable (some one-sided, some infinite).
inline DenseQp randomQp(SeededRng& rng, Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in) {
  DenseQp qp = DenseQp::zeros(n, m_eq, m_in);
  const Eigen::MatrixXd B = rng.uniformMatrix(n + 2, n);
  qp.H = B.transpose() * B + 0.1 * Eigen::MatrixXd::Identity(n, n);
  qp.g = 5.0 * rng.uniformVector(n);
  const Eigen::VectorXd x_feasible = 0.5 * rng.uniformVector(n);
  qp.A_eq = rng.uniformMatrix(m_eq, n);
  qp.b_eq = qp.A_eq * x_feasible;
  qp.A = rng.uniformMatrix(m_in, n);
  const Eigen::VectorXd ax = qp.A * x_feasible;
  for (Eigen::Index i = 0; i < m_in; ++i) {
    const double kind = rng.uniform(0.0, 1.0);
    qp.lb_A[i] = kind < 0.2 ? -kQpInfinity : ax[i] - rng.uniform(0.0, 0.5);
    qp.ub_A[i] = kind > 0.8 ? kQpInfinity : ax[i] + rng.uniform(0.0, 0.5);
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const double kind = rng.uniform(0.0, 1.0);
    qp.lb[j] = kind < 0.3 ? -kQpInfinity : x_feasible[j] - rng.uniform(0.0, 0.6);
    qp.ub[j] = kind > 0.7 ? kQpInfinity : x_feasible[j] + rng.uniform(0.0, 0.6);
  }
  return qp;
}

}  // namespace mcid::test
