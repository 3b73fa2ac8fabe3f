// `mcid campaign` and `mcid reproduce` without simulating: the expansion into runs, the merge of
// summaries into fall rates with Wilson intervals, goals, resumption, bad files, the Slurm script,
// and the reproduce table's reporting of missing scenarios and finished rows.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mcid/config/campaign_loader.hpp"
#include "mcid/config/outcome_table_loader.hpp"

namespace mcid::test {
namespace {

namespace fs = std::filesystem;

std::string fresh(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mcid_campaign_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir.string();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A campaign file of one study of `seeds` seeds of the shipped stand (nothing is simulated).
std::string standCampaign(int seeds, const std::string& extra = "") {
  return writeTempFile(
      "c.yaml", "name: fake\nscenario: " + sourceRoot() +
                    "/config/scenarios/stand.yaml\nseeds: " + std::to_string(seeds) + "\n" + extra);
}

void fakeSummary(const std::string& dir, bool fell, bool success) {
  fs::create_directories(dir);
  std::ofstream(dir + "/summary.json") << nlohmann::json{
      {"scenario", "stand"},
      {"success", success},
      {"fell", fell},
      {"fall_time", fell ? nlohmann::json(2.5) : nlohmann::json(nullptr)},
      {"fall_reason", fell ? "base height 0.5 m below 0.6 m" : ""},
      {"criteria_met", !fell && success},
      {"criteria_failure", success ? "" : "base drifted"},
      {"metrics",
       {{"final_com_error_xy", 0.01}}}}.dump();
}

std::string seedDir(const std::string& out,
                    int seed,
                    const std::string& study = "fake",
                    int c = 0) {
  char tail[64];
  std::snprintf(tail, sizeof tail, "/runs/%s/c%02d/s%04d", study.c_str(), c, seed);
  return out + tail;
}

/// The Wilson score interval, written out independently of the implementation.
std::pair<double, double> wilson(double k, double n) {
  const double z = 1.959963984540054, p = k / n;
  const double c = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double h = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
  // The interval lies in [0, 1]; at k = 0 (k = n) c - h (c + h) is 0 (1) up to rounding, which
  // would print as "-0.0 %" for some n.
  return {std::max(0.0, c - h), std::min(1.0, c + h)};
}

std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100 * v);
  return b;
}

TEST(CampaignCli, DryRunExpandsStudiesConditionsAndSeedsDeterministically) {
  const std::string smoke = sourceRoot() + "/config/campaigns/smoke.yaml";
  const CliResult a = runMcid("campaign " + smoke + " --out /tmp/unused --dry-run");
  const CliResult b = runMcid("campaign " + smoke + " --out /tmp/unused --dry-run");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);  // deterministic
  const auto runs = lines(a.out);
  ASSERT_EQ(runs.size(), 10u);  // stand: 4 seeds x latency {0, 2}; quadruple stance: 2 seeds
  // Every run has its own directory; the same seed meets the same push in every condition.
  std::set<std::string> dirs;
  for (const auto& r : runs) dirs.insert(r.substr(0, r.find(" && ")));
  EXPECT_EQ(dirs.size(), runs.size());
  auto push = [](const std::string& r) { return r.substr(r.find("--push"), 50); };
  EXPECT_NE(runs[0].find("plant.actuation_latency_ticks=0"), std::string::npos);
  EXPECT_NE(runs[4].find("plant.actuation_latency_ticks=2"), std::string::npos);
  EXPECT_EQ(push(runs[0]), push(runs[4]));
  EXPECT_NE(push(runs[0]), push(runs[1]));
  EXPECT_NE(runs[0].find("--no-log"), std::string::npos);
  // The study's fixed overrides reach every run (the QP's wall-clock budget off: reproducible).
  for (const auto& r : runs)
    EXPECT_NE(r.find("--set 'controller.params.qp.time_limit_fraction=0'"), std::string::npos) << r;
  EXPECT_NE(runs[9].find("--seed 5"), std::string::npos);
  EXPECT_EQ(runs[9].find("--push"), std::string::npos);
}

