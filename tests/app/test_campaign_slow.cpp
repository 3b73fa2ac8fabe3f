// `mcid campaign` and `mcid reproduce` for real (label slow): the smoke campaign through GNU
// parallel, resumed, each run reproduced bit for bit by its own command; the same runs over ssh
// on localhost (the test starts its own sshd); one task of the Slurm array; `reproduce --quick`.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_runner.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pwd.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mcid::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string fresh(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mcid_campaign_slow_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<json> readJsonl(const std::string& path) {
  std::vector<json> out;
  std::ifstream in(path);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(json::parse(l));
  return out;
}

/// What a run's summary says, without what depends on the machine: wall time, and the ticks
/// whose solve overran the control period (counted; with the QP budget off they change nothing).
json physics(json summary) {
  summary.erase("wall_time");
  summary["metrics"].erase("real_time_factor");
  summary["metrics"].erase("deadline_misses");
  return summary;
}

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string kSmoke = sourceRoot() + "/config/campaigns/smoke.yaml";

TEST(CampaignSlow, TheSmokeCampaignRunsResumesAndEachRunIsItsOwnCommand) {
  const std::string out = fresh("smoke");
  const CliResult r = runMcid("campaign " + kSmoke + " --out " + out + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto runs = readJsonl(out + "/runs.jsonl");
  ASSERT_EQ(runs.size(), 10u);
  for (const auto& run : runs) EXPECT_TRUE(run["finished"].get<bool>()) << run["id"];
  const std::string report = readFile(out + "/report.md");
  EXPECT_NE(report.find("| latency=0 | 4 |"), std::string::npos) << report;
  EXPECT_NE(report.find("| latency=2 | 4 |"), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/push_recovery_stand.png"));
  EXPECT_GT(fs::file_size(out + "/push_recovery_stand.png"), 10000u);

  // Resumed: nothing left to run.
  const CliResult again = runMcid("campaign " + kSmoke + " --out " + out + " --jobs 2");
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("10 runs, 0 to run"), std::string::npos) << again.out;

  // A run is deterministic for its seed: its own command line gives the same summary.
  const CliResult plan = runMcid("campaign " + kSmoke + " --out " + out + "/again --dry-run");
  std::string first;
  std::getline(std::istringstream(plan.out) >> std::ws, first);
  ASSERT_EQ(shell(first), 0) << first;
  const json a = json::parse(readFile(out + "/runs/stand/c00/s0001/summary.json"));
  const json b = json::parse(readFile(out + "/again/runs/stand/c00/s0001/summary.json"));
  EXPECT_EQ(physics(a), physics(b));
}

/// sshd on a free port of localhost with throw-away keys; empty `reason()` when it runs.
class LocalSshd {
 public:
  explicit LocalSshd(const std::string& dir) : dir_(dir) {
    if (!fs::exists("/usr/sbin/sshd")) {
      reason_ = "/usr/sbin/sshd is not installed (Debian package openssh-server, scripts/setup.sh)";
      return;
    }
    if (shell("ssh-keygen -q -t ed25519 -N '' -f " + dir +
              "/host_key && ssh-keygen -q -t ed25519 "
              "-N '' -f " +
              dir + "/client_key && cp " + dir + "/client_key.pub " + dir +
              "/authorized_keys && chmod 600 " + dir + "/authorized_keys") != 0) {
      reason_ = "ssh-keygen failed";
      return;
    }
    fs::create_directories("/run/sshd");  // sshd's privilege-separation directory
    for (int attempt = 0; attempt < 5 && pid_ <= 0; ++attempt) {
      port_ = 20000 + (::getpid() * 7 + attempt * 131) % 30000;
      const std::string command =
          "/usr/sbin/sshd -D -e -f /dev/null -o ListenAddress=127.0.0.1 -p " +
          std::to_string(port_) + " -h " + dir + "/host_key -o AuthorizedKeysFile=" + dir +
          "/authorized_keys -o StrictModes=no -o PasswordAuthentication=no -o PidFile=" + dir +
          "/sshd.pid -o PermitRootLogin=prohibit-password > " + dir + "/sshd.log 2>&1";
      const pid_t pid = ::fork();
      if (pid == 0) {
        ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
      }
      for (int k = 0; k < 50; ++k) {  // up to 5 s for it to listen
        ::usleep(100000);
        if (readFile(dir + "/sshd.log").find("Server listening") != std::string::npos) {
          pid_ = pid;
          break;
        }
        if (::waitpid(pid, nullptr, WNOHANG) == pid) break;  // it exited (port taken?)
      }
      if (pid_ <= 0) {
        ::kill(pid, SIGTERM);
        ::waitpid(pid, nullptr, 0);
      }
    }
    if (pid_ <= 0) {
      reason_ = "sshd does not start here: " + readFile(dir + "/sshd.log");
      return;
    }
    login_ = "ssh -p " + std::to_string(port_) + " -i " + dir_ +
             "/client_key -o StrictHostKeyChecking=no -o UserKnownHostsFile=/dev/null "
             "-o BatchMode=yes -o LogLevel=ERROR " +
             std::string(::getpwuid(::getuid())->pw_name) + "@127.0.0.1";
    if (shell(login_ + " true") != 0) reason_ = "cannot log in to the test's own sshd";
  }
  ~LocalSshd() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  const std::string& reason() const { return reason_; }
  const std::string& login() const { return login_; }

 private:
  std::string dir_, reason_, login_;
  int port_ = 0;
  pid_t pid_ = -1;
};

TEST(CampaignSlow, RunsSpreadOverSshWithAnSshLoginFile) {
  const std::string out = fresh("ssh");
  LocalSshd sshd(out);
  if (!sshd.reason().empty()) GTEST_SKIP() << "sshd cannot run here: " << sshd.reason();
  std::ofstream(out + "/machines") << "2/" << sshd.login() << "\n";
  const std::string campaign =
      writeTempFile("ssh.yaml", "name: ssh\nscenario: " + sourceRoot() +
                                    "/config/scenarios/stand.yaml\nseeds: 3\nduration: 1.0\n");
  const CliResult r =
      runMcid("campaign " + campaign + " --out " + out + "/c --sshloginfile " + out + "/machines");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err << readFile(out + "/c/parallel.log");
  // Every run went through ssh (the job log's Host column) and merged into the report.
  const std::string joblog = readFile(out + "/c/joblog.txt");
  int over_ssh = 0;
  for (std::size_t p = joblog.find("ssh -p"); p != std::string::npos;
       p = joblog.find("ssh -p", p + 1))
    ++over_ssh;
  EXPECT_EQ(over_ssh, 3) << joblog;
  EXPECT_EQ(readJsonl(out + "/c/runs.jsonl").size(), 3u);
  EXPECT_NE(readFile(out + "/c/report.md").find("| baseline | 3 | 0 |"), std::string::npos);
}

TEST(CampaignSlow, OneTaskOfTheSlurmArrayRunsItsRun) {
  const std::string out = fresh("slurm");
  const std::string campaign =
      writeTempFile("slurm.yaml", "name: slurm\nscenario: " + sourceRoot() +
                                      "/config/scenarios/stand.yaml\nseeds: 3\nduration: 1.0\n");
  ASSERT_EQ(runMcid("campaign " + campaign + " --out " + out + " --emit-slurm").exit_code, 0);
  ASSERT_EQ(shell("bash -n " + out + "/campaign.slurm"), 0);
  // The array body for task 2, as Slurm would run it.
  ASSERT_EQ(shell("SLURM_ARRAY_TASK_ID=2 bash " + out + "/campaign.slurm"), 0);
  EXPECT_TRUE(fs::exists(out + "/runs/slurm/c00/s0002/summary.json"));
  EXPECT_FALSE(fs::exists(out + "/runs/slurm/c00/s0001/summary.json"));
  // Merging counts the finished task and reports the two others as missing.
  const CliResult merged = runMcid("campaign " + campaign + " --out " + out + " --merge");
  EXPECT_EQ(merged.exit_code, 1);
  EXPECT_NE(merged.out.find("2 runs have no summary"), std::string::npos) << merged.out;
}

TEST(ReproduceSlow, QuickRunsTheFastRowsOfThePaperTable) {
  const std::string out = fresh("reproduce");
  const CliResult r = runMcid("reproduce --quick --jobs 2 --out " + out);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.out << r.err;
  const json results = json::parse(readFile(out + "/results.json"));
  ASSERT_GE(results["rows"].size(), 4u);
  for (const auto& row : results["rows"]) {
    EXPECT_NE(row["mcid"]["status"], "error") << row["id"];
    EXPECT_FALSE(row["agrees"].is_null()) << row["id"];
  }
  // The flat walk as the paper has it, with its Figure 7.
  EXPECT_EQ(results["rows"][0]["id"], "flat");
  EXPECT_EQ(results["rows"][0]["mcid"]["status"], "success");
  EXPECT_LE(results["rows"][0]["metrics"]["final_com_error"].get<double>(), 0.05);
  EXPECT_TRUE(fs::exists(out + "/figures/fig07_flat.png"));
  EXPECT_NE(readFile(out + "/results.md").find("| 5.1 a | 11-step walk, flat floor |"),
            std::string::npos);
  // The README block written from these runs (merged, not rerun) passes the README check.
  const std::string readme = writeTempFile(
      "README.md", "x\n<!-- mcid reproduce: begin -->\n<!-- mcid reproduce: end -->\ny\n");
  const CliResult written = runMcid("reproduce --quick --out " + out + " --readme " + readme);
  EXPECT_NE(written.out.find("0 jobs to run"), std::string::npos) << written.out;
  const CliResult check = runMcid("reproduce --check-readme " + readme);
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
}

}  // namespace
}  // namespace mcid::test
