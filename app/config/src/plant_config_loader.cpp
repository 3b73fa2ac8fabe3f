#include "mcid/config/plant_config_loader.hpp"

#include <utility>

#include "plant_config_reader.hpp"

#include "mcid/config/robot_config_loader.hpp"

namespace mcid::config {

namespace {

void readFriction(const YamlNode& n, JointFrictionParams& p) {
  n.allowOnly({"static", "kinetic", "viscous", "breakaway_velocity"});
  p.static_torque = n.getDouble("static", p.static_torque);
  p.kinetic_torque = n.getDouble("kinetic", p.kinetic_torque);
  p.viscous = n.getDouble("viscous", p.viscous);
  p.breakaway_velocity = n.getDouble("breakaway_velocity", p.breakaway_velocity);
  if (p.static_torque < 0.0) n["static"].fail("expected a number >= 0");
  if (p.kinetic_torque < 0.0 || p.kinetic_torque > p.static_torque)
    n.fail("expected 0 <= kinetic <= static");
  if (p.viscous < 0.0) n["viscous"].fail("expected a number >= 0");
  if (p.breakaway_velocity <= 0.0) n.fail("expected breakaway_velocity > 0");
}

}  // namespace

void readPlantConfig(const YamlNode& plant, const RobotConfig& robot, PlantConfig& cfg) {
  if (plant.isNull()) return;
  plant.allowOnly({"joint_friction", "contact", "link_friction", "solver_iterations", "fixed_base",
                   "actuation_latency_ticks", "model_error"});
  if (plant.has("joint_friction")) {
    const YamlNode f = plant["joint_friction"];
    f.allowOnly({"enabled", "default", "overrides"});
    cfg.friction_enabled = f.getBool("enabled", cfg.friction_enabled);
    if (f.has("default")) readFriction(f["default"], cfg.friction);
    if (f.has("overrides")) {
      const YamlNode overrides = f["overrides"];
      if (!overrides.isMap()) overrides.fail("expected a map joint name -> friction parameters");
      for (const auto& joint : overrides.keys()) {
        JointFrictionParams p = cfg.frictionFor(joint);  // unspecified fields keep their value
        readFriction(overrides[joint], p);
        bool replaced = false;
        for (auto& [name, params] : cfg.friction_overrides)
          if (name == joint) params = p, replaced = true;
        if (!replaced) cfg.friction_overrides.emplace_back(joint, p);
      }
    }
  }
  if (plant.has("contact")) {
    const YamlNode contact = plant["contact"];
    if (!contact.isMap()) contact.fail("expected a map surface name -> {stiffness, damping}");
    for (const auto& surface : contact.keys()) {
      const YamlNode s = contact[surface];
      if (robot.surfaceIndex(surface) < 0) s.fail("unknown contact surface '" + surface + "'");
      s.allowOnly({"stiffness", "damping"});
      ContactCompliance c;
      c.stiffness = nonNegative(s, "stiffness", 0.0);
      c.damping = nonNegative(s, "damping", 0.0);
      bool replaced = false;
      for (auto& [name, value] : cfg.surface_compliance)
        if (name == surface) value = c, replaced = true;
      if (!replaced) cfg.surface_compliance.emplace_back(surface, c);
    }
  }
  cfg.link_friction = nonNegative(plant, "link_friction", cfg.link_friction);
  cfg.solver_iterations = plant.getInt("solver_iterations", cfg.solver_iterations);
  if (cfg.solver_iterations < 1) plant["solver_iterations"].fail("expected an integer >= 1");
  cfg.fixed_base = plant.getBool("fixed_base", cfg.fixed_base);
  cfg.actuation_latency_ticks =
      plant.getInt("actuation_latency_ticks", cfg.actuation_latency_ticks);
  if (cfg.actuation_latency_ticks < 0 || cfg.actuation_latency_ticks > 100)
    plant["actuation_latency_ticks"].fail("expected an integer in 0..100");
  if (plant.has("model_error")) {
    const YamlNode e = plant["model_error"];
    e.allowOnly({"mass", "com", "inertia"});
    ModelErrorConfig& m = cfg.model_error;
    for (auto [key, value] :
         {std::pair{"mass", &m.mass}, {"com", &m.com}, {"inertia", &m.inertia}}) {
      *value = nonNegative(e, key, *value);
      if (*value >= 1.0) e[key].fail("expected a relative error below 1");
    }
  }
}

PlantConfig loadPlantConfig(const std::string& robot_yaml_path) {
  const RobotConfig robot = loadRobotConfig(robot_yaml_path);
  const YamlNode root = YamlNode::loadFile(robot_yaml_path);
  PlantConfig cfg;
  if (root.has("plant")) readPlantConfig(root["plant"], robot, cfg);
  return cfg;
}

}  // namespace mcid::config
