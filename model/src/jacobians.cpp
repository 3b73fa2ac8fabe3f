#include "mcid/model/jacobians.hpp"

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {
/// The last velocity index of the joints that move `body` (-1 for a fixed root).
int lastDof(const Model& model, BodyIndex body) {
  const Joint& j = model.body(body).joint;
  return j.nv() > 0 ? j.v_index + j.nv() - 1 : -1;
}
}  // namespace

void frameJacobian(const Model& model,
                   const Data& data,
                   FrameIndex frame,
                   Eigen::Ref<Eigen::MatrixXd> J) {
  MCID_CHECK_SIZE("frame Jacobian rows", J.rows(), 6);
  MCID_CHECK_SIZE("frame Jacobian cols", J.cols(), model.nv());
  const Frame& f = model.frame(frame);
  const Eigen::Vector3d p = data.body_pose[f.body].apply(f.placement.translation);
  J.setZero();
  // Moving the world-origin motion subspace to the frame origin: v_F = v_O + ω × p_F.
  for (int k = lastDof(model, f.body); k >= 0; k = model.dofParent(k)) {
    const auto S = data.S.col(k);
    J.col(k).head<3>() = S.head<3>() + S.tail<3>().cross(p);
    J.col(k).tail<3>() = S.tail<3>();
  }
}

Vector6d frameJdotTimesV(const Model& model, const Data& data, FrameIndex frame) {
  const Frame& f = model.frame(frame);
  const Eigen::Vector3d p = data.body_pose[f.body].apply(f.placement.translation);
  const Vector6d& V = data.body_velocity[f.body];
  const Vector6d& a = data.body_bias_acceleration[f.body];
  const Eigen::Vector3d w = V.tail<3>();
  const Eigen::Vector3d v_F = V.head<3>() + w.cross(p);
  // Classical acceleration of the point p from the spatial one: p̈ = a_O + ω̇ × p + ω × ṗ.
  Vector6d out;
  out << a.head<3>() + a.tail<3>().cross(p) + w.cross(v_F), a.tail<3>();
  return out;
}

}  // namespace mcid
