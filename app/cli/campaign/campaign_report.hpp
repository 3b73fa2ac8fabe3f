#pragma once
// What a campaign's runs say, merged from their summaries however they ran: D/runs.jsonl (one
// line per run: its parameters and summary), D/report.md (fall rates per condition with 95 %
// Wilson intervals, the failing runs), and the push-recovery curves.

#include <string>
#include <utility>
#include <vector>

#include "run_plan.hpp"

#include "mcid/config/campaign_loader.hpp"

namespace mcid::cli {

/// The 95 % Wilson score interval of `k` successes in `n` trials ([0, 1] when n = 0).
std::pair<double, double> wilsonInterval(int k, int n, double z = 1.959963984540054);

/// Per study and condition: how many runs, falls, criteria misses, errors (no summary).
struct ConditionOutcome {
  std::string study, condition;
  int runs = 0, with_summary = 0, falls = 0, missed = 0;
  double fallRate() const {
    return with_summary > 0 ? static_cast<double>(falls) / with_summary : 0.0;
  }
};

struct CampaignOutcome {
  std::vector<ConditionOutcome> conditions;
  int runs = 0, errors = 0;  ///< errors: runs with no summary (they did not run, or crashed)
  /// Studies whose fall rate exceeds their goal (all conditions pooled), e.g.
  /// "flat_walk: 3 falls in 200 runs > 1 %".
  std::vector<std::string> goal_failures;
};

/// Merges the summaries of `runs` into `out_dir`/runs.jsonl and `out_dir`/report.md, and draws
/// the push-recovery curves of the studies that ask for them (`out_dir`/push_recovery_*.png, via
/// app/plots/plot_campaign.py).
CampaignOutcome writeCampaignReport(const config::Campaign& campaign,
                                    const std::vector<RunSpec>& runs,
                                    const std::string& out_dir);

}  // namespace mcid::cli
