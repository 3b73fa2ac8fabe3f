#pragma once
// How the plant simulates the robot: joint friction (eq. 50), compliant contact surfaces ("rubber
// bush"), solver settings. Read from the `plant:` section of config/robots/<robot>.yaml (and a
// scenario's `plant:` overrides) by mcid::config::readPlantConfig.

#include <string>
#include <utility>
#include <vector>

#include "mcid/bullet_sim/joint_friction.hpp"
#include "mcid/bullet_sim/model_error.hpp"

namespace mcid {

/// Spring-damper contact of a collider: per contact point, normal force k * penetration + d *
/// penetration rate. stiffness = 0 means rigid (Bullet's default velocity-level contact).
struct ContactCompliance {
  double stiffness = 0.0;  ///< N/m per contact point
  double damping = 0.0;    ///< N·s/m per contact point
  bool rigid() const { return stiffness <= 0.0; }
};

struct PlantConfig {
  bool friction_enabled = true;
  JointFrictionParams friction;  ///< every joint (Table 1 by default)
  /// Joint name -> parameters replacing `friction` for that joint.
  std::vector<std::pair<std::string, JointFrictionParams>> friction_overrides;
  /// Contact surface name (RobotConfig::surfaces) -> compliance of the collider carrying it.
  std::vector<std::pair<std::string, ContactCompliance>> surface_compliance;
  double link_friction = 1.0;  ///< Coulomb coefficient of robot colliders (times the world's)
  int solver_iterations = 10;  ///< Bullet's sequential-impulse iterations per step
  bool fixed_base = false;     ///< weld the base to the world (tests, bench rigs)
  // Applied by whoever builds the plant from a scenario (plantOptionsFor, plantModelFor in
  // scenario.hpp), not by Plant itself: they need the control rate and the controller's model.
  /// Control ticks between a torque command and the tick it first acts in (0: at once).
  int actuation_latency_ticks = 0;
  ModelErrorConfig model_error;  ///< the plant's robot against the controller's model

  /// The friction parameters of a joint (its override, else the default).
  const JointFrictionParams& frictionFor(const std::string& joint) const {
    for (const auto& [name, params] : friction_overrides)
      if (name == joint) return params;
    return friction;
  }
};

}  // namespace mcid
