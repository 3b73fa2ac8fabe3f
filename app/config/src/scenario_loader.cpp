#include "mcid/config/scenario_loader.hpp"

#include <cmath>
#include <filesystem>

#include "armature_reader.hpp"
#include "controller_params_reader.hpp"
#include "planning_yaml.hpp"
#include "plant_config_reader.hpp"
#include "sensors_reader.hpp"
#include "yaml_node.hpp"

#include "mcid/config/controller_params_loader.hpp"
#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::config {

namespace {

constexpr double kDegree = M_PI / 180.0;

double positive(const YamlNode& parent, const std::string& key, double fallback) {
  const double v = parent.getDouble(key, fallback);
  if (!(v > 0.0)) parent[key].fail("expected a positive number");
  return v;
}

Eigen::Vector3d vector3(const YamlNode& n) { return n.asVector(3); }

Eigen::Matrix3d rotationRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// --- world ---------------------------------------------------------------------------------------

void readScaffold(const YamlNode& n, ScaffoldParams& p) {
  n.allowOnly({"width", "rail_height", "rail_thickness", "start_x", "length", "post_spacing"});
  p.width = positive(n, "width", p.width);
  p.rail_height = positive(n, "rail_height", p.rail_height);
  p.rail_thickness = positive(n, "rail_thickness", p.rail_thickness);
  p.start_x = n.getDouble("start_x", p.start_x);
  p.length = positive(n, "length", p.length);
  p.post_spacing = positive(n, "post_spacing", p.post_spacing);
}

void readUneven(const YamlNode& n, UnevenParams& p) {
  n.allowOnly({"amplitude", "tile_size", "start_x", "length", "half_width", "entrance",
               "entrance_x", "entrance_width", "entrance_height", "post_thickness"});
  p.amplitude = nonNegative(n, "amplitude", p.amplitude);
  p.tile_size = positive(n, "tile_size", p.tile_size);
  p.start_x = n.getDouble("start_x", p.start_x);
  p.length = positive(n, "length", p.length);
  p.half_width = positive(n, "half_width", p.half_width);
  p.entrance = n.getBool("entrance", p.entrance);
  p.entrance_x = n.getDouble("entrance_x", p.entrance_x);
  p.entrance_width = positive(n, "entrance_width", p.entrance_width);
  p.entrance_height = positive(n, "entrance_height", p.entrance_height);
  p.post_thickness = positive(n, "post_thickness", p.post_thickness);
}

void readGuardrail(const YamlNode& n, GuardrailParams& p) {
  n.allowOnly({"contact_x", "contact_y", "contact_z", "slope_deg", "y_min", "y_max", "plate_width",
               "plate_thickness", "rail_thickness", "post_spacing", "plate_friction"});
  p.contact_x = n.getDouble("contact_x", p.contact_x);
  p.contact_y = n.getDouble("contact_y", p.contact_y);
  p.contact_z = positive(n, "contact_z", p.contact_z);
  p.slope_deg = n.getDouble("slope_deg", p.slope_deg);
  if (!(p.slope_deg >= 0.0 && p.slope_deg < 90.0))
    n["slope_deg"].fail("expected a slope in [0, 90) degrees");
  p.y_min = n.getDouble("y_min", p.y_min);
  p.y_max = n.getDouble("y_max", p.y_max);
  if (p.y_max <= p.y_min) n.fail("expected y_max > y_min");
  p.plate_width = positive(n, "plate_width", p.plate_width);
  p.plate_thickness = positive(n, "plate_thickness", p.plate_thickness);
  p.rail_thickness = positive(n, "rail_thickness", p.rail_thickness);
  p.post_spacing = positive(n, "post_spacing", p.post_spacing);
  p.plate_friction = nonNegative(n, "plate_friction", p.plate_friction);
}

StaticBox readBox(const YamlNode& n, double default_friction) {
  n.allowOnly({"name", "size", "position", "rpy", "friction", "ground"});
  StaticBox b;
  b.name = n["name"].asString();
  b.size = vector3(n["size"]);
  if (b.size.minCoeff() <= 0.0) n["size"].fail("expected three positive numbers");
  b.pose.translation() = vector3(n["position"]);
  if (n.has("rpy")) b.pose.linear() = rotationRpy(vector3(n["rpy"]));
  b.friction = n.has("friction") ? nonNegative(n, "friction", 0.0) : default_friction;
  b.ground = n.getBool("ground", false);
  return b;
}

void readWorldMap(const YamlNode& n, WorldConfig& w) {
  n.allowOnly(
      {"type", "floor_friction", "obstacle_friction", "scaffold", "uneven", "guardrail", "boxes"});
  w.kind = n.getEnum("type", WorldKind::kFlat);
  w.floor_friction = nonNegative(n, "floor_friction", w.floor_friction);
  w.obstacle_friction = nonNegative(n, "obstacle_friction", w.obstacle_friction);
  if (n.has("scaffold")) readScaffold(n["scaffold"], w.scaffold);
  if (n.has("uneven")) readUneven(n["uneven"], w.uneven);
  if (n.has("guardrail")) readGuardrail(n["guardrail"], w.guardrail);
  if (n.has("boxes")) {
    const YamlNode boxes = n["boxes"];
    if (!boxes.isSequence()) boxes.fail("expected a sequence of boxes");
    for (std::size_t i = 0; i < boxes.size(); ++i)
      w.extra_boxes.push_back(readBox(boxes.at(i), w.floor_friction));
  }
}

/// `world:` is either a map or the path of a world file (config/worlds/*.yaml).
WorldConfig readWorld(const YamlNode& n) {
  WorldConfig w;
  if (n.isScalar()) {
    const std::string path = resolveRelativeTo(n.asString(), n.file());
    if (!std::filesystem::exists(path)) n.fail("world file not found: " + path);
    readWorldMap(YamlNode::loadFile(path), w);
  } else {
    readWorldMap(n, w);
  }
  return w;
}

// --- controller ----------------------------------------------------------------------------------

/// A sequence of the robot's contact surface names; an unknown name fails at its index.
std::vector<std::string> readSurfaceNames(const YamlNode& s, const RobotConfig& robot) {
  if (!s.isSequence()) s.fail("expected a sequence of surface names");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < s.size(); ++i) {
    names.push_back(s.at(i).asString());
    if (robot.surfaceIndex(names.back()) < 0)
      s.at(i).fail("unknown contact surface '" + names.back() + "'");
  }
  return names;
}