TEST(CampaignCli, TheShippedCampaignsAndTheOutcomeTableLoad) {
  for (const char* name : {"smoke", "robustness", "push_recovery", "robustness_levels",
                           "uneven_model_error", "robustness_first60"}) {
    const std::string file = sourceRoot() + "/config/campaigns/" + name + ".yaml";
    EXPECT_NO_THROW(config::loadCampaign(file)) << file;
  }
  const config::Campaign robustness =
      config::loadCampaign(sourceRoot() + "/config/campaigns/robustness.yaml");
  for (const auto& study : robustness.studies) EXPECT_GE(study.seeds.size(), 200u) << study.name;
  config::OutcomeTable table;
  ASSERT_NO_THROW(table = config::loadOutcomeTable(config::defaultOutcomeTablePath()));
  EXPECT_GE(table.rows.size(), 15u);
}

TEST(CampaignCli, MergesSummariesIntoFallRatesWithWilsonIntervals) {
  const std::string file = standCampaign(200, "goal: {max_fall_rate: 0.01}\n");
  const std::string out = fresh("merge");
  for (int s = 1; s <= 200; ++s) fakeSummary(seedDir(out, s), s == 17, s != 17 && s != 40);
  const CliResult r = runMcid("campaign " + file + " --out " + out + " --merge");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;  // 1 fall in 200 meets the 1 % goal
  const std::string report = readFile(out + "/report.md");
  const auto [lo, hi] = wilson(1, 200);
  EXPECT_NE(
      report.find("| baseline | 200 | 1 | 0.5 % | [" + pct(lo) + ", " + pct(hi) + "] | 1 | 0 |"),
      std::string::npos)
      << report;
  EXPECT_EQ(pct(lo) + " " + pct(hi), "0.1 % 2.8 %");
  EXPECT_NE(report.find("**met**"), std::string::npos);
  EXPECT_NE(report.find("fake/c00/s0017"), std::string::npos);  // the fall, with its command
  EXPECT_NE(report.find("`mcid run config/scenarios/stand.yaml --seed 17`"), std::string::npos);
  EXPECT_NE(report.find("missed its criteria: base drifted"), std::string::npos);  // seed 40
  const auto jsonl = lines(readFile(out + "/runs.jsonl"));
  ASSERT_EQ(jsonl.size(), 200u);
  const auto first = nlohmann::json::parse(jsonl[16]);
  EXPECT_EQ(first["seed"], 17);
  EXPECT_EQ(first["summary"]["fell"], true);

  // A partial campaign does not claim its goal: 199 summaries, no fall so far.
  {
    const std::string partial = fresh("merge_partial");
    for (int s = 1; s <= 199; ++s) fakeSummary(seedDir(partial, s), false, true);
    const CliResult p = runMcid("campaign " + file + " --out " + partial + " --merge");
    EXPECT_EQ(p.exit_code, 1) << p.out;
    const std::string partial_report = readFile(partial + "/report.md");
    EXPECT_EQ(partial_report.find("**met**"), std::string::npos) << partial_report;
    EXPECT_NE(partial_report.find("**not decided** (0 of 199, 0.0 %; 1 of 200 runs without a "
                                  "summary)"),
              std::string::npos)
        << partial_report;
  }

  // Three falls miss the goal; a run without a summary is an error: exit 1 either way.
  fakeSummary(seedDir(out, 18), true, false);
  fakeSummary(seedDir(out, 19), true, false);
  const CliResult missed = runMcid("campaign " + file + " --out " + out + " --merge");
  EXPECT_EQ(missed.exit_code, 1);
  EXPECT_NE(missed.out.find("goal missed: fake: 3 falls in 200 runs > 1.0 %"), std::string::npos)
      << missed.out;
  fs::remove(seedDir(out, 18) + "/summary.json");
  const CliResult incomplete = runMcid("campaign " + file + " --out " + out + " --merge");
  EXPECT_EQ(incomplete.exit_code, 1);
  EXPECT_NE(incomplete.out.find("1 runs have no summary"), std::string::npos);
  EXPECT_NE(readFile(out + "/report.md").find("no summary (see run.log)"), std::string::npos);
  // 0 falls in 200: the upper bound alone, z²/(n + z²).
  const auto [lo0, hi0] = wilson(0, 200);
  EXPECT_NEAR(hi0, 3.8415 / 203.8415, 1e-5);
  EXPECT_DOUBLE_EQ(lo0 + 1.0, 1.0);
}

