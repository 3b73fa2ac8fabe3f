#include "mcid/runner/scenario_run.hpp"

#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "mcid/bullet_sim/initial_configuration.hpp"
#include "mcid/bullet_sim/plant.hpp"
#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/config/scenario_loader.hpp"
#include "mcid/control/controller_params.hpp"
#include "mcid/control/joint_hold_controller.hpp"
#include "mcid/control/whole_body_controller.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"
#include "mcid/planning/hold_plan.hpp"

namespace mcid {

namespace {

/// One entry per controller type of the scenario's `controller.type`. The controller module adds
/// its own (e.g. "wbc") next to "hold".
using ControllerFactory = std::unique_ptr<Controller> (*)(const Scenario&, const Model&);

std::unique_ptr<Controller> makeHoldController(const Scenario& s, const Model& model) {
  return std::make_unique<JointHoldController>(model, s.robot, s.controller.hold);
}

/// The paper's whole-body controller following the scenario's plan (or holding its supports),
/// with the CoM trajectory optimised offline for that plan.
std::unique_ptr<Controller> makeWholeBodyController(const Scenario& s, const Model& model) {
  const ControllerConfig& c = s.controller;
  ContactPlan plan =
      c.plan_file.empty()
          ? holdPlan(model, s.robot, initialConfiguration(model, s.robot, s.initial_state),
                     c.support_surfaces, s.duration + 1.0, c.ratios)
          : config::loadContactPlan(c.plan_file);
  if (c.plan_first_phase > 0) {
    if (c.plan_first_phase >= static_cast<int>(plan.phases.size()))
      throw ConfigError(s.file + ": controller.plan_first_phase: the plan has only " +
                        std::to_string(plan.phases.size()) + " phases");
    plan.phases.erase(plan.phases.begin(), plan.phases.begin() + c.plan_first_phase);
  }
  ComTrajectoryReport report;
  CentroidalReference centroidal = optimizeComTrajectory(plan, {}, &report);
  if (!report.converged)
    std::cerr << "mcid run: warning: the CoM trajectory optimiser stopped early ("
              << report.stop_reason << "), max ZMP error " << report.max_zmp_error << " m\n";
  ControllerParams params = c.wbc;
  params.control_period = 1.0 / s.control_hz;  // the QP budget's default is a fraction of it
  if (!s.wall_clock_qp_budget) {
    // Simulated time is not wall time: a tick the machine's load slows past the budget would get
    // the safe command, and the same run would end differently on a busy machine. Every QP
    // runs to its end; tick_us and deadline_miss still measure the wall clock.
    params.qp.settings.time_limit_us = 0.0;
    params.qp_time_limit_fraction = 0.0;
  }
  return std::make_unique<WholeBodyController>(model, s.robot, std::move(plan),
                                               std::move(centroidal), params);
}

const std::pair<const char*, ControllerFactory> kControllerFactories[] = {
    {"hold", makeHoldController},
    {"wbc", makeWholeBodyController},
};

std::unique_ptr<Controller> makeController(const Scenario& s, const Model& model) {
  for (const auto& [type, make] : kControllerFactories)
    if (s.controller.type == type) return make(s, model);
  throw ConfigError(s.file + ": controller.type: no controller '" + s.controller.type +
                    "' in this build");
}

/// The surfaces whose contacts the scenario plans: the plan's contacts, else the held supports.
/// Contacts anywhere else are reported as unexpected.
std::vector<std::string> expectedSurfaces(const Scenario& s) {
  const ControllerConfig& c = s.controller;
  if (c.type == "wbc" && !c.plan_file.empty()) {
    std::vector<std::string> names;
    for (const PlanContact& pc : config::loadContactPlan(c.plan_file).contacts)
      names.push_back(pc.name);
    return names;
  }
  return c.support_surfaces;
}

/// "LINK,T0,DT,FX,FY,FZ" as a disturbance; InputError naming the text otherwise.
Disturbance parsePush(const std::string& text, const Model& model) {
  const std::string what = "--push " + text;
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() != 6) throw InputError(what + ": expected LINK,T0,DT,FX,FY,FZ");
  if (!model.hasFrame(parts[0])) throw InputError(what + ": unknown link '" + parts[0] + "'");
  double numbers[5];
  for (int k = 0; k < 5; ++k) {
    const std::string& p = parts[static_cast<std::size_t>(k) + 1];
    std::size_t used = 0;
    double value = NAN;
    try {
      value = std::stod(p, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (p.empty() || used != p.size() || !std::isfinite(value))
      throw InputError(what + ": expected a number, got '" + p + "'");
    numbers[k] = value;
  }
  if (numbers[0] < 0.0 || numbers[1] <= 0.0)
    throw InputError(what + ": expected T0 >= 0 and DT > 0");
  Disturbance d;
  d.link = parts[0];
  d.start = numbers[0];
  d.duration = numbers[1];
  d.force = Eigen::Vector3d(numbers[2], numbers[3], numbers[4]);
  return d;
}

}  // namespace

ScenarioRun::ScenarioRun(const RunRequest& request)
    : scenario_(config::loadScenario(request.scenario_file, request.sets)) {
  Scenario& s = scenario_;
  if (const auto& d = request.duration) {
    if (!(*d > 0.0) || !std::isfinite(*d))
      throw InputError("--duration: expected a positive number");
    s.duration = *d;
  }
  if (request.seed) s.seed = *request.seed;
  try {  // the robot config's armature names joints of its URDF
    model_ = std::make_unique<const Model>(buildRobotModel(s.robot));
  } catch (const ModelError& e) {
    throw ConfigError(s.robot_file + ": " + e.what());
  }
  const Model& model = *model_;
  for (const auto& push : request.pushes) s.disturbances.push_back(parsePush(push, model));

  // The plant senses as the scenario says (realistic unless `sensors: ideal`), acts with its
  // actuation latency and simulates the robot as it is (plant.model_error, drawn from the seed);
  // the controller knows the URDF.
  PlantOptions options = plantOptionsFor(s);
  options.expected_surfaces = expectedSurfaces(s);
  try {  // names in the scenario are checked against the model here: say which file
    plant_model_ = std::make_unique<const Model>(plantModelFor(s, model));
    plant_ = std::make_unique<Plant>(*plant_model_, s.robot, s.plant, buildWorld(s.world, s.seed),
                                     options);
    plant_->reset(initialConfiguration(model, s.robot, s.initial_state));
    controller_ = makeController(s, model);
  } catch (const ModelError& e) {
    throw ConfigError(s.file + ": " + e.what());
  } catch (const InputError& e) {
    throw ConfigError(s.file + ": " + e.what());
  }

  ClosedLoopOptions loop_options;
  loop_options.duration = s.duration;
  loop_options.control_hz = s.control_hz;
  loop_options.fall = s.fall;
  loop_options.criteria = s.criteria;
  loop_ = std::make_unique<ClosedLoop>(*plant_, *controller_, loop_options);
  loop_->start();
}

ScenarioRun::~ScenarioRun() = default;

std::string runSummaryJson(const std::string& scenario, const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario;
  j["success"] = s.success();
  j["fell"] = s.fell;
  j["fall_time"] = s.fell ? nlohmann::ordered_json(s.fall_time) : nlohmann::ordered_json(nullptr);
  j["fall_reason"] = s.fall_reason;
  j["criteria_met"] = s.criteria_met;
  j["criteria_failure"] = s.criteria_failure;
  j["sim_time"] = s.sim_time;
  j["wall_time"] = s.wall_time;
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const auto& [name, value] : s.metrics)
    metrics[name] =
        std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
  j["metrics"] = metrics;
  // Contacts with the world that no plan surface explains (arms on guardrails, shoulders on door
  // frames), per link; the log marks them per tick (unexpected_links, unexpected_force, ...).
  nlohmann::ordered_json unexpected = nlohmann::ordered_json::array();
  for (const UnexpectedContactRecord& r : s.unexpected_contacts) {
    nlohmann::ordered_json u;
    u["link"] = r.link;
    u["obstacles"] = r.obstacles;
    u["episodes"] = r.episodes;
    u["first_time"] = r.first_time;
    u["last_time"] = r.last_time;
    u["impulse"] = r.impulse;
    u["max_force"] = r.max_force;
    unexpected.push_back(u);
  }
  j["unexpected_contacts"] = unexpected;
  return j.dump(2);
}

}  // namespace mcid