void readPosture(const YamlNode& n, std::vector<std::pair<std::string, double>>& posture) {
  if (!n.isMap()) n.fail("expected a map joint name -> angle (rad)");
  for (const auto& joint : n.keys()) posture.emplace_back(joint, n[joint].asDouble());
}

void readHoldController(const YamlNode& n, const RobotConfig& robot, ControllerConfig& c) {
  n.allowOnly({"type", "kp_per_effort", "kd_per_effort", "gains", "gravity_compensation",
               "support_surfaces", "target", "posture"});
  JointHoldParams& p = c.hold;
  p.kp_per_effort = nonNegative(n, "kp_per_effort", p.kp_per_effort);
  p.kd_per_effort = nonNegative(n, "kd_per_effort", p.kd_per_effort);
  if (n.has("gains")) {
    const YamlNode gains = n["gains"];
    if (!gains.isMap()) gains.fail("expected a map joint name -> [kp, kd]");
    for (const auto& joint : gains.keys()) {
      const Eigen::VectorXd g = gains[joint].asVector(2);
      if (g.minCoeff() < 0.0) gains[joint].fail("expected gains >= 0");
      p.gain_overrides.push_back({joint, {g[0], g[1]}});
    }
  }
  p.gravity_compensation = n.getBool("gravity_compensation", p.gravity_compensation);
  if (n.has("support_surfaces"))
    p.support_surfaces = readSurfaceNames(n["support_surfaces"], robot);
  p.target = n.getEnum("target", JointHoldParams::Target::kStart);
  if (n.has("posture")) readPosture(n["posture"], p.posture);
}

