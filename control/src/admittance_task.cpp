#include "mcid/control/admittance_task.hpp"

#include <algorithm>
#include <cmath>

#include "mcid/control/contact_set.hpp"
#include "mcid/core/errors.hpp"

namespace mcid {

AdmittanceTask::AdmittanceTask(const ContactSet& contacts,
                               int contact,
                               int nv,
                               const AdmittanceTaskParams& params)
    : Task("admittance_" + contacts.description(contact).name,
           TaskSpace::kAcceleration,
           6,
           nv,
           params.weight,
           params.mask),
      params_(params),
      contact_(contact) {
  MCID_THROW_UNLESS(params.tangential_force_scale >= 0.0, InputError,
                    "admittance: tangential_force_scale must be >= 0, got ",
                    params.tangential_force_scale);
}

void AdmittanceTask::reset() {
  has_previous_ = false;
  error_rate_.setZero();
}

double AdmittanceTask::compute(const TaskContext& ctx) {
  const ContactSet& contacts = ctx.contacts;
  const double dt = ctx.dt;
  const ContactState& s = contacts.state(contact_);
  if (!s.enabled) {
    reset();
    A().setZero();
    b().setZero();
    return 0.0;
  }
  // Force error: plain (eq. 42) or projected on the null space of the distribution (eq. 44).
  Eigen::Vector3d force_error = s.wrench_reference.head<3>() - s.wrench_measured.head<3>();
  if (params_.null_space) {
    Eigen::Vector3d total_error = Eigen::Vector3d::Zero();
    // A contact ramping in (or out) enters the distribution's error with its activation, so
    // that its touchdown does not step the other contacts' objectives.
    for (int k = 0; k < contacts.size(); ++k) {
      const ContactState& sk = contacts.state(k);
      if (sk.enabled)
        total_error +=
            sk.activation * (sk.wrench_reference.head<3>() - sk.wrench_measured.head<3>());
    }
    force_error -= s.ratio.cwiseProduct(total_error);  // Φ_l (f_c,r − f_c)
  }
  error_.head<3>() = force_error;
  error_.tail<3>() = s.wrench_reference.tail<3>() - s.wrench_measured.tail<3>();
  // Filtered finite difference of the error (first-order low-pass on the raw derivative).
  if (has_previous_ && dt > 0.0) {
    const double a = 1.0 - std::exp(-2.0 * M_PI * params_.derivative_cutoff_hz * dt);
    error_rate_ += a * ((error_ - previous_error_) / dt - error_rate_);
  }
  previous_error_ = error_;
  has_previous_ = true;
  acc_.head<3>() = -params_.force.kp * error_.head<3>() - params_.force.kd * error_rate_.head<3>();
  if (params_.tangential_force_scale != 1.0) {
    // The diagonal gain in the surface frame: tangential components scaled, the normal kept.
    const Eigen::Matrix3d& R = s.surface_pose.rotation;
    Eigen::Vector3d local = R.transpose() * acc_.head<3>();
    local.head<2>() *= params_.tangential_force_scale;
    acc_.head<3>() = R * local;
  }
  acc_.tail<3>() =
      -params_.moment.kp * error_.tail<3>() - params_.moment.kd * error_rate_.tail<3>();
  A() = s.J;  // eq. 46 with the link's (anchor's) Jacobian
  b() = acc_ - s.Jdot_v;
  return std::clamp(s.activation, 0.0, 1.0);  // the weight ramps with the contact
}

}  // namespace mcid
