#include "mcid/bullet_sim/initial_configuration.hpp"

#include <cmath>

#include "mcid/core/errors.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/planning/stance_posture.hpp"

namespace mcid {

Eigen::VectorXd initialConfiguration(const Model& model,
                                     const RobotConfig& robot,
                                     const InitialState& initial) {
  Eigen::VectorXd q = neutralConfiguration(model);
  const int base = model.hasFloatingBase() ? 7 : 0;
  auto set = [&](const std::vector<std::pair<std::string, double>>& posture, const char* what) {
    for (const auto& [joint, angle] : posture) {
      const JointIndex j = model.jointIndex(joint, what);
      MCID_THROW_UNLESS(std::isfinite(angle), InputError, what, ": joint '", joint,
                        "': expected a finite angle");
      q[base + j] = angle;
    }
  };
  set(robot.default_posture, "robot default_posture");
  set(initial.posture, "initial_state.posture");
  if (model.hasFloatingBase()) {
    const double height =
        std::isnan(initial.base_height) ? robot.default_base_height : initial.base_height;
    q.head<3>() << initial.base_xy.x(), initial.base_xy.y(), height;
    const Eigen::Quaterniond yaw(Eigen::AngleAxisd(initial.yaw, Eigen::Vector3d::UnitZ()));
    q.segment<4>(3) << yaw.x(), yaw.y(), yaw.z(), yaw.w();
  }
  if (initial.surface_poses.empty()) return q;
  auto frameOfSurface = [&](const std::string& name) {
    const int i = robot.surfaceIndex(name);
    MCID_THROW_UNLESS(i >= 0, ModelError, "initial_state.surface_poses: unknown surface '", name,
                      "'");
    return model.frameIndex(robot.surfaces[static_cast<std::size_t>(i)].frame,
                            "robot surface '" + name + "'");
  };
  Data data(model);
  forwardKinematics(model, data, q);
  std::vector<PostureTarget> targets;
  for (const auto& s : robot.surfaces) {
    if (s.kind != ContactSurfaceConfig::Kind::kFoot) continue;
    bool posed = false;
    for (const auto& p : initial.surface_poses) posed = posed || p.surface == s.name;
    const FrameIndex f = model.frameIndex(s.frame);
    if (!posed) targets.push_back({f, framePose(model, data, f)});
  }
  for (const auto& p : initial.surface_poses)
    targets.push_back({frameOfSurface(p.surface), Transform{p.rotation, p.position}});
  StancePostureSettings settings;
  settings.tolerance = 1e-5;  // 10 µm: far below the soles' and palms' compliance
  settings.limit_margin = initial.limit_margin;
  const StancePostureResult posture =
      solveStancePosture(model, q, targets, settings, initial.com_xy);
  MCID_THROW_UNLESS(posture.converged, InputError,
                    "initial_state.surface_poses: out of reach (worst pose error ",
                    posture.max_error, ")");
  return posture.q;
}

}  // namespace mcid
