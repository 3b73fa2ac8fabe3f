#pragma once
// What every task reads in its update (task.hpp): the model and its Data at the estimated state,
// the contact set of this tick, and the references the controller derived from the plan and the
// DCM balance for this tick. Tasks read only what they need and never write into it.

#include <vector>

#include <Eigen/Core>

#include "mcid/model/spatial.hpp"

namespace mcid {

class Model;
struct Data;
class ContactSet;

/// Desired motion of a frame, world frame.
struct FrameTarget {
  Transform pose;
  Vector6d velocity = Vector6d::Zero();      ///< [v; ω]
  Vector6d acceleration = Vector6d::Zero();  ///< [v̇; ω̇]
  /// 0..1: the pose task's activity this tick (its weight scale). A support contact's pose task
  /// may weigh more than the same link's swing (ContactLinkParams::contact_weight): the swing
  /// then runs at pose.weight / contact_weight.
  double activity = 1.0;
};

/// The centroidal references of a tick, wall-time derivatives (the plan clock's rate applied).
struct CentroidalTaskReference {
  Eigen::Vector2d omega = Eigen::Vector2d::Constant(3.0);  ///< ω of eq. 31 per axis
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  ///< reference ZMP p_ref of eq. 34 (DCM output)
  double zmp_height = 0.0;                        ///< plane of the ZMP (eq. 12's virtual heights)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< desired CoM
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
};

/// Every reference a task may read, written by the controller once per tick before the tasks.
struct TaskReferences {
  /// The posture target (model joint order).
  Eigen::VectorXd joint_position, joint_velocity, joint_acceleration;
  /// The desired motion of each frame Data tracks, indexed like data.frames.
  std::vector<FrameTarget> frames;
  CentroidalTaskReference centroidal;

  TaskReferences() = default;
  TaskReferences(int joint_count, int tracked_frames)
      : joint_position(Eigen::VectorXd::Zero(joint_count)),
        joint_velocity(Eigen::VectorXd::Zero(joint_count)),
        joint_acceleration(Eigen::VectorXd::Zero(joint_count)),
        frames(static_cast<std::size_t>(tracked_frames)) {}
};

struct TaskContext {
  const Model& model;
  const Data& data;            ///< computeAllTerms at (q, v), tracked frames included
  const Eigen::VectorXd& q;    ///< estimated configuration (nq)
  const Eigen::VectorXd& v;    ///< estimated velocity (nv)
  const ContactSet& contacts;  ///< kinematics, measured and reference wrenches of this tick
  const TaskReferences& references;
  double dt;  ///< s since the previous tick
};

}  // namespace mcid