TEST(CampaignCli, ResumesWhereItStopped) {
  // Every run already has a summary: nothing to run (GNU parallel is not even needed).
  const std::string file = standCampaign(3);
  const std::string out = fresh("resume");
  for (int s = 1; s <= 3; ++s) fakeSummary(seedDir(out, s), false, true);
  const CliResult r = runMcid("campaign " + file + " --out " + out + " --jobs 2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 runs, 0 to run"), std::string::npos) << r.out;
}

TEST(CampaignCli, EmitsAWellFormedSlurmArray) {
  const std::string file = standCampaign(5,
                                         "pushes: {link: base_link, time: 1, duration: 0.1, "
                                         "direction_deg: [0, 360], magnitude: [0, 50]}\n");
  const std::string out = fresh("slurm");
  fakeSummary(seedDir(out, 2), false, true);  // finished runs are left out of the array
  const CliResult r = runMcid("campaign " + file + " --out " + out + " --emit-slurm");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string script = out + "/campaign.slurm";
  EXPECT_EQ(std::system(("bash -n " + script).c_str()), 0);
  const std::string text = readFile(script);
  EXPECT_NE(text.find("#SBATCH --array=1-4\n"), std::string::npos) << text;
  EXPECT_NE(text.find("--merge"), std::string::npos);
  EXPECT_EQ(lines(readFile(out + "/jobs.txt")).size(), 4u);
  // Outside an array task the body refuses to run.
  EXPECT_NE(std::system(("bash " + script + " > /dev/null 2>&1").c_str()), 0);
}

TEST(CampaignCli, BadCampaignFilesNameTheKeyPath) {
  const std::string stand = sourceRoot() + "/config/scenarios/stand.yaml";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"scenario: " + stand + "\nseeds: 2\nsead: 1\n", "sead: unknown key"},
      {"scenario: nowhere.yaml\nseeds: 2\n", "scenario: scenario file not found"},
      {"scenario: " + stand + "\nseeds: 0\n", "seeds: expected a count >= 1"},
      {"scenario: " + stand + "\nseeds: 2\ngrid: {plant.actuation_latency_ticks: []}\n",
       "grid.plant.actuation_latency_ticks: expected a non-empty list"},
      {"scenario: " + stand +
           "\nseeds: 2\npushes: {link: base_link, time: [3, 1], duration: 0.1, "
           "direction_deg: 0, magnitude: 10}\n",
       "pushes.time: expected [lo, hi] with lo <= hi"},
      {"scenario: " + stand + "\nseeds: 2\ngoal: {max_fall_rate: 2}\n",
       "goal.max_fall_rate: expected a fraction in [0, 1]"},
      {"scenario: " + stand + "\nseeds: 2\nrecovery_curve: true\n",
       "recovery_curve: a recovery curve needs exactly one push per run"},
  };
  for (const auto& [yaml, message] : cases) {
    const CliResult r = runMcid("campaign " + writeTempFile("bad.yaml", yaml) + " --dry-run");
    EXPECT_EQ(r.exit_code, 2) << yaml;
    EXPECT_NE(r.err.find(message), std::string::npos) << yaml << "\n" << r.err;
  }
  // Modes exclude each other.
  const CliResult usage =
      runMcid("campaign " + writeTempFile("ok.yaml", "scenario: " + stand + "\nseeds: 1\n") +
              " --merge --dry-run");
  EXPECT_EQ(usage.exit_code, 2);
}

