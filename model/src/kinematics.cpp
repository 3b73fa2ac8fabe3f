#include "mcid/model/kinematics.hpp"

#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {

void checkSizes(const Model& model, const Data& data, Eigen::Index nq) {
  MCID_CHECK_SIZE("q", nq, model.nq());
  MCID_CHECK_SIZE("data (built for another model): nv", data.nv, model.nv());
}

/// Positions: body poses and world-frame motion subspaces.
void positionPass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
    const Body& body = model.body(b);
    const Joint& joint = body.joint;
    Transform& X_WB = data.body_pose[b];
    switch (joint.type) {
      case JointType::kFixed:
        X_WB = Transform::identity();
        break;
      case JointType::kFree: {
        const Eigen::Vector3d p = q.segment<3>(joint.q_index);
        const Eigen::Quaterniond quat(q[joint.q_index + 6], q[joint.q_index + 3],
                                      q[joint.q_index + 4], q[joint.q_index + 5]);
        X_WB.rotation = quat.normalized().toRotationMatrix();
        X_WB.translation = p;
        // V = [v_B + p_B × ω; ω]: the base velocity moved to the world origin.
        auto S = data.S.middleCols<6>(joint.v_index);
        S.setIdentity();
        S.topRightCorner<3, 3>() = skew(p);
        break;
      }
      case JointType::kRevolute: {
        const Transform& X_WP = data.body_pose[body.parent];
        const Eigen::Matrix3d R_WJ = X_WP.rotation * joint.placement.rotation;
        X_WB.translation = X_WP.apply(joint.placement.translation);
        X_WB.rotation = R_WJ * Eigen::AngleAxisd(q[joint.q_index], joint.axis).toRotationMatrix();
        const Eigen::Vector3d axis = R_WJ * joint.axis;
        data.S.col(joint.v_index) << X_WB.translation.cross(axis), axis;
        break;
      }
      case JointType::kPrismatic: {
        const Transform& X_WP = data.body_pose[body.parent];
        X_WB.rotation = X_WP.rotation * joint.placement.rotation;
        const Eigen::Vector3d axis = X_WB.rotation * joint.axis;
        X_WB.translation = X_WP.apply(joint.placement.translation) + axis * q[joint.q_index];
        data.S.col(joint.v_index) << axis, Eigen::Vector3d::Zero();
        break;
      }
    }
    const SpatialInertia world = body.inertia.expressedIn(X_WB);
    data.body_com[b] = world.com;
    data.body_inertia[b] = world.matrix();
  }
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  checkSizes(model, data, q.size());
  positionPass(model, data, q);
  for (auto& V : data.body_velocity) V.setZero();
  for (auto& a : data.body_bias_acceleration) a.setZero();
  data.S_dot.setZero();
}

void forwardKinematics(const Model& model,
                       Data& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  checkSizes(model, data, q.size());
  MCID_CHECK_SIZE("v", v.size(), model.nv());
  positionPass(model, data, q);
  for (BodyIndex b = 0; b < model.bodyCount(); ++b) {
    const Body& body = model.body(b);
    const Joint& joint = body.joint;
    Vector6d& V = data.body_velocity[b];
    Vector6d& a = data.body_bias_acceleration[b];
    switch (joint.type) {
      case JointType::kFixed:
        V.setZero();
        a.setZero();
        break;
      case JointType::kFree: {
        const int i = joint.v_index;
        const Eigen::Vector3d v_B = v.segment<3>(i), w = v.segment<3>(i + 3);
        V << v_B + data.body_pose[b].translation.cross(w), w;
        // d/dt [p_B]× = [v_B]×: only the angular columns of S move.
        auto S_dot = data.S_dot.middleCols<6>(i);
        S_dot.setZero();
        S_dot.topRightCorner<3, 3>() = skew(v_B);
        a << v_B.cross(w), Eigen::Vector3d::Zero();
        break;
      }
      case JointType::kRevolute:
      case JointType::kPrismatic: {
        const int i = joint.v_index;
        const auto S = data.S.col(i);
        V = data.body_velocity[body.parent] + S * v[i];
        // A one-DoF subspace is fixed in the child body: dS/dt = V × S.
        data.S_dot.col(i) = crossMotion(Motion(V), Motion(S)).vector;
        a = data.body_bias_acceleration[body.parent] + data.S_dot.col(i) * v[i];
        break;
      }
    }
  }
}

}  // namespace mcid
