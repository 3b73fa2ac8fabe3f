#include "campaign_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mcid/config/paths.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::cli {

namespace {

using nlohmann::json;

std::string percent(double fraction, int decimals = 1) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f %%", decimals, 100.0 * fraction);
  return buffer;
}

std::string number(double v, const char* format = "%.3g") {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

/// A path as the report shows it: relative to the data root when it lies inside it.
std::string shown(const std::string& path) {
  const std::string root = config::dataRoot() + "/";
  return path.rfind(root, 0) == 0 ? path.substr(root.size()) : path;
}

json readSummary(const RunSpec& run) {
  std::ifstream in(run.out_dir + "/summary.json");
  if (!in) return nullptr;
  try {
    json j = json::parse(in);
    if (j.is_object() && j.contains("success")) return j;
  } catch (const std::exception&) {
  }
  return nullptr;
}

std::string describePush(const DrawnPush& p) {
  std::ostringstream s;
  s << p.link << " at " << number(p.start, "%.3f") << " s for " << number(p.duration, "%.3g")
    << " s, " << number(p.direction_deg, "%.1f") << "°, " << number(p.magnitude, "%.1f") << " N ("
    << number(p.impulse(), "%.1f") << " N·s)";
  return s.str();
}

std::string describeRange(const config::DrawRange& r, const char* unit) {
  std::ostringstream s;
  if (r.fixed())
    s << number(r.lo, "%.4g") << " " << unit;
  else
    s << "[" << number(r.lo, "%.4g") << ", " << number(r.hi, "%.4g") << "] " << unit;
  return s.str();
}

std::string describePushSpec(const config::PushSpec& p) {
  std::string links;
  for (const auto& l : p.links) links += (links.empty() ? "" : " or ") + l;
  return links + ", start " + describeRange(p.time, "s") + ", duration " +
         describeRange(p.duration, "s") + ", direction " + describeRange(p.direction_deg, "°") +
         ", magnitude " + describeRange(p.magnitude, "N");
}

/// "fell at 8.21 s: link 'x' touched the ground", "missed: base drifted ...", "success".
std::string outcomeText(const json& summary) {
  if (summary.is_null()) return "no summary (see run.log)";
  if (summary.value("fell", false)) {
    std::string t = "fell";
    if (summary.contains("fall_time") && summary["fall_time"].is_number())
      t += " at " + number(summary["fall_time"].get<double>(), "%.2f") + " s";
    const std::string reason = summary.value("fall_reason", "");
    return reason.empty() ? t : t + ": " + reason;
  }
  if (!summary.value("success", false))
    return "missed its criteria: " + summary.value("criteria_failure", std::string("?"));
  return "success";
}

std::string reproduceCommand(const RunSpec& run) {
  std::ostringstream cmd;
  cmd << "mcid run " << shown(run.scenario) << " --seed " << run.seed;
  if (run.duration) cmd << " --duration " << number(*run.duration, "%.10g");
  for (const auto& s : run.sets) cmd << " --set " << s;
  for (const auto& p : run.pushes) cmd << " --push " << p.argument();
  return cmd.str();
}

}  // namespace

std::pair<double, double> wilsonInterval(int k, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(k) / n, z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double center = (p + z2 / (2.0 * n)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, center - half), std::min(1.0, center + half)};
}