TEST(CampaignCli, ReproduceReportsMissingScenariosAndFinishedRows) {
  const std::string out = fresh("reproduce");
  const std::string table = writeTempFile(
      "table.yaml",
      "rows:\n"
      "  - {id: flat, section: '5.1 a', description: walk, scenario: " +
          sourceRoot() +
          "/config/scenarios/flat_walk.yaml,\n"
          "     paper: {success: true, outcome: walks}, quick: true, figures: {7: zmp_com.png}}\n"
          "  - {id: ablation, section: '5.3.1 c', description: no anti-windup, scenario: " +
          sourceRoot() +
          "/config/scenarios/flat_walk.yaml,\n"
          "     sets: [controller.params.anti_windup.enabled=false], paper: {success: false, "
          "outcome: unstable}, quick: true}\n"
          "  - {id: scaffold, section: '5.1 b', description: scaffold, scenario: "
          "no_such_walk.yaml,\n"
          "     pending: 'issue 12', paper: {success: true, outcome: walks through}, quick: "
          "true}\n");
  fakeSummary(out + "/runs/flat", false, true);      // finished rows are merged, not run
  fakeSummary(out + "/runs/ablation", false, true);  // the paper saw this one fail
  std::ofstream(out + "/runs/flat/zmp_com.png") << "png";
  const CliResult r = runMcid("reproduce --quick --table " + table + " --out " + out);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // a row differs from the paper, one did not run
  const auto results = nlohmann::json::parse(readFile(out + "/results.json"));
  ASSERT_EQ(results["rows"].size(), 3u);
  EXPECT_EQ(results["rows"][0]["agrees"], true);
  EXPECT_EQ(results["rows"][0]["metrics"]["final_com_error"], 0.01);
  EXPECT_EQ(results["rows"][0]["figures"][0]["present"], true);
  EXPECT_TRUE(fs::exists(out + "/figures/fig07_flat.png"));
  EXPECT_EQ(results["rows"][1]["agrees"], false);
  EXPECT_EQ(results["rows"][2]["mcid"]["status"], "missing_scenario");
  const std::string md = readFile(out + "/results.md");
  EXPECT_NE(md.find("not run: "), std::string::npos);
  EXPECT_NE(md.find("(issue 12)"), std::string::npos);
  EXPECT_NE(md.find("| **no** |"), std::string::npos);
  // --readme replaces the marked block and keeps the rest.
  const std::string readme = writeTempFile("README.md",
                                           "# x\nbefore\n<!-- mcid reproduce: begin "
                                           "-->\nOLD_TABLE\n<!-- mcid reproduce: end -->\nafter\n");
  EXPECT_EQ(runMcid("reproduce --quick --table " + table + " --out " + out + " --readme " + readme)
                .exit_code,
            1);
  const std::string updated = readFile(readme);
  EXPECT_EQ(updated.find("OLD_TABLE"), std::string::npos);
  EXPECT_NE(updated.find("| 5.1 a | walk |"), std::string::npos);
  EXPECT_NE(updated.find("before"), std::string::npos);
  EXPECT_NE(updated.find("after"), std::string::npos);
  // What the generator wrote passes the README check, which runs nothing.
  const CliResult check = runMcid("reproduce --table " + table + " --check-readme " + readme);
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
}

/// The README's `mcid reproduce` block with `from` replaced by `to` (first occurrence inside it).
std::string readmeWith(const std::string& from, const std::string& to) {
  std::string text = readFile(sourceRoot() + "/README.md");
  const auto begin = text.find("<!-- mcid reproduce: begin -->");
  const auto at = text.find(from, begin);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the README's generated block";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return writeTempFile("README.md", text);
}

