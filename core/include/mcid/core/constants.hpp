#pragma once
// Physical constants shared by every module.

namespace mcid {

/// Gravitational acceleration, m/s², of every default: a model's gravity vector (0, 0, −g), a
/// contact plan's and a stance's g, the estimator's. A Model built with another gravity vector
/// carries it (Model::gravity()); code that has a model uses the model's.
inline constexpr double kDefaultGravity = 9.81;

}  // namespace mcid
