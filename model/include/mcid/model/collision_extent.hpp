#pragma once
// How far a robot's collision shapes reach sideways inside a horizontal slab, at a configuration:
// the width of the robot at a given height (e.g. at a guardrail, or through a door), from the same
// shapes the plant collides with. Worlds are sized to the robot with it (docs/bullet_sim.md).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/model/data.hpp"
#include "mcid/model/mesh.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

/// The extent of the robot along a horizontal `direction` (world, unit, z component 0) of the
/// part of its collision shapes that lies in the slab z_min <= z <= z_max (world).
struct SlabExtent {
  bool empty = true;                       ///< no shape reaches into the slab
  double min = 0.0, max = 0.0;             ///< m along `direction`
  BodyIndex min_body = -1, max_body = -1;  ///< the bodies that reach min and max
  int skipped_meshes = 0;                  ///< mesh shapes given no hull points (see below)
  double width() const { return empty ? 0.0 : max - min; }
};

/// The points whose convex hull is each Mesh shape's collider, as the plant builds it
/// (meshCollisionPoints): [body][shape of Body::collisions], in the shape's frame; empty for the
/// other shapes.
using CollisionHullPoints = std::vector<std::vector<std::vector<Eigen::Vector3d>>>;

/// Reads them for every Mesh shape of `model`. Throws ModelError naming the link and the file.
CollisionHullPoints loadCollisionHullPoints(const Model& model,
                                            const std::string& urdf_path,
                                            const MeshSources& sources);

/// Boxes and spheres exactly; cylinders as inscribed 64-gon prisms (their surface at most
/// 0.12 % of the radius inside the true one); meshes exactly as the convex hulls of their
/// `hulls` points (without them, a mesh is counted in SlabExtent::skipped_meshes). Needs
/// forwardKinematics(model, data, q) first. Throws InputError unless z_min <= z_max and
/// `direction` is a horizontal unit vector, or when `hulls` does not fit the model.
SlabExtent collisionExtentInSlab(const Model& model,
                                 const Data& data,
                                 double z_min,
                                 double z_max,
                                 const Eigen::Vector3d& direction = Eigen::Vector3d::UnitY(),
                                 const CollisionHullPoints* hulls = nullptr);

}  // namespace mcid
