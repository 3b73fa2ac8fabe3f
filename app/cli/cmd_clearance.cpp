// mcid clearance SCENARIO.yaml — how wide the robot is at its start posture, in the height band of
// every passage of the scenario's world (a scaffold's guardrails, an entrance's posts), and the
// clearance that leaves on each side: how the worlds are sized to the robot (paper section 5.1).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include <nlohmann/json.hpp>

#include "mcid/bullet_sim/initial_configuration.hpp"
#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/config/scenario_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/collision_extent.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::cli {

const char* const kClearanceUsage =
    "usage: mcid clearance SCENARIO.yaml [--set key.path=value]... [--slab Z0,Z1]... [--json]\n"
    "\n"
    "The robot's width (world y) at the scenario's start posture — the posture the controller's\n"
    "posture task then holds — within the height band of every passage of the scenario's world\n"
    "(scaffold guardrails, entrance posts), from the collision shapes the plant uses (boxes,\n"
    "cylinders, spheres, mesh convex hulls), and the\n"
    "clearance per side that leaves (inner face minus the robot's reach, each side).\n"
    "  --set K=V       override a scalar of the scenario file (e.g. --set "
    "world.scaffold.width=0.9)\n"
    "  --slab Z0,Z1    also report the width within z0 <= z <= z1 (m, world)\n"
    "  --json          machine-readable output\n";

namespace {

nlohmann::ordered_json extentJson(const Model& model, const SlabExtent& e) {
  nlohmann::ordered_json j;
  j["width"] = e.width();
  j["y_min"] = e.min;
  j["y_max"] = e.max;
  j["left_link"] = e.empty ? "" : model.body(e.max_body).name;
  j["right_link"] = e.empty ? "" : model.body(e.min_body).name;
  return j;
}

std::string describe(const Model& model, const SlabExtent& e) {
  if (e.empty) return "no part of the robot";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.4f m wide (y %+.4f to %+.4f m: ", e.width(), e.min, e.max);
  return buf + model.body(e.min_body).name + " to " + model.body(e.max_body).name + ")";
}

}  // namespace

namespace {

struct ClearanceLine {
  std::vector<std::string> positionals, sets, slabs;
  bool json = false;
};

int run(const ClearanceLine& line) {
  const std::string& path = onlyPositional(line.positionals, "SCENARIO.yaml");
  const Scenario s = config::loadScenario(path, line.sets);
  const Model model = buildRobotModel(s.robot);
  Eigen::VectorXd q;
  WorldGeometry world;
  CollisionHullPoints hulls;  // the mesh colliders, as the plant builds them
  try {
    q = initialConfiguration(model, s.robot, s.initial_state);
    world = buildWorld(s.world, s.seed);
    hulls = loadCollisionHullPoints(model, s.robot.urdf_path, s.robot.meshes);
  } catch (const ModelError& e) {
    throw ConfigError(s.file + ": " + e.what());
  } catch (const InputError& e) {
    throw ConfigError(s.file + ": " + e.what());
  }
  Data data(model);
  forwardKinematics(model, data, q);

  nlohmann::ordered_json out;
  out["scenario"] = s.name;
  out["passages"] = nlohmann::ordered_json::array();
  std::string text = s.name + ": the robot at its start posture\n";
  int skipped = 0;
  for (const Passage& p : world.passages) {
    const SlabExtent e =
        collisionExtentInSlab(model, data, p.z_min, p.z_max, Eigen::Vector3d::UnitY(), &hulls);
    skipped = e.skipped_meshes;
    nlohmann::ordered_json j;
    j["name"] = p.name;
    j["z_min"] = p.z_min;
    j["z_max"] = p.z_max;
    j["gap"] = p.width();
    j["robot"] = extentJson(model, e);
    j["clearance_left"] = e.empty ? nullptr : nlohmann::ordered_json(p.y_left - e.max);
    j["clearance_right"] = e.empty ? nullptr : nlohmann::ordered_json(e.min - p.y_right);
    j["clearance_per_side"] =
        e.empty ? nullptr : nlohmann::ordered_json(0.5 * (p.width() - e.width()));
    out["passages"].push_back(j);
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %s (z %.3f to %.3f m), gap %.4f m: robot ", p.name.c_str(),
                  p.z_min, p.z_max, p.width());
    text += buf + describe(model, e);
    if (!e.empty) {
      std::snprintf(buf, sizeof buf,
                    "; clearance left %.4f m, right %.4f m, centred %.4f m per side",
                    p.y_left - e.max, e.min - p.y_right, 0.5 * (p.width() - e.width()));
      text += buf;
    }
    text += "\n";
  }
  out["slabs"] = nlohmann::ordered_json::array();
  for (const std::string& slab : line.slabs) {
    const auto z = parseNumberList(slab, "--slab " + slab);
    if (z.size() != 2 || !(z[0] <= z[1]))
      throw UsageError("--slab " + slab + ": expected Z0,Z1 with Z0 <= Z1");
    const SlabExtent e =
        collisionExtentInSlab(model, data, z[0], z[1], Eigen::Vector3d::UnitY(), &hulls);
    skipped = e.skipped_meshes;
    nlohmann::ordered_json j;
    j["z_min"] = z[0];
    j["z_max"] = z[1];
    j["robot"] = extentJson(model, e);
    out["slabs"].push_back(j);
    char buf[120];
    std::snprintf(buf, sizeof buf, "  slab z %.3f to %.3f m: robot ", z[0], z[1]);
    text += buf + describe(model, e) + "\n";
  }
  if (world.passages.empty() && line.slabs.empty())
    text += "  (the world has no passage; give --slab Z0,Z1)\n";
  if (skipped > 0)
    text += "  note: " + std::to_string(skipped) + " mesh collision shapes have no hull points\n";
  out["skipped_meshes"] = skipped;
  if (line.json)
    std::cout << out.dump(2) << "\n";
  else
    std::cout << text;
  return 0;
}

}  // namespace

Job declareClearance(CLI::App& app) {
  auto line = std::make_shared<ClearanceLine>();
  addPositionals(app, line->positionals);
  addRepeated(app, "set", line->sets);
  addRepeated(app, "slab", line->slabs);
  addFlag(app, "json", line->json);
  return [line] { return run(*line); };
}

}  // namespace mcid::cli
