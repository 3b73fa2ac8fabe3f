#include "mcid/control/zmp_com_task.hpp"

namespace mcid {

ZmpComTask::ZmpComTask(const Model& model, const ZmpComTaskParams& params)
    : Task("com", TaskSpace::kAcceleration, 3, model.nv(), params.weight, params.mask),
      params_(params) {}

void ZmpComTask::setReference(const Eigen::Vector2d& omega,
                              const Eigen::Vector2d& zmp_reference,
                              double height,
                              double height_velocity,
                              double height_acceleration) {
  omega_ = omega;
  zmp_ref_ = zmp_reference;
  z_d_ = height;
  zd_d_ = height_velocity;
  zdd_d_ = height_acceleration;
}

void ZmpComTask::update(const Data& data) {
  const Eigen::Vector3d& c = data.com_position;
  acc_.head<2>() = omega_.cwiseAbs2().cwiseProduct(c.head<2>() - zmp_ref_);  // eq. 12 with eq. 34
  acc_.z() = params_.height_gains.kp * (z_d_ - c.z()) +
             params_.height_gains.kd * (zd_d_ - data.com_velocity.z()) + zdd_d_;
  A_ = data.J_com;  // eq. 38
  b_ = acc_ - data.Jdot_com_v;
}

}  // namespace mcid
