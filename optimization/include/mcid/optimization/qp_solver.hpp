#pragma once
// Lifecycle of every QP backend: setup() sizes all workspaces (the only call that allocates for
// the in-house solver), then solve() once per tick, optionally warm-started from the previous
// solution. The returned reference stays valid until the next solve().

#include <memory>
#include <string_view>

#include "mcid/core/enum_names.hpp"
#include "mcid/optimization/dense_qp.hpp"
#include "mcid/optimization/qp_result.hpp"
#include "mcid/optimization/qp_settings.hpp"
#include "mcid/optimization/qp_structure.hpp"

namespace mcid {

enum class WarmStart {
  kNone,          ///< cold: ignore any previous solve
  kFromPrevious,  ///< start from the previous solve's active set / primal-dual point
};
MCID_ENUM_NAMES(WarmStart, {WarmStart::kNone, "none"}, {WarmStart::kFromPrevious, "from_previous"});

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual std::string_view name() const = 0;
  virtual QpBackend backend() const = 0;

  /// Sizes the solver for QPs of this structure. Throws mcid::InputError on bad sizes.
  virtual void setup(const QpStructure& structure, const QpSettings& settings) = 0;

  /// Solves `qp` (sizes must match setup(); data may change freely, the structure may not).
  /// Numerical outcomes are statuses, never exceptions.
  virtual const QpResult& solve(const DenseQp& qp, WarmStart warm) = 0;

  /// Replaces QpSettings::time_limit_us (µs, 0 = none) for the following solves, without
  /// allocating: how a fallback chain hands each backend what is left of its budget.
  virtual void setTimeLimit(double time_limit_us) = 0;
};

/// std::chrono::steady_clock in µs: the clock of every time budget.
double steadyClockUs();

/// "active-set", "ipopt" or "auto" (active-set, Ipopt as fallback). Throws InputError otherwise.
std::unique_ptr<QpSolver> makeQpSolver(std::string_view name);

}  // namespace mcid
