#include "contact_sensing.hpp"

#include <algorithm>

#include "bullet_world.hpp"
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

namespace mcid::detail {

void ContactSensing::sense(btDispatcher& dispatcher,
                           const BulletRobot& robot,
                           const WorldGeometry& world,
                           const std::vector<SensedSurface>& surfaces,
                           double dt,
                           double surface_tolerance) {
  for (auto& w : body_wrench) w.setZero();
  std::fill(body_touches_ground.begin(), body_touches_ground.end(), 0);
  std::fill(surface_in_contact.begin(), surface_in_contact.end(), 0);
  std::fill(surface_points.begin(), surface_points.end(), 0);
  for (auto& f : unexpected_force) f.setZero();
  for (auto& p : unexpected_point) p.setZero();
  std::fill(unexpected_box.begin(), unexpected_box.end(), -1);
  std::fill(unexpected_strongest_.begin(), unexpected_strongest_.end(), 0.0);
  std::fill(unexpected_magnitude.begin(), unexpected_magnitude.end(), 0.0);
  const int manifolds = dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const BodyIndex body0 = robot.bodyOf(manifold->getBody0());
    const BodyIndex body1 = robot.bodyOf(manifold->getBody1());
    if ((body0 < 0) == (body1 < 0)) continue;  // not robot-world (self contacts are internal)
    const bool robot_is_a = body0 >= 0;
    const BodyIndex b = robot_is_a ? body0 : body1;
    const int box = BulletWorld::boxIndex(robot_is_a ? manifold->getBody1() : manifold->getBody0());
    const bool ground = box >= 0 && world.boxes[static_cast<std::size_t>(box)].ground;
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& pt = manifold->getContactPoint(i);
      if (pt.m_appliedImpulse <= 0.0) continue;
      // Impulses act on body A along +normal (m_normalWorldOnB points from B to A) and on the
      // friction directions with the same convention; body B receives the opposite.
      const btVector3 impulse = pt.m_normalWorldOnB * pt.m_appliedImpulse +
                                pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                                pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
      const Eigen::Vector3d f = (robot_is_a ? 1.0 : -1.0) / dt * toEigen(impulse);
      const Eigen::Vector3d p =
          toEigen(robot_is_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      body_wrench[static_cast<std::size_t>(b)].head<3>() += f;
      body_wrench[static_cast<std::size_t>(b)].tail<3>() += p.cross(f);
      if (ground) body_touches_ground[static_cast<std::size_t>(b)] = 1;
      bool explained = false;
      for (std::size_t s = 0; s < surfaces.size(); ++s) {
        if (surfaces[s].body != b) continue;
        const Eigen::Vector3d local =
            surfaces[s].pose.rotation.transpose() * (p - surfaces[s].pose.translation);
        if (std::abs(local.z()) <= surface_tolerance) {
          surface_in_contact[s] = 1;
          ++surface_points[s];
          explained = explained || surfaces[s].expected;
        }
      }
      if (explained) continue;
      const std::size_t k = static_cast<std::size_t>(b);
      const double magnitude = f.norm();
      unexpected_force[k] += f;
      unexpected_point[k] += magnitude * p;
      unexpected_magnitude[k] += magnitude;
      if (magnitude > unexpected_strongest_[k]) {
        unexpected_strongest_[k] = magnitude;
        unexpected_box[k] = box;
      }
    }
  }
  for (std::size_t i = 0; i < unexpected_point.size(); ++i)
    if (unexpected_magnitude[i] > 0.0) unexpected_point[i] /= unexpected_magnitude[i];
}

}  // namespace mcid::detail
