#include "mcid/control/safe_command.hpp"

#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

SafeCommand::SafeCommand(const SafeCommandParams& params, const Eigen::VectorXd& effort_limits)
    : params_(params),
      limits_(effort_limits.cwiseAbs()),
      last_good_(Eigen::VectorXd::Zero(effort_limits.size())),
      decaying_(Eigen::VectorXd::Zero(effort_limits.size())) {
  MCID_THROW_UNLESS(params.decay_time > 0.0 && params.joint_damping >= 0.0, InputError,
                    "safe command: decay_time must be > 0 and joint_damping >= 0");
}

void SafeCommand::recordGood(const Eigen::Ref<const Eigen::VectorXd>& torques) {
  last_good_ = torques;
}

void SafeCommand::compute(const Eigen::Ref<const Eigen::VectorXd>& qd,
                          double dt,
                          Eigen::Ref<Eigen::VectorXd> torques) {
  if (!active_) {
    decaying_ = last_good_;
    active_ = true;
  }
  // A non-finite dt (from a non-finite time stamp) must not poison the decaying torques.
  const double step = std::isfinite(dt) ? std::max(dt, 0.0) : 0.0;
  decaying_ *= std::exp(-step / params_.decay_time);
  // A velocity vector of the wrong size (rejected measurements) gives no damping, and is never
  // read past its end.
  const bool damp = qd.size() == torques.size();
  for (Eigen::Index i = 0; i < torques.size(); ++i) {
    const double v = damp && std::isfinite(qd[i]) ? qd[i] : 0.0;
    torques[i] = decaying_[i] - params_.joint_damping * v;
  }
  clampToLimits(torques);
}

bool SafeCommand::clampToLimits(Eigen::Ref<Eigen::VectorXd> torques) const {
  if (!torques.allFinite()) {
    torques.setZero();
    return false;
  }
  torques = torques.cwiseMax(-limits_).cwiseMin(limits_);
  return true;
}

}  // namespace mcid
