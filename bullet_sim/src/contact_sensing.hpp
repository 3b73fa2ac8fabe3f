#pragma once
// What the contact solver did in the last step, from the contact manifolds' impulses (Bullet
// 3.24's joint-feedback sensor reads ~18 % high and is not used): per robot body the wrench the
// environment exerted on it, whether it touched ground, per contact surface whether it is in
// contact, and per body the contacts no expected surface explains (unexpected collisions).

#include <vector>

#include "bullet_robot.hpp"
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <Eigen/Core>

#include "mcid/bullet_sim/world_geometry.hpp"
#include "mcid/model/fwd.hpp"
#include "mcid/model/spatial.hpp"

namespace mcid::detail {

/// A contact surface as the sensing sees it: the body carrying it and its frame pose (world),
/// refreshed by the caller before each sense().
struct SensedSurface {
  BodyIndex body = 0;
  Transform pose;
  bool expected = true;  ///< a contact on it is explained (a surface of the plan)
};

class ContactSensing {
 public:
  ContactSensing(int body_count, int surface_count)
      : body_wrench(static_cast<std::size_t>(body_count)),
        body_touches_ground(static_cast<std::size_t>(body_count), 0),
        surface_in_contact(static_cast<std::size_t>(surface_count), 0),
        surface_points(static_cast<std::size_t>(surface_count), 0),
        unexpected_force(static_cast<std::size_t>(body_count), Eigen::Vector3d::Zero()),
        unexpected_point(static_cast<std::size_t>(body_count), Eigen::Vector3d::Zero()),
        unexpected_box(static_cast<std::size_t>(body_count), -1),
        unexpected_magnitude(static_cast<std::size_t>(body_count), 0.0),
        unexpected_strongest_(static_cast<std::size_t>(body_count), 0.0) {}

  /// Sums the impulses of every manifold between the robot and the world over the last step.
  /// A contact belongs to a surface when it lies within `surface_tolerance` of the surface plane.
  void sense(btDispatcher& dispatcher,
             const BulletRobot& robot,
             const WorldGeometry& world,
             const std::vector<SensedSurface>& surfaces,
             double dt,
             double surface_tolerance = 0.01);

  std::vector<Vector6d> body_wrench;  ///< [f; n about the world origin], world frame, N and N·m
  std::vector<char> body_touches_ground;  ///< pressed against a `ground` box in the last step
  std::vector<char> surface_in_contact;   ///< per RobotConfig surface
  std::vector<int> surface_points;        ///< per surface: loaded contact points in the last step
  /// Per body: the force (world, N) of its contact points that lie on no expected surface of it,
  /// their force-weighted point of application, the world box of the strongest (-1: none) and
  /// the sum of the points' |f| (N).
  std::vector<Eigen::Vector3d> unexpected_force, unexpected_point;
  std::vector<int> unexpected_box;
  std::vector<double> unexpected_magnitude;

 private:
  std::vector<double> unexpected_strongest_;  // per body, this step: the strongest point's |f|
};

}  // namespace mcid::detail
