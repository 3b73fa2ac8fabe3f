// mcid run SCENARIO.yaml — a closed-loop scenario in Bullet: log, summary, plots.
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "run_output.hpp"

#include "mcid/bullet_sim/closed_loop.hpp"
#include "mcid/bullet_sim/log_file.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/version.hpp"
#include "mcid/replay/replay_page.hpp"
#include "mcid/replay/run_record.hpp"
#include "mcid/runner/scenario_run.hpp"

namespace mcid::cli {

const char* const kRunUsage =
    "usage: mcid run SCENARIO.yaml [--out DIR] [--duration S] [--seed N] [--set "
    "key.path=value]...\n"
    "                [--push LINK,T0,DT,FX,FY,FZ]... [--log-format h5|csv] [--log-rate HZ]\n"
    "                [--log-precision single|double] [--plot] [--replay] [--no-log]\n"
    "\n"
    "Runs a closed-loop scenario headless in Bullet and writes DIR/summary.json, DIR/log.h5\n"
    "(one row per control tick), DIR/run.json (how the run was made) and, with --plot,\n"
    "DIR/*.png.\n"
    "  --out DIR       output directory (default: runs/<scenario name>)\n"
    "  --duration S    simulated seconds (overrides the scenario's duration)\n"
    "  --seed N        seed of the terrain and the sensor noise\n"
    "  --set K=V       override a scalar of the scenario file by its dotted key path\n"
    "                  (e.g. --set controller.kp_per_effort=8, --set criteria.max_tilt_deg=3)\n"
    "  --push L,T0,DT,FX,FY,FZ  push link L with the world-frame force (FX,FY,FZ) N from T0 for DT "
    "s\n"
    "  --log-format F  h5 (default: HDF5, one compressed dataset per signal; h5py and pandas\n"
    "                  read it) or csv (every double exact, 5x larger)\n"
    "  --log-rate HZ   log every control_hz/HZ-th tick (default: every tick)\n"
    "  --log-precision single (default: float32 signals, float64 time) or double (h5)\n"
    "  --plot          PNG plots via /usr/bin/python3 app/plots/plot_run.py\n"
    "  --replay        DIR/replay.html, the run in a browser (also: mcid replay DIR)\n"
    "  --no-log        write no log (campaigns: the summary is all they read)\n"
    "  (sensing, actuation latency and model error are the robot configuration's realistic ones\n"
    "  unless the scenario says `sensors: ideal`; --set sensors.*, plant.* reach them)\n"
    "exit status: 0 success, 1 the robot fell or missed the scenario's criteria, 2 bad input\n";

namespace {

struct RunLine {
  std::vector<std::string> positionals;
  std::optional<std::string> out;
  std::optional<double> duration;
  std::optional<long> seed;
  std::vector<std::string> sets, pushes;
  std::optional<std::string> log_format, log_precision;
  std::optional<double> log_rate;
  bool plot = false, replay = false, no_log = false;
};

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The log file's options from the command line; throws UsageError on a bad value.
LogFileOptions logOptions(const RunLine& line, const Scenario& s) {
  LogFileOptions options;
  if (line.log_format) {
    try {
      options.format = parseLogFormat(*line.log_format, "--log-format");
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
  }
  if (line.log_precision) {
    if (*line.log_precision != "single" && *line.log_precision != "double")
      throw UsageError("--log-precision: expected single or double, got '" + *line.log_precision +
                       "'");
    if (options.format == LogFormat::kCsv)
      throw UsageError("--log-precision applies to the h5 log (the CSV keeps every double)");
    options.double_precision = *line.log_precision == "double";
  }
  double log_hz = s.control_hz;
  if (line.log_rate) {
    const double stride = s.control_hz / *line.log_rate;
    if (!(*line.log_rate > 0.0) || stride < 1.0 - 1e-9 ||
        std::abs(stride - std::round(stride)) > 1e-9)
      throw UsageError("--log-rate: expected a rate that divides the control rate (" +
                       formatNumber(s.control_hz) + " Hz), got " + formatNumber(*line.log_rate));
    options.row_stride = static_cast<int>(std::lround(stride));
    log_hz = *line.log_rate;
  }
  options.numeric_attributes = {{"control_hz", s.control_hz}, {"log_hz", log_hz}};
  options.attributes = {{"scenario", s.name},
                        {"scenario_file", s.file},
                        {"robot_file", s.robot_file},
                        {"mcid_version", std::string(version())}};
  return options;
}

int run(const RunLine& line) {
  const std::string path = onlyPositional(line.positionals, "SCENARIO.yaml");
  if ((line.plot || line.replay) && line.no_log)
    throw UsageError(std::string(line.plot ? "--plot" : "--replay") +
                     " reads the log: it cannot go with --no-log");
  RunRequest request;
  request.scenario_file = path;
  request.sets = line.sets;
  request.pushes = line.pushes;
  if (const auto& d = line.duration) {
    if (*d <= 0.0) throw UsageError("--duration: expected a positive number");
    request.duration = *d;
  }
  if (const auto& seed = line.seed) {
    if (*seed < 0) throw UsageError("--seed: expected an integer >= 0");
    request.seed = static_cast<std::uint64_t>(*seed);
  }
  ScenarioRun scenario_run(request);
  const Scenario& s = scenario_run.scenario();
  ClosedLoop& loop = scenario_run.loop();

  const std::string out_dir = line.out.value_or("runs/" + s.name);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError("--out " + out_dir + ": cannot create the directory: " + ec.message());
  const LogFileOptions log_options = logOptions(line, s);
  const std::string log_name = std::string("log.") + logFileExtension(log_options.format);
  // A log of the other format left by an earlier run would be read in place of this one.
  for (const char* stale : {"log.h5", "log.csv"})
    if (log_name != stale) std::filesystem::remove(std::filesystem::path(out_dir) / stale, ec);
  RunRecord record;
  record.scenario_file = path;
  record.sets = line.sets;
  record.pushes = line.pushes;
  record.seed = s.seed;
  record.duration = s.duration;
  record.log = line.no_log ? std::string() : log_name;
  record.log_hz = s.control_hz / log_options.row_stride;
  writeRunRecord(out_dir + "/run.json", record);
  RunSummary summary;
  const double cpu_start = processCpuSeconds();
  {
    std::unique_ptr<LogFileWriter> log;  // none with --no-log
    if (!line.no_log)
      log = std::make_unique<LogFileWriter>(out_dir + "/" + log_name, loop.registry().names(),
                                            log_options);
    ProgressBar bar("mcid run " + s.name);
    summary = loop.run([&](double f) { bar.update(f); },
                       [&](const LogBuffer& rows) {
                         if (log) log->append(rows);
                       });
    bar.finish();
    if (log) log->close();
  }
  // CPU time of every thread (the loop and the log writer): the cost of the run on a shared
  // machine, where wall time also counts other processes.
  record.cpu_time = processCpuSeconds() - cpu_start;
  record.sim_time = summary.sim_time;
  writeRunRecord(out_dir + "/run.json", record);
  writeRunSummary(out_dir + "/summary.json", s.name, summary);
  if (line.plot) plotRun(out_dir);
  if (line.replay) writeReplay(out_dir, out_dir + "/replay.html");

  std::cout << s.name << ": " << (summary.success() ? "success" : "FAILED");
  if (summary.fell)
    std::cout << " (fell at " << summary.fall_time << " s: " << summary.fall_reason << ")";
  else if (!summary.criteria_met)
    std::cout << " (" << summary.criteria_failure << ")";
  std::cout << ", " << summary.sim_time << " s simulated in " << summary.wall_time << " s";
  for (const auto& [name, value] : summary.metrics)
    if (name == "real_time_factor") std::cout << " (" << value << "x real time)";
  if (!summary.unexpected_contacts.empty()) {
    std::cout << "\n  unexpected contacts:";
    for (const UnexpectedContactRecord& r : summary.unexpected_contacts) {
      std::cout << " " << r.link << " (" << r.episodes << "x from " << r.first_time << " s, "
                << r.impulse << " N·s";
      for (const auto& o : r.obstacles) std::cout << ", " << o;
      std::cout << ")";
    }
  }
  std::cout << "\n  " << out_dir << "/summary.json"
            << (line.no_log ? std::string() : ", " + out_dir + "/" + log_name)
            << (line.replay ? ", " + out_dir + "/replay.html" : std::string()) << "\n";
  return summary.success() ? 0 : 1;
}

}  // namespace

Job declareRun(CLI::App& app) {
  auto line = std::make_shared<RunLine>();
  addPositionals(app, line->positionals);
  addText(app, "out", line->out);
  addNumber(app, "duration", line->duration);
  addInteger(app, "seed", line->seed);
  addRepeated(app, "set", line->sets);
  addRepeated(app, "push", line->pushes);
  addText(app, "log-format", line->log_format);
  addNumber(app, "log-rate", line->log_rate);
  addText(app, "log-precision", line->log_precision);
  addFlag(app, "plot", line->plot);
  addFlag(app, "replay", line->replay);
  addFlag(app, "no-log", line->no_log);
  return [line] { return run(*line); };
}

}  // namespace mcid::cli
