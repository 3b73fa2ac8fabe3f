// mcid campaign CAMPAIGN.yaml — Monte-Carlo robustness: one `mcid run` per seed × condition,
// through GNU parallel (or a Slurm job array), merged into fall rates with their intervals.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "campaign/campaign_report.hpp"
#include "campaign/parallel_runner.hpp"
#include "campaign/run_plan.hpp"
#include "commands.hpp"

#include "mcid/config/campaign_loader.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::cli {

const char* const kCampaignUsage =
    "usage: mcid campaign CAMPAIGN.yaml [--out DIR] [--jobs N] [--sshloginfile FILE]\n"
    "                     [--emit-slurm | --merge | --dry-run] [--keep-logs]\n"
    "\n"
    "Runs every run of the campaign (studies x grid conditions x seeds, pushes drawn per seed;\n"
    "format in docs/campaigns.md) as one `mcid run` each through GNU parallel, then merges their\n"
    "summaries into DIR/runs.jsonl and DIR/report.md (fall rate per condition with 95 % Wilson\n"
    "intervals) and DIR/push_recovery_<study>.png. Runs that already have a summary are not run\n"
    "again: an interrupted campaign resumes.\n"
    "  --out DIR            output directory (default: runs/campaigns/<campaign name>)\n"
    "  --jobs N             runs at once on each machine (default: the number of cores)\n"
    "  --sshloginfile FILE  spread the runs over the machines of FILE (GNU parallel's format;\n"
    "                       each machine needs mcid at the same path and the same DIR, e.g. NFS)\n"
    "  --emit-slurm         write DIR/campaign.slurm (a job array, one run per task) and stop\n"
    "  --merge              run nothing: merge the summaries there are (after Slurm or ssh)\n"
    "  --dry-run            print the runs' command lines and stop\n"
    "  --keep-logs          keep each run's log.h5 (default: summaries only)\n"
    "exit status: 0 every run finished and every study met its goal, 1 a goal was missed or runs\n"
    "have no summary, 2 bad input\n";

namespace {

std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot find the mcid executable (/proc/self/exe): " + ec.message());
  return p.string();
}

struct CampaignLine {
  std::vector<std::string> positionals;
  std::optional<std::string> out, sshloginfile;
  std::optional<long> jobs;
  bool emit_slurm = false, merge = false, dry_run = false, keep_logs = false;
};

int campaign(const CampaignLine& line) {
  const std::string path = onlyPositional(line.positionals, "CAMPAIGN.yaml");
  if (int(line.emit_slurm) + int(line.merge) + int(line.dry_run) > 1)
    throw UsageError("--emit-slurm, --merge and --dry-run exclude each other");
  const config::Campaign campaign = config::loadCampaign(path);
  const std::string out_dir =
      std::filesystem::absolute(line.out.value_or("runs/campaigns/" + campaign.name))
          .lexically_normal()
          .string();
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (const auto& j = line.jobs) {
    if (*j < 1) throw UsageError("--jobs: expected an integer >= 1");
    jobs = static_cast<int>(*j);
  }

  std::vector<RunSpec> runs = expandCampaign(campaign, out_dir);
  for (auto& r : runs) r.keep_log = line.keep_logs;
  const std::string mcid = selfExecutable();
  std::vector<std::string> pending;
  for (const auto& r : runs)
    if (!runFinished(r)) pending.push_back(commandLine(r, mcid));

  if (line.dry_run) {
    for (const auto& r : runs) std::cout << commandLine(r, mcid) << "\n";
    return 0;
  }
  std::filesystem::create_directories(out_dir);
  std::cout << "mcid campaign " << campaign.name << ": " << runs.size() << " runs, "
            << pending.size() << " to run, in " << out_dir << std::endl;
  if (line.emit_slurm) {
    const std::string merge = "mcid campaign " + path + " --out " + out_dir + " --merge";
    const std::string script = writeSlurmArray(pending, out_dir, "mcid-" + campaign.name, merge);
    std::cout << "  " << script << ": sbatch it, then merge with: " << merge << "\n";
    return 0;
  }
  if (!line.merge && !pending.empty()) {
    ParallelOptions options;
    options.jobs = jobs;
    options.sshloginfile = line.sshloginfile.value_or("");
    options.label = "mcid campaign " + campaign.name;
    runWithGnuParallel(pending, out_dir, options);
  }

  const CampaignOutcome outcome = writeCampaignReport(campaign, runs, out_dir);
  for (const auto& c : outcome.conditions) {
    const auto [lo, hi] = wilsonInterval(c.falls, c.with_summary);
    std::printf("  %s [%s]: %d/%d fell (%.1f %%, 95 %% interval %.1f-%.1f %%)%s\n", c.study.c_str(),
                c.condition.c_str(), c.falls, c.with_summary, 100.0 * c.fallRate(), 100.0 * lo,
                100.0 * hi,
                c.missed > 0 ? (", " + std::to_string(c.missed) + " missed criteria").c_str() : "");
  }
  std::cout << "  " << out_dir << "/report.md, " << out_dir << "/runs.jsonl\n";
  if (outcome.errors > 0)
    std::cout << "  " << outcome.errors << " runs have no summary (see their run.log)\n";
  for (const auto& g : outcome.goal_failures) std::cout << "  goal missed: " << g << "\n";
  return outcome.errors == 0 && outcome.goal_failures.empty() ? 0 : 1;
}

}  // namespace

Job declareCampaign(CLI::App& app) {
  auto line = std::make_shared<CampaignLine>();
  addPositionals(app, line->positionals);
  addText(app, "out", line->out);
  addInteger(app, "jobs", line->jobs);
  addText(app, "sshloginfile", line->sshloginfile);
  addFlag(app, "emit-slurm", line->emit_slurm);
  addFlag(app, "merge", line->merge);
  addFlag(app, "dry-run", line->dry_run);
  addFlag(app, "keep-logs", line->keep_logs);
  return [line] { return campaign(*line); };
}

}  // namespace mcid::cli