TEST(CampaignCli, TheReadmeOutcomeTableIsInTheGeneratorsFormat) {
  // The README's measured outcome table is `mcid reproduce --readme README.md`'s output: every
  // row of config/reproduce/outcome_table.yaml (or every --quick row), in order, each cell as the
  // generator renders it. The check compares formats, not the figures a run measured.
  const CliResult shipped = runMcid("reproduce --check-readme " + sourceRoot() + "/README.md");
  ASSERT_EQ(shipped.exit_code, 0) << shipped.out << shipped.err;
  const std::string block = [] {
    const std::string text = readFile(sourceRoot() + "/README.md");
    const auto b = text.find("<!-- mcid reproduce: begin -->");
    return text.substr(b, text.find("<!-- mcid reproduce: end -->") - b);
  }();
  ASSERT_NE(block.find("| 5.1 a | 11-step walk, flat floor | success: "), std::string::npos);

  // Each kind of drift from the generator fails, naming what differs.
  struct Drift {
    std::string from, to, names;
  };
  const std::vector<Drift> drifts = {
      {"| unexpected contacts |", "| contacts |", "line 2 of the block"},
      {"| 5.1 a | 11-step walk, flat floor | success: walks the 11 steps (Fig. 7) |",
       "| 5.1 a | 11-step walk, flat floor | success: walks the 11 steps |", "('flat')"},
      {" m | ", "0 m | ", "row 1 ('flat')"},  // a metric with one more decimal
      {"| 5.1 a |", "| 5.1 |", "('flat')"},
      {"Generated by `mcid reproduce", "Generated by `mcid run", "line 1 of the block"},
  };
  for (const auto& d : drifts) {
    const CliResult r = runMcid("reproduce --check-readme " + readmeWith(d.from, d.to));
    EXPECT_EQ(r.exit_code, 1) << d.from << " -> " << d.to;
    EXPECT_NE(r.out.find(d.names), std::string::npos) << r.out;
  }
  // A row left out (the table's last row is the last line of the block).
  std::string text = readFile(sourceRoot() + "/README.md");
  const auto end = text.find("<!-- mcid reproduce: end -->");
  const auto last = text.rfind("\n| ", end - 2);
  text.erase(last + 1, end - last - 1);
  const CliResult missing = runMcid("reproduce --check-readme " + writeTempFile("README.md", text));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.out.find("rows, expected"), std::string::npos) << missing.out;
  // No block at all is bad input.
  EXPECT_EQ(runMcid("reproduce --check-readme " + writeTempFile("README.md", "# x\n")).exit_code,
            2);
}

/// The cells of a markdown table row ("| a | b |" -> {"a", "b"}); empty when it is not one.
std::vector<std::string> tableCells(const std::string& line) {
  std::vector<std::string> cells;
  if (line.size() < 4 || line.rfind("| ", 0) != 0 || line.compare(line.size() - 2, 2, " |"))
    return cells;
  std::string inner = line.substr(2, line.size() - 4);
  for (std::size_t at; (at = inner.find(" | ")) != std::string::npos; inner.erase(0, at + 3))
    cells.push_back(inner.substr(0, at));
  cells.push_back(inner);
  return cells;
}