// The whole-body controller: a preset (config/controllers/<preset>.yaml or a file), the
// scenario's `params` merged over it, then the `--set controller.params.*` overrides.
void readWbcController(const YamlNode& n,
                       const RobotConfig& robot,
                       ControllerConfig& c,
                       const std::vector<std::string>& param_overrides) {
  n.allowOnly(
      {"type", "preset", "params", "plan", "plan_first_phase", "support_surfaces", "ratios"});
  const std::string preset = n.getString("preset", "bipedal");
  std::string preset_path = controllerPresetPath(preset);
  if (!std::filesystem::exists(preset_path)) preset_path = resolveRelativeTo(preset, n.file());
  if (!std::filesystem::exists(preset_path))
    n["preset"].fail("no preset '" + preset + "' (neither " + controllerPresetPath(preset) +
                     " nor " + preset_path + " exists)");
  YamlNode params = YamlNode::loadFile(preset_path);
  if (n.has("params")) {
    // Checked on its own first, so that messages about its keys name the scenario file.
    readControllerParams(n["params"]);
    params = mergeOver(params, n["params"]);
  }
  applyOverrides(params, param_overrides);
  c.wbc = readControllerParams(params);
  const std::string plan = n.getString("plan", "hold");
  if (plan != "hold") {
    c.plan_file = resolveRelativeTo(plan, n.file());
    if (!std::filesystem::exists(c.plan_file))
      n["plan"].fail("plan file not found: " + c.plan_file);
    c.plan_first_phase = n.getInt("plan_first_phase", 0);
    if (c.plan_first_phase < 0) n["plan_first_phase"].fail("expected an integer >= 0");
  }
  c.support_surfaces = robot.footSurfaces();
  if (n.has("support_surfaces"))
    c.support_surfaces = readSurfaceNames(n["support_surfaces"], robot);
  if (n.has("ratios")) {
    const YamlNode r = n["ratios"];
    if (plan != "hold") r.fail("ratios apply to the hold plan only");
    if (!r.isSequence() || r.size() != c.support_surfaces.size())
      r.fail("expected one [sx, sy, sz] per support surface (" +
             std::to_string(c.support_surfaces.size()) + ")");
    for (std::size_t i = 0; i < r.size(); ++i) c.ratios.emplace_back(r.at(i).asVector(3));
    for (int axis = 0; axis < 3; ++axis) {
      double sum = 0.0;
      for (const auto& v : c.ratios) {
        if (v[axis] < 0.0) r.fail("ratios must be >= 0");
        sum += v[axis];
      }
      if (std::abs(sum - 1.0) > 1e-9) r.fail("ratios must sum to 1 along each axis");
    }
  }
}

/// One entry per controller type; a controller module adds its reader here.
struct ControllerReader {
  const char* type;
  void (*read)(const YamlNode&, const RobotConfig&, ControllerConfig&);
};
constexpr ControllerReader kControllerReaders[] = {
    {"hold", readHoldController},
};

ControllerConfig readController(const YamlNode& n,
                                const RobotConfig& robot,
                                const std::vector<std::string>& param_overrides) {
  ControllerConfig c;
  c.type = n["type"].asString();
  if (c.type == "wbc") {
    readWbcController(n, robot, c, param_overrides);
    return c;
  }
  if (!param_overrides.empty())
    throw mcid::ConfigError(n.file() + ": --set " + param_overrides.front() +
                            ": controller.params exists only for controller type wbc");
  std::string known;
  for (const auto& reader : kControllerReaders) {
    if (c.type == reader.type) {
      reader.read(n, robot, c);
      return c;
    }
    known += (known.empty() ? "" : ", ") + std::string(reader.type);
  }
  known += ", wbc";
  n["type"].fail("unknown controller type '" + c.type + "' (known: " + known + ")");
}

// --- the rest ------------------------------------------------------------------------------------

