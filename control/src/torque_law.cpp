#include "mcid/control/torque_law.hpp"

#include "mcid/core/errors.hpp"

namespace mcid {

TorqueLaw::TorqueLaw(const TorqueLawParams& params, int nv, BaseKind base)
    : params_(params),
      alpha_r_(Eigen::VectorXd::Zero(nv)),
      s_(Eigen::VectorXd::Zero(nv)),
      integral_term_(Eigen::VectorXd::Zero(nv)),
      u_(Eigen::VectorXd::Zero(nv)),
      gain_(Eigen::MatrixXd::Zero(nv, nv)),
      actuated_offset_(base == BaseKind::kFloating ? 6 : 0) {
  MCID_THROW_UNLESS(params.lambda > 0.0, InputError, "torque law: lambda must be > 0, got ",
                    params.lambda);
}

void TorqueLaw::reset(const Eigen::Ref<const Eigen::VectorXd>& velocity) {
  MCID_CHECK_SIZE("torque law: velocity", velocity.size(), alpha_r_.size());
  alpha_r_ = velocity;
  s_.setZero();
  integral_term_.setZero();
  epsilon_ = 1.0;
}

void TorqueLaw::computeIntegralTerm(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                    const Eigen::Ref<const Eigen::MatrixXd>& C,
                                    const Eigen::Ref<const Eigen::VectorXd>& velocity,
                                    const AntiWindup& anti_windup) {
  s_ = alpha_r_ - velocity;
  if (!params_.integral_enabled) {
    integral_term_.setZero();
    epsilon_ = 1.0;
    return;
  }
  gain_ = C;  // eq. 24: L = C + K
  if (params_.gain == TorqueLawParams::Gain::kDiagonalMass)
    gain_.diagonal() += params_.lambda * M.diagonal();
  else
    gain_ += params_.lambda * M;
  const Eigen::Index nj = gain_.rows() - actuated_offset_;
  gain_.diagonal().tail(nj).array() += params_.lambda * params_.rotor_inertia;
  integral_term_.noalias() = gain_ * s_;  // eq. 23
  epsilon_ = anti_windup.apply(integral_term_);
  if (epsilon_ > 1.0 && anti_windup.params().rescale_velocity_error) {
    s_ /= epsilon_;
    alpha_r_ = velocity + s_;
  }
}

void TorqueLaw::computeTorques(const Eigen::Ref<const Eigen::MatrixXd>& M,
                               const Eigen::Ref<const Eigen::VectorXd>& h,
                               const Eigen::Ref<const Eigen::VectorXd>& d_rho,
                               const Eigen::Ref<const Eigen::VectorXd>& alpha_dot_r,
                               double dt,
                               Eigen::Ref<Eigen::VectorXd> joint_torques) {
  u_.noalias() = M * alpha_dot_r;  // eq. 22
  u_ += h - d_rho + integral_term_;
  MCID_CHECK_SIZE("torque law: joint torques", joint_torques.size(), u_.size() - actuated_offset_);
  joint_torques = u_.tail(u_.size() - actuated_offset_);
  alpha_r_ += alpha_dot_r * dt;
}

}  // namespace mcid
