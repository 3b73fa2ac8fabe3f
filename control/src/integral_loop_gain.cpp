#include "mcid/control/integral_loop_gain.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "mcid/core/errors.hpp"

namespace mcid {

IntegralLoopGain integralLoopGain(const Eigen::MatrixXd& mass_matrix,
                                  const Eigen::MatrixXd& contact_jacobian,
                                  const Eigen::MatrixXd& K,
                                  double dt) {
  const Eigen::Index nv = mass_matrix.rows();
  MCID_CHECK_SIZE("integral loop gain: mass matrix columns", mass_matrix.cols(), nv);
  MCID_CHECK_SIZE("integral loop gain: K rows", K.rows(), nv);
  MCID_CHECK_SIZE("integral loop gain: K columns", K.cols(), nv);
  MCID_THROW_UNLESS(dt > 0.0, InputError, "integral loop gain: dt must be > 0, got ", dt);
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(nv, nv);
  if (contact_jacobian.rows() > 0) {
    MCID_CHECK_SIZE("integral loop gain: contact Jacobian columns", contact_jacobian.cols(), nv);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(contact_jacobian);
    if (lu.rank() == nv) return {0.0, Eigen::VectorXd::Zero(nv)};  // every motion held
    N = lu.kernel();
  }
  IntegralLoopGain out;
  const Eigen::MatrixXd Mn = N.transpose() * mass_matrix * N;
  const Eigen::MatrixXd Kn = N.transpose() * K * N;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(Kn, Mn);
  MCID_THROW_UNLESS(eig.info() == Eigen::Success, InputError,
                    "integral loop gain: M is not positive definite on the free motions");
  const Eigen::Index last = eig.eigenvalues().size() - 1;
  out.gain = dt * eig.eigenvalues()[last];
  out.mode = N * eig.eigenvectors().col(last);
  Eigen::Index largest = 0;
  out.mode.cwiseAbs().maxCoeff(&largest);
  if (out.mode[largest] != 0.0) out.mode /= out.mode[largest];
  return out;
}

Eigen::MatrixXd integralGain(const Eigen::MatrixXd& mass_matrix,
                             const TorqueLawParams& params,
                             const Eigen::VectorXd& joint_rotor_inertia) {
  const Eigen::Index nv = mass_matrix.rows();
  MCID_THROW_UNLESS(joint_rotor_inertia.size() <= nv, InputError,
                    "integral gain: ", joint_rotor_inertia.size(), " rotor inertias for nv = ", nv);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv, nv);
  if (params.gain == TorqueLawParams::Gain::kDiagonalMass)
    K.diagonal() = params.lambda * mass_matrix.diagonal();
  else
    K = params.lambda * mass_matrix;
  K.diagonal().tail(joint_rotor_inertia.size()) += params.lambda * joint_rotor_inertia;
  return K;
}

}  // namespace mcid
