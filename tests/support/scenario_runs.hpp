#pragma once
// `mcid run` from tests: shipped scenarios, fresh output directories, summaries and logs.
// Tests that include it link mcid::bullet_sim (the log reader).

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "mcid/bullet_sim/log_file.hpp"

namespace mcid::test {

/// A shipped scenario file (config/scenarios/<name>).
inline std::string scenario(const std::string& name) {
  return sourceRoot() + "/config/scenarios/" + name;
}

/// The run directories of this test process, removed when its tests end without a failure: a
/// walk's full-rate log is ~100 MB and the slow set makes dozens (1.2 GB per run of it, which
/// filled a shared /tmp). A failing test's are kept for its diagnosis, and all of them with
/// MCID_KEEP_TEST_RUNS set.
class RunDirCleanup final : public ::testing::Environment {
 public:
  void TearDown() override {
    if (::testing::UnitTest::GetInstance()->Failed() || std::getenv("MCID_KEEP_TEST_RUNS")) return;
    for (const auto& dir : dirs) {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  }
  std::vector<std::filesystem::path> dirs;
};

/// Registered before main (an inline variable: once per test program), as gtest requires.
inline RunDirCleanup* const kRunDirCleanup =
    static_cast<RunDirCleanup*>(::testing::AddGlobalTestEnvironment(new RunDirCleanup));

/// An empty directory name for this test process; `mcid run --out` creates it.
inline std::string outDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mcid_run_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  kRunDirCleanup->dirs.push_back(dir);
  return dir.string();
}

inline nlohmann::json summaryOf(const std::string& dir) {
  std::ifstream in(dir + "/summary.json");
  return nlohmann::json::parse(in);
}

/// A run's log (log.h5 or log.csv, read by mcid::readLog) as columns.
struct RunLog {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  const std::vector<double>& operator[](const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return columns[i];
    throw std::runtime_error("log: no column " + name);
  }
  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
};

inline RunLog readRunLog(const std::string& dir) {
  const LogTable table = readLog(findRunLog(dir));
  RunLog log;
  log.names = table.names;
  for (Eigen::Index c = 0; c < table.values.cols(); ++c)
    log.columns.emplace_back(table.values.col(c).data(),
                             table.values.col(c).data() + table.values.rows());
  return log;
}

/// `mcid run` overrides for an ideal plant: exact sensors (no noise or bias, no encoder counts,
/// the simulator's joint velocities), no actuation latency, the plant's robot equal to its URDF.
/// For the slow tests that hold README figures measured that way; each says why, and what
/// realistic sensing gives (docs/bullet_sim.md, "What realistic sensing does to the shipped
/// scenarios").
inline const std::string kIdealPlant =
    "--set sensors.noise_scale=0 --set sensors.encoders.resolution=0 "
    "--set sensors.encoders.velocity_from=simulator --set plant.actuation_latency_ticks=0 "
    "--set plant.model_error.mass=0 --set plant.model_error.com=0 "
    "--set plant.model_error.inertia=0";

/// A finished `mcid run` of a shipped scenario.
struct ScenarioRun {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
  std::string dir;
  nlohmann::json summary;
  double metric(const std::string& name) const { return summary["metrics"][name].get<double>(); }
  RunLog log() const { return readRunLog(dir); }
};

/// `mcid run config/scenarios/<file> --out <fresh dir> <extra>`.
inline ScenarioRun runScenario(const std::string& file,
                               const std::string& tag,
                               const std::string& extra = "") {
  ScenarioRun run;
  run.dir = outDir(tag);
  const CliResult r = runMcid("run " + scenario(file) + " --out " + run.dir + " " + extra);
  run.exit_code = r.exit_code;
  run.output = r.out + r.err;
  if (std::filesystem::exists(run.dir + "/summary.json")) run.summary = summaryOf(run.dir);
  return run;
}

}  // namespace mcid::test
