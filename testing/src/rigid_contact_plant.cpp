#include "mcid/testing/rigid_contact_plant.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"
#include "mcid/model/all_terms.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/frames.hpp"

namespace mcid {

RigidContactPlant::RigidContactPlant(const Model& model,
                                     const RobotConfig& robot,
                                     const Eigen::VectorXd& q0,
                                     const std::vector<std::string>& welded)
    : model_(model), robot_(robot), q_(q0), v_(Eigen::VectorXd::Zero(model.nv())) {
  checkConfiguration(model, q0, "rigid contact plant: q0");
  std::vector<FrameIndex> frames;
  for (const auto& name : welded) {
    const int s = robot.surfaceIndex(name);
    MCID_THROW_UNLESS(s >= 0, InputError, "rigid contact plant: unknown surface '", name, "'");
    frames.push_back(model.frameIndex(robot.surfaces[s].frame));
    welded_surfaces_.push_back(s);
  }
  frames.push_back(model.frameIndex(robot.imu.frame));
  for (const auto& f : robot.force_sensors) sensor_frames_.push_back(model.frameIndex(f.frame));
  data_ = std::make_unique<Data>(model, frames);
  const int nc = 6 * static_cast<int>(welded.size());
  kkt_ = Eigen::MatrixXd::Zero(model.nv() + nc, model.nv() + nc);
  rhs_ = Eigen::VectorXd::Zero(model.nv() + nc);
  forces_ = Eigen::VectorXd::Zero(nc);
  acceleration_ = Eigen::VectorXd::Zero(model.nv());
  computeAllTerms(model_, *data_, q_, v_);
}

RigidContactPlant::~RigidContactPlant() = default;

void RigidContactPlant::step(const Eigen::Ref<const Eigen::VectorXd>& tau,
                             double dt,
                             const Eigen::Vector3d& base_force) {
  MCID_CHECK_SIZE("rigid contact plant: joint torques", tau.size(), model_.jointCount());
  const int nv = model_.nv(), nj = model_.jointCount();
  const int nc = static_cast<int>(forces_.size());
  computeAllTerms(model_, *data_, q_, v_);
  // [M −J_cᵀ; J_c 0] [α̇; f] = [Sᵀτ + F_ext − h; −J̇_c α − k v_c] (k: drift stabilisation).
  kkt_.setZero();
  kkt_.topLeftCorner(nv, nv) = data_->M;
  rhs_.setZero();
  rhs_.head(nv) = -data_->h;
  rhs_.segment(6, nj) += tau;
  rhs_.head<3>() += base_force;
  for (int c = 0; c < nc / 6; ++c) {
    const FrameKinematics& fk = data_->frames[c];
    kkt_.block(0, nv + 6 * c, nv, 6) = -fk.J.transpose();
    kkt_.block(nv + 6 * c, 0, 6, nv) = fk.J;
    rhs_.segment<6>(nv + 6 * c) = -fk.Jdot_v - 20.0 * fk.velocity;
  }
  const Eigen::VectorXd sol = kkt_.partialPivLu().solve(rhs_);
  acceleration_ = sol.head(nv);
  forces_ = sol.tail(nc);
  v_ += acceleration_ * dt;
  integrate(model_, q_, v_, dt, q_);
  time_ += dt;
}

void RigidContactPlant::measure(RobotMeasurements& m) {
  computeAllTerms(model_, *data_, q_, v_);
  const int nj = model_.jointCount();
  m.time = time_;
  m.joint_position = q_.tail(nj);
  m.joint_velocity = v_.tail(nj);
  for (auto& w : m.wrenches) w = WrenchMeasurement{};
  for (std::size_t c = 0; c < welded_surfaces_.size(); ++c) {
    const std::string& surface =
        robot_.surfaces[static_cast<std::size_t>(welded_surfaces_[c])].name;
    for (std::size_t f = 0; f < robot_.force_sensors.size() && f < m.wrenches.size(); ++f) {
      if (robot_.force_sensors[f].surface != surface) continue;
      const Transform X_S = framePose(model_, *data_, sensor_frames_[f]);
      const Eigen::Vector3d p = data_->frames[c].pose.translation;
      const Eigen::Vector3d force = forces_.segment<3>(6 * static_cast<int>(c));
      const Eigen::Vector3d moment =
          forces_.segment<3>(6 * static_cast<int>(c) + 3) + (p - X_S.translation).cross(force);
      m.wrenches[f].force = X_S.rotation.transpose() * force;
      m.wrenches[f].torque = X_S.rotation.transpose() * moment;
    }
  }
  const FrameKinematics& imu = data_->frames.back();
  const Eigen::Matrix3d& R = imu.pose.rotation;
  m.imu.orientation = Eigen::Quaterniond(R);
  m.imu.angular_velocity = R.transpose() * imu.velocity.tail<3>();
  const Eigen::Vector3d a = imu.J.topRows<3>() * acceleration_ + imu.Jdot_v.head<3>();
  m.imu.linear_acceleration = R.transpose() * (a - model_.gravity());
}

Eigen::Vector3d RigidContactPlant::centerOfMass() const { return data_->com_position; }

}  // namespace mcid
