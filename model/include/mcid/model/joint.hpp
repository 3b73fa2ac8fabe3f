#pragma once
// The joint that connects a body to its parent body.

#include <limits>
#include <string>

#include <Eigen/Core>

#include "mcid/core/enum_names.hpp"
#include "mcid/model/spatial.hpp"

namespace mcid {

enum class JointType {
  kFixed,  ///< root of a fixed-base model: no degree of freedom
  kFree,   ///< floating base: q = [p (3); quaternion x, y, z, w (4)], α = [v (3); ω (3)], world
           ///< frame
  kRevolute,   ///< one angle about `axis` (URDF revolute and continuous)
  kPrismatic,  ///< one displacement along `axis`
};
MCID_ENUM_NAMES(JointType,
                {JointType::kFixed, "fixed"},
                {JointType::kFree, "free"},
                {JointType::kRevolute, "revolute"},
                {JointType::kPrismatic, "prismatic"});

struct Joint {
  std::string name;  ///< URDF joint name; "root_joint" for the floating base
  JointType type = JointType::kRevolute;
  /// Unit axis in the child body frame (= the joint frame, as in URDF).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Pose of the child body frame in the parent body frame at zero joint position.
  Transform placement;
  int q_index = 0;  ///< first index into q
  int v_index = 0;  ///< first index into α
  /// Position limits (rad or m); ±infinity for continuous joints and the floating base.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity_limit = std::numeric_limits<double>::infinity();  ///< rad/s or m/s
  double effort_limit = std::numeric_limits<double>::infinity();    ///< N·m or N
  /// True for a URDF "continuous" joint (a revolute joint without position limits).
  bool continuous = false;
  /// URDF <dynamics>: viscous damping (N·m·s/rad or N·s/m) and Coulomb friction (N·m or N).
  /// Not used by the rigid-body algorithms; kept for plants and friction models.
  double damping = 0.0;
  double friction = 0.0;
  /// Reflected rotor inertia (armature) of the joint's drive, kg·m² (kg for a prismatic joint):
  /// a rotor geared rigidly to the joint adds it to M's diagonal entry of the joint (CRBA) and
  /// nothing else (its gyroscopic terms are neglected, as in MuJoCo's `armature`). Not in URDF:
  /// set from the robot config's `armature:` (buildRobotModel, robot_model.hpp).
  double armature = 0.0;

  int nq() const { return type == JointType::kFree ? 7 : type == JointType::kFixed ? 0 : 1; }
  int nv() const { return type == JointType::kFree ? 6 : type == JointType::kFixed ? 0 : 1; }
};

}  // namespace mcid
