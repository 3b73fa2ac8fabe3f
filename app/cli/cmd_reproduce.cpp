// mcid reproduce — every row of the paper's outcome table (sections 5.1-5.3), run and reported
// beside the paper's outcome, with the paper's figures where they apply.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "campaign/parallel_runner.hpp"
#include "campaign/run_plan.hpp"
#include "commands.hpp"
#include <nlohmann/json.hpp>

#include "mcid/config/outcome_table_loader.hpp"
#include "mcid/config/paths.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::cli {

const char* const kReproduceUsage =
    "usage: mcid reproduce [--out DIR] [--jobs N] [--quick] [--table FILE] [--readme FILE]\n"
    "\n"
    "Runs every row of the paper's outcome table (config/reproduce/outcome_table.yaml): the walks\n"
    "on the flat floor, in the scaffold and over the uneven floor through the entrance, the\n"
    "multi-contact walk, the anti-windup ablation and the null-space against the original\n"
    "admittance, with the robot configuration's realistic sensing. Writes DIR/results.md and\n"
    "DIR/results.json (per row: the paper's outcome, mcid's, final CoM error, ratio error, fall\n"
    "time, unexpected contacts) and DIR/figures/ (the paper's Figures 7-20 where they apply).\n"
    "Rows whose scenario is not shipped yet are reported as such. Finished rows are not run\n"
    "again (delete DIR to start over).\n"
    "  --out DIR      output directory (default: runs/reproduce)\n"
    "  --jobs N       rows at once (default: the number of cores)\n"
    "  --quick        only the fast rows (the flat-floor ones: a few minutes)\n"
    "  --table FILE   another outcome table\n"
    "  --readme FILE  replace the table between the `mcid reproduce` markers of FILE (README.md)\n"
    "exit status: 0 every row agrees with the paper, 1 a row differs or could not run, 2 bad "
    "input\n";

namespace {

using nlohmann::json;

std::string shown(const std::string& path) {
  const std::string root = config::dataRoot() + "/";
  return path.rfind(root, 0) == 0 ? path.substr(root.size()) : path;
}

std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

/// The first of `names` the summary's metrics carry.
json metric(const json& summary, std::initializer_list<const char*> names) {
  if (summary.is_null() || !summary.contains("metrics")) return nullptr;
  for (const char* n : names)
    if (summary["metrics"].contains(n)) return summary["metrics"][n];
  return nullptr;
}

std::string cell(const json& v, int decimals, const std::string& unit = "") {
  if (v.is_null()) return "–";
  if (v.is_number()) return fixed(v.get<double>(), decimals) + unit;
  return v.dump();
}

std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot find the mcid executable (/proc/self/exe): " + ec.message());
  return p.string();
}

