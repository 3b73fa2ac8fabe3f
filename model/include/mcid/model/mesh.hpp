#pragma once
// Collision and visual meshes of a URDF: readers for STL (binary and ASCII), Wavefront OBJ,
// COLLADA (.dae) and convex-hull point files, and the resolution of the URDF's mesh file names
// (package://, file://, relative paths). Used by the plant (convex-hull colliders), the
// controller's self-collision capsules, `mcid inspect` and the replay viewer; no Bullet here.
// Every reader throws ModelError "<path>: <what>" on a file it cannot read or understand.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mcid/model/collision.hpp"

namespace mcid {

/// A triangle mesh in its file's frame, in metres.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< vertex indices, in the file's winding
};

/// Reads an .stl (binary or ASCII), .obj or .dae file, by extension (case-insensitive). COLLADA:
/// every <triangles>, <polylist> and <polygons> (fan-triangulated) of the geometries the visual
/// scene instantiates, moved by their nodes' <matrix>/<translate>/<rotate>/<scale>, scaled by
/// <unit meter> and turned Z-up from <up_axis> Y_UP or X_UP (geometries as they are when the
/// file has no visual scene).
TriangleMesh readMesh(const std::string& path);

/// Reads a convex-hull point file: a line with the dimension (3), a line whose first number is
/// the point count N, then N lines "x y z" (qhull's output, e.g. a robot's convex/*-ch.txt);
/// anything after the N points (facets) is ignored.
std::vector<Eigen::Vector3d> readPointsFile(const std::string& path);

/// Where a robot's meshes are (RobotConfig::meshes).
struct MeshSources {
  /// package name -> absolute folder for package://<name>/<path>. A package not listed resolves
  /// to the first of the URDF's folder and its three parents that holds <path>.
  std::vector<std::pair<std::string, std::string>> packages;
  /// Ready convex hulls of the collision meshes: an absolute path pattern in which "{stem}" is
  /// the mesh file name without its extension (e.g. ".../convex/{stem}-ch.txt"). Empty: the hull
  /// of the mesh's own vertices.
  std::string collision_hulls;
};

/// The file a URDF mesh name refers to: package://<pkg>/<path> (see MeshSources::packages),
/// file://<absolute path>, an absolute path, or a path relative to the URDF's folder. Throws
/// ModelError naming the URI and where it looked when no such file exists.
std::string resolveMeshPath(const std::string& uri,
                            const std::string& urdf_path,
                            const MeshSources& sources);

/// The points whose convex hull is the collider of a Mesh collision shape, in the shape's frame
/// (CollisionShape::placement) with its scale applied: the ready hull file when `sources` names
/// one, else the mesh's vertices. Throws ModelError naming the link and the file.
std::vector<Eigen::Vector3d> meshCollisionPoints(const CollisionShape& shape,
                                                 const std::string& urdf_path,
                                                 const MeshSources& sources);

}  // namespace mcid
