#include "mcid/planning/joint_torque_limits.hpp"

#include <cmath>

#include "mcid/core/errors.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/spatial.hpp"

namespace mcid {

Eigen::MatrixXd contactTorqueMap(const Model& model,
                                 const Data& data,
                                 const std::vector<FrameIndex>& contact_frames,
                                 const std::vector<ContactSurface>& contacts) {
  MCID_CHECK_SIZE("contactTorqueMap: contact_frames", contact_frames.size(), contacts.size());
  MCID_THROW_UNLESS(model.hasFloatingBase(), InputError,
                    "contactTorqueMap: expected a floating-base model");
  const int n_joints = model.jointCount();
  const int L = static_cast<int>(contacts.size());
  // Generalised force of a wrench F = [f; n_p] about p on a frame with origin o:
  // J_oᵀ [f; n_p + (p − o) × f].
  Eigen::MatrixXd JtF = Eigen::MatrixXd::Zero(n_joints, 6 * L);
  Eigen::MatrixXd J(6, model.nv());
  for (int l = 0; l < L; ++l) {
    frameJacobian(model, data, contact_frames[l], J);
    const Eigen::Vector3d o = data.body_pose[model.frame(contact_frames[l]).body].apply(
        model.frame(contact_frames[l]).placement.translation);
    Eigen::Matrix<double, 6, 6> shift = Eigen::Matrix<double, 6, 6>::Identity();
    shift.block<3, 3>(3, 0) = skew(contacts[l].p_WS - o);
    JtF.block(0, 6 * l, n_joints, 6) = J.rightCols(n_joints).transpose() * shift;
  }
  return JtF;
}

WrenchLimits jointTorqueLimits(const Model& model,
                               const Data& data,
                               const std::vector<FrameIndex>& contact_frames,
                               const std::vector<ContactSurface>& contacts,
                               double effort_fraction) {
  MCID_THROW_UNLESS(effort_fraction > 0.0, InputError,
                    "jointTorqueLimits: effort_fraction must be > 0, got ", effort_fraction);
  const int n_joints = model.jointCount();
  const Eigen::MatrixXd JtF = contactTorqueMap(model, data, contact_frames, contacts);
  WrenchLimits w;
  int rows = 0;
  for (int j = 0; j < n_joints; ++j)
    if (std::isfinite(model.effortLimits()[j])) ++rows;
  w.A.resize(rows, JtF.cols());
  w.lower.resize(rows);
  w.upper.resize(rows);
  const Eigen::VectorXd g = data.g.tail(n_joints);
  for (int j = 0, r = 0; j < n_joints; ++j) {
    const double limit = effort_fraction * model.effortLimits()[j];
    if (!std::isfinite(limit)) continue;
    // −limit ≤ g_j − (Jᵀ F)_j ≤ limit.
    w.A.row(r) = -JtF.row(j);
    w.lower[r] = -limit - g[j];
    w.upper[r] = limit - g[j];
    ++r;
  }
  return w;
}

StaticStance stanceAtPosture(const Model& model,
                             Data& data,
                             const Eigen::VectorXd& q,
                             const std::vector<ContactSurfaceConfig>& surfaces,
                             const PostureStanceOptions& options) {
  forwardKinematics(model, data, q);
  computeGravity(model, data);
  StaticStance stance;
  stance.mass = model.totalMass();
  stance.gravity = -model.gravity().z();
  MCID_THROW_UNLESS(model.gravity().head<2>().isZero(1e-12) && stance.gravity > 0.0, InputError,
                    "stanceAtPosture: expected gravity along −z, got (",
                    model.gravity().transpose(), ")");
  std::vector<FrameIndex> frames;
  for (const ContactSurfaceConfig& s : surfaces) {
    const FrameIndex f = model.frameIndex(s.frame);
    const Frame& frame = model.frame(f);
    const Transform X_WF = data.body_pose[frame.body] * frame.placement;
    stance.contacts.push_back(
        ContactSurface{s.name, X_WF.translation, X_WF.rotation, s.vertices, s.friction});
    frames.push_back(f);
  }
  if (options.torque_limits)
    stance.wrench_limits =
        jointTorqueLimits(model, data, frames, stance.contacts, options.effort_fraction);
  return stance;
}

}  // namespace mcid
