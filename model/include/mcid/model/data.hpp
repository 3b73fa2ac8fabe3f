#pragma once
// The per-tick workspace of the model algorithms. Built once from a Model (which sizes every
// buffer); the algorithms fill it and never allocate. One Data per thread.
//
// Spatial quantities are world-frame spatial vectors at the world origin, linear part first
// (see spatial.hpp); frame quantities (FrameKinematics, J, J̇α) are world-aligned at the frame
// origin.

#include <vector>

#include <Eigen/Core>

#include "mcid/model/fwd.hpp"
#include "mcid/model/spatial.hpp"

namespace mcid {

/// Kinematics of one frame chosen at setup, filled by computeAllTerms.
struct FrameKinematics {
  FrameIndex frame = 0;
  Transform pose;     ///< X_WF
  Vector6d velocity;  ///< [ṗ; ω], world-aligned, at the frame origin
  Matrix6Xd J;        ///< 6 × nv, linear rows first: velocity = J α
  Vector6d Jdot_v;    ///< J̇α: [p̈; ω̇] = J α̇ + J̇α
};

struct Data {
  /// Sizes every buffer for `model`; `tracked_frames` are the frames whose pose, velocity,
  /// J and J̇α computeAllTerms fills (in data.frames, same order).
  explicit Data(const Model& model, const std::vector<FrameIndex>& tracked_frames = {});

  int nq = 0, nv = 0;

  // forwardKinematics
  std::vector<Transform> body_pose;              ///< X_WB of each body frame
  std::vector<Eigen::Vector3d> body_com;         ///< centre of mass of each body, world
  std::vector<Matrix6d> body_inertia;            ///< spatial inertia at the world origin
  Matrix6Xd S;                                   ///< motion subspace: V_b = Σ_ancestors S_k α_k
  Matrix6Xd S_dot;                               ///< dS/dt along α
  std::vector<Vector6d> body_velocity;           ///< spatial velocity V_b
  std::vector<Vector6d> body_bias_acceleration;  ///< dV_b/dt at α̇ = 0 (without gravity)

  // dynamics: M(q) α̇ + h(q, α) = τ + τ_ext, h = C(q, α) α + g(q)   (eq. 2)
  Eigen::MatrixXd M;  ///< mass matrix, nv × nv
  Eigen::MatrixXd C;  ///< Coriolis matrix with Ṁ − 2C skew-symmetric, nv × nv
  Eigen::VectorXd h;  ///< bias C α + g
  Eigen::VectorXd g;  ///< gravity term

  // centre of mass and centroidal momentum (about the CoM; linear rows first)   (eq. 47)
  double mass = 0.0;  ///< total mass, kg
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  Matrix3Xd J_com;                                       ///< 3 × nv: ṗ_G = J_com α
  Eigen::Vector3d Jdot_com_v = Eigen::Vector3d::Zero();  ///< p̈_G = J_com α̇ + J̇_com α
  Matrix6Xd A_c;                                    ///< centroidal momentum matrix: h_G = A_c α
  Vector6d Adot_c_v = Vector6d::Zero();             ///< ḣ_G = A_c α̇ + Ȧ_c α
  Vector6d centroidal_momentum = Vector6d::Zero();  ///< h_G = [m ṗ_G; k_G]
  Eigen::Matrix3d com_inertia =
      Eigen::Matrix3d::Zero();  ///< whole-body rotational inertia about the CoM

  std::vector<FrameKinematics> frames;  ///< the tracked frames

  // Intermediate results, per body.
  std::vector<Matrix6d> composite_inertia;   ///< Σ over the subtree of body_inertia
  std::vector<Matrix6d> composite_coriolis;  ///< Σ over the subtree of (V_b ×*) I_b
  std::vector<Vector6d> body_force;      ///< computeBias: Newton–Euler forces, then subtree sums
  std::vector<Vector6d> subtree_weight;  ///< computeGravity: weight of each subtree at the origin
};

}  // namespace mcid
