#include "mcid/config/stance_loader.hpp"

#include "planning_yaml.hpp"
#include "robot_stance_loader.hpp"

namespace mcid::config {

StaticStance loadStance(const std::string& yaml_path) {
  const YamlNode root = YamlNode::loadFile(yaml_path);
  if (root.has("robot")) return loadRobotStance(root, yaml_path);
  root.allowOnly({"mass", "gravity", "contacts"});
  StaticStance stance;
  stance.mass = root["mass"].asDouble();
  if (stance.mass <= 0.0) root["mass"].fail("mass must be > 0");
  stance.gravity = root.getDouble("gravity", stance.gravity);
  if (stance.gravity <= 0.0) root["gravity"].fail("gravity must be > 0");
  const YamlNode contacts = root["contacts"];
  if (!contacts.isSequence() || contacts.size() == 0)
    contacts.fail("a stance needs at least one contact");
  bool any_cap = false;
  std::vector<double> caps;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const YamlNode c = contacts.at(i);
    c.allowOnly({"name", "position", "rpy", "vertices", "friction", "max_normal_force"});
    ContactSurface s;
    s.name = c["name"].asString();
    s.p_WS = c["position"].asVector(3);
    s.R_WS = readRpy(c);
    s.vertices = readVertices(c["vertices"]);
    s.friction = c.getDouble("friction", s.friction);
    if (s.friction < 0.0) c["friction"].fail("friction coefficient must be >= 0");
    checkAsConfig(yaml_path, [&] { validateContactSurface(s, c.path() + " (" + s.name + ")"); });
    caps.push_back(c.getDouble("max_normal_force", kLpInfinity));
    if (c.has("max_normal_force")) {
      any_cap = true;
      if (caps.back() < 0.0) c["max_normal_force"].fail("max_normal_force must be >= 0");
    }
    for (const auto& other : stance.contacts)
      if (other.name == s.name) c["name"].fail("duplicate contact name '" + s.name + "'");
    stance.contacts.push_back(std::move(s));
  }
  if (any_cap) stance.max_normal_force = caps;
  checkAsConfig(yaml_path, [&] { validateStance(stance); });
  return stance;
}

}  // namespace mcid::config
