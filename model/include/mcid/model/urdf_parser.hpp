#pragma once
// URDF → Model (through urdfdom, which only src/ includes).
//
// - revolute, continuous (revolute without position limits) and prismatic joints become bodies;
//   fixed joints merge their child link exactly into the parent body (inertia by the
//   parallel-axis theorem, collision shapes and a named frame for the link);
// - a 6-DoF floating base is put on the root link (or none, with floating_base = false);
// - joint order: depth-first from the root, the children of a link in joint-name order.
// Bad input throws ModelError with one line naming the file and the element: unreadable or
// malformed file, unknown or unsupported joint type, a joint naming a missing link, a body
// without mass (a moving link with no <inertial> on it nor on the links fixed to it), zero or
// negative mass, an inertia that is not positive definite or violates the triangle inequality,
// non-finite numbers, a zero joint axis, inverted or negative limits.
// Joint axes are normalised; <mimic> is ignored (a mimic joint is an independent joint); visual
// elements are ignored. Parsing redirects urdfdom's console_bridge log while it runs, so do not
// parse from two threads at once.

#include <string>

#include <Eigen/Core>

#include "mcid/model/model.hpp"

namespace mcid {

struct UrdfOptions {
  bool floating_base = true;  ///< false: the root link is welded to the world at the origin
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -kDefaultGravity);
};

/// Reads the URDF file at `path`; error messages start with `path`.
Model buildModelFromUrdf(const std::string& path, const UrdfOptions& options = {});

/// Parses URDF text; error messages start with `source_name`.
Model buildModelFromUrdfString(const std::string& xml,
                               const std::string& source_name,
                               const UrdfOptions& options = {});

}  // namespace mcid
