#include "mcid/control/tilt_observer.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {
// Rotates v by the rotation vector θ (exact, so unit vectors stay unit).
Eigen::Vector3d rotate(const Eigen::Vector3d& theta, const Eigen::Vector3d& v) {
  const double angle = theta.norm();
  if (angle < 1e-12) return v + theta.cross(v);
  return Eigen::AngleAxisd(angle, theta / angle) * v;
}
}  // namespace

TiltObserver::TiltObserver(const TiltObserverParams& params) : params_(params) {
  MCID_THROW_UNLESS(
      params.alpha1 > 0.0 && params.alpha2 > 0.0 && params.gamma > 0.0 && params.gravity > 0.0,
      InputError, "tilt observer: gains and gravity must be > 0");
}

void TiltObserver::reset(const Eigen::Vector3d& tilt, const Eigen::Vector3d& velocity) {
  const double n = tilt.norm();
  MCID_THROW_UNLESS(n > 1e-6 && std::isfinite(n), InputError,
                    "tilt observer: initial tilt must be a finite non-zero vector");
  x2_ = tilt / n;
  x2_prime_ = x2_;
  x1_ = velocity;
}

void TiltObserver::update(const Eigen::Vector3d& w,
                          const Eigen::Vector3d& a_m,
                          const Eigen::Vector3d& x1_kin,
                          double dt) {
  const double g = params_.gravity;
  const Eigen::Vector3d e = x1_kin - x1_;
  // Linear stage, explicit Euler on the correction, exact rotation for the −ω× terms.
  const Eigen::Vector3d x1_dot_rest = -g * x2_prime_ + a_m + params_.alpha1 * e;
  const Eigen::Vector3d x2p_dot_rest = -(params_.alpha2 / g) * e;
  x1_ = rotate(-w * dt, x1_) + dt * x1_dot_rest;
  x2_prime_ = rotate(-w * dt, x2_prime_) + dt * x2p_dot_rest;
  // Sphere stage: rotate x̂2 with ω − γ x̂2 × x̂2′ (stays unit by construction).
  const Eigen::Vector3d w_corrected = w - params_.gamma * x2_.cross(x2_prime_);
  x2_ = rotate(-w_corrected * dt, x2_).normalized();
}

Eigen::Matrix3d rotationFromTiltAndYaw(const Eigen::Vector3d& tilt, double yaw) {
  // R = Rz(ψ) Ry(θ) Rx(φ) has Rᵀ e_z = (−sin θ, sin φ cos θ, cos φ cos θ).
  const Eigen::Vector3d t = tilt.normalized();
  const double pitch = std::asin(std::clamp(-t.x(), -1.0, 1.0));
  const double roll = std::atan2(t.y(), t.z());
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace mcid
