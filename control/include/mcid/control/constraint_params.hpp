#pragma once
// Parameters of the controller's constraints besides the dynamics: the joint range and speed
// limits (joint_limits.hpp) and the self-collision velocity dampers (self_collision.hpp).

#include <string>
#include <utility>
#include <vector>

namespace mcid {

struct JointLimitParams {
  double position_margin = 0.02;  ///< rad kept away from the URDF range
  double position_horizon = 0.1;  ///< s: time constant of the approach to a limit (> 4 × the next)
  double velocity_horizon = 0.02;  ///< s over which the speed limit may be approached
  double velocity_fraction = 1.0;  ///< of the URDF speed limit
};

struct SelfCollisionParams {
  std::vector<std::pair<std::string, std::string>> pairs;  ///< body (URDF link) names
  double influence_distance = 0.08;                        ///< d_i, m
  double safety_distance = 0.02;                           ///< d_s, m
  double damping = 1.0;                                    ///< ξ, m/s at d = d_i
  double horizon = 0.02;                                   ///< T, s
};

}  // namespace mcid
