#pragma once
// The QP every solver consumes, in dense form:
//   min ½ xᵀHx + gᵀx  s.t.  A_eq x = b_eq,  lb_A ≤ A x ≤ ub_A,  lb ≤ x ≤ ub.
// An infinite bound (±infinity) means "no bound". Sizes are fixed by the solver's setup().

#include <limits>
#include <string>

#include <Eigen/Core>

namespace mcid {

inline constexpr double kQpInfinity = std::numeric_limits<double>::infinity();

struct DenseQp {
  Eigen::MatrixXd H;     ///< n × n, symmetric positive (semi-)definite
  Eigen::VectorXd g;     ///< n
  Eigen::MatrixXd A_eq;  ///< m_eq × n
  Eigen::VectorXd b_eq;  ///< m_eq
  Eigen::MatrixXd A;     ///< m_in × n
  Eigen::VectorXd lb_A;  ///< m_in, −∞ allowed
  Eigen::VectorXd ub_A;  ///< m_in, +∞ allowed
  Eigen::VectorXd lb;    ///< n, −∞ allowed
  Eigen::VectorXd ub;    ///< n, +∞ allowed

  /// A QP of these sizes with zero data and no bounds.
  static DenseQp zeros(Eigen::Index n, Eigen::Index m_eq, Eigen::Index m_in);

  Eigen::Index numVariables() const { return H.rows(); }
  Eigen::Index numEqualities() const { return A_eq.rows(); }
  Eigen::Index numInequalities() const { return A.rows(); }

  /// ½ xᵀHx + gᵀx.
  double objective(const Eigen::Ref<const Eigen::VectorXd>& x) const;
};

/// Full check of a QP given by a user (e.g. a file): consistent sizes, finite values (bounds may
/// be infinite), H symmetric and positive semidefinite, lb ≤ ub, lb_A ≤ ub_A. Throws
/// mcid::InputError with a one-line message that starts with `what` and names the culprit.
void validateDenseQp(const DenseQp& qp, const std::string& what = "QP");

}  // namespace mcid
