#include "mcid/control/anti_windup.hpp"

#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

AntiWindup::AntiWindup(const AntiWindupParams& params, int nv, BaseKind base)
    : params_(params),
      limits_(Eigen::VectorXd::Constant(nv, 1.0)),
      actuated_offset_(base == BaseKind::kFloating ? 6 : 0) {
  MCID_THROW_UNLESS(params.torque_fraction > 0.0 && params.torque_fraction <= 1.0, InputError,
                    "anti-windup: torque_fraction p must be in (0, 1], got ",
                    params.torque_fraction);
  MCID_THROW_UNLESS((params.max_base_linear_acceleration.array() > 0.0).all() &&
                        (params.max_base_angular_acceleration_deg.array() > 0.0).all(),
                    InputError, "anti-windup: maximum base accelerations must be > 0");
  MCID_THROW_UNLESS(nv > actuated_offset_, InputError, "anti-windup: nv must exceed ",
                    actuated_offset_, ", got ", nv);
}

void AntiWindup::updateLimits(double mass,
                              const Eigen::Matrix3d& inertia,
                              const Eigen::Ref<const Eigen::VectorXd>& joint_torque_limits) {
  MCID_CHECK_SIZE("anti-windup: joint torque limits", joint_torque_limits.size(),
                  limits_.size() - actuated_offset_);
  if (actuated_offset_ == 6) {  // eq. 27
    const Eigen::Vector3d omega_dot_max =
        params_.max_base_angular_acceleration_deg * (M_PI / 180.0);
    limits_.head<3>() = mass * params_.max_base_linear_acceleration;
    limits_.segment<3>(3) = (inertia * omega_dot_max).cwiseAbs().cwiseMax(1e-9);
  }
  limits_.tail(limits_.size() - actuated_offset_) =
      params_.torque_fraction * joint_torque_limits.cwiseAbs();
}

double AntiWindup::apply(Eigen::Ref<Eigen::VectorXd> u) const {
  if (!params_.enabled) return 1.0;
  double epsilon = 0.0;  // eq. 28
  for (Eigen::Index i = 0; i < u.size(); ++i)
    if (limits_[i] > 0.0) epsilon = std::max(epsilon, std::abs(u[i] / limits_[i]));
  if (!(epsilon > 1.0)) return 1.0;
  u /= epsilon;  // eq. 29
  return epsilon;
}

}  // namespace mcid
