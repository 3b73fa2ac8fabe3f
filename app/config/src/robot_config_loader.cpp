#include "mcid/config/robot_config_loader.hpp"

#include <cmath>
#include <filesystem>

#include "armature_reader.hpp"
#include "yaml_node.hpp"

#include "mcid/config/paths.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::config {

namespace {

ContactSurfaceConfig readSurface(const YamlNode& n) {
  n.allowOnly({"name", "frame", "vertices", "friction", "kind"});
  ContactSurfaceConfig s;
  s.name = n["name"].asString();
  s.frame = n["frame"].asString();
  s.friction = n.getDouble("friction", s.friction);
  s.kind = n.getEnum("kind", s.kind);
  if (s.friction < 0.0) n["friction"].fail("friction coefficient must be >= 0");
  const YamlNode vertices = n["vertices"];
  if (vertices.size() < 3) vertices.fail("a contact polygon needs at least 3 vertices");
  for (std::size_t i = 0; i < vertices.size(); ++i)
    s.vertices.emplace_back(vertices.at(i).asVector(2));
  // Counter-clockwise, non-degenerate: twice the signed area must be clearly positive.
  double area2 = 0.0;
  for (std::size_t i = 0; i < s.vertices.size(); ++i) {
    const auto& a = s.vertices[i];
    const auto& b = s.vertices[(i + 1) % s.vertices.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  if (area2 <= 1e-10) vertices.fail("polygon must be counter-clockwise with non-zero area");
  return s;
}

double armatureValue(const YamlNode& n) {
  const double value = n.asDouble();
  if (!(std::isfinite(value) && value >= 0.0)) n.fail("armature must be finite and >= 0");
  return value;
}

}  // namespace

ArmatureConfig readArmature(const YamlNode& n, ArmatureConfig a) {
  n.allowOnly({"enabled", "default", "joints"});
  a.enabled = n.getBool("enabled", a.enabled);
  if (n.has("default")) a.default_armature = armatureValue(n["default"]);
  if (n.has("joints")) {
    const YamlNode joints = n["joints"];
    if (!joints.isMap()) joints.fail("expected a map joint name -> armature (kg·m²)");
    for (const auto& joint : joints.keys()) {
      const double value = armatureValue(joints[joint]);
      bool replaced = false;
      for (auto& [name, v] : a.joints)
        if (name == joint) v = value, replaced = true;
      if (!replaced) a.joints.emplace_back(joint, value);
    }
  }
  return a;
}

RobotConfig loadRobotConfig(const std::string& yaml_path) {
  const YamlNode root = YamlNode::loadFile(yaml_path);
  // `plant` and `sensors` belong to the plant loaders (plant_config_loader, sensors_reader).
  root.allowOnly({"name", "urdf", "meshes", "default_base_height", "default_posture", "imu",
                  "surfaces", "force_sensors", "armature", "plant", "sensors"});
  RobotConfig cfg;
  cfg.name = root["name"].asString();
  cfg.urdf_path = resolveRelativeTo(root["urdf"].asString(), yaml_path);
  if (!std::filesystem::exists(cfg.urdf_path))
    root["urdf"].fail("URDF file not found: " + cfg.urdf_path);
  if (root.has("meshes")) {
    const YamlNode meshes = root["meshes"];
    meshes.allowOnly({"packages", "collision_hulls"});
    if (meshes.has("packages")) {
      const YamlNode packages = meshes["packages"];
      if (!packages.isMap()) packages.fail("expected a map package name -> folder");
      for (const auto& name : packages.keys()) {
        const std::string folder = resolveRelativeTo(packages[name].asString(), yaml_path);
        if (!std::filesystem::is_directory(folder))
          packages[name].fail("folder not found: " + folder);
        cfg.meshes.packages.emplace_back(name, folder);
      }
    }
    if (meshes.has("collision_hulls")) {
      cfg.meshes.collision_hulls =
          resolveRelativeTo(meshes["collision_hulls"].asString(), yaml_path);
      const std::string folder =
          std::filesystem::path(cfg.meshes.collision_hulls).parent_path().string();
      if (!std::filesystem::is_directory(folder))
        meshes["collision_hulls"].fail("folder not found: " + folder);
    }
  }
  cfg.default_base_height = root.getDouble("default_base_height", cfg.default_base_height);
  if (root.has("default_posture")) {
    const YamlNode posture = root["default_posture"];
    for (const auto& joint : posture.keys())
      cfg.default_posture.emplace_back(joint, posture[joint].asDouble());
  }
  if (root.has("armature")) cfg.armature = readArmature(root["armature"]);
  if (root.has("imu")) {
    const YamlNode imu = root["imu"];
    imu.allowOnly({"frame"});
    cfg.imu.frame = imu["frame"].asString();
  }
  const YamlNode surfaces = root["surfaces"];
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    cfg.surfaces.push_back(readSurface(surfaces.at(i)));
    for (std::size_t j = 0; j + 1 < cfg.surfaces.size(); ++j)
      if (cfg.surfaces[j].name == cfg.surfaces.back().name)
        surfaces.at(i)["name"].fail("duplicate surface name '" + cfg.surfaces.back().name + "'");
  }
  if (root.has("force_sensors")) {
    const YamlNode sensors = root["force_sensors"];
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      const YamlNode s = sensors.at(i);
      s.allowOnly({"name", "frame", "surface"});
      ForceSensorConfig f{s["name"].asString(), s["frame"].asString(), s["surface"].asString()};
      if (cfg.surfaceIndex(f.surface) < 0) s["surface"].fail("unknown surface '" + f.surface + "'");
      cfg.force_sensors.push_back(f);
    }
  }
  return cfg;
}

}  // namespace mcid::config
