#pragma once
// Collision geometry of a body, as given by the URDF <collision> elements (the plant builds its
// colliders from it).

#include <string>

#include <Eigen/Core>

#include "mcid/core/enum_names.hpp"
#include "mcid/model/spatial.hpp"

namespace mcid {

struct CollisionShape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full edge lengths (Box)
  double radius = 0.0;                                 ///< Cylinder, Sphere
  double length = 0.0;                                 ///< Cylinder, along its z axis
  std::string mesh_file;                               ///< Mesh: URDF filename, unresolved
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  /// Pose of the shape (its centre; cylinder axis = z) in the frame of the body that owns it.
  Transform placement;
  std::string link;  ///< the URDF link it came from (may be a link merged into the body)
};
MCID_ENUM_NAMES(CollisionShape::Kind,
                {CollisionShape::Kind::kBox, "box"},
                {CollisionShape::Kind::kCylinder, "cylinder"},
                {CollisionShape::Kind::kSphere, "sphere"},
                {CollisionShape::Kind::kMesh, "mesh"});

}  // namespace mcid
