#pragma once
// Index types and forward declarations of the rigid-body model (the Eigen aliases come from
// mcid/core/fwd.hpp).

#include "mcid/core/fwd.hpp"

namespace mcid {

/// Index of a body of a Model (0 is the root body, which carries the floating base).
using BodyIndex = int;
/// Index of an actuated joint, in model joint order (its position is q[7 + index] on a floating
/// base model, its velocity α[6 + index]).
using JointIndex = int;
/// Index of a named frame of a Model.
using FrameIndex = int;

class Model;
struct Data;
struct Transform;
struct SpatialInertia;

}  // namespace mcid
