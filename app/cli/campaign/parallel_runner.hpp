#pragma once
// Runs shell command lines through GNU parallel (locally with --jobs, or over machines with
// --sshloginfile), with a progress line on a terminal; or writes them as a Slurm job array.

#include <string>
#include <vector>

namespace mcid::cli {

struct ParallelOptions {
  int jobs = 1;              ///< per machine
  std::string sshloginfile;  ///< empty: this machine only
  std::string label;         ///< progress line prefix
};

/// Writes `commands` to `work_dir`/jobs.txt (one per line) and runs them with GNU parallel,
/// keeping its job log in `work_dir`/joblog.txt. On a terminal, stderr shows the runs done of the
/// total and the time left; otherwise nothing is printed. Returns the number of commands that
/// exited with a status other than 0 or 1 (1 is "the run missed its goal", a result). Throws
/// InputError when GNU parallel is missing or cannot start.
int runWithGnuParallel(const std::vector<std::string>& commands,
                       const std::string& work_dir,
                       const ParallelOptions& options);

/// Writes `work_dir`/jobs.txt and a Slurm job-array script running one line per array task
/// (`script_path`). Returns the script's path.
std::string writeSlurmArray(const std::vector<std::string>& commands,
                            const std::string& work_dir,
                            const std::string& job_name,
                            const std::string& merge_command);

/// "1h02m", "4m10s", "12s".
std::string formatDuration(double seconds);

}  // namespace mcid::cli
