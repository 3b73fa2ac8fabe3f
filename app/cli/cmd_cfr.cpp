// mcid cfr — CoM feasible regions of a stance, or of every support phase of a contact plan
// together with the plan's CoM and ZMP references (Figure 10 style plot).
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/config/stance_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"
#include "mcid/planning/feasible_region.hpp"
#include "mcid/planning/plan_feasibility.hpp"

namespace mcid::cli {

const char* const kCfrUsage =
    "usage: mcid cfr STANCE.yaml [--json] [--png FILE]\n"
    "       mcid cfr --plan PLAN.yaml [--robot ROBOT.yaml [--limit-margin RAD]] [--json]\n"
    "                [--png FILE]\n"
    "\n"
    "CoM feasible region: where the CoM can be for the robot to stand still on the given\n"
    "contacts (friction pyramids, optional normal-force caps and joint-torque limits), by\n"
    "Bretl-Lall projection with GLPK.\n"
    "\n"
    "  STANCE.yaml   {mass, gravity, contacts: [{name, position: [x,y,z], rpy: [r,p,y],\n"
    "                 vertices: [[x,y],...], friction, max_normal_force}]}; surface frame z = the\n"
    "                 normal into the robot, vertices counter-clockwise (e.g. config/stances/);\n"
    "                 or {robot: ROBOT.yaml, contacts: [{surface, position, rpy, friction,\n"
    "                 max_normal_force}], torque_limits, effort_fraction}: the robot's surfaces\n"
    "                 at its default posture or at the posture reaching the given poses, with\n"
    "                 the joint-torque limits of that posture (config/stances/talos_*.yaml)\n"
    "  --plan PLAN    the region of every phase of a contact plan (e.g. config/plans/), with the\n"
    "                 CoM trajectory optimised for the plan and its desired ZMP\n"
    "  --robot ROBOT  with --plan: per phase, the robot's posture by the stance IK (contacts at\n"
    "                 their placements, CoM over the plan's), the closed chain's CoM mobility\n"
    "                 there (per axis: CoM speed per unit generalised speed holding the\n"
    "                 contacts), the torque-limited region and the planned CoM's margin in it,\n"
    "                 the joint torques at the plan's own\n"
    "                 wrenches and at the best wrenches keeping its vertical ratios\n"
    "  --limit-margin RAD  the stance IK keeps the joints this far inside their range (0)\n"
    "  --json         print JSON: {\"vertices\": [[x,y],...] (CCW), \"lps\", \"time_us\", "
    "\"area\",\n"
    "                 \"status\"}; with --plan {\"phases\": [{..., \"contacts\": [...]}],\n"
    "                 \"com\": [[t,x,y],...], \"zmp\": [[t,x,y],...], \"com_report\": {...}}\n"
    "  --png FILE     draw it (Figure 10 style with --plan), with /usr/bin/python3 + matplotlib\n"
    "                 ($MCID_PYTHON overrides the interpreter)\n"
    "\n"
    "exit status: 0 ok, 1 a region is empty, unbounded or failed, 2 bad input\n";

namespace {

using Json = nlohmann::json;

struct TimedRegion {
  FeasibleRegion region;
  double time_us = 0.0;
};

TimedRegion timedRegion(const StaticStance& stance) {
  const auto t0 = std::chrono::steady_clock::now();
  TimedRegion r{computeFeasibleRegion(stance), 0.0};
  r.time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Json regionJson(const TimedRegion& r) {
  Json vertices = Json::array();
  for (const auto& v : r.region.vertices) vertices.push_back({v.x(), v.y()});
  return {{"vertices", vertices},
          {"lps", r.region.lp_count},
          {"time_us", r.time_us},
          {"area", r.region.area()},
          {"status", toString(r.region.status)}};
}

Json polygonJson(const ContactSurface& s) {
  Json corners = Json::array();
  for (std::size_t k = 0; k < s.vertices.size(); ++k) {
    const Eigen::Vector3d v = s.vertexInWorld(k);
    corners.push_back({v.x(), v.y(), v.z()});
  }
  return {{"name", s.name}, {"corners", corners}};
}

bool regionOk(const FeasibleRegion& r) {
  return r.status == RegionStatus::kOk || r.status == RegionStatus::kDegenerate;
}

// Runs the plot script on the JSON file; returns its exit status.
int runPlotScript(const std::string& json_path, const std::string& png_path) {
  const std::string script =
      (std::filesystem::path(config::dataRoot()) / "planning" / "scripts" / "plot_cfr.py").string();
  if (!std::filesystem::exists(script)) throw InputError("plot script not found: " + script);
  const char* env = std::getenv("MCID_PYTHON");
  const std::string python = env != nullptr && *env != '\0' ? env : "/usr/bin/python3";
  const pid_t pid = fork();
  if (pid == 0) {
    execl(python.c_str(), python.c_str(), script.c_str(), json_path.c_str(), png_path.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

int plot(const Json& doc, const std::string& png) {
  const std::string json_path = png + ".json";
  std::ofstream(json_path) << doc.dump();
  const int rc = runPlotScript(json_path, png);
  std::filesystem::remove(json_path);
  if (rc != 0) {
    std::cerr << "mcid cfr: the plot script failed (exit " << rc
              << "); is matplotlib installed for "
              << "/usr/bin/python3?\n";
    return 1;
  }
  std::cerr << "mcid cfr: wrote " << png << "\n";
  return 0;
}

void printRegion(const TimedRegion& r) {
  std::cout << "status " << toString(r.region.status) << ", " << r.region.vertices.size()
            << " vertices, area " << r.region.area() << " m^2, " << r.region.lp_count << " LPs, "
            << std::fixed << std::setprecision(1) << r.time_us << " us\n"
            << std::setprecision(6);
  for (const auto& v : r.region.vertices) std::cout << "  " << v.x() << " " << v.y() << "\n";
  std::cout.unsetf(std::ios::fixed);
}

int runStance(const std::string& path, bool json, const std::optional<std::string>& png) {
  const StaticStance stance = config::loadStance(path);
  const TimedRegion r = timedRegion(stance);
  Json doc = regionJson(r);
  if (json) {
    std::cout << doc.dump(2) << "\n";
  } else {
    printRegion(r);
  }
  int rc = regionOk(r.region) ? 0 : 1;
  if (rc != 0) std::cerr << "mcid cfr: region is " << toString(r.region.status) << "\n";
  if (png) {
    Json contacts = Json::array();
    for (const auto& c : stance.contacts) contacts.push_back(polygonJson(c));
    doc["contacts"] = contacts;
    doc["title"] = std::filesystem::path(path).filename().string();
    rc = std::max(rc, plot(doc, *png));
  }
  return rc;
}

Json ratiosJson(const Model& model, const JointLoad& load) {
  Json ratios = Json::array();
  for (int j = 0; j < model.jointCount(); ++j)
    ratios.push_back(load.valid ? std::abs(load.torque[j]) / model.effortLimits()[j] : 0.0);
  Json wrenches = Json::array(), shares = Json::array();
  for (std::size_t l = 0; l < load.wrenches.size(); ++l) {
    wrenches.push_back(std::vector<double>(load.wrenches[l].data(), load.wrenches[l].data() + 6));
    shares.push_back(load.vertical_share[static_cast<Eigen::Index>(l)]);
  }
  return {{"valid", load.valid},
          {"worst_ratio", load.worst_ratio},
          {"worst_joint", load.worst_joint >= 0 ? model.jointNames()[load.worst_joint] : ""},
          {"ratios", ratios},
          {"wrenches", wrenches},
          {"vertical_share", shares}};
}

// Per-phase robot feasibility (torque-limited regions replace the friction-only ones).
Json robotFeasibilityJson(const Model& model,
                          const std::vector<PhaseFeasibility>& phases,
                          Json& phase_docs) {
  for (std::size_t k = 0; k < phases.size(); ++k) {
    const PhaseFeasibility& p = phases[k];
    Json& doc = phase_docs[k];
    Json vertices = Json::array();
    for (const auto& v : p.region.vertices) vertices.push_back({v.x(), v.y()});
    doc["friction_area"] = doc["area"];
    doc["vertices"] = vertices;
    doc["area"] = p.region.area();
    doc["status"] = toString(p.region.status);
    doc["lps"] = p.region.lp_count;
    doc["robot"] = {{"reached", p.reached},
                    {"ik_error", p.ik_error},
                    {"joint_range_margin", p.joint_range_margin},
                    {"joint_range_joint", model.jointNames()[p.joint_range_joint]},
                    {"com", {p.com.x(), p.com.y(), p.com.z()}},
                    {"com_margin", p.com_margin},
                    {"com_mobility", {p.com_mobility.x(), p.com_mobility.y(), p.com_mobility.z()}},
                    {"planned_in_pyramids", p.planned_in_pyramids},
                    {"planned", ratiosJson(model, p.planned)},
                    {"best", ratiosJson(model, p.best)},
                    {"q", std::vector<double>(p.q.data(), p.q.data() + p.q.size())}};
  }
  return model.jointNames();
}

void printRobotFeasibility(const Model& model, const std::vector<PhaseFeasibility>& phases) {
  std::cout << "per phase at the stance IK's posture (torque-limited region; worst |tau|/limit):\n"
            << "phase   t_end  IK err   range margin (joint)        CoM margin  CoM mobility x/y/z"
               "  plan's wrenches (joint)         best with its sigma_z (joint)\n";
  for (const PhaseFeasibility& p : phases) {
    auto name = [&](int j) { return j >= 0 ? model.jointNames()[j] : std::string("-"); };
    std::cout << std::setw(5) << p.phase << std::fixed << std::setprecision(2) << std::setw(8)
              << p.start + p.duration << std::scientific << std::setprecision(1) << std::setw(9)
              << p.ik_error << std::fixed << std::setprecision(3) << std::setw(9)
              << p.joint_range_margin << " " << std::left << std::setw(18)
              << name(p.joint_range_joint) << std::right << std::setw(9) << p.com_margin
              << std::setw(8) << p.com_mobility.x() << std::setw(6) << p.com_mobility.y()
              << std::setw(6) << p.com_mobility.z() << std::setprecision(2) << std::setw(8)
              << p.planned.worst_ratio << " " << std::left << std::setw(18)
              << name(p.planned.worst_joint) << std::right
              << (p.planned_in_pyramids ? "      " : " (out)");
    if (p.best.valid)
      std::cout << std::setw(8) << p.best.worst_ratio << " " << name(p.best.worst_joint);
    else
      std::cout << "  infeasible";
    std::cout << "\n";
  }
  std::cout.unsetf(std::ios::fixed | std::ios::scientific);
  std::cout << std::setprecision(6);
}

int runPlan(const std::string& path,
            const std::optional<std::string>& robot_path,
            double limit_margin,
            bool json,
            const std::optional<std::string>& png) {
  const ContactPlan plan = config::loadContactPlan(path);
  Json phases = Json::array();
  bool all_ok = true;
  for (int k = 0; k < static_cast<int>(plan.phases.size()); ++k) {
    StaticStance stance;
    stance.gravity = plan.gravity;
    Json contacts = Json::array();
    for (int j = 0; j < static_cast<int>(plan.phases[k].contacts.size()); ++j) {
      stance.contacts.push_back(plan.surface(k, j));
      contacts.push_back(polygonJson(stance.contacts.back()));
    }
    const TimedRegion r = timedRegion(stance);
    all_ok = all_ok && regionOk(r.region);
    Json p = regionJson(r);
    p["index"] = k;
    p["start"] = plan.phaseStart(k);
    p["duration"] = plan.phases[k].duration;
    p["contacts"] = contacts;
    phases.push_back(p);
  }
  ComTrajectoryReport report;
  const CentroidalReference ref = optimizeComTrajectory(plan, {}, &report);
  std::vector<PhaseFeasibility> robot_phases;
  std::optional<Model> model;
  Json joint_names;
  if (robot_path) {
    const RobotConfig robot = config::loadRobotConfig(*robot_path);
    model.emplace(buildRobotModel(robot));
    PlanFeasibilitySettings settings;
    settings.ik.tolerance = 1e-5;  // as a scenario's initial_state IK
    settings.ik.limit_margin = limit_margin;
    robot_phases = analysePlanFeasibility(*model, robot, plan, ref, settings);
    joint_names = robotFeasibilityJson(*model, robot_phases, phases);
    for (const auto& p : robot_phases) all_ok = all_ok && regionOk(p.region);
  }
  Json com = Json::array(), zmp = Json::array();
  const int every = std::max(1, static_cast<int>(std::lround(0.01 / ref.samplePeriod())));
  for (std::size_t i = 0; i < ref.samples().size(); i += every) {
    const CentroidalState& s = ref.samples()[i];
    com.push_back({s.time, s.com.x(), s.com.y()});
    zmp.push_back({s.time, s.zmp.x(), s.zmp.y()});
  }
  Json doc = {{"plan", plan.name},
              {"phases", phases},
              {"com", com},
              {"zmp", zmp},
              {"com_report",
               {{"converged", report.converged},
                {"evaluations", report.evaluations},
                {"max_zmp_error", report.max_zmp_error},
                {"rms_zmp_error", report.rms_zmp_error}}}};
  if (robot_path) doc["joint_names"] = joint_names;
  if (json) {
    std::cout << doc.dump(2) << "\n";
  } else {
    std::cout << "plan " << plan.name << ": " << plan.phases.size() << " phases, "
              << plan.duration()
              << " s; CoM trajectory: max |ZMP(CoM) - ZMP desired| = " << report.max_zmp_error * 1e3
              << " mm (" << report.stop_reason << ")\n";
    for (const auto& p : phases) {
      std::cout << "phase " << p["index"].get<int>() << " t=" << p["start"].get<double>() << " s:";
      for (const auto& c : p["contacts"]) std::cout << " " << c["name"].get<std::string>();
      std::cout << " -> " << p["status"].get<std::string>() << ", " << p["vertices"].size()
                << " vertices, area " << p["area"].get<double>() << " m^2, " << p["lps"].get<int>()
                << " LPs, " << std::fixed << std::setprecision(1) << p["time_us"].get<double>()
                << " us\n";
      std::cout.unsetf(std::ios::fixed);
      std::cout << std::setprecision(6);
    }
    if (robot_path) printRobotFeasibility(*model, robot_phases);
  }
  int rc = all_ok ? 0 : 1;
  if (!all_ok) std::cerr << "mcid cfr: some phase has no bounded feasible region\n";
  if (png) rc = std::max(rc, plot(doc, *png));
  return rc;
}

}  // namespace

Job declareCfr(CLI::App& app) {
  struct Line {
    std::vector<std::string> positionals;
    bool json = false;
    std::optional<std::string> png, plan, robot;
    std::optional<double> limit_margin;
  };
  auto line = std::make_shared<Line>();
  addPositionals(app, line->positionals);
  addFlag(app, "json", line->json);
  addText(app, "png", line->png);
  addText(app, "plan", line->plan);
  addText(app, "robot", line->robot);
  addNumber(app, "limit-margin", line->limit_margin);
  return [line] {
    if (line->robot && !line->plan) throw UsageError("--robot goes with --plan");
    if (line->limit_margin && !line->robot) throw UsageError("--limit-margin goes with --robot");
    const double margin = line->limit_margin.value_or(0.0);
    if (!(margin >= 0.0 && margin < 1.0))
      throw UsageError("--limit-margin: expected a margin in [0, 1) rad");
    if (line->plan) {
      if (!line->positionals.empty())
        throw UsageError("give either STANCE.yaml or --plan PLAN.yaml, not both");
      return runPlan(*line->plan, line->robot, margin, line->json, line->png);
    }
    return runStance(onlyPositional(line->positionals, "STANCE.yaml"), line->json, line->png);
  };
}

}  // namespace mcid::cli
