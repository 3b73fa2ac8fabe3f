#include "mcid/control/self_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mcid/core/errors.hpp"
#include "mcid/model/mesh.hpp"

namespace mcid {

Capsule fitCapsule(const Model& model,
                   BodyIndex body,
                   const std::string& urdf_path,
                   const MeshSources& meshes) {
  const Body& b = model.body(body);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const CollisionShape& s : b.collisions) {
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    switch (s.kind) {
      case CollisionShape::Kind::kBox:
        half = 0.5 * s.box_size;
        break;
      case CollisionShape::Kind::kCylinder:
        half << s.radius, s.radius, 0.5 * s.length;
        break;
      case CollisionShape::Kind::kSphere:
        half.setConstant(s.radius);
        break;
      case CollisionShape::Kind::kMesh:
        for (const Eigen::Vector3d& p : meshCollisionPoints(s, urdf_path, meshes)) {
          lo = lo.cwiseMin(s.placement.apply(p));
          hi = hi.cwiseMax(s.placement.apply(p));
        }
        continue;
    }
    // Bounding box of the placed shape in the body frame.
    const Eigen::Vector3d extent = s.placement.rotation.cwiseAbs() * half;
    lo = lo.cwiseMin(s.placement.translation - extent);
    hi = hi.cwiseMax(s.placement.translation + extent);
  }
  MCID_THROW_UNLESS((hi.array() >= lo.array()).all(), ModelError, "self-collision: body '", b.name,
                    "' has no collision shape");
  const Eigen::Vector3d centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  int axis = 0;
  half.maxCoeff(&axis);
  Capsule c;
  c.body = body;
  c.radius = std::max(half[(axis + 1) % 3], half[(axis + 2) % 3]);
  const double reach = std::max(0.0, half[axis] - c.radius);
  c.a = centre - reach * Eigen::Vector3d::Unit(axis);
  c.b = centre + reach * Eigen::Vector3d::Unit(axis);
  return c;
}

double closestPointsOnSegments(const Eigen::Vector3d& p0,
                               const Eigen::Vector3d& p1,
                               const Eigen::Vector3d& q0,
                               const Eigen::Vector3d& q1,
                               Eigen::Vector3d& on_p,
                               Eigen::Vector3d& on_q) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  constexpr double eps = 1e-12;
  if (a <= eps && e <= eps) {
    s = t = 0.0;
  } else if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  on_p = p0 + s * d1;
  on_q = q0 + t * d2;
  return (on_p - on_q).norm();
}

SelfCollision::SelfCollision(const Model& model,
                             const SelfCollisionParams& params,
                             const std::string& urdf_path,
                             const MeshSources& meshes)
    : params_(params) {
  MCID_THROW_UNLESS(params.influence_distance > params.safety_distance && params.horizon > 0.0 &&
                        params.damping > 0.0,
                    InputError,
                    "self-collision: need influence_distance > safety_distance, horizon > 0 and "
                    "damping > 0");
  auto bodySlot = [&](BodyIndex b) {
    auto it = std::find(bodies_.begin(), bodies_.end(), b);
    if (it != bodies_.end()) return static_cast<int>(it - bodies_.begin());
    bodies_.push_back(b);
    return static_cast<int>(bodies_.size()) - 1;
  };
  for (const auto& [name_a, name_b] : params.pairs) {
    const BodyIndex a = model.bodyIndex(name_a), b = model.bodyIndex(name_b);
    MCID_THROW_UNLESS(a != b, InputError, "self-collision: pair (", name_a, ", ", name_b,
                      ") names the same body twice");
    pairs_.emplace_back(fitCapsule(model, a, urdf_path, meshes),
                        fitCapsule(model, b, urdf_path, meshes));
    slots_a_.push_back(bodySlot(a));
    slots_b_.push_back(bodySlot(b));
  }
  distances_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pairs_.size()));
}

std::vector<FrameIndex> SelfCollision::trackedFrames(const Model& model) const {
  std::vector<FrameIndex> frames;
  for (BodyIndex b : bodies_) frames.push_back(model.frameIndex(model.body(b).name));
  return frames;
}

void SelfCollision::setFrameSlots(int first_slot) {
  for (auto& s : slots_a_) s += first_slot;
  for (auto& s : slots_b_) s += first_slot;
}

void SelfCollision::compute(const Data& data,
                            Eigen::Ref<Eigen::MatrixXd> A,
                            Eigen::Ref<Eigen::VectorXd> lower) {
  const double di = params_.influence_distance, ds = params_.safety_distance;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const auto& [ca, cb] = pairs_[k];
    const FrameKinematics& fa = data.frames[slots_a_[k]];
    const FrameKinematics& fb = data.frames[slots_b_[k]];
    Eigen::Vector3d pa, pb;
    const double centre_distance = closestPointsOnSegments(
        fa.pose.apply(ca.a), fa.pose.apply(ca.b), fb.pose.apply(cb.a), fb.pose.apply(cb.b), pa, pb);
    const double d = centre_distance - ca.radius - cb.radius;
    distances_[static_cast<Eigen::Index>(k)] = d;
    const auto row = static_cast<Eigen::Index>(k);
    if (d >= di || centre_distance < 1e-9) {
      A.row(row).setZero();
      lower[row] = -std::numeric_limits<double>::infinity();
      continue;
    }
    const Eigen::Vector3d n = (pa - pb) / centre_distance;  // from b to a
    // Point Jacobians and J̇α of the closest points, rigidly attached to each body's frame.
    const Eigen::Vector3d ra = pa - fa.pose.translation, rb = pb - fb.pose.translation;
    const Eigen::Vector3d wa = fa.velocity.tail<3>(), wb = fb.velocity.tail<3>();
    double ddot = 0.0, bias = 0.0;
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
      const Eigen::Vector3d va = fa.J.col(j).head<3>() + fa.J.col(j).tail<3>().cross(ra);
      const Eigen::Vector3d vb = fb.J.col(j).head<3>() + fb.J.col(j).tail<3>().cross(rb);
      A(row, j) = n.dot(va - vb);
    }
    ddot = n.dot((fa.velocity.head<3>() + wa.cross(ra)) - (fb.velocity.head<3>() + wb.cross(rb)));
    const Eigen::Vector3d acc_a =
        fa.Jdot_v.head<3>() + fa.Jdot_v.tail<3>().cross(ra) + wa.cross(wa.cross(ra));
    const Eigen::Vector3d acc_b =
        fb.Jdot_v.head<3>() + fb.Jdot_v.tail<3>().cross(rb) + wb.cross(wb.cross(rb));
    bias = n.dot(acc_a - acc_b);
    const double damper = -params_.damping * (d - ds) / (di - ds);
    lower[row] = (damper - ddot) / params_.horizon - bias;
  }
}

}  // namespace mcid
