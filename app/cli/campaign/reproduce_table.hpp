#pragma once
// The table `mcid reproduce` writes (results.md, the README's generated block): one function
// renders a row, and the README check parses a row back into what it was rendered from and renders
// it again, so that a hand-edited or stale-format README fails `mcid reproduce --check-readme`.

#include <string>

#include <nlohmann/json.hpp>

#include "mcid/config/outcome_table_loader.hpp"

namespace mcid::cli {

/// What a row's run gave (all from its summary.json); null metrics print as "–".
struct RowOutcome {
  /// "success", "fell", "missed_criteria", "error" (no summary) or "missing_scenario".
  std::string status;
  std::string text;  ///< the mcid column: "success", "fell at 3.20 s: …", …
  nlohmann::json final_com_error, ratio_error, fall_time, unexpected_contacts;
};

/// A row's outcome from its run's summary.json (null: the run left none, see run_dir/run.log).
RowOutcome outcomeOfRun(const nlohmann::json& summary, const std::string& run_dir);

/// Whether mcid's outcome agrees with the paper's: null when the row did not run.
nlohmann::json agreesWithPaper(const config::OutcomeRow& row, const RowOutcome& outcome);

/// The caption line, the header and its rule (each ending in '\n').
std::string reproduceTableHead(const config::OutcomeTable& table, std::size_t rows, bool quick);
/// One row of the table (ending in '\n').
std::string reproduceTableRow(const config::OutcomeRow& row, const RowOutcome& outcome);

/// The lines between the `mcid reproduce` markers of `readme`; throws InputError when absent.
std::string readmeBlock(const std::string& readme);
/// Replaces the lines between the markers of `readme` with `block`.
void writeReadmeBlock(const std::string& readme, const std::string& block);

/// Checks that `block` is a table `mcid reproduce` writes for `table` (every row, or the quick
/// rows, in order; each row equal to its re-rendering from its parsed cells). Returns "" when it
/// is, else what differs, naming the line.
std::string checkReproduceBlock(const config::OutcomeTable& table, const std::string& block);

}  // namespace mcid::cli