void readInitialState(const YamlNode& n, const RobotConfig& robot, InitialState& s) {
  n.allowOnly(
      {"base_height", "base_xy", "yaw_deg", "posture", "surface_poses", "com_xy", "limit_margin"});
  if (n.has("base_height")) s.base_height = positive(n, "base_height", 1.0);
  if (n.has("base_xy")) s.base_xy = n["base_xy"].asVector(2);
  s.yaw = n.getDouble("yaw_deg", 0.0) * kDegree;
  if (n.has("posture")) readPosture(n["posture"], s.posture);
  if (n.has("surface_poses")) {
    const YamlNode poses = n["surface_poses"];
    if (!poses.isSequence()) poses.fail("expected a sequence of {surface, position, rpy}");
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const YamlNode p = poses.at(i);
      p.allowOnly({"surface", "position", "rpy"});
      SurfacePose sp;
      sp.surface = p["surface"].asString();
      if (robot.surfaceIndex(sp.surface) < 0)
        p["surface"].fail("unknown contact surface '" + sp.surface + "'");
      sp.position = p["position"].asVector(3);
      sp.rotation = readRpy(p);
      s.surface_poses.push_back(sp);
    }
  }
  if (n.has("com_xy")) {
    if (s.surface_poses.empty())
      n["com_xy"].fail("com_xy needs surface_poses (it is an IK target)");
    s.com_xy = n["com_xy"].asVector(2);
  }
  if (n.has("limit_margin")) {
    if (s.surface_poses.empty())
      n["limit_margin"].fail("limit_margin needs surface_poses (it shapes the stance IK)");
    s.limit_margin = n.getDouble("limit_margin", 0.0);
    if (!(s.limit_margin >= 0.0 && s.limit_margin < 1.0))
      n["limit_margin"].fail("expected a margin in [0, 1) rad");
  }
}

Disturbance readDisturbance(const YamlNode& n) {
  n.allowOnly({"link", "start", "duration", "force"});
  Disturbance d;
  d.link = n["link"].asString();
  d.start = nonNegative(n, "start", 0.0);
  d.duration = positive(n, "duration", 0.0);
  d.force = vector3(n["force"]);
  return d;
}

