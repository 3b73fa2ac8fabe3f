// A stance of a robot at a posture: the contacts are the robot's own surfaces, placed by forward
// kinematics of its default posture or, when some are given a pose, of the posture the stance IK
// finds for them; optionally with the joint-torque rows of that posture (jet-leg style).
#include "robot_stance_loader.hpp"

#include <optional>
#include <sstream>

#include "planning_yaml.hpp"

#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/hold_plan.hpp"
#include "mcid/planning/joint_torque_limits.hpp"
#include "mcid/planning/stance_posture.hpp"

namespace mcid::config {

namespace {

struct ContactEntry {
  ContactSurfaceConfig surface;
  std::optional<Transform> pose;  ///< where the stance puts it; none: where the posture has it
  double max_normal_force = kLpInfinity;
};

ContactEntry readContact(const YamlNode& c, const RobotConfig& robot) {
  c.allowOnly({"surface", "position", "rpy", "friction", "max_normal_force"});
  const std::string name = c["surface"].asString();
  const int index = robot.surfaceIndex(name);
  if (index < 0) {
    std::ostringstream known;
    for (const auto& s : robot.surfaces) known << " " << s.name;
    c["surface"].fail("unknown surface '" + name + "' (the robot has:" + known.str() + ")");
  }
  ContactEntry e{robot.surfaces[static_cast<std::size_t>(index)], std::nullopt, kLpInfinity};
  e.surface.friction = c.getDouble("friction", e.surface.friction);
  if (e.surface.friction < 0.0) c["friction"].fail("friction coefficient must be >= 0");
  if (c.has("position"))
    e.pose = Transform{readRpy(c), c["position"].asVector(3)};
  else if (c.has("rpy"))
    c["rpy"].fail("rpy needs a position");
  e.max_normal_force = c.getDouble("max_normal_force", kLpInfinity);
  if (e.max_normal_force < 0.0) c["max_normal_force"].fail("max_normal_force must be >= 0");
  return e;
}

}  // namespace

StaticStance loadRobotStance(const YamlNode& root, const std::string& yaml_path) {
  root.allowOnly({"robot", "contacts", "torque_limits", "effort_fraction"});
  const RobotConfig robot = loadRobotConfig(resolveRelativeTo(root["robot"].asString(), yaml_path));
  const Model model = buildRobotModel(robot);
  const YamlNode contacts = root["contacts"];
  if (!contacts.isSequence() || contacts.size() == 0)
    contacts.fail("a stance needs at least one contact");
  std::vector<ContactEntry> entries;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    entries.push_back(readContact(contacts.at(i), robot));
    for (std::size_t k = 0; k + 1 < entries.size(); ++k)
      if (entries[k].surface.name == entries.back().surface.name)
        contacts.at(i)["surface"].fail("duplicate surface '" + entries.back().surface.name + "'");
  }

  Data data(model);
  Eigen::VectorXd q = defaultStandingConfiguration(model, robot);
  bool any_pose = false;
  for (const auto& e : entries) any_pose = any_pose || e.pose.has_value();
  if (any_pose) {
    // Surfaces without a pose stay where the default posture has them.
    forwardKinematics(model, data, q);
    std::vector<PostureTarget> targets;
    for (const auto& e : entries) {
      const FrameIndex f = model.frameIndex(e.surface.frame);
      targets.push_back({f, e.pose ? *e.pose : framePose(model, data, f)});
    }
    const StancePostureResult posture = solveStancePosture(model, q, targets);
    if (!posture.converged)
      contacts.fail("the robot cannot reach these contact poses (worst pose error " +
                    std::to_string(posture.max_error) + ")");
    q = posture.q;
  }

  PostureStanceOptions options;
  options.torque_limits = root.getBool("torque_limits", true);
  options.effort_fraction = root.getDouble("effort_fraction", 1.0);
  if (!(options.effort_fraction > 0.0 && options.effort_fraction <= 1.0))
    root["effort_fraction"].fail("effort_fraction must be in (0, 1]");
  std::vector<ContactSurfaceConfig> surfaces;
  for (const auto& e : entries) surfaces.push_back(e.surface);
  StaticStance stance = stanceAtPosture(model, data, q, surfaces, options);
  bool any_cap = false;
  for (const auto& e : entries) {
    stance.max_normal_force.push_back(e.max_normal_force);
    any_cap = any_cap || e.max_normal_force < kLpInfinity;
  }
  if (!any_cap) stance.max_normal_force.clear();
  checkAsConfig(yaml_path, [&] { validateStance(stance); });
  return stance;
}

}  // namespace mcid::config
