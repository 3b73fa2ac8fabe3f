#pragma once
#include <cstdint>

#include "mcid/bullet_sim/world_config.hpp"
#include "mcid/bullet_sim/world_geometry.hpp"

namespace mcid {

/// The boxes of a world. Deterministic: the uneven tiles come from a generator seeded with `seed`.
/// Throws InputError naming the parameter on non-positive sizes.
WorldGeometry buildWorld(const WorldConfig& config, std::uint64_t seed);

/// The unit normal of the guardrail plate's surface, pointing out of the plate into the hand:
/// (−sin β, 0, cos β) for a slope of β degrees.
Eigen::Vector3d guardrailPlateNormal(double slope_deg = 45.0);

}  // namespace mcid