/// The robot configuration's `key:` section (plant, sensors or armature) as the scenario's base:
/// the scenario's own section merged over it, so that `--set plant.x=` and `--set sensors.x=` reach
/// the robot's values. Each part is checked alone first, so messages name the file that holds the
/// culprit. A scalar scenario section (`sensors: ideal`) replaces the robot's.
template <class Check>
void mergeRobotSection(YamlNode& root, const YamlNode& robot_root, const char* key, Check check) {
  const bool scenario_has = root.has(key) && !root[key].isNull();
  if (scenario_has) check(root[key]);
  if (!robot_root.has(key) || (scenario_has && root[key].isScalar())) return;
  check(robot_root[key]);
  const YamlNode merged =
      scenario_has ? mergeOver(robot_root[key], root[key])
                   : mergeOver(robot_root[key], YamlNode(YAML::Node(), root.file(), key));
  root.raw()[key] = merged.raw();
}

}  // namespace

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  YamlNode root = YamlNode::loadFile(path);
  // `controller.params.*` address the controller preset (merged later), the rest this file.
  std::vector<std::string> scenario_overrides, param_overrides;
  const std::string params_prefix = "controller.params.";
  for (const auto& o : overrides) {
    if (o.rfind(params_prefix, 0) == 0)
      param_overrides.push_back(o.substr(params_prefix.size()));
    else
      scenario_overrides.push_back(o);
  }
  // `plant.*` and `sensors.*` may name keys that only the robot configuration has: applied after
  // its sections are merged in.
  std::vector<std::string> early, late;
  for (const auto& o : scenario_overrides)
    (o.rfind("plant.", 0) == 0 || o.rfind("sensors.", 0) == 0 || o.rfind("armature.", 0) == 0
         ? late
         : early)
        .push_back(o);
  applyOverrides(root, early);
  root.allowOnly({"name", "robot", "world", "controller", "duration", "rates", "seed",
                  "initial_state", "disturbances", "sensors", "fall", "criteria",
                  "self_collision_pairs", "plant", "armature", "wall_clock_qp_budget"});
  Scenario s;
  s.file = path;
  s.name = root.has("name") ? root["name"].asString() : std::filesystem::path(path).stem().string();
  s.robot_file = root.has("robot") ? resolveRelativeTo(root["robot"].asString(), path)
                                   : defaultRobotConfigPath();
  if (!std::filesystem::exists(s.robot_file))
    root["robot"].fail("robot configuration not found: " + s.robot_file);
  s.robot = loadRobotConfig(s.robot_file);
  {
    const YamlNode robot_root = YamlNode::loadFile(s.robot_file);
    mergeRobotSection(root, robot_root, "plant", [&](const YamlNode& n) {
      PlantConfig check;
      readPlantConfig(n, s.robot, check);
    });
    mergeRobotSection(root, robot_root, "sensors", [&](const YamlNode& n) {
      Scenario check;
      readSensors(n, s.robot, check);
    });
    mergeRobotSection(root, robot_root, "armature",
                      [&](const YamlNode& n) { readArmature(n, s.robot.armature); });
  }
  applyOverrides(root, late);
  // The robot's drives as the scenario says (`armature.enabled`: a diagnosis switch; the values
  // are the robot's).
  if (root.has("armature")) s.robot.armature = readArmature(root["armature"], s.robot.armature);
  if (root.has("plant")) readPlantConfig(root["plant"], s.robot, s.plant);
  if (root.has("world")) s.world = readWorld(root["world"]);
  s.controller = readController(root["controller"], s.robot, param_overrides);
  s.duration = positive(root, "duration", s.duration);
  s.wall_clock_qp_budget = root.getBool("wall_clock_qp_budget", s.wall_clock_qp_budget);
  if (root.has("rates")) {
    const YamlNode rates = root["rates"];
    rates.allowOnly({"plant_hz", "control_hz"});
    s.plant_hz = positive(rates, "plant_hz", s.plant_hz);
    s.control_hz = positive(rates, "control_hz", s.control_hz);
    const double ratio = s.plant_hz / s.control_hz;
    if (ratio < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-9)
      rates.fail("plant_hz must be an integer multiple of control_hz");
  }
  if (root.has("seed")) {
    const int seed = root["seed"].asInt();
    if (seed < 0) root["seed"].fail("expected an integer >= 0");
    s.seed = static_cast<std::uint64_t>(seed);
  }
  if (root.has("initial_state")) readInitialState(root["initial_state"], s.robot, s.initial_state);
  if (root.has("disturbances")) {
    const YamlNode d = root["disturbances"];
    if (!d.isSequence() && !d.isNull()) d.fail("expected a sequence of disturbances");
    for (std::size_t i = 0; i < d.size(); ++i) s.disturbances.push_back(readDisturbance(d.at(i)));
  }
  if (root.has("sensors")) readSensors(root["sensors"], s.robot, s);
  if (root.has("fall")) {
    const YamlNode f = root["fall"];
    f.allowOnly({"min_base_height", "link_contact"});
    s.fall.min_base_height = nonNegative(f, "min_base_height", s.fall.min_base_height);
    s.fall.link_contact = f.getBool("link_contact", s.fall.link_contact);
  }
  if (root.has("criteria")) {
    const YamlNode c = root["criteria"];
    c.allowOnly({"max_base_drift", "max_tilt_deg", "metrics", "min_metrics"});
    s.criteria.max_base_drift = positive(c, "max_base_drift", s.criteria.max_base_drift);
    if (c.has("metrics")) {
      const YamlNode m = c["metrics"];
      if (!m.isMap()) m.fail("expected a map metric name -> largest allowed value");
      for (const auto& name : m.keys())
        s.criteria.metric_limits.emplace_back(name, m[name].asDouble());
    }
    if (c.has("min_metrics")) {
      const YamlNode m = c["min_metrics"];
      if (!m.isMap()) m.fail("expected a map metric name -> smallest required value");
      for (const auto& name : m.keys())
        s.criteria.metric_minimums.emplace_back(name, m[name].asDouble());
    }
    if (c.has("max_tilt_deg")) s.criteria.max_tilt = positive(c, "max_tilt_deg", 1.0) * kDegree;
  }
  if (root.has("self_collision_pairs")) {
    const YamlNode pairs = root["self_collision_pairs"];
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const YamlNode pair = pairs.at(i);
      if (!pair.isSequence() || pair.size() != 2) pair.fail("expected a pair [link_a, link_b]");
      s.self_collision_pairs.emplace_back(pair.at(0).asString(), pair.at(1).asString());
    }
  }
  return s;
}

}  // namespace mcid::config
