#pragma once
// What a QP solve returns. Multipliers follow one sign convention for every backend:
//   H x + g + A_eqᵀ y_eq + Aᵀ y_A + y_bounds = 0,
// with y > 0 where an upper bound is active and y < 0 where a lower bound is active.

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "mcid/core/enum_names.hpp"

namespace mcid {

enum class QpStatus {
  kSolved,
  kInfeasible,
  kMaxIterations,
  kTimeLimit,
  kNumericalError,
  kInvalidInput
};
MCID_ENUM_NAMES(QpStatus,
                {QpStatus::kSolved, "solved"},
                {QpStatus::kInfeasible, "infeasible"},
                {QpStatus::kMaxIterations, "max_iterations"},
                {QpStatus::kTimeLimit, "time_limit"},
                {QpStatus::kNumericalError, "numerical_error"},
                {QpStatus::kInvalidInput, "invalid_input"});

/// Which solver produced a result (for the fallback chain: which one answered, or none).
enum class QpBackend { kNone, kActiveSet, kIpopt };
MCID_ENUM_NAMES(QpBackend,
                {QpBackend::kNone, "none"},
                {QpBackend::kActiveSet, "active-set"},
                {QpBackend::kIpopt, "ipopt"});

/// Relative KKT residuals (dimensionless; see kkt.hpp for the exact scaling).
struct KktResiduals {
  double primal = 0.0;           ///< worst constraint violation
  double dual = 0.0;             ///< worst stationarity error or wrong-signed multiplier
  double complementarity = 0.0;  ///< worst multiplier × slack
};

struct QpResult {
  QpStatus status = QpStatus::kInvalidInput;
  QpBackend backend = QpBackend::kNone;         ///< who answered (none when all failed)
  QpStatus primary_status = QpStatus::kSolved;  ///< fallback only: the primary's status
  bool used_fallback = false;                   ///< fallback only: the secondary was called
  bool cold_retry =
      false;             ///< fallback only: the primary's warm solve failed and it was retried cold
  Eigen::VectorXd x;     ///< n
  Eigen::VectorXd y_eq;  ///< m_eq
  Eigen::VectorXd y_A;   ///< m_in
  Eigen::VectorXd y_bounds;  ///< n
  double objective = 0.0;    ///< ½ xᵀHx + gᵀx
  int iterations = 0;
  KktResiduals kkt;
  double solve_us = 0.0;            ///< wall-clock time of solve()
  std::array<char, 160> message{};  ///< why the status is not `solved` (empty otherwise)

  bool solved() const { return status == QpStatus::kSolved; }
  std::string_view messageView() const { return std::string_view(message.data()); }
};

}  // namespace mcid
