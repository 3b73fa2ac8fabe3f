#include "mcid/bullet_sim/run_evaluator.hpp"

#include <algorithm>
#include <cmath>

namespace mcid {

namespace {
int column(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}
}  // namespace

RunEvaluator::RunEvaluator(const std::vector<std::string>& names) {
  phase_ = column(names, "plan_phase");
  phase_left_ = column(names, "plan_phase_time_left");
  plan_time_ = column(names, "plan_time");
  plan_left_ = column(names, "plan_time_left");
  antiwindup_ = column(names, "antiwindup_factor");
  zmp_des_ = column(names, "zmp_des_x");
  zmp_ref_ = column(names, "zmp_ref_x");
  com_des_ = column(names, "com_des_x");
  true_com_ = column(names, "true_com_x");
  // Contacts: every "<name>_enabled" with its ratio columns.
  const std::string suffix = "_enabled";
  for (const std::string& n : names) {
    if (n.size() <= suffix.size() || n.compare(n.size() - suffix.size(), suffix.size(), suffix))
      continue;
    const std::string contact = n.substr(0, n.size() - suffix.size());
    ContactColumns c;
    c.enabled = column(names, n);
    c.ratio_des = column(names, contact + "_ratio_des_x");
    c.ratio_meas_z = column(names, contact + "_ratio_meas_z");
    if (c.ratio_des >= 0 && c.ratio_meas_z >= 0) contacts_.push_back(c);
  }
  const auto nc = static_cast<Eigen::Index>(contacts_.size());
  phase_ratios_ = Eigen::VectorXd::Zero(3 * nc);
  last_enabled_ = error_sum_ = Eigen::VectorXd::Zero(nc);
}

void RunEvaluator::finishPhase() {
  if (holds_ && error_count_ > 0.0)
    worst_ratio_error_ = std::max(worst_ratio_error_, error_sum_.maxCoeff() / error_count_);
}

void RunEvaluator::observe(const double* row, const TickStatus& status) {
  ++ticks_;
  switch (status.safety) {
    case SafetyReason::kNone:
      break;
    case SafetyReason::kMeasurementRejected:
      ++measurement_rejections_;
      break;
    case SafetyReason::kQpFailed:
      ++qp_failures_;
      break;
    case SafetyReason::kQpTimeLimit:
      ++qp_time_limits_;
      break;
    case SafetyReason::kNonFiniteTorque:
      ++nonfinite_;
      break;
    case SafetyReason::kNotStarted:
    case SafetyReason::kOutputWrongSize:
      break;
  }
  if (!status.ok()) ++safe_ticks_;
  if (status.qp_fallback) ++qp_fallbacks_;
  if (status.qp_fallback && status.qp_status == QpStatus::kSolved) ++qp_fallback_answers_;
  if (status.deadline_miss) ++deadline_misses_;
  if (!status.qp_attempted) return;  // the controller's signals are those of an earlier tick
  ++controlled_ticks_;

  if (antiwindup_ >= 0) {
    const double epsilon = row[antiwindup_];
    if (epsilon > 1.0) {
      ++antiwindup_ticks_;
      antiwindup_sum_ += epsilon;
      antiwindup_max_ = std::max(antiwindup_max_, epsilon);
    }
  }
  if (zmp_des_ >= 0 && zmp_ref_ >= 0) {
    const Eigen::Vector2d mod(row[zmp_ref_] - row[zmp_des_], row[zmp_ref_ + 1] - row[zmp_des_ + 1]);
    max_zmp_modification_ = std::max(max_zmp_modification_, mod.norm());
  }
  if (plan_time_ >= 0) plan_time_value_ = row[plan_time_];
  if (plan_left_ >= 0) plan_left_value_ = row[plan_left_];
  if (com_des_ >= 0) com_des_value_ << row[com_des_], row[com_des_ + 1], row[com_des_ + 2];
  if (true_com_ >= 0) true_com_value_ << row[true_com_], row[true_com_ + 1], row[true_com_ + 2];

  if (phase_ < 0 || phase_left_ < 0 || contacts_.empty()) return;
  const int k = static_cast<int>(std::lround(row[phase_]));
  const auto nc = static_cast<Eigen::Index>(contacts_.size());
  Eigen::Index changed = 0;  // contacts whose registration differs from the previous tick
  for (Eigen::Index c = 0; c < nc; ++c)
    if (row[contacts_[c].enabled] != last_enabled_[c]) ++changed;
  if (k != current_phase_) {
    if (current_phase_ >= 0) finishPhase();
    // A hold phase keeps the previous phase's contacts, and its ratios stay where they start
    // (plan ratios are continuous, so that is where the previous phase ended). The first phase
    // holds its own.
    holds_ = current_phase_ < 0 || changed == 0;
    for (Eigen::Index c = 0; c < nc; ++c)
      for (int a = 0; a < 3; ++a) phase_ratios_[3 * c + a] = row[contacts_[c].ratio_des + a];
    current_phase_ = k;
    error_sum_.setZero();
    error_count_ = 0.0;
  } else if (changed > 0) {
    holds_ = false;
  }
  for (Eigen::Index c = 0; c < nc; ++c) {
    last_enabled_[c] = row[contacts_[c].enabled];
    for (int a = 0; a < 3; ++a)
      if (std::abs(row[contacts_[c].ratio_des + a] - phase_ratios_[3 * c + a]) > 1e-9)
        holds_ = false;
  }
  const double left = row[phase_left_];
  if (holds_ && left >= 0.0 && left <= kSteadyWindow) {
    for (Eigen::Index c = 0; c < nc; ++c)
      if (row[contacts_[c].enabled] > 0.5)
        error_sum_[c] += std::abs(row[contacts_[c].ratio_meas_z] - row[contacts_[c].ratio_des + 2]);
    error_count_ += 1.0;
  }
}

void RunEvaluator::appendMetrics(std::vector<std::pair<std::string, double>>& out) const {
  auto count = [&](const char* name, long n) { out.emplace_back(name, static_cast<double>(n)); };
  count("qp_failures", qp_failures_);
  count("qp_time_limits", qp_time_limits_);
  count("measurement_rejections", measurement_rejections_);
  count("nonfinite_torques", nonfinite_);
  count("safe_command_ticks", safe_ticks_);
  count("qp_fallbacks", qp_fallbacks_);
  count("qp_fallback_answers", qp_fallback_answers_);
  count("deadline_misses", deadline_misses_);
  if (antiwindup_ >= 0) {
    count("antiwindup_ticks", antiwindup_ticks_);
    out.emplace_back("antiwindup_fraction", controlled_ticks_ > 0
                                                ? static_cast<double>(antiwindup_ticks_) /
                                                      static_cast<double>(controlled_ticks_)
                                                : 0.0);
    out.emplace_back(
        "antiwindup_epsilon_mean",
        antiwindup_ticks_ > 0 ? antiwindup_sum_ / static_cast<double>(antiwindup_ticks_) : 1.0);
    out.emplace_back("antiwindup_epsilon_max", antiwindup_max_);
  }
  if (zmp_des_ >= 0 && zmp_ref_ >= 0)
    out.emplace_back("max_zmp_modification", max_zmp_modification_);
  // The current phase counts once it reached its window (as a phase that ended).
  double worst = worst_ratio_error_;
  if (holds_ && error_count_ > 0.0) worst = std::max(worst, error_sum_.maxCoeff() / error_count_);
  if (worst >= 0.0) out.emplace_back("ratio_error_steady_max", worst);
  if (plan_time_ >= 0) {
    out.emplace_back("plan_time", plan_time_value_);
    if (plan_left_ >= 0) {
      out.emplace_back("plan_finished", plan_left_value_ <= 0.0 ? 1.0 : 0.0);
      out.emplace_back("plan_time_left", plan_left_value_);
    }
  }
  if (com_des_ >= 0 && true_com_ >= 0 && controlled_ticks_ > 0) {
    out.emplace_back("final_com_error", (true_com_value_ - com_des_value_).norm());
    out.emplace_back("final_com_error_xy", (true_com_value_ - com_des_value_).head<2>().norm());
  }
}

}  // namespace mcid
