#include "mcid/model/configuration.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"
#include "mcid/core/random.hpp"

namespace mcid {

namespace {
Eigen::Quaterniond quaternionAt(const Eigen::Ref<const Eigen::VectorXd>& q, int i) {
  return Eigen::Quaterniond(q[i + 6], q[i + 3], q[i + 4], q[i + 5]);  // stored x, y, z, w
}
void storeQuaternion(const Eigen::Quaterniond& quat, Eigen::Ref<Eigen::VectorXd> q, int i) {
  q.segment<4>(i + 3) << quat.x(), quat.y(), quat.z(), quat.w();
}
}  // namespace

Eigen::VectorXd neutralConfiguration(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  if (model.hasFloatingBase()) q[6] = 1.0;
  return q;
}

void integrate(const Model& model,
               const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v,
               double dt,
               Eigen::Ref<Eigen::VectorXd> q_out) {
  MCID_CHECK_SIZE("q", q.size(), model.nq());
  MCID_CHECK_SIZE("v", v.size(), model.nv());
  MCID_CHECK_SIZE("q_out", q_out.size(), model.nq());
  int q0 = 0, v0 = 0;
  if (model.hasFloatingBase()) {
    const Eigen::Vector3d w = v.segment<3>(3) * dt;
    const double angle = w.norm();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    if (angle > 0.0) rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
    // World-frame ω: the increment multiplies from the left.
    const Eigen::Quaterniond quat = (rotation * quaternionAt(q, 0).normalized()).normalized();
    q_out.head<3>() = q.head<3>() + v.head<3>() * dt;
    storeQuaternion(quat, q_out, 0);
    q0 = 7;
    v0 = 6;
  }
  q_out.tail(model.nq() - q0) = q.tail(model.nq() - q0) + v.tail(model.nv() - v0) * dt;
}

Eigen::VectorXd integrate(const Model& model,
                          const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v,
                          double dt) {
  Eigen::VectorXd out(model.nq());
  integrate(model, q, v, dt, out);
  return out;
}

Eigen::VectorXd difference(const Model& model,
                           const Eigen::Ref<const Eigen::VectorXd>& q0,
                           const Eigen::Ref<const Eigen::VectorXd>& q1) {
  MCID_CHECK_SIZE("q0", q0.size(), model.nq());
  MCID_CHECK_SIZE("q1", q1.size(), model.nq());
  Eigen::VectorXd v(model.nv());
  int qi = 0, vi = 0;
  if (model.hasFloatingBase()) {
    Eigen::Quaterniond delta =
        quaternionAt(q1, 0).normalized() * quaternionAt(q0, 0).normalized().conjugate();
    if (delta.w() < 0.0) delta.coeffs() = -delta.coeffs();  // shortest rotation
    const Eigen::AngleAxisd aa(delta);
    v.head<3>() = q1.head<3>() - q0.head<3>();
    v.segment<3>(3) = aa.axis() * aa.angle();
    qi = 7;
    vi = 6;
  }
  v.tail(model.nv() - vi) = q1.tail(model.nq() - qi) - q0.tail(model.nq() - qi);
  return v;
}

Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937& rng, double base_range) {
  Eigen::VectorXd q(model.nq());
  int qi = 0;
  if (model.hasFloatingBase()) {
    for (int k = 0; k < 3; ++k) q[k] = base_range * uniformReal(rng, -1.0, 1.0);
    Eigen::Vector4d quat;
    do {
      for (int k = 0; k < 4; ++k) quat[k] = standardNormal(rng);
    } while (quat.norm() < 1e-6);
    q.segment<4>(3) = quat.normalized();  // a normalised Gaussian is uniform on SO(3)
    qi = 7;
  }
  for (JointIndex j = 0; j < model.jointCount(); ++j) {
    const Joint& joint = model.joint(j);
    double lo = joint.lower, hi = joint.upper;
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      const double range = joint.type == JointType::kRevolute ? std::numbers::pi : 1.0;
      lo = std::isfinite(lo) ? lo : -range;
      hi = std::isfinite(hi) ? hi : range;
      if (lo > hi) std::swap(lo, hi);
    }
    q[qi + j] = uniformReal(rng, lo, hi);
  }
  return q;
}

void checkConfiguration(const Model& model,
                        const Eigen::Ref<const Eigen::VectorXd>& q,
                        const std::string& what) {
  MCID_THROW_UNLESS(q.size() == model.nq(), InputError, what, ": expected ", model.nq(),
                    " numbers, got ", q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i)
    MCID_THROW_UNLESS(std::isfinite(q[i]), InputError, what, "[", i,
                      "]: expected a finite number, got ", q[i]);
  if (model.hasFloatingBase()) {
    const double norm = q.segment<4>(3).norm();
    MCID_THROW_UNLESS(std::abs(norm - 1.0) <= 1e-4, InputError, what, "[3..6]: quaternion norm ",
                      norm, ", expected 1");
  }
}

void checkVelocity(const Model& model,
                   const Eigen::Ref<const Eigen::VectorXd>& v,
                   const std::string& what) {
  MCID_THROW_UNLESS(v.size() == model.nv(), InputError, what, ": expected ", model.nv(),
                    " numbers, got ", v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i)
    MCID_THROW_UNLESS(std::isfinite(v[i]), InputError, what, "[", i,
                      "]: expected a finite number, got ", v[i]);
}

}  // namespace mcid