/// Replaces the lines between the markers of `readme` with `table`.
void updateReadme(const std::string& readme, const std::string& table) {
  const std::string begin = "<!-- mcid reproduce: begin -->", end = "<!-- mcid reproduce: end -->";
  std::ifstream in(readme);
  if (!in) throw InputError("--readme " + readme + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const auto b = s.find(begin), e = s.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw InputError("--readme " + readme + ": no '" + begin + "' ... '" + end + "' block");
  const std::string updated = s.substr(0, b + begin.size()) + "\n" + table + s.substr(e);
  std::ofstream out(readme);
  out << updated;
  if (!out) throw InputError("--readme " + readme + ": cannot write");
}

struct ReproduceLine {
  std::vector<std::string> positionals;
  std::optional<std::string> out, table, readme;
  std::optional<long> jobs;
  bool quick = false;
};

int reproduce(const ReproduceLine& line) {
  if (!line.positionals.empty())
    throw UsageError("unexpected argument '" + line.positionals.front() + "'");
  const config::OutcomeTable table =
      config::loadOutcomeTable(line.table.value_or(config::defaultOutcomeTablePath()));
  const bool quick = line.quick;
  const std::string out_dir =
      std::filesystem::absolute(line.out.value_or("runs/reproduce")).lexically_normal().string();
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (const auto& j = line.jobs) {
    if (*j < 1) throw UsageError("--jobs: expected an integer >= 1");
    jobs = static_cast<int>(*j);
  }
  const std::string figures = out_dir + "/figures";
  std::filesystem::create_directories(figures);
  const std::string mcid = selfExecutable();

  // Every row that can run becomes an `mcid run --plot` (the figures need the log).
  struct Row {
    const config::OutcomeRow* spec;
    RunSpec run;
    bool runnable;
  };
  std::vector<Row> rows;
  std::vector<std::string> commands;
  for (const auto& r : table.rows) {
    if (quick && !r.quick) continue;
    Row row{&r, {}, std::filesystem::exists(r.scenario)};
    row.run.id = r.id;
    row.run.study = "reproduce";
    row.run.condition_label = r.id;
    row.run.scenario = r.scenario;
    row.run.seed = r.seed;
    row.run.sets = r.sets;
    row.run.out_dir = out_dir + "/runs/" + r.id;
    row.run.plot = true;
    if (row.runnable && !runFinished(row.run)) commands.push_back(commandLine(row.run, mcid));
    rows.push_back(std::move(row));
  }
  for (const auto& f : table.cfr_figures) {
    if (quick && !f.quick) continue;
    const std::string png =
        figures + "/fig" + (f.figure < 10 ? "0" : "") + std::to_string(f.figure) + "_cfr.png";
    if (!std::filesystem::exists(png))
      commands.push_back(shellQuote(mcid) + " cfr --plan " + shellQuote(f.plan) + " --png " +
                         shellQuote(png) + " > " + shellQuote(png + ".log") + " 2>&1");
  }
  std::cout << "mcid reproduce: " << rows.size() << " rows" << (quick ? " (--quick)" : "") << ", "
            << commands.size() << " jobs to run, in " << out_dir << std::endl;
  if (!commands.empty()) {
    ParallelOptions options;
    options.jobs = jobs;
    options.label = "mcid reproduce";
    runWithGnuParallel(commands, out_dir, options);
  }

  // Results: the paper's outcome beside mcid's, the figures copied under the paper's numbers.
  json results = {{"table", shown(table.file)}, {"quick", quick}, {"rows", json::array()}};
  std::ostringstream md;
  md << "| section | case | paper | mcid | agrees | final CoM error | ratio error | fall time | "
        "unexpected contacts |\n|---|---|---|---|---|---:|---:|---:|---:|\n";
  int disagreements = 0;
  for (const auto& row : rows) {
    const config::OutcomeRow& r = *row.spec;
    json entry = {{"id", r.id},
                  {"section", r.section},
                  {"description", r.description},
                  {"scenario", shown(r.scenario)},
                  {"sets", r.sets},
                  {"paper", {{"success", r.paper_success}, {"outcome", r.paper_outcome}}}};
    std::string mcid_outcome;
    json agrees = nullptr, summary = nullptr;
    if (!row.runnable) {
      mcid_outcome = "not run: " + shown(r.scenario) + " does not exist yet" +
                     (r.pending.empty() ? "" : " (" + r.pending + ")");
      entry["mcid"] = {{"status", "missing_scenario"}, {"outcome", mcid_outcome}};
    } else {
      summary = readJson(row.run.out_dir + "/summary.json");
      std::string status;
      if (summary.is_null()) {
        status = "error";
        mcid_outcome = "no summary (see " + shown(row.run.out_dir) + "/run.log)";
      } else if (summary.value("fell", false)) {
        status = "fell";
        mcid_outcome = "fell at " + cell(summary["fall_time"], 2, " s");
        if (summary.contains("fall_reason"))
          mcid_outcome += ": " + summary["fall_reason"].get<std::string>();
      } else if (!summary.value("success", false)) {
        status = "missed_criteria";
        mcid_outcome =
            "finished, missed its criteria: " + summary.value("criteria_failure", std::string());
      } else {
        status = "success";
        mcid_outcome = "success";
      }
      if (!summary.is_null()) agrees = summary.value("success", false) == r.paper_success;
      entry["mcid"] = {{"status", status},
                       {"outcome", mcid_outcome},
                       {"summary", summary},
                       {"command", "mcid run " + shown(r.scenario) + [&] {
                          std::string s;
                          for (const auto& set : r.sets) s += " --set " + set;
                          return s;
                        }()}};
    }
    const json com = metric(summary, {"final_com_error_xy", "final_com_error"});
    const json ratio = metric(summary, {"ratio_error_steady_max", "ratio_error_max"});
    const json contacts = metric(summary, {"unexpected_contacts", "unexpected_contact_count"});
    const json fall = summary.is_null() ? json(nullptr) : summary.value("fall_time", json(nullptr));
    entry["metrics"] = {{"final_com_error", com},
                        {"ratio_error", ratio},
                        {"fall_time", fall},
                        {"unexpected_contacts", contacts}};
    entry["agrees"] = agrees;
    if (agrees != true) ++disagreements;
    json figure_list = json::array();
    for (const auto& [number, png] : r.figures) {
      const std::string from = row.run.out_dir + "/" + png;
      const std::string to = figures + "/fig" + (number < 10 ? "0" : "") + std::to_string(number) +
                             "_" + r.id + ".png";
      const bool present = row.runnable && std::filesystem::exists(from);
      if (present)
        std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing);
      figure_list.push_back(
          {{"figure", number}, {"file", present ? shown(to) : ""}, {"present", present}});
    }
    entry["figures"] = figure_list;
    results["rows"].push_back(entry);
    md << "| " << r.section << " | " << r.description << " | "
       << (r.paper_success ? "success" : "failure") << ": " << r.paper_outcome << " | "
       << mcid_outcome << " | "
       << (agrees.is_null()     ? "–"
           : agrees.get<bool>() ? "yes"
                                : "**no**")
       << " | " << cell(com, 3, " m") << " | " << cell(ratio, 3) << " | "
       << (fall.is_null() ? "–" : cell(fall, 2, " s")) << " | " << cell(contacts, 0) << " |\n";
  }
  for (const auto& f : table.cfr_figures) {
    if (quick && !f.quick) continue;
    const std::string png =
        figures + "/fig" + (f.figure < 10 ? "0" : "") + std::to_string(f.figure) + "_cfr.png";
    results["cfr_figures"].push_back({{"figure", f.figure},
                                      {"plan", shown(f.plan)},
                                      {"file", shown(png)},
                                      {"present", std::filesystem::exists(png)}});
  }
  const std::string table_md = md.str();
  {
    std::ofstream out(out_dir + "/results.json");
    out << results.dump(2) << "\n";
    std::ofstream text(out_dir + "/results.md");
    text << "# mcid reproduce" << (quick ? " --quick" : "") << "\n\nThe paper's outcome table ("
         << shown(table.file) << "), measured with the robot configuration's realistic sensing, "
         << "actuation latency and model error. Figures: `figures/figNN_<row>.png`.\n\n"
         << table_md;
    if (!out || !text) throw InputError(out_dir + ": cannot write the results");
  }
  if (const auto& readme = line.readme) updateReadme(*readme, table_md);
  std::cout << table_md << "  " << out_dir << "/results.md, " << out_dir << "/results.json, "
            << figures << "/\n";
  return disagreements == 0 ? 0 : 1;
}

}  // namespace

Job declareReproduce(CLI::App& app) {
  auto line = std::make_shared<ReproduceLine>();
  addPositionals(app, line->positionals);
  addText(app, "out", line->out);
  addInteger(app, "jobs", line->jobs);
  addFlag(app, "quick", line->quick);
  addText(app, "table", line->table);
  addText(app, "readme", line->readme);
  return [line] { return reproduce(*line); };
}

}  // namespace mcid::cli
