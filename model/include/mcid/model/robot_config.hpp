#pragma once
// Robot-specific facts that the URDF does not carry, shared by the plant (bullet_sim/) and the
// controller (control/): contact surfaces, force/torque sensors, IMU, default posture, the drives'
// reflected rotor inertia and where the meshes are.
// Plain data; read from config/robots/<robot>.yaml by mcid::config::loadRobotConfig.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mcid/core/enum_names.hpp"
#include "mcid/model/mesh.hpp"

namespace mcid {

/// A planar contact surface attached to a frame of the model. The frame's z axis is the surface
/// normal pointing into the robot; vertices are the corners (x, y) of a convex polygon in that
/// frame, counter-clockwise seen from +z.
struct ContactSurfaceConfig {
  enum class Kind { kFoot, kHand };
  std::string name;   ///< the name plans and scenarios use, e.g. "left_sole"
  std::string frame;  ///< model frame (a URDF link) the surface is attached to
  std::vector<Eigen::Vector2d> vertices;
  double friction = 0.7;    ///< Coulomb coefficient mu used for the friction pyramid
  Kind kind = Kind::kFoot;  ///< which of the controller's foot or hand parameters apply
};
MCID_ENUM_NAMES(ContactSurfaceConfig::Kind,
                {ContactSurfaceConfig::Kind::kFoot, "foot"},
                {ContactSurfaceConfig::Kind::kHand, "hand"});

/// A 6-axis force/torque sensor. It measures the wrench that the part of the robot beyond the
/// sensor (towards `surface`) receives from the environment, expressed in the sensor frame.
struct ForceSensorConfig {
  std::string name;     ///< e.g. "left_ankle_ft"
  std::string frame;    ///< model frame of the sensor
  std::string surface;  ///< name of the contact surface whose wrench it measures
};

/// The drives' reflected rotor inertia (Joint::armature): `default_armature` for every joint,
/// `joints` replacing it for the named ones. A property of the robot: the controller's model and
/// the plant both carry it (buildRobotModel, robot_model.hpp).
struct ArmatureConfig {
  bool enabled = true;            ///< false: every joint's armature 0 (the names are still checked)
  double default_armature = 0.0;  ///< kg·m² (kg for a prismatic joint)
  std::vector<std::pair<std::string, double>> joints;  ///< joint name -> armature
};

struct ImuConfig {
  std::string frame = "base_link";  ///< model frame of the IMU (waist by default)
};

struct RobotConfig {
  std::string name;       ///< the robot's name in its configuration file
  std::string urdf_path;  ///< absolute, resolved relative to the YAML file
  MeshSources meshes;     ///< where the URDF's meshes and ready collision hulls are
  /// Joint name -> angle of the default standing posture; joints not listed are at 0.
  std::vector<std::pair<std::string, double>> default_posture;
  double default_base_height = 1.0;  ///< base-frame height with soles on a z = 0 floor
  std::vector<ContactSurfaceConfig> surfaces;
  std::vector<ForceSensorConfig> force_sensors;
  ImuConfig imu;
  ArmatureConfig armature;

  /// The surfaces of kind kFoot, in configuration order: what a stand holds by default.
  std::vector<std::string> footSurfaces() const {
    std::vector<std::string> feet;
    for (const auto& s : surfaces)
      if (s.kind == ContactSurfaceConfig::Kind::kFoot) feet.push_back(s.name);
    return feet;
  }

  /// Index of a surface by name, or -1.
  int surfaceIndex(const std::string& surface_name) const {
    for (std::size_t i = 0; i < surfaces.size(); ++i)
      if (surfaces[i].name == surface_name) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace mcid
