#pragma once
// The whole-body controller's state (internal to mcid::control): its contacts, tasks,
// constraints, estimator, torque law and safety, the per-tick references and the logged signals.
// The tick is in whole_body_controller.cpp, the signals in whole_body_controller_log.cpp, the
// list of tasks in controller_tasks.cpp.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mcid/control/anti_windup.hpp"
#include "mcid/control/contact_set.hpp"
#include "mcid/control/controller_params.hpp"
#include "mcid/control/controller_tasks.hpp"
#include "mcid/control/dcm_balance.hpp"
#include "mcid/control/floating_base_estimator.hpp"
#include "mcid/control/joint_limits.hpp"
#include "mcid/control/measurement_check.hpp"
#include "mcid/control/plan_follower.hpp"
#include "mcid/control/qp_formulation.hpp"
#include "mcid/control/safe_command.hpp"
#include "mcid/control/self_collision.hpp"
#include "mcid/control/task.hpp"
#include "mcid/control/task_shares.hpp"
#include "mcid/control/torque_law.hpp"
#include "mcid/control/whole_body_controller.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"

namespace mcid {

struct WholeBodyController::Impl {
  // End effectors: every surface of the robot (feet and hands), each with a pose task.
  struct EndEffector {
    EffectorSlot slot;
    int contact = -1;        ///< index in the contact set, -1 if the plan does not use it
    Transform hold_in_base;  ///< hands outside the plan keep their initial pose in the base frame
    /// With support_target = touchdown: the surface's estimated pose when its contact was
    /// registered, and whether it is held (from then to the contact's release).
    Transform support_pose;
    bool support_held = false;
  };

  const Model& model;
  RobotConfig robot;
  ControllerParams params;
  ContactSet contacts;
  std::vector<bool> contact_is_hand;  ///< per contact: a hand surface (else a foot)
  std::vector<EndEffector> effectors;
  int contact_first_slot = 0, collision_first_slot = 0;
  std::unique_ptr<Data> data;
  PlanFollower follower;
  FloatingBaseEstimator estimator;
  std::vector<EstimatorContact> estimator_contacts;
  /// Per contact, with estimator.anchor = touchdown: its estimated position when it touched down
  /// (horizontal; z stays the plan's), and whether it is held (from touchdown to release).
  std::vector<Eigen::Vector3d> touchdown_anchor;
  std::vector<char> touchdown_anchored;
  bool estimator_started = false;            ///< the contacts' poses exist (after the first tick)
  std::vector<std::unique_ptr<Task>> tasks;  ///< makeControllerTasks, in QP order
  TaskReferences references;                 ///< what the tasks read this tick
  JointLimits joint_limits;
  SelfCollision self_collision;
  std::unique_ptr<QpFormulation> formulation;
  std::unique_ptr<TaskShares> task_shares;  ///< only with params.task_share_joints
  std::vector<const TaskBlock*> share_blocks;
  std::vector<TaskSpace> share_spaces;
  /// Each contact's pose and admittance tasks (the prioritised solve's first level).
  std::vector<ContactLevelTask> contactTasks() const;
  TorqueLaw torque_law;
  AntiWindup anti_windup;
  DcmBalance dcm;
  MeasurementCheck check;
  SafeCommand safe;
  Eigen::VectorXd tau_lo, tau_hi, acc_lo, acc_hi;
  double qp_time_limit_us = 0.0;
  double measured_zmp_min_force = 0.0;  ///< N

  double last_time = 0.0, base_height0 = 0.0, com_height0 = 0.0;
  /// Base and chest orientation in the yaw-aligned frame: identity (upright) or the start lean.
  Eigen::Matrix3d base_lean = Eigen::Matrix3d::Identity(), chest_lean = Eigen::Matrix3d::Identity();
  bool started = false;
  TickStatus status;
  QpResult empty_result;
  TickTiming timing;

  // Logged signals (storage owned here, registered once).
  Eigen::Vector2d zmp_measured = Eigen::Vector2d::Zero(), zmp_qp = Eigen::Vector2d::Zero();
  Eigen::Vector3d com_desired = Eigen::Vector3d::Zero();
  /// The CoM acceleration the QP planned, J_G α̇ + J̇_G α (0 when its torques were not sent), and
  /// the planned and measured total contact force: Σf_ref − m(g + c̈_planned) is the integral
  /// term's base share, Σf_ref − Σf_meas what the plan did not realise (docs/control.md, "The
  /// QP's vertical force against the measured one").
  Eigen::Vector3d com_acc_qp = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_qp = Eigen::Vector3d::Zero(), force_meas = Eigen::Vector3d::Zero();
  double log_plan_time = 0, log_plan_time_left = 0, log_phase = 0, log_phase_time_left = 0,
         log_qp_status = 0, log_qp_iterations = 0, log_qp_us = 0, log_qp_backend = 0,
         log_qp_fallback = 0, log_safety = 0, log_fault = 0, log_antiwindup = 1,
         log_integral_joint_norm = 0, log_integral_base_norm = 0, log_velocity_error_norm = 0,
         log_clock_rate = 1, log_tick_us = 0, log_deadline_miss = 0;
  Eigen::MatrixXd log_ratios;   ///< 9 × contacts: desired, reference, measured σ (x, y, z each)
  Eigen::MatrixXd log_contact;  ///< 2 × contacts: enabled, activation
  Eigen::MatrixXd log_wrench_ref, log_wrench_meas;     ///< 6 × contacts, world at the anchor
  Eigen::MatrixXd log_effector_des, log_effector_est;  ///< 3 × end effectors: surface positions
  /// Per task, |A x − b| of the last solution over its active rows (0 if inactive or unsolved):
  /// how far the QP's reference is from what the task asked (the diagnosis of docs/control.md).
  Eigen::VectorXd log_task_residual;
  Eigen::VectorXd task_residual_scratch;  ///< rows of the largest task

  Impl(const Model& m,
       const RobotConfig& r,
       ContactPlan plan,
       CentroidalReference centroidal,
       const ControllerParams& p);
  void trackFrames();
  void estimate(const RobotMeasurements& meas, double dt, bool reset);
  void updateModel(const RobotMeasurements& meas);
  void applyContactReferences();
  void anchorAtTouchdown(int c, const ContactReference& cr, const ContactState& s);
  void holdSupportAtTouchdown(EndEffector& e,
                              const ContactLinkParams& link,
                              const ContactReference& cr);
  void updateReferences(double dt);
  void updateTasks(double dt);
  /// The safe command for this tick, with the reason; returns the status.
  TickStatus& sendSafe(SafetyReason reason,
                       const RobotMeasurements& m,
                       double dt,
                       Eigen::Ref<Eigen::VectorXd> tau);
  void logSignals();
  void logTaskResiduals(bool solved);
  /// params.task_share_joints: the solved QP's reference torque split into task shares.
  void splitReferenceTorque(const QpResult& result) noexcept;
};

}  // namespace mcid