CampaignOutcome writeCampaignReport(const config::Campaign& campaign,
                                    const std::vector<RunSpec>& runs,
                                    const std::string& out_dir) {
  CampaignOutcome outcome;
  std::ofstream jsonl(out_dir + "/runs.jsonl");
  if (!jsonl) throw InputError(out_dir + "/runs.jsonl: cannot write");
  std::map<std::pair<std::string, int>, ConditionOutcome> by_condition;
  std::map<std::string, std::vector<std::pair<const RunSpec*, json>>> notable;  // per study
  for (const RunSpec& run : runs) {
    const json summary = readSummary(run);
    json line = {{"id", run.id},
                 {"study", run.study},
                 {"condition", run.condition},
                 {"condition_label", run.condition_label},
                 {"seed", run.seed},
                 {"scenario", shown(run.scenario)},
                 {"sets", run.sets},
                 {"pushes", json::array()},
                 {"finished", !summary.is_null()},
                 {"summary", summary}};
    for (const auto& p : run.pushes)
      line["pushes"].push_back({{"link", p.link},
                                {"start", p.start},
                                {"duration", p.duration},
                                {"direction_deg", p.direction_deg},
                                {"magnitude", p.magnitude},
                                {"impulse", p.impulse()}});
    jsonl << line.dump() << "\n";
    ConditionOutcome& c = by_condition[{run.study, run.condition}];
    c.study = run.study;
    c.condition = run.condition_label;
    ++c.runs;
    ++outcome.runs;
    if (summary.is_null()) {
      ++outcome.errors;
      notable[run.study].emplace_back(&run, summary);
      continue;
    }
    ++c.with_summary;
    if (summary.value("fell", false))
      ++c.falls;
    else if (!summary.value("success", false))
      ++c.missed;
    if (!summary.value("success", false)) notable[run.study].emplace_back(&run, summary);
  }
  for (auto& [key, c] : by_condition) outcome.conditions.push_back(c);

  std::ofstream md(out_dir + "/report.md");
  if (!md) throw InputError(out_dir + "/report.md: cannot write");
  md << "# Campaign `" << campaign.name << "`\n\n"
     << "From `" << shown(campaign.file) << "`: " << outcome.runs << " runs";
  if (outcome.errors > 0) md << ", **" << outcome.errors << " without a summary**";
  md << ". Fall rates with their 95 % Wilson score intervals; a run that did not fall but missed "
        "its scenario's criteria is counted apart. Every run is reproduced, with its log, by "
        "the `mcid run` command given for it.\n";
  for (const auto& study : campaign.studies) {
    int runs_n = 0, falls = 0, missing = 0;
    md << "\n## " << study.name << "\n\nScenario `" << shown(study.scenario) << "`, "
       << study.seeds.size() << " seeds";
    for (const auto& p : study.pushes) md << "; push: " << describePushSpec(p);
    md << ".\n\n| condition | runs | falls | fall rate | 95 % interval | missed criteria | no "
          "summary |\n|---|---:|---:|---:|---|---:|---:|\n";
    for (const auto& c : outcome.conditions) {
      if (c.study != study.name) continue;
      const auto [lo, hi] = wilsonInterval(c.falls, c.with_summary);
      md << "| " << c.condition << " | " << c.runs << " | " << c.falls << " | "
         << percent(c.fallRate()) << " | [" << percent(lo) << ", " << percent(hi) << "] | "
         << c.missed << " | " << (c.runs - c.with_summary) << " |\n";
      runs_n += c.with_summary;
      falls += c.falls;
      missing += c.runs - c.with_summary;
    }
    if (study.max_fall_rate >= 0.0) {
      const double rate = runs_n > 0 ? static_cast<double>(falls) / runs_n : 0.0;
      const bool met = runs_n > 0 && rate <= study.max_fall_rate;
      // A partial campaign decides nothing unless its falls already exceed the goal counted
      // over every run, as if each run still without a summary had finished.
      const int total = runs_n + missing;
      const bool decided = missing == 0 || static_cast<double>(falls) / total > study.max_fall_rate;
      md << "\nGoal: fall rate ≤ " << percent(study.max_fall_rate, 1) << " — **"
         << (!decided ? "not decided"
             : met    ? "met"
                      : "not met")
         << "** (" << falls << " of " << runs_n << ", " << percent(rate);
      if (missing > 0) md << "; " << missing << " of " << total << " runs without a summary";
      md << ").\n";
      if (decided && !met)
        outcome.goal_failures.push_back(study.name + ": " + std::to_string(falls) + " falls in " +
                                        std::to_string(runs_n) + " runs > " +
                                        percent(study.max_fall_rate, 1));
    }
    if (study.recovery_curve)
      md << "\nPush recovery: `push_recovery_" << study.name << ".png` (largest survived "
         << "impulse against push direction).\n";
    const auto& list = notable[study.name];
    if (!list.empty()) {
      md << "\n### Runs that fell, missed their criteria or did not finish\n\n"
            "| run | condition | push | outcome | reproduce |\n|---|---|---|---|---|\n";
      for (const auto& [run, summary] : list) {
        std::string pushes;
        for (const auto& p : run->pushes) pushes += (pushes.empty() ? "" : "; ") + describePush(p);
        md << "| " << run->id << " | " << run->condition_label << " | "
           << (pushes.empty() ? "–" : pushes) << " | " << outcomeText(summary) << " | `"
           << reproduceCommand(*run) << "` |\n";
      }
    }
  }
  md.close();

  std::vector<std::string> curves;
  for (const auto& study : campaign.studies)
    if (study.recovery_curve) curves.push_back(study.name);
  if (!curves.empty()) {
    namespace fs = std::filesystem;
    const fs::path root(config::dataRoot());
    fs::path script = root / "app" / "plots" / "plot_campaign.py";          // source tree
    if (!fs::exists(script)) script = root / "plots" / "plot_campaign.py";  // installed
    std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + out_dir + "'";
    for (const auto& c : curves) cmd += " '" + c + "'";
    if (!fs::exists(script) || std::system(cmd.c_str()) != 0)
      std::cerr << "mcid campaign: the push-recovery curves were not drawn (" << cmd << ")\n";
  }
  return outcome;
}

}  // namespace mcid::cli
