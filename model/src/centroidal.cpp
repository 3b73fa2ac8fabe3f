#include "mcid/model/centroidal.hpp"

#include "composites.hpp"

namespace mcid {

namespace detail {

void centroidalFromComposites(const Model& model, Data& data) {
  const double m = model.totalMass();
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Vector6d momentum = Vector6d::Zero(), momentum_rate = Vector6d::Zero();
  for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
    const Matrix6d& I = data.body_inertia[b];
    const Vector6d& V = data.body_velocity[b];
    const Vector6d h_b = I * V;
    first_moment += model.body(b).inertia.mass * data.body_com[b];
    momentum += h_b;
    // d/dt (I_b V_b) at α̇ = 0, with dI_b/dt = (V_b ×*) I_b − I_b (V_b ×).
    momentum_rate.noalias() += I * data.body_bias_acceleration[b];
    momentum_rate += crossForce(Motion(V), Force(h_b)).vector;
  }
  const Eigen::Vector3d p_G = first_moment / m;
  data.com_position = p_G;

  // Moving the world-origin momentum to the CoM: k_G = k_O − p_G × l. Since ṗ_G ∥ l,
  // d/dt k_G = k̇_O − p_G × l̇ as well.
  for (int i = 0; i < model.nv(); ++i) {
    const Vector6d F = data.composite_inertia[model.dofBody(i)] * data.S.col(i);
    data.A_c.col(i) << F.head<3>(), F.tail<3>() - p_G.cross(F.head<3>());
  }
  data.centroidal_momentum << momentum.head<3>(),
      momentum.tail<3>() - p_G.cross(momentum.head<3>());
  data.Adot_c_v << momentum_rate.head<3>(),
      momentum_rate.tail<3>() - p_G.cross(momentum_rate.head<3>());

  const Eigen::Matrix3d c = skew(p_G);
  data.com_inertia = data.composite_inertia[0].bottomRightCorner<3, 3>() + m * c * c;
  data.com_velocity = momentum.head<3>() / m;
  data.J_com = data.A_c.topRows<3>() / m;
  data.Jdot_com_v = momentum_rate.head<3>() / m;
}

}  // namespace detail

void computeCentroidalMomentum(const Model& model, Data& data) {
  detail::compositeInertias(model, data);
  detail::centroidalFromComposites(model, data);
}

}  // namespace mcid
