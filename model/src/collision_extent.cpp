#include "mcid/model/collision_extent.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {

constexpr int kCylinderSides = 64;

/// Widens `out` to reach `s` along the direction, owned by `body`.
void extend(SlabExtent& out, double s, BodyIndex body) {
  if (out.empty || s < out.min) out.min = s, out.min_body = body;
  if (out.empty || s > out.max) out.max = s, out.max_body = body;
  out.empty = false;
}

/// Extends `out` by the part of the convex polytope (vertices `v`, edges `edges`) inside the slab:
/// its extreme points along d are vertices inside the slab or edge crossings of the slab planes.
template <std::size_t NV, std::size_t NE>
void addPolytope(const std::array<Eigen::Vector3d, NV>& v,
                 const std::array<std::array<int, 2>, NE>& edges,
                 double z_min,
                 double z_max,
                 const Eigen::Vector3d& d,
                 BodyIndex body,
                 SlabExtent& out) {
  auto add = [&](const Eigen::Vector3d& p) { extend(out, d.dot(p), body); };
  for (const auto& p : v)
    if (p.z() >= z_min && p.z() <= z_max) add(p);
  for (const auto& [a, b] : edges) {
    for (const double h : {z_min, z_max}) {
      const double za = v[a].z() - h, zb = v[b].z() - h;
      if (za * zb < 0.0) add(v[a] + (za / (za - zb)) * (v[b] - v[a]));
    }
  }
}

void addBox(const Transform& X,
            const Eigen::Vector3d& half,
            double z_min,
            double z_max,
            const Eigen::Vector3d& d,
            BodyIndex body,
            SlabExtent& out) {
  std::array<Eigen::Vector3d, 8> v;
  for (int i = 0; i < 8; ++i)
    v[i] = X.apply(Eigen::Vector3d((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                   (i & 4) ? half.z() : -half.z()));
  static const std::array<std::array<int, 2>, 12> edges{{{0, 1},
                                                         {2, 3},
                                                         {4, 5},
                                                         {6, 7},
                                                         {0, 2},
                                                         {1, 3},
                                                         {4, 6},
                                                         {5, 7},
                                                         {0, 4},
                                                         {1, 5},
                                                         {2, 6},
                                                         {3, 7}}};
  addPolytope(v, edges, z_min, z_max, d, body, out);
}

void addCylinder(const Transform& X,
                 double radius,
                 double length,
                 double z_min,
                 double z_max,
                 const Eigen::Vector3d& d,
                 BodyIndex body,
                 SlabExtent& out) {
  std::array<Eigen::Vector3d, 2 * kCylinderSides> v;
  std::array<std::array<int, 2>, 3 * kCylinderSides> edges;
  for (int k = 0; k < kCylinderSides; ++k) {
    const double a = 2.0 * M_PI * k / kCylinderSides;
    const Eigen::Vector3d rim(radius * std::cos(a), radius * std::sin(a), 0.0);
    v[k] = X.apply(rim - Eigen::Vector3d(0, 0, 0.5 * length));
    v[kCylinderSides + k] = X.apply(rim + Eigen::Vector3d(0, 0, 0.5 * length));
    const int next = (k + 1) % kCylinderSides;
    edges[k] = {k, next};
    edges[kCylinderSides + k] = {kCylinderSides + k, kCylinderSides + next};
    edges[2 * kCylinderSides + k] = {k, kCylinderSides + k};
  }
  addPolytope(v, edges, z_min, z_max, d, body, out);
}

// The convex hull of `points` (shape frame, moved by X): its extreme points along d inside the
// slab are points inside it or crossings of the slab planes by hull edges. Every segment between
// two points lies in the hull and the hull's edges are among them, so all pairs give the exact
// extent without building the hull (O(N²): a CLI's measurement, not a tick's).
void addPointHull(const Transform& X,
                  const std::vector<Eigen::Vector3d>& points,
                  double z_min,
                  double z_max,
                  const Eigen::Vector3d& d,
                  BodyIndex body,
                  SlabExtent& out) {
  std::vector<Eigen::Vector3d> v;
  v.reserve(points.size());
  for (const Eigen::Vector3d& p : points) v.push_back(X.apply(p));
  auto add = [&](const Eigen::Vector3d& p) { extend(out, d.dot(p), body); };
  for (const auto& p : v)
    if (p.z() >= z_min && p.z() <= z_max) add(p);
  for (const double h : {z_min, z_max}) {
    for (std::size_t a = 0; a < v.size(); ++a) {
      const double za = v[a].z() - h;
      for (std::size_t b = a + 1; b < v.size(); ++b) {
        const double zb = v[b].z() - h;
        if (za * zb < 0.0) add(v[a] + (za / (za - zb)) * (v[b] - v[a]));
      }
    }
  }
}

void addSphere(const Eigen::Vector3d& c,
               double radius,
               double z_min,
               double z_max,
               const Eigen::Vector3d& d,
               BodyIndex body,
               SlabExtent& out) {
  // The sphere's widest circle inside the slab is at the slab height closest to its centre.
  const double dz = c.z() < z_min ? z_min - c.z() : (c.z() > z_max ? c.z() - z_max : 0.0);
  if (dz > radius) return;
  const double r = std::sqrt(radius * radius - dz * dz), s = d.dot(c);
  extend(out, s - r, body);
  extend(out, s + r, body);
}

}  // namespace

