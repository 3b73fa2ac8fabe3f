#pragma once
// The immutable description of a robot: a tree of rigid bodies (URDF links joined by fixed joints
// are merged into one body), their joints, inertias, collision shapes and named frames.
//
// Conventions (binding for every algorithm of mcid):
// - q = [p_B (3); quaternion x, y, z, w (4); joint positions in model joint order], where p_B and
//   the quaternion give the pose of the root body frame in the world;
// - α = [v_B; ω_B; q̇], v_B the velocity of the root body frame origin and ω_B its angular
//   velocity, both in the world frame;
// - model joint order: depth-first from the root over the URDF tree, the children of a link
//   visited in joint-name order; actuated joint k is the joint of body k + 1;
// - gravity (0, 0, −kDefaultGravity) m/s² unless set.
// A fixed-base model (UrdfOptions::floating_base = false) has q = joint positions, α = q̇.

#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "mcid/core/constants.hpp"
#include "mcid/model/collision.hpp"
#include "mcid/model/fwd.hpp"
#include "mcid/model/joint.hpp"
#include "mcid/model/spatial.hpp"

namespace mcid {

/// A rigid body: one moving URDF link and every link fixed to it.
struct Body {
  std::string name;  ///< URDF name of the moving link; its frame is the body frame
  std::vector<std::string> merged_links;   ///< URDF links merged into this body (fixed joints)
  BodyIndex parent = -1;                   ///< -1 for the root body
  Joint joint;                             ///< connects the parent body (or the world) to this body
  SpatialInertia inertia;                  ///< merged inertia, in the body frame
  std::vector<CollisionShape> collisions;  ///< merged collision shapes, in the body frame
};

/// A named frame rigidly attached to a body: every URDF link is one (the moving links with an
/// identity placement; merged links, sensor and contact frames where the URDF puts them).
struct Frame {
  std::string name;
  BodyIndex body = 0;
  Transform placement;  ///< pose of the frame in the body frame
};

class Model {
 public:
  /// Builds the model from bodies in depth-first order (parent index < own index; body 0 the root
  /// with a Free or Fixed joint, the others Revolute or Prismatic) and frames. Assigns the q/α
  /// indices, adds a frame for every body that has none. Throws ModelError on an inconsistency.
  Model(std::string name,
        std::vector<Body> bodies,
        std::vector<Frame> frames,
        const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -kDefaultGravity));

  const std::string& name() const { return name_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  bool hasFloatingBase() const { return bodies_[0].joint.type == JointType::kFree; }

  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  const std::vector<Body>& bodies() const { return bodies_; }
  const Body& body(BodyIndex index) const { return bodies_[index]; }
  const std::vector<BodyIndex>& children(BodyIndex index) const { return children_[index]; }
  /// Throws ModelError naming the unknown body (and the closest known name).
  BodyIndex bodyIndex(const std::string& name) const;

  /// Actuated joints (every body but the root), in model joint order.
  int jointCount() const { return bodyCount() - 1; }
  /// Throws ModelError on an index outside 0..jointCount() − 1.
  const Joint& joint(JointIndex index) const;
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  /// Throws ModelError naming the unknown joint (and the closest known name), prefixed with
  /// `context` (e.g. the configuration key that named it) when given.
  JointIndex jointIndex(const std::string& name, const std::string& context = "") const;

  int frameCount() const { return static_cast<int>(frames_.size()); }
  const std::vector<Frame>& frames() const { return frames_; }
  /// Throws ModelError on an index outside 0..frameCount() − 1.
  const Frame& frame(FrameIndex index) const;
  bool hasFrame(const std::string& name) const { return frame_index_.count(name) > 0; }
  /// Throws ModelError naming the unknown frame (and the closest known name), prefixed with
  /// `context` when given.
  FrameIndex frameIndex(const std::string& name, const std::string& context = "") const;

  /// Per actuated joint, in model joint order (±infinity where the URDF gives none).
  const Eigen::VectorXd& lowerPositionLimits() const { return lower_; }
  const Eigen::VectorXd& upperPositionLimits() const { return upper_; }
  const Eigen::VectorXd& velocityLimits() const { return velocity_limit_; }
  const Eigen::VectorXd& effortLimits() const { return effort_limit_; }
  /// Per actuated joint, in model joint order: Joint::armature (kg·m² or kg).
  const Eigen::VectorXd& armature() const { return armature_; }
  /// True if some joint has a non-zero armature.
  bool hasArmature() const { return has_armature_; }

  double totalMass() const { return total_mass_; }
  const Eigen::Vector3d& gravity() const { return gravity_; }
  /// A copy of this model with another gravity vector (world frame, m/s²).
  Model withGravity(const Eigen::Vector3d& gravity) const;
  /// A copy of this model with these armatures (per actuated joint, model joint order, each
  /// finite and >= 0); throws ModelError otherwise.
  Model withArmature(const Eigen::VectorXd& armature) const;

  /// The body whose joint moves velocity index k.
  BodyIndex dofBody(int k) const { return dof_body_[k]; }
  /// The previous velocity index on the path from k to the root (-1 at the root): walking
  /// k, dofParent(k), ... visits every degree of freedom that moves the body of k.
  int dofParent(int k) const { return dof_parent_[k]; }

 private:
  std::string name_;
  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
  std::vector<std::vector<BodyIndex>> children_;
  std::vector<std::string> joint_names_;
  std::unordered_map<std::string, int> body_index_, joint_index_, frame_index_;
  std::vector<int> dof_body_, dof_parent_;
  Eigen::VectorXd lower_, upper_, velocity_limit_, effort_limit_, armature_;
  Eigen::Vector3d gravity_;
  bool has_armature_ = false;
  double total_mass_ = 0.0;
  int nq_ = 0, nv_ = 0;
};

}  // namespace mcid
