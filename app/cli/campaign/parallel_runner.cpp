#include "parallel_runner.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mcid/core/errors.hpp"

extern char** environ;

namespace mcid::cli {

namespace {

void writeJobs(const std::vector<std::string>& commands, const std::string& path) {
  std::ofstream out(path);
  for (const auto& c : commands) out << c << "\n";
  if (!out) throw InputError(path + ": cannot write the job list");
}

/// Finished jobs in GNU parallel's job log, and how many exited with 1 / with another failure.
struct JobLogCount {
  int done = 0, missed = 0, errors = 0;
};

JobLogCount readJobLog(const std::string& path) {
  JobLogCount c;
  std::ifstream in(path);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {  // Seq Host Starttime JobRuntime Send Receive Exitval Signal Command
      header = false;
      continue;
    }
    std::istringstream fields(line);
    std::string field;
    int exit_value = 0, signal = 0;
    for (int k = 0; k < 8 && std::getline(fields, field, '\t'); ++k) {
      if (k == 6) exit_value = std::atoi(field.c_str());
      if (k == 7) signal = std::atoi(field.c_str());
    }
    ++c.done;
    if (exit_value == 1 && signal == 0)
      ++c.missed;
    else if (exit_value != 0 || signal != 0)
      ++c.errors;
  }
  return c;
}

}  // namespace

std::string formatDuration(double seconds) {
  const long s = std::max(0L, static_cast<long>(seconds + 0.5));
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lds", s);
  return buffer;
}

int runWithGnuParallel(const std::vector<std::string>& commands,
                       const std::string& work_dir,
                       const ParallelOptions& options) {
  if (commands.empty()) return 0;
  std::filesystem::create_directories(work_dir);
  const std::string jobs = work_dir + "/jobs.txt", joblog = work_dir + "/joblog.txt";
  writeJobs(commands, jobs);
  std::filesystem::remove(joblog);
  std::vector<std::string> argv_text = {"parallel", "--will-cite",
                                        "--halt",   "never",
                                        "--jobs",   std::to_string(std::max(1, options.jobs)),
                                        "--joblog", joblog};
  if (!options.sshloginfile.empty()) {
    if (!std::filesystem::exists(options.sshloginfile))
      throw InputError("--sshloginfile " + options.sshloginfile + ": no such file");
    argv_text.insert(argv_text.end(), {"--sshloginfile", options.sshloginfile});
  }
  argv_text.insert(argv_text.end(), {"::::", jobs});
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  // GNU parallel's own output (the jobs write theirs to run.log files) would interleave with the
  // progress line: it goes to a file, shown if parallel itself fails.
  const std::string parallel_log = work_dir + "/parallel.log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, parallel_log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "parallel", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw InputError(std::string("cannot start GNU parallel (") + std::strerror(spawned) +
                     "): install the Debian package 'parallel' (bash scripts/setup.sh)");

  const bool tty = ::isatty(STDERR_FILENO) == 1;
  const auto begin = std::chrono::steady_clock::now();
  const int total = static_cast<int>(commands.size());
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (tty) {
      const JobLogCount c = readJobLog(joblog);
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
      std::string left = "estimating";
      if (c.done > 0) left = formatDuration(elapsed / c.done * (total - c.done)) + " left";
      std::fprintf(stderr, "\r%s: %d/%d runs, %d missed their goal%s, %s   ", options.label.c_str(),
                   c.done, total, c.missed,
                   c.errors > 0 ? (", " + std::to_string(c.errors) + " errors").c_str() : "",
                   left.c_str());
      std::fflush(stderr);
    }
    if (done == pid) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  if (tty) std::fprintf(stderr, "\n");
  const JobLogCount c = readJobLog(joblog);
  if (c.done < total) {
    std::ifstream in(parallel_log);
    std::stringstream text;
    text << in.rdbuf();
    throw InputError("GNU parallel stopped after " + std::to_string(c.done) + " of " +
                     std::to_string(total) + " runs (" + parallel_log + "):\n" + text.str());
  }
  return c.errors;
}

std::string writeSlurmArray(const std::vector<std::string>& commands,
                            const std::string& work_dir,
                            const std::string& job_name,
                            const std::string& merge_command) {
  std::filesystem::create_directories(work_dir + "/slurm");
  const std::string jobs = std::filesystem::absolute(work_dir + "/jobs.txt").string();
  writeJobs(commands, jobs);
  const std::string script = work_dir + "/campaign.slurm";
  const std::string logs = std::filesystem::absolute(work_dir + "/slurm").string();
  std::ofstream out(script);
  out << "#!/bin/bash\n"
      << "# Slurm job array written by `mcid campaign --emit-slurm`: one array task per line of\n"
      << "# jobs.txt (one `mcid run` each). Submit with `sbatch " << script << "`; when the\n"
      << "# array has finished, merge the summaries (finished runs are not run again):\n"
      << "#   " << merge_command << "\n"
      << "#SBATCH --job-name=" << job_name << "\n"
      << "#SBATCH --array=1-" << commands.size() << "\n"
      << "#SBATCH --ntasks=1\n"
      << "#SBATCH --cpus-per-task=1\n"
      << "#SBATCH --output=" << logs << "/%A_%a.out\n"
      << "set -euo pipefail\n"
      << "jobs='" << jobs << "'\n"
      << "line=$(sed -n \"${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}p\" \"$jobs\")\n"
      << "if [ -z \"$line\" ]; then echo \"no line ${SLURM_ARRAY_TASK_ID} in $jobs\" >&2; exit 2; "
         "fi\n"
      << "# Exit status 1 is a run that fell or missed its criteria: a result, not a failure.\n"
      << "status=0\n"
      << "bash -c \"$line\" || status=$?\n"
      << "[ \"$status\" -le 1 ]\n";
  if (!out) throw InputError(script + ": cannot write the Slurm script");
  out.close();
  std::filesystem::permissions(script, std::filesystem::perms::owner_exec,
                               std::filesystem::perm_options::add);
  return script;
}

}  // namespace mcid::cli
