#pragma once
// Fixed-size rigid-body algebra in the conventions of the whole library:
// - a spatial motion V = [v; ω] (linear first) is the velocity of the body point that currently
//   coincides with the origin of the frame it is expressed in, and the angular velocity;
// - a spatial force F = [f; n] (linear first) is a force and its moment about that origin.
// The algorithms work with world-frame spatial vectors at the world origin, so no frame changes
// are needed along the tree (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mcid/model/fwd.hpp"

namespace mcid {

/// [x]× such that skew(x) * y = x × y.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d s;
  s << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return s;
}

/// A rigid transform X_AB: the pose of frame B in frame A (p_A = rotation * p_B + translation).
struct Transform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  static Transform identity() { return {}; }
  Transform operator*(const Transform& X_BC) const {
    return {rotation * X_BC.rotation, rotation * X_BC.translation + translation};
  }
  Transform inverse() const {
    return {rotation.transpose(), -(rotation.transpose() * translation)};
  }
  /// A point given in B, expressed in A.
  Eigen::Vector3d apply(const Eigen::Vector3d& p_B) const { return rotation * p_B + translation; }
};

/// A spatial motion [v; ω] and a spatial force [f; n] are both six numbers but live in dual spaces.
/// Where they meet — the cross products V × M and V ×* F, and the power Fᵀ V — they are wrapped in
/// these two types, so that a force passed where a motion belongs does not compile. Each holds its
/// six numbers (`vector`) and is built explicitly from any 6-vector expression.
struct Motion {
  Vector6d vector;
  template <class Derived>
  explicit Motion(const Eigen::MatrixBase<Derived>& v) : vector(v) {}
};
struct Force {
  Vector6d vector;
  template <class Derived>
  explicit Force(const Eigen::MatrixBase<Derived>& f) : vector(f) {}
};

/// V1 × M: the spatial motion cross product (derivative of a motion vector moving with V1).
inline Motion crossMotion(const Motion& V1, const Motion& M) {
  const auto v = V1.vector.head<3>(), w = V1.vector.tail<3>();
  Vector6d out;
  out.head<3>() = w.cross(M.vector.head<3>()) + v.cross(M.vector.tail<3>());
  out.tail<3>() = w.cross(M.vector.tail<3>());
  return Motion(out);
}

/// V ×* F: the spatial force cross product (derivative of a force vector moving with V).
inline Force crossForce(const Motion& V, const Force& F) {
  const auto v = V.vector.head<3>(), w = V.vector.tail<3>();
  Vector6d out;
  out.head<3>() = w.cross(F.vector.head<3>());
  out.tail<3>() = w.cross(F.vector.tail<3>()) + v.cross(F.vector.head<3>());
  return Force(out);
}

/// Fᵀ V: the power of force F on motion V (the duality pairing; invariant under frame changes).
inline double power(const Force& F, const Motion& V) { return F.vector.dot(V.vector); }

/// The inertia of a rigid body, described in some frame B: mass, centre of mass c_B and the
/// rotational inertia about the centre of mass with B's axes.
struct SpatialInertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();

  /// The same body described in frame A, given X_AB.
  SpatialInertia expressedIn(const Transform& X_AB) const {
    return {mass, X_AB.apply(com), X_AB.rotation * inertia * X_AB.rotation.transpose()};
  }
  /// Two bodies rigidly joined, both described in the same frame (parallel-axis theorem).
  SpatialInertia operator+(const SpatialInertia& other) const {
    const double m = mass + other.mass;
    if (m <= 0.0) return {};
    const Eigen::Vector3d c = (mass * com + other.mass * other.com) / m;
    const Eigen::Vector3d d1 = com - c, d2 = other.com - c;
    const Eigen::Matrix3d s1 = skew(d1), s2 = skew(d2);
    return {m, c, inertia - mass * s1 * s1 + other.inertia - other.mass * s2 * s2};
  }
  /// The 6 × 6 spatial inertia about the frame origin, linear first:
  /// [[m I, −[m c]×], [[m c]×, I_c − m [c]×[c]×]], so that I·V = [momentum; angular momentum].
  Matrix6d matrix() const {
    const Eigen::Matrix3d h = skew(mass * com);
    Matrix6d out;
    out.topLeftCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
    out.topRightCorner<3, 3>() = -h;
    out.bottomLeftCorner<3, 3>() = h;
    // I_c − m [c]×[c]× = I_c + m (|c|² I − c cᵀ)
    out.bottomRightCorner<3, 3>() = inertia;
    out.bottomRightCorner<3, 3>().diagonal().array() += mass * com.squaredNorm();
    out.bottomRightCorner<3, 3>().noalias() -= (mass * com) * com.transpose();
    return out;
  }
};

}  // namespace mcid
