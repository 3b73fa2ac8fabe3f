#pragma once
// The paper's outcome table as `mcid reproduce` runs it (config/reproduce/outcome_table.yaml):
// one row per simulation case of sections 5.1-5.3, with the paper's outcome and figures.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mcid::config {

struct OutcomeRow {
  std::string id;           ///< names the row's run directory, e.g. "flat_aw_off_l2"
  std::string section;      ///< of the paper, e.g. "5.3.1"
  std::string description;  ///< what is run
  std::string scenario;     ///< absolute; the file may not exist yet (`pending` says who makes it)
  std::string pending;      ///< shown when the scenario file does not exist
  std::vector<std::string>
      sets;  ///< --set assignments on the scenario: the table's, then the row's
  std::uint64_t seed = 1;
  bool paper_success = true;
  std::string paper_outcome;
  bool quick = false;  ///< part of `mcid reproduce --quick`
  /// The paper's figure number -> the PNG of this row's `mcid run --plot` that shows it.
  std::vector<std::pair<int, std::string>> figures;
};

/// A figure from `mcid cfr --plan` (Figure 10).
struct CfrFigure {
  int figure = 0;
  std::string plan;  ///< absolute
  bool quick = true;
};

struct OutcomeTable {
  std::string file;
  std::vector<std::string> sets;  ///< --set assignments on every row (already in each row's sets)
  std::vector<OutcomeRow> rows;
  std::vector<CfrFigure> cfr_figures;
};

/// Throws ConfigError naming the file and key path (unknown keys, duplicate ids, bad figures).
OutcomeTable loadOutcomeTable(const std::string& path);

/// config/reproduce/outcome_table.yaml under the data root.
std::string defaultOutcomeTablePath();

}  // namespace mcid::config
