#include "mcid/model/dynamics.hpp"

#include "composites.hpp"

namespace mcid {

namespace detail {

void compositeInertias(const Model& model, Data& data) {
  for (BodyIndex b = 0; b < model.bodyCount(); ++b)
    data.composite_inertia[b] = data.body_inertia[b];
  for (BodyIndex b = model.bodyCount() - 1; b > 0; --b)
    data.composite_inertia[model.body(b).parent] += data.composite_inertia[b];
}

void compositeCoriolis(const Model& model, Data& data) {
  for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
    // (V ×*) I with V ×* = [[ω×, 0], [v×, ω×]] and I = [[m, −[h]×], [[h]×, I_O]], block-wise.
    const Vector6d& V = data.body_velocity[b];
    const Matrix6d& I = data.body_inertia[b];
    const Eigen::Matrix3d W = skew(V.tail<3>()), Vx = skew(V.head<3>());
    const double m = I(0, 0);
    Matrix6d& B = data.composite_coriolis[b];
    B.topLeftCorner<3, 3>() = m * W;
    B.topRightCorner<3, 3>().noalias() = W * I.topRightCorner<3, 3>();
    B.bottomLeftCorner<3, 3>() = m * Vx;
    B.bottomLeftCorner<3, 3>().noalias() += W * I.bottomLeftCorner<3, 3>();
    B.bottomRightCorner<3, 3>().noalias() = Vx * I.topRightCorner<3, 3>();
    B.bottomRightCorner<3, 3>().noalias() += W * I.bottomRightCorner<3, 3>();
  }
  for (BodyIndex b = model.bodyCount() - 1; b > 0; --b)
    data.composite_coriolis[model.body(b).parent] += data.composite_coriolis[b];
}

void massMatrixFromComposites(const Model& model, Data& data) {
  // M_ki = S_kᵀ Ic_i S_i for every k on the path from i to the root.
  for (int i = 0; i < model.nv(); ++i) {
    const Vector6d F = data.composite_inertia[model.dofBody(i)] * data.S.col(i);
    for (int k = i; k >= 0; k = model.dofParent(k)) {
      data.M(k, i) = data.S.col(k).dot(F);
      data.M(i, k) = data.M(k, i);
    }
  }
  // The drives' reflected rotor inertia on the joints' diagonal (Joint::armature).
  if (model.hasArmature()) data.M.diagonal().tail(model.jointCount()) += model.armature();
}

void coriolisFromComposites(const Model& model, Data& data) {
  // With J_b = [S_k]_(k moves b): C_ik = S_iᵀ Σ_(b moved by i and k) (I_b Ṡ_k + B_b S_k),
  // B_b = (V_b ×*) I_b. Bodies moved by both are the subtree of the deeper of i and k.
  for (int i = 0; i < model.nv(); ++i) {
    const BodyIndex b = model.dofBody(i);
    const Matrix6d& Ic = data.composite_inertia[b];
    const Matrix6d& Bc = data.composite_coriolis[b];
    const auto S_i = data.S.col(i);
    const Vector6d F = Ic * data.S_dot.col(i) + Bc * S_i;  // column i, rows k above it
    const Vector6d G1 = Ic * S_i;                          // row i, columns k above it
    const Vector6d G2 = Bc.transpose() * S_i;
    data.C(i, i) = S_i.dot(F);
    for (int k = model.dofParent(i); k >= 0; k = model.dofParent(k)) {
      data.C(k, i) = data.S.col(k).dot(F);
      data.C(i, k) = data.S_dot.col(k).dot(G1) + data.S.col(k).dot(G2);
    }
  }
}

}  // namespace detail

void computeMassMatrix(const Model& model, Data& data) {
  detail::compositeInertias(model, data);
  detail::massMatrixFromComposites(model, data);
}

void computeCoriolisMatrix(const Model& model, Data& data) {
  detail::compositeInertias(model, data);
  detail::compositeCoriolis(model, data);
  detail::coriolisFromComposites(model, data);
}

void computeBias(const Model& model, Data& data) {
  // Gravity enters as an upward acceleration of the world, a_g = [−g; 0].
  Vector6d minus_gravity;
  minus_gravity << -model.gravity(), Eigen::Vector3d::Zero();
  for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
    const Matrix6d& I = data.body_inertia[b];
    const Vector6d& V = data.body_velocity[b];
    const Vector6d momentum = I * V;
    data.body_force[b].noalias() = I * (data.body_bias_acceleration[b] + minus_gravity);
    data.body_force[b] += crossForce(Motion(V), Force(momentum)).vector;
  }
  for (BodyIndex b = model.bodyCount() - 1; b > 0; --b)
    data.body_force[model.body(b).parent] += data.body_force[b];
  for (int i = 0; i < model.nv(); ++i)
    data.h[i] = data.S.col(i).dot(data.body_force[model.dofBody(i)]);
}

void computeGravity(const Model& model, Data& data) {
  // Weight of each body as a spatial force at the world origin: [m g; c × m g].
  for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
    const Eigen::Vector3d weight = model.body(b).inertia.mass * model.gravity();
    data.subtree_weight[b] << weight, data.body_com[b].cross(weight);
  }
  for (BodyIndex b = model.bodyCount() - 1; b > 0; --b)
    data.subtree_weight[model.body(b).parent] += data.subtree_weight[b];
  for (int i = 0; i < model.nv(); ++i)
    data.g[i] = -data.S.col(i).dot(data.subtree_weight[model.dofBody(i)]);
}

}  // namespace mcid
