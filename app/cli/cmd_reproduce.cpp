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
#include "campaign/reproduce_table.hpp"
#include "campaign/run_plan.hpp"
#include "commands.hpp"
#include <nlohmann/json.hpp>

#include "mcid/config/outcome_table_loader.hpp"
#include "mcid/config/paths.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::cli {

const char* const kReproduceUsage =
    "usage: mcid reproduce [--out DIR] [--jobs N] [--quick] [--table FILE] [--readme FILE]\n"
    "       mcid reproduce --check-readme FILE [--table FILE]\n"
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
    "  --check-readme FILE  run nothing: exit 1 unless the table between FILE's markers is in the\n"
    "                 format this generator writes for the outcome table (rows, cells, the paper)\n"
    "exit status: 0 every row agrees with the paper, 1 a row differs or could not run, 2 bad "
    "input\n";

namespace {

using nlohmann::json;

std::string shown(const std::string& path) {
  const std::string root = config::dataRoot() + "/";
  return path.rfind(root, 0) == 0 ? path.substr(root.size()) : path;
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

std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot find the mcid executable (/proc/self/exe): " + ec.message());
  return p.string();
}

struct ReproduceLine {
  std::vector<std::string> positionals;
  std::optional<std::string> out, table, readme, check_readme;
  std::optional<long> jobs;
  bool quick = false;
};

int reproduce(const ReproduceLine& line) {
  if (!line.positionals.empty())
    throw UsageError("unexpected argument '" + line.positionals.front() + "'");
  const config::OutcomeTable table =
      config::loadOutcomeTable(line.table.value_or(config::defaultOutcomeTablePath()));
  if (const auto& readme = line.check_readme) {
    // Runs nothing: is the README's generated block what this generator writes?
    const std::string problem = checkReproduceBlock(table, readmeBlock(*readme));
    if (problem.empty()) {
      std::cout << *readme << ": the `mcid reproduce` table is in the generator's format\n";
      return 0;
    }
    std::cout << *readme
              << ": the `mcid reproduce` table differs from the generator's format: " << problem
              << "\n(regenerate it: mcid reproduce --readme " << *readme << ")\n";
    return 1;
  }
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
  md << reproduceTableHead(table, rows.size(), quick);
  int disagreements = 0;
  for (const auto& row : rows) {
    const config::OutcomeRow& r = *row.spec;
    json entry = {{"id", r.id},
                  {"section", r.section},
                  {"description", r.description},
                  {"scenario", shown(r.scenario)},
                  {"sets", r.sets},
                  {"paper", {{"success", r.paper_success}, {"outcome", r.paper_outcome}}}};
    RowOutcome outcome;
    json summary = nullptr;
    if (!row.runnable) {
      outcome.status = "missing_scenario";
      outcome.text = "not run: " + shown(r.scenario) + " does not exist yet" +
                     (r.pending.empty() ? "" : " (" + r.pending + ")");
      entry["mcid"] = {{"status", outcome.status}, {"outcome", outcome.text}};
    } else {
      summary = readJson(row.run.out_dir + "/summary.json");
      outcome = outcomeOfRun(summary, shown(row.run.out_dir));
      entry["mcid"] = {{"status", outcome.status},
                       {"outcome", outcome.text},
                       {"summary", summary},
                       {"command", "mcid run " + shown(r.scenario) + [&] {
                          std::string s;
                          for (const auto& set : r.sets) s += " --set " + set;
                          return s;
                        }()}};
    }
    entry["metrics"] = {{"final_com_error", outcome.final_com_error},
                        {"ratio_error", outcome.ratio_error},
                        {"fall_time", outcome.fall_time},
                        {"unexpected_contacts", outcome.unexpected_contacts}};
    const json agrees = agreesWithPaper(r, outcome);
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
    md << reproduceTableRow(r, outcome);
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
    text << "# mcid reproduce" << (quick ? " --quick" : "") << "\n\n"
         << table_md << "\nFigures: `figures/figNN_<row>.png`.\n";
    if (!out || !text) throw InputError(out_dir + ": cannot write the results");
  }
  if (const auto& readme = line.readme) writeReadmeBlock(*readme, table_md);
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
  addText(app, "check-readme", line->check_readme);
  return [line] { return reproduce(*line); };
}

}  // namespace mcid::cli
