#include "mcid/control/joint_limits.hpp"

#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

JointLimits::JointLimits(const Model& model, const JointLimitParams& params)
    : params_(params),
      q_lo_(model.lowerPositionLimits().array() + params.position_margin),
      q_hi_(model.upperPositionLimits().array() - params.position_margin),
      v_max_(model.velocityLimits() * params.velocity_fraction) {
  MCID_THROW_UNLESS(params.position_horizon > 0.0 && params.velocity_horizon > 0.0, InputError,
                    "joint limits: horizons must be > 0");
  MCID_THROW_UNLESS(params.position_horizon > 4.0 * params.velocity_horizon, InputError,
                    "joint limits: position_horizon (", params.position_horizon,
                    " s) must exceed 4 × velocity_horizon (", params.velocity_horizon,
                    " s), or a joint driven at its bound overshoots its range");
}

void JointLimits::compute(const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& qd,
                          Eigen::Ref<Eigen::VectorXd> lower,
                          Eigen::Ref<Eigen::VectorXd> upper) const {
  const double Tp = params_.position_horizon, Tv = params_.velocity_horizon;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    // Position, as a velocity damper ([22]): after T_v the speed towards a limit is at most the
    // distance to it over T_p, q̇ + q̈ T_v ≤ (q_max − q) / T_p. At the bound the joint follows
    // T_v q̈ + q̇ + (q − q_max) / T_p = 0, overdamped for T_p > 4 T_v: it approaches the limit
    // without overshoot. (The earlier bound, q + q̇ T_p + ½ q̈ T_p² ≤ q_max, is underdamped and
    // let the walk's legs overshoot their range by up to 0.074 rad:
    // tests/control/test_joint_limits.)
    if (std::isfinite(q_hi_[i])) hi = ((q_hi_[i] - q[i]) / Tp - qd[i]) / Tv;
    if (std::isfinite(q_lo_[i])) lo = ((q_lo_[i] - q[i]) / Tp - qd[i]) / Tv;
    // Speed: q̇ + q̈ T stays inside ±v_max.
    if (std::isfinite(v_max_[i])) {
      hi = std::min(hi, (v_max_[i] - qd[i]) / Tv);
      lo = std::max(lo, (-v_max_[i] - qd[i]) / Tv);
    }
    if (lo > hi) lo = hi = 0.5 * (lo + hi);  // already outside: brake as both limits demand
    lower[i] = lo;
    upper[i] = hi;
  }
}

}  // namespace mcid