/// docs/campaigns.md quotes the tables of `mcid campaign config/campaigns/<file>`'s report.md
/// between `<!-- mcid campaign <block>: begin/end -->` markers, and pooled rows. Each row must be
/// in the report's format; the report's rows are the shipped campaign's conditions in order, each
/// with its seed count; each rate is k/n and each interval the Wilson closed form (wilson() above)
/// for its own k and n; each pooled row ("pooled <study> <level>") is the sum of that study's
/// conditions at the level.
/// Returns each condition's figures as the README quotes them: "k of n (rate, [lo, hi])".
std::vector<std::string> expectDocumentedCampaign(const std::string& file,
                                                  const std::string& block,
                                                  std::size_t conditions,
                                                  std::size_t pooled_rows) {
  std::vector<std::string> quoted;
  const config::Campaign campaign =
      config::loadCampaign(sourceRoot() + "/config/campaigns/" + file);
  struct Condition {
    std::string study, label;
    std::size_t runs;
  };
  std::vector<Condition> expected;
  for (const auto& study : campaign.studies) {
    std::vector<std::string> labels = {""};
    for (const auto& axis : study.grid) {
      std::vector<std::string> crossed;
      for (const auto& prefix : labels)
        for (const auto& value : axis.values)
          crossed.push_back(prefix + (prefix.empty() ? "" : " ") + value.label);
      labels = crossed;
    }
    for (const auto& l : labels)
      expected.push_back({study.name, l.empty() ? "baseline" : l, study.seeds.size()});
  }
  EXPECT_EQ(expected.size(), conditions) << file;

  const std::string docs = readFile(sourceRoot() + "/docs/campaigns.md");
  const auto begin = docs.find("<!-- mcid campaign " + block + ": begin -->");
  const auto end = docs.find("<!-- mcid campaign " + block + ": end -->");
  EXPECT_NE(begin, std::string::npos) << block;
  EXPECT_NE(end, std::string::npos) << block;
  if (begin == std::string::npos || end == std::string::npos) return quoted;
  std::size_t row = 0, pooled = 0;
  std::vector<std::array<int, 3>> counts;  // runs, falls, missed of each condition, in order
  for (const auto& line : lines(docs.substr(begin, end - begin))) {
    const auto cells = tableCells(line);
    if (cells.size() != 7 || cells[0] == "condition" || cells[0].rfind("---", 0) == 0) continue;
    const int runs = std::stoi(cells[1]), falls = std::stoi(cells[2]);
    const int missed = std::stoi(cells[5]), without_summary = std::stoi(cells[6]);
    EXPECT_EQ(without_summary, 0) << line;  // the quoted campaign ran to the end
    const int n = runs - without_summary;
    EXPECT_GT(n, 0) << line;
    if (n <= 0) return quoted;
    EXPECT_EQ(cells[3], pct(static_cast<double>(falls) / n)) << line;
    const auto [lo, hi] = wilson(falls, n);
    EXPECT_EQ(cells[4], "[" + pct(lo) + ", " + pct(hi) + "]") << line;
    EXPECT_GE(missed, 0) << line;
    if (cells[0].rfind("pooled ", 0) == 0) {
      std::istringstream words(cells[0].substr(7));
      std::string study, level;
      words >> study >> level;
      std::array<int, 3> sum{0, 0, 0};
      int matched = 0;
      for (std::size_t c = 0; c < counts.size(); ++c) {
        const std::string label = " " + expected[c].label + " ";
        if (expected[c].study != study || label.find(" " + level + " ") == std::string::npos)
          continue;
        ++matched;
        for (int i = 0; i < 3; ++i) sum[i] += counts[c][i];
      }
      EXPECT_GT(matched, 1) << line;
      EXPECT_EQ((std::array<int, 3>{runs, falls, missed}), sum) << line;
      ++pooled;
      continue;
    }
    EXPECT_LT(row, expected.size()) << line;
    if (row >= expected.size()) return quoted;
    EXPECT_EQ(cells[0], expected[row].label) << line;
    EXPECT_EQ(static_cast<std::size_t>(runs), expected[row].runs) << line;
    counts.push_back({runs, falls, missed});
    quoted.push_back(cells[2] + " of " + cells[1] + " (" + cells[3] + ", " + cells[4] + ")");
    ++row;
  }
  EXPECT_EQ(row, expected.size());
  EXPECT_EQ(pooled, pooled_rows);
  return quoted;
}

TEST(CampaignCli, TheDocumentedFallRatesAreTheShippedCampaignsWilsonIntervals) {
  expectDocumentedCampaign("robustness_levels.yaml", "robustness_levels", 16, 4);  // 2 x 2 x 2 x 2
  // The README quotes the shipped-level campaign's two fall rates.
  const std::string readme = readFile(sourceRoot() + "/README.md");
  for (const auto& figures :
       expectDocumentedCampaign("robustness_first60.yaml", "robustness_first60", 2, 0))
    EXPECT_NE(readme.find(figures), std::string::npos) << figures;
  // And the whole campaign on today's walk.
  for (const auto& figures : expectDocumentedCampaign("robustness.yaml", "robustness", 2, 0))
    EXPECT_NE(readme.find(figures), std::string::npos) << figures;
}

}  // namespace
}  // namespace mcid::test
