#pragma once
// A Model as a torque-driven btMultiBody: one Bullet link per model body (fixed URDF links are
// already merged by the model), link frames at the body's centre of mass along its principal axes
// (what btMultiBody requires), box/cylinder/sphere colliders and convex hulls of the mesh
// colliders (RobotConfig::meshes: ready hull files or the meshes' vertices), joint limits and eq.
// 50 friction as solver rows (joint_constraint.hpp), no motors, no damping, no velocity clamp.
// Converts the state to and from the model's conventions (q = [p_B; quat xyzw; joints], α = [v_B;
// ω_B; q̇], world frame).

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bullet_world.hpp"
#include "joint_constraint.hpp"
#include "tree_mass_inverse.hpp"
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <Eigen/Core>

#include "mcid/bullet_sim/plant_config.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"

namespace mcid::detail {

class BulletRobot {
 public:
  /// Adds the robot to `world`. `self_collision_pairs` name URDF links (or bodies) whose bodies
  /// may collide; every other pair of the robot's own colliders is filtered out.
  BulletRobot(BulletWorld& world,
              const Model& model,
              const RobotConfig& robot,
              const PlantConfig& config,
              const std::vector<std::pair<std::string, std::string>>& self_collision_pairs);
  ~BulletRobot();
  BulletRobot(const BulletRobot&) = delete;
  BulletRobot& operator=(const BulletRobot&) = delete;

  btMultiBody& multiBody() { return *body_; }
  const btMultiBody& multiBody() const { return *body_; }

  /// Sets the state (model conventions) and places the colliders there.
  void setState(const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& v);
  /// Reads the state (model conventions). Allocation-free.
  void getState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const;

  /// Before a step: latch the friction levels, add the joint torques (model joint order).
  /// `M` is the model's mass matrix at the current configuration (with the model's armature,
  /// which is taken off again: Bullet's links have no rotors, the joint rows carry them); the
  /// joint rows take their unit-impulse response M⁻¹ e_k from it (the same as Bullet's own
  /// articulated-body pass to 1e-14, test_bullet_robot, and several times cheaper than 30 of those
  /// passes). Allocation-free.
  void beginStep(const Eigen::Ref<const Eigen::VectorXd>& joint_torques, const Eigen::MatrixXd& M);
  /// The unit-impulse responses computed by the last beginStep, one column per joint in Bullet's
  /// velocity layout [ω; v_com; q̇] (tests compare them with Bullet's).
  const Eigen::MatrixXd& jointResponses() const { return response_; }
  /// After a step of dt: the friction torque that acted on each joint (model joint order).
  void frictionTorques(double dt, Eigen::Ref<Eigen::VectorXd> out) const;

  /// A world-frame force on `body` applied at `point` (world).
  void addForce(BodyIndex body, const Eigen::Vector3d& force, const Eigen::Vector3d& point);

  /// The model body of a collision object of this robot, or -1.
  BodyIndex bodyOf(const btCollisionObject* object) const;

 private:
  /// Throws naming the culprit (fixed base without fixed_base, unsupported joints,
  /// unknown joints, surfaces or links, bad friction); returns the self-collision link pairs.
  static std::vector<std::pair<int, int>> validate(
      const Model& model,
      const RobotConfig& robot,
      const PlantConfig& config,
      const std::vector<std::pair<std::string, std::string>>& self_collision_pairs);
  /// `hulls[k]` is the ready shape of the body's k-th collision shape when it is a mesh.
  void addCollider(BodyIndex b,
                   const PlantConfig& config,
                   const RobotConfig& robot,
                   std::vector<std::unique_ptr<btCollisionShape>>& hulls);

  const Model& model_;
  BulletWorld& bullet_;
  btMultiBodyDynamicsWorld& world_;
  std::unique_ptr<btMultiBody> body_;
  std::vector<Eigen::Matrix3d> R_BL_;  // principal axes of each body (Bullet link frame axes)
  std::vector<Eigen::Vector3d> c_B_;   // centre of mass of each body, body frame
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<JointConstraint>> joints_;  // friction and limits, per joint
  std::unique_ptr<btOverlapFilterCallback> self_collision_filter_;
  std::unique_ptr<TreeMassInverse>
      mass_inverse_of_;       // joint columns of M⁻¹ (joint block if welded)
  Eigen::MatrixXd response_;  // (6 + dofs) x joints
  Eigen::MatrixXd link_M_;    // M without the armature (Bullet's links), when the model has one
  mutable btAlignedObjectArray<btQuaternion> scratch_q_;
  mutable btAlignedObjectArray<btVector3> scratch_v_;
};

/// Principal axes of a symmetric positive definite inertia: R (det +1, columns the axes, the
/// signed permutation of them closest to the identity) and the principal moments, I = R diag R^T.
void principalAxes(const Eigen::Matrix3d& inertia, Eigen::Matrix3d& R, Eigen::Vector3d& moments);

}  // namespace mcid::detail
