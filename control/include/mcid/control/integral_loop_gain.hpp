#pragma once
// The integral term of the torque law (eqs. 23-24) sampled at the control period dt. With the
// contacts held and the QP's α̇_r consistent with them, u = M α̇_r + h − D ρ_r + K s gives the
// plant M (α̇ − α̇_r) = K s + Jᵀ (f − ρ_r), so α̇ − α̇_r = M_c⁻¹ K s with the constrained inverse
// inertia M_c⁻¹ = N (Nᵀ M N)⁻¹ Nᵀ (N: a basis of the contact Jacobian's null space), and
//     s_{k+1} = (I − dt M_c⁻¹ K) s_k.
// The loop converges iff every eigenvalue μ of Nᵀ K N x = μ Nᵀ M N x has dt μ < 2. For
// K = λ diag(M) the diagonal bound dt λ M_ii / M_ii = dt λ is tiny at 1 kHz, but a reflected
// rotor inertia added to K and not to the plant's M (TorqueLawParams::rotor_inertia) meets the
// *effective* inertia of the lightest motion, which may be far below any M_ii: two nearly
// coaxial joints turning against each other move only the links between them.
// An offline check (allocates): docs/your_robot.md, tests/control/test_integral_loop_gain.cpp.

#include <Eigen/Core>

#include "mcid/control/torque_law.hpp"

namespace mcid {

struct IntegralLoopGain {
  double gain = 0.0;     ///< dt μ_max: the loop diverges when it exceeds 2
  Eigen::VectorXd mode;  ///< the velocity error s of that eigenvalue (nv, largest entry ±1)
};

/// dt μ_max of s_{k+1} = (I − dt M_c⁻¹ K) s_k. `K`: nv × nv, symmetric positive semi-definite;
/// `contact_jacobian`: the held contacts' stacked Jacobians (rows × nv; zero rows: no contact).
IntegralLoopGain integralLoopGain(const Eigen::MatrixXd& mass_matrix,
                                  const Eigen::MatrixXd& contact_jacobian,
                                  const Eigen::MatrixXd& K,
                                  double dt);

/// The torque law's K at mass matrix M (nv × nv): λ diag(M) or λ M, plus λ J_r on the joint rows
/// (`joint_rotor_inertia`, jointRotorInertia()); a floating base (the first 6 rows) gets no J_r.
Eigen::MatrixXd integralGain(const Eigen::MatrixXd& mass_matrix,
                             const TorqueLawParams& params,
                             const Eigen::VectorXd& joint_rotor_inertia);

}  // namespace mcid