CollisionHullPoints loadCollisionHullPoints(const Model& model,
                                            const std::string& urdf_path,
                                            const MeshSources& sources) {
  CollisionHullPoints hulls(static_cast<std::size_t>(model.bodyCount()));
  for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
    const auto& shapes = model.body(b).collisions;
    auto& body_hulls = hulls[static_cast<std::size_t>(b)];
    body_hulls.resize(shapes.size());
    for (std::size_t i = 0; i < shapes.size(); ++i)
      if (shapes[i].kind == CollisionShape::Kind::kMesh)
        body_hulls[i] = meshCollisionPoints(shapes[i], urdf_path, sources);
  }
  return hulls;
}

SlabExtent collisionExtentInSlab(const Model& model,
                                 const Data& data,
                                 double z_min,
                                 double z_max,
                                 const Eigen::Vector3d& direction,
                                 const CollisionHullPoints* hulls) {
  MCID_THROW_UNLESS(std::isfinite(z_min) && std::isfinite(z_max) && z_min <= z_max, InputError,
                    "collision extent: expected z_min <= z_max, got ", z_min, " and ", z_max);
  MCID_THROW_UNLESS(direction.allFinite() && std::abs(direction.norm() - 1.0) < 1e-9 &&
                        std::abs(direction.z()) < 1e-9,
                    InputError, "collision extent: the direction must be a horizontal unit vector");
  MCID_THROW_UNLESS(hulls == nullptr || static_cast<BodyIndex>(hulls->size()) == model.bodyCount(),
                    InputError, "collision extent: hull points for ", hulls ? hulls->size() : 0,
                    " bodies, the model has ", model.bodyCount());
  SlabExtent out;
  for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
    const Transform& X_WB = data.body_pose[static_cast<std::size_t>(b)];
    const auto& shapes = model.body(b).collisions;
    const auto* body_hulls = hulls ? &(*hulls)[static_cast<std::size_t>(b)] : nullptr;
    MCID_THROW_UNLESS(body_hulls == nullptr || body_hulls->size() == shapes.size(), InputError,
                      "collision extent: hull points for ", body_hulls ? body_hulls->size() : 0,
                      " shapes of body '", model.body(b).name, "', it has ", shapes.size());
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const CollisionShape& s = shapes[i];
      const Transform X = X_WB * s.placement;
      switch (s.kind) {
        case CollisionShape::Kind::kBox:
          addBox(X, 0.5 * s.box_size, z_min, z_max, direction, b, out);
          break;
        case CollisionShape::Kind::kCylinder:
          addCylinder(X, s.radius, s.length, z_min, z_max, direction, b, out);
          break;
        case CollisionShape::Kind::kSphere:
          addSphere(X.translation, s.radius, z_min, z_max, direction, b, out);
          break;
        case CollisionShape::Kind::kMesh:
          if (body_hulls != nullptr && !(*body_hulls)[i].empty())
            addPointHull(X, (*body_hulls)[i], z_min, z_max, direction, b, out);
          else
            ++out.skipped_meshes;
          break;
      }
    }
  }
  return out;
}

}  // namespace mcid
