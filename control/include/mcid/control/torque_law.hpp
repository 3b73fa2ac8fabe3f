#pragma once
// The passivity-based torque law (paper section 3.4): the inverse-dynamics reference torque u_r
// of eq. 22 plus the integral term L s of eq. 23, with L = C + K (eq. 24), K = λ diag(M) or λ M.
// The integral term's base rows are moved into the QP's under-actuation constraint (eq. 26), so
// the base rows of the final command vanish. Measured joint torques are never used.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/anti_windup.hpp"
#include "mcid/core/enum_names.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

struct TorqueLawParams {
  enum class Gain { kDiagonalMass, kFullMass };
  Gain gain = Gain::kDiagonalMass;  ///< K = λ diag(M) (paper section 5) or K = λ M
  double lambda = 2.0;              ///< λ > 0: 2 for walking, 20 for multi-contact (section 5)
  bool integral_enabled = true;     ///< off: u = u_r (for the ablation)
  /// Reflected rotor inertia added to diag(M) in K (kg·m² or kg), per joint: K = λ (diag(M) + J_r)
  /// on the joint rows. HRP-5P's high-ratio gears put a large rotor inertia into its diag(M);
  /// a URDF without rotor data has none, which leaves K tiny on light distal joints (see
  /// docs/control.md).
  double rotor_inertia = 0.0;
  /// J_r of named joints (a joint name, or a prefix ending in '*'), replacing `rotor_inertia`
  /// there. K enters the plant through its constrained inverse inertia: the sampled integral
  /// loop needs dt λ_max(M_c⁻¹ K) < 2 (integral_loop_gain.hpp), which a large J_r on a pair of
  /// light, nearly coaxial joints breaks (docs/your_robot.md).
  std::vector<std::pair<std::string, double>> rotor_inertia_joints;
};
MCID_ENUM_NAMES(TorqueLawParams::Gain,
                {TorqueLawParams::Gain::kDiagonalMass, "diagonal_mass"},
                {TorqueLawParams::Gain::kFullMass, "full_mass"});

/// The per-joint J_r (model joint order) of `params`. Throws InputError naming a joint or
/// pattern that matches no joint of the model, or a negative value.
Eigen::VectorXd jointRotorInertia(const Model& model, const TorqueLawParams& params);

/// Workspace and state of the torque law for one robot (nv = 6 + joints). Allocation-free per tick.
class TorqueLaw {
 public:
  /// `joint_rotor_inertia`: J_r per actuated joint (jointRotorInertia()); empty: `rotor_inertia`
  /// on every joint.
  TorqueLaw(const TorqueLawParams& params,
            int nv,
            BaseKind base = BaseKind::kFloating,
            const Eigen::VectorXd& joint_rotor_inertia = Eigen::VectorXd());

  /// Starts integrating from the current velocity: α_r = α, s = 0.
  void reset(const Eigen::Ref<const Eigen::VectorXd>& velocity);

  /// Before the QP: s = α_r − α and u_c = L s, L = C + K (eqs. 23–24), scaled by the anti-windup
  /// (eqs. 27–29). When the anti-windup scales, s is scaled with it (α_r ← α + s/ε) so the
  /// integrator holds its bounded value instead of winding on. u_c's first 6 rows enter eq. 26.
  void computeIntegralTerm(const Eigen::Ref<const Eigen::MatrixXd>& mass_matrix,
                           const Eigen::Ref<const Eigen::MatrixXd>& coriolis,
                           const Eigen::Ref<const Eigen::VectorXd>& velocity,
                           const AntiWindup& anti_windup);

  /// After the QP: u = M α̇_r + h − D ρ_r + u_c (eqs. 22–23); writes the joint rows of u and
  /// integrates α_r ← α_r + α̇_r dt. `contact_generalized_force` is D ρ_r (nv). With a floating
  /// base the joint rows are rows 6.., otherwise all rows.
  void computeTorques(const Eigen::Ref<const Eigen::MatrixXd>& mass_matrix,
                      const Eigen::Ref<const Eigen::VectorXd>& bias,
                      const Eigen::Ref<const Eigen::VectorXd>& contact_generalized_force,
                      const Eigen::Ref<const Eigen::VectorXd>& reference_acceleration,
                      double dt,
                      Eigen::Ref<Eigen::VectorXd> joint_torques);

  const TorqueLawParams& params() const { return params_; }
  const Eigen::VectorXd& integralTerm() const { return integral_term_; }  ///< u_c (nv)
  const Eigen::VectorXd& velocityError() const { return s_; }             ///< s (nv)
  const Eigen::VectorXd& referenceVelocity() const { return alpha_r_; }   ///< α_r (nv)
  const Eigen::VectorXd& generalizedForce() const { return u_; }          ///< u (nv)
  double antiWindupFactor() const { return epsilon_; }  ///< ε applied last tick (1: none)

 private:
  TorqueLawParams params_;
  Eigen::VectorXd alpha_r_, s_, integral_term_, u_;
  Eigen::MatrixXd gain_;           ///< L = C + K
  Eigen::VectorXd rotor_inertia_;  ///< J_r per actuated joint
  double epsilon_ = 1.0;
  int actuated_offset_ = 6;
};

}  // namespace mcid
