#include "mcid/optimization/fallback_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string_view>

#include "mcid/core/errors.hpp"

namespace mcid {

double steadyClockUs() {
  return std::chrono::duration<double, std::micro>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

FallbackSolver::FallbackSolver(std::unique_ptr<QpSolver> primary,
                               std::unique_ptr<QpSolver> secondary,
                               MicrosecondClock clock)
    : primary_(std::move(primary)), secondary_(std::move(secondary)), clock_(std::move(clock)) {
  MCID_THROW_UNLESS(primary_ && secondary_, InputError,
                    "FallbackSolver: both a primary and a secondary solver are required");
  MCID_THROW_UNLESS(static_cast<bool>(clock_), InputError, "FallbackSolver: no clock given");
}

void FallbackSolver::setup(const QpStructure& structure, const QpSettings& settings) {
  primary_->setup(structure, settings);
  secondary_->setup(structure, settings);
  settings_ = settings;
  budget_us_ = settings.time_limit_us;
  secondary_fastest_us_ = 0.0;
  result_.x.setZero(structure.num_variables);
  result_.y_eq.setZero(structure.num_equalities);
  result_.y_A.setZero(structure.num_inequalities);
  result_.y_bounds.setZero(structure.num_variables);
}

namespace {
/// µs: the limit given to a backend when the budget is already spent (any positive value stops
/// it at its first time check).
constexpr double kSpentBudgetUs = 1e-6;
}  // namespace

double FallbackSolver::remaining(double start) const {
  return budget_us_ > 0.0 ? budget_us_ - (clock_() - start) : kQpInfinity;
}

const QpResult& FallbackSolver::finish(double start) {
  result_.solve_us = clock_() - start;
  return result_;
}

const QpResult& FallbackSolver::ranOutOfTime(double start, const char* where) {
  result_.status = QpStatus::kTimeLimit;
  result_.backend = QpBackend::kNone;
  const std::string_view primary = primary_->name(), said = toString(result_.primary_status);
  std::snprintf(result_.message.data(), result_.message.size(),
                "time budget of %g us ran out %s (%.*s said %.*s)", budget_us_, where,
                static_cast<int>(primary.size()), primary.data(), static_cast<int>(said.size()),
                said.data());
  return finish(start);
}

const QpResult& FallbackSolver::solve(const DenseQp& qp, WarmStart warm) {
  const double start = clock_();
  // Each backend gets what is left of the budget; its own cap then bounds it. A budget already
  // spent is passed as the smallest positive limit, not as 0, which a backend reads as "none".
  auto limitFor = [&](QpSolver& s) {
    s.setTimeLimit(budget_us_ > 0.0 ? std::max(remaining(start), kSpentBudgetUs) : 0.0);
  };

  limitFor(*primary_);
  const QpResult& first = primary_->solve(qp, warm);
  if (first.status == QpStatus::kSolved || first.status == QpStatus::kInvalidInput) {
    // Bad input is bad for every backend: no point asking again.
    result_ = first;
    result_.primary_status = first.status;
    result_.used_fallback = false;
    result_.cold_retry = false;
    if (!first.solved()) result_.backend = QpBackend::kNone;
    return finish(start);
  }
  const QpStatus primary_status = first.status;
  result_.primary_status = primary_status;
  result_.used_fallback = false;
  result_.cold_retry = false;
  if (primary_status == QpStatus::kTimeLimit || remaining(start) <= 0.0) {
    result_.x = first.x;
    return ranOutOfTime(start, "in the primary solve");
  }

  // A warm start can mislead the primary (a stale active set, pins that make it infeasible):
  // one cold retry, bounded by the rest of the budget.
  if (warm == WarmStart::kFromPrevious) {
    limitFor(*primary_);
    const QpResult& again = primary_->solve(qp, WarmStart::kNone);
    if (again.solved()) {
      result_ = again;
      result_.primary_status = primary_status;
      result_.used_fallback = false;
      result_.cold_retry = true;
      return finish(start);
    }
    result_.cold_retry = true;
    if (remaining(start) <= 0.0) return ranOutOfTime(start, "in the primary's cold retry");
  }

  // The secondary only when it can answer in what is left: its fastest solve so far (and at
  // least QpSettings::secondary_min_us).
  if (budget_us_ > 0.0 &&
      remaining(start) < std::max(settings_.secondary_min_us, secondary_fastest_us_))
    return ranOutOfTime(start, "before the secondary could start");
  limitFor(*secondary_);
  const double secondary_start = clock_();
  const QpResult& second = secondary_->solve(qp, warm);
  const double secondary_us = clock_() - secondary_start;
  const bool cold_retry = result_.cold_retry;
  result_ = second;
  result_.primary_status = primary_status;
  result_.used_fallback = true;
  result_.cold_retry = cold_retry;
  if (second.solved()) {
    secondary_fastest_us_ =
        secondary_fastest_us_ > 0.0 ? std::min(secondary_fastest_us_, secondary_us) : secondary_us;
    return finish(start);
  }
  if (second.status == QpStatus::kTimeLimit || remaining(start) <= 0.0)
    return ranOutOfTime(start, "in the secondary solve");
  // Both failed: report the primary's verdict (e.g. the active-set certificate of
  // infeasibility) and name both.
  result_.backend = QpBackend::kNone;
  result_.status = primary_status;
  // string_views printed with %.*s: the failure path allocates nothing either.
  const std::string_view p = primary_->name(), ps = toString(primary_status);
  const std::string_view s = secondary_->name(), ss = toString(second.status);
  std::snprintf(result_.message.data(), result_.message.size(),
                "both backends failed: %.*s said %.*s, %.*s said %.*s", static_cast<int>(p.size()),
                p.data(), static_cast<int>(ps.size()), ps.data(), static_cast<int>(s.size()),
                s.data(), static_cast<int>(ss.size()), ss.data());
  return finish(start);
}

}  // namespace mcid
