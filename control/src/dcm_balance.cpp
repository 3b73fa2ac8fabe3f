#include "mcid/control/dcm_balance.hpp"

#include <algorithm>
#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

DcmGains dcmGains(double omega, double gp, const Eigen::Vector3d& poles) {
  MCID_THROW_UNLESS(omega > 0.0 && gp > 0.0, InputError,
                    "dcmGains: omega and g_p must be > 0, got ", omega, " and ", gp);
  const double a = poles[0], b = poles[1], c = poles[2];
  const double wg = omega * gp;
  // Eq. 33. With e = ξ_d − ξ the gains are negative: the ZMP moves ahead of a DCM that runs away.
  DcmGains k;
  k.k1 = -(a * b * c) / wg;
  k.k2 = -(a * b + b * c + c * a + wg) / wg;
  k.k3 = -(a + b + c + omega - gp) / wg;
  return k;
}

DcmBalance::DcmBalance(const DcmBalanceParams& params) : params_(params) {
  MCID_THROW_UNLESS((params.poles.array() > 0.0).all(), InputError,
                    "DcmBalance: poles must be > 0 (placed at -alpha, -beta, -gamma)");
  MCID_THROW_UNLESS(params.zmp_response_rate > 0.0, InputError,
                    "DcmBalance: zmp_response_rate must be > 0, got ", params.zmp_response_rate);
}

void DcmBalance::reset() {
  error_integral_.setZero();
  zmp_modification_.setZero();
}

void DcmBalance::update(const DcmBalanceInput& in, double dt) {
  const Eigen::Vector2d& w = in.omega;
  for (int axis = 0; axis < 2; ++axis)  // ω varies with the CoM height
    gains_[axis] = dcmGains(w[axis], params_.zmp_response_rate, params_.poles);
  dcm_ = in.com + in.com_velocity.cwiseQuotient(w);  // eq. 30
  dcm_desired_ = in.com_desired + in.com_velocity_desired.cwiseQuotient(w);
  if (!params_.enabled) {
    zmp_modification_.setZero();
    zmp_reference_ = in.zmp_desired;
    return;
  }
  const Eigen::Vector2d error = dcm_desired_ - dcm_;
  const Eigen::Vector2d error_rate =
      w.cwiseProduct(dcm_desired_ - in.zmp_desired) - w.cwiseProduct(dcm_ - in.zmp_measured);
  const double il = params_.integral_limit;
  error_integral_ = (error_integral_ + error * dt).cwiseMax(-il).cwiseMin(il);
  const double ml = params_.max_zmp_modification;
  for (int axis = 0; axis < 2; ++axis) {
    const DcmGains& k = gains_[axis];
    const double mod = k.k1 * error_integral_[axis] + k.k2 * error[axis] + k.k3 * error_rate[axis];
    zmp_modification_[axis] = std::clamp(mod, -ml, ml);  // eq. 32
  }
  zmp_reference_ = in.zmp_desired + zmp_modification_;  // eq. 34
}

}  // namespace mcid
