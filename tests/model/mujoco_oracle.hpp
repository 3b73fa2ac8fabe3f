#pragma once
// MuJoCo 2.2.2 as an independent dynamics oracle (tests only). Loads the same URDF (with the
// <mujoco> compiler element and, for a floating base, a floating joint from a `world` link),
// disables constraints, passive forces and contacts, and converts MuJoCo's velocity convention
// to mcid's: ν = S α with S = blkdiag(I, R_Bᵀ, joint permutation), since MuJoCo's free joint
// takes ω in the base frame. Joints are matched by name; each joint's armature (Joint::armature)
// becomes MuJoCo's own `dof_armature`, which adds it to M's diagonal.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "mcid/model/model.hpp"

namespace mcid::test {

class MujocoOracle {
 public:
  MujocoOracle(const std::string& urdf_path, const Model& model);
  ~MujocoOracle();
  MujocoOracle(const MujocoOracle&) = delete;
  MujocoOracle& operator=(const MujocoOracle&) = delete;

  /// Sets the state (mcid convention) and runs mj_forward.
  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v);

  double totalMass() const;
  Eigen::MatrixXd massMatrix() const;  ///< Sᵀ M_mj S
  Eigen::VectorXd bias() const;        ///< Sᵀ qfrc_bias
  Eigen::VectorXd gravity();           ///< bias at α = 0 (re-runs mj_forward, restores v)
  Transform linkPose(const std::string& link) const;
  /// 6 × nv Jacobian of the link frame origin, world-aligned, linear rows first, mcid α.
  Eigen::MatrixXd linkJacobian(const std::string& link) const;
  Eigen::Vector3d com() const;
  Eigen::MatrixXd comJacobian();
  /// MuJoCo's inverse dynamics at the state set: Sᵀ qfrc_inverse for ν̇ = S α̇ (mj_inverse).
  Eigen::VectorXd inverseDynamics(const Eigen::VectorXd& alpha_dot);
  /// MuJoCo's forward dynamics at the state set: α̇ for generalised forces τ (mcid convention).
  Eigen::VectorXd forwardDynamics(const Eigen::VectorXd& tau);
  /// Fixed-base models: `steps` RK4 steps of `dt` under joint torques τ from the state set; the
  /// state then is (jointPositions(), jointVelocities()).
  void integrate(const Eigen::VectorXd& tau, double dt, int steps);
  Eigen::VectorXd jointPositions() const;
  Eigen::VectorXd jointVelocities() const;

 private:
  int body(const std::string& link) const;

  const Model& model_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int root_body_ = -1;
  std::vector<int> qpos_adr_, dof_adr_;  ///< per mcid joint
  Eigen::MatrixXd S_;                    ///< ν = S α
  Eigen::VectorXd q_, v_;
};

}  // namespace mcid::test
