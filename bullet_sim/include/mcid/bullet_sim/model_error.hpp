#pragma once
// Model error: the plant's robot differs from the model the controller uses. Each body's mass,
// centre of mass and rotational inertia are drawn (seeded) within ±x of the URDF's, so that a
// run tests the controller against the robot it will meet, not the one its URDF describes.

#include <cstdint>

#include "mcid/model/model.hpp"

namespace mcid {

struct ModelErrorConfig {
  double mass = 0.0;  ///< relative: each body's mass × (1 + u), u uniform in [-mass, mass]
  /// Each CoM coordinate moves by u × the body's radius of gyration √(tr I_c / 2m), u uniform in
  /// [-com, com] (a fraction of the body's size rather than of its CoM offset, which is often 0).
  double com = 0.0;
  double inertia = 0.0;  ///< relative: each body's I_c × (1 + u), u uniform in [-inertia, inertia]
  bool any() const { return mass > 0.0 || com > 0.0 || inertia > 0.0; }
};

/// `model` with every body's inertia perturbed by `error`, drawn from `seed` (the same seed gives
/// the same robot). Kinematics, limits, frames and collision shapes are unchanged. Throws
/// InputError when a relative error is negative or ≥ 1 (a body would lose its mass).
Model perturbedModel(const Model& model, const ModelErrorConfig& error, std::uint64_t seed);

}  // namespace mcid
