// mcid bench tick: the cost of the whole control tick on a robot (TALOS by default) with 2 and
// 4 contacts.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include <nlohmann/json.hpp>

#include "mcid/bullet_sim/initial_configuration.hpp"
#include "mcid/config/controller_params_loader.hpp"
#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/config/scenario_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/testing/tick_benchmark.hpp"

namespace mcid::cli {

const char* const kBenchUsage =
    "usage: mcid bench tick [--json] [--ticks N] [--robot ROBOT.yaml] [--stance SCENARIO.yaml]\n"
    "\n"
    "Times the whole control tick (checks, plan, floating-base estimation, model update, tasks\n"
    "and constraints, QP, torque law) of the whole-body controller on the robot standing at its\n"
    "default posture, in closed loop with the rigid-contact plant: 2 contacts (soles, bipedal\n"
    "preset) and 4 contacts (soles and palms, multi-contact preset).\n"
    "Every solve runs to its end: the presets' per-solve time budget (qp.time_limit_fraction) is\n"
    "off here, so a slow tick is timed, not cut into a safe-command tick.\n"
    "Each row has the dense floor beside it, measured in the same run: one dense LLT of that\n"
    "tick's QP Hessian (n x n), timed after every tick; /floor is the tick's median over it.\n"
    "  --json        a list of {\"contacts\", \"variables\", \"median_us\", \"p99_us\", "
    "\"cpu_median_us\",\n"
    "                \"cpu_p99_us\", \"dense_floor_median_us\", \"dense_floor_p99_us\",\n"
    "                \"floor_ratio\", \"stages\": {...}} (wall and thread CPU time)\n"
    "  --ticks N     timed ticks per row (default 3000, after 200 warm-up ticks)\n"
    "  --robot FILE  robot configuration (default: config/robots/talos.yaml); the presets are\n"
    "                config/controllers/<robot name>/{bipedal,multi_contact}.yaml where they\n"
    "                exist (e.g. jvrc1), else config/controllers/{bipedal,multi_contact}.yaml\n"
    "  --stance FILE the 4-contact row's stance: the start (initial_state, whose surface_poses\n"
    "                put the palms on their plates) and ratios of this scenario; default:\n"
    "                config/scenarios/<robot name>/stand_multi_contact.yaml where it exists\n"
    "                (e.g. jvrc1), else section 5.2's stance sized for TALOS\n";

namespace {

/// The robot's own preset (config/controllers/<robot>/<preset>.yaml) if it ships one.
std::string presetFor(const RobotConfig& robot, const std::string& preset) {
  const std::string own = config::controllerPresetPath(robot.name + "/" + preset);
  return std::filesystem::exists(own) ? own : config::controllerPresetPath(preset);
}

/// The 4-contact stance of `file`, or of the robot's own quadruple-support scenario; none: the
/// benchmark's built-in one.
std::optional<FourContactStance> stanceFor(const Model& model,
                                           const RobotConfig& robot,
                                           const std::optional<std::string>& file) {
  std::string path = file.value_or(config::dataRoot() + "/config/scenarios/" + robot.name +
                                   "/stand_multi_contact.yaml");
  if (!file && !std::filesystem::exists(path)) return std::nullopt;
  const Scenario scenario = config::loadScenario(path);
  for (const char* palm : {"left_palm", "right_palm"}) {
    bool placed = false;
    for (const auto& pose : scenario.initial_state.surface_poses) placed |= pose.surface == palm;
    MCID_THROW_UNLESS(placed, InputError, "bench tick: the stance ", path, " puts no ", palm,
                      " on a plate (initial_state.surface_poses)");
  }
  return FourContactStance{initialConfiguration(model, robot, scenario.initial_state),
                           scenario.controller.ratios};
}

struct BenchLine {
  std::vector<std::string> positionals;
  bool json = false;
  std::optional<long> ticks;
  std::optional<std::string> robot;
  std::optional<std::string> stance;
};

int bench(const BenchLine& line) {
  if (line.positionals.empty() || line.positionals[0] != "tick")
    throw UsageError("expected the subcommand 'tick'");
  if (line.positionals.size() > 1)
    throw UsageError("unexpected argument '" + line.positionals[1] + "'");
  const long ticks = line.ticks.value_or(3000);
  if (ticks <= 0) throw UsageError("--ticks must be > 0");
  const RobotConfig robot =
      config::loadRobotConfig(line.robot.value_or(config::defaultRobotConfigPath()));
  const Model model = buildRobotModel(robot);
  const std::optional<FourContactStance> stance = stanceFor(model, robot, line.stance);
  nlohmann::json rows = nlohmann::json::array();
  if (!line.json)
    std::printf("%-9s %-10s %10s %10s %14s %11s %9s %7s   %s\n", "contacts", "variables",
                "median_us", "p99_us", "cpu_median_us", "cpu_p99_us", "floor_us", "/floor",
                "stage medians (us): estimation model tasks qp (solve) torque");
  for (int contacts : {2, 4}) {
    const ControllerParams params =
        config::loadControllerParams(presetFor(robot, contacts == 2 ? "bipedal" : "multi_contact"));
    const TickBenchRow r = runTickBenchmark(model, robot, params, contacts, static_cast<int>(ticks),
                                            stance ? &*stance : nullptr);
    if (line.json) {
      rows.push_back({{"contacts", r.contacts},
                      {"variables", r.variables},
                      {"median_us", r.median_us},
                      {"p99_us", r.p99_us},
                      {"cpu_median_us", r.cpu_median_us},
                      {"cpu_p99_us", r.cpu_p99_us},
                      {"dense_floor_median_us", r.floor_median_us},
                      {"dense_floor_p99_us", r.floor_p99_us},
                      {"floor_ratio", r.floorRatio()},
                      {"ticks", r.ticks},
                      {"safety_events", r.safety_events},
                      {"first_safety_reason", r.first_safety_reason},
                      {"stages",
                       {{"estimation", r.estimation_us},
                        {"model", r.model_us},
                        {"tasks", r.tasks_us},
                        {"qp", r.qp_us},
                        {"qp_solve", r.qp_solve_us},
                        {"torque", r.torque_us}}}});
    } else {
      std::printf(
          "%-9d %-10d %10.1f %10.1f %14.1f %11.1f %9.1f %7.2f   %.1f %.1f %.1f %.1f (%.1f) "
          "%.1f%s\n",
          r.contacts, r.variables, r.median_us, r.p99_us, r.cpu_median_us, r.cpu_p99_us,
          r.floor_median_us, r.floorRatio(), r.estimation_us, r.model_us, r.tasks_us, r.qp_us,
          r.qp_solve_us, r.torque_us, r.safety_events > 0 ? "   (safe-command ticks!)" : "");
    }
  }
  if (line.json) std::cout << rows.dump(2) << "\n";
  return 0;
}

}  // namespace

Job declareBench(CLI::App& app) {
  auto line = std::make_shared<BenchLine>();
  addPositionals(app, line->positionals);
  addFlag(app, "json", line->json);
  addInteger(app, "ticks", line->ticks);
  addText(app, "robot", line->robot);
  addText(app, "stance", line->stance);
  return [line] { return bench(*line); };
}

}  // namespace mcid::cli
