#pragma once
// Every parameter of the whole-body controller, as plain structs with defaults (Table 2's
// bipedal column, section 5's torque-law and anti-windup values). config/controllers/*.yaml
// presets override them; mcid::config::loadControllerParams reads them. Only parameter headers
// are included here (no model, solver or planning header).

#include <string>

#include <Eigen/Core>

#include "mcid/control/anti_windup.hpp"
#include "mcid/control/constraint_params.hpp"
#include "mcid/control/dcm_balance.hpp"
#include "mcid/control/estimator_params.hpp"
#include "mcid/control/measurement_check.hpp"
#include "mcid/control/qp_formulation_params.hpp"
#include "mcid/control/safe_command.hpp"
#include "mcid/control/task_params.hpp"
#include "mcid/control/torque_law.hpp"
#include "mcid/planning/centroidal_replanner.hpp"

namespace mcid {

/// Tasks and parameters of one kind of contact link (feet or hands).
struct ContactLinkParams {
  FrameTaskParams pose;             ///< poseRF/poseLF, poseRH/poseLH
  AdmittanceTaskParams admittance;  ///< admiRF/…: null-space admittance
  LocalCopTaskParams local_cop;     ///< lcopRF/…
  /// Weight of the pose task while the link is a support contact (its target: zero
  /// acceleration at the placement); 0 or below pose.weight: pose.weight, as in the paper. Issue
  /// 11.3: a contact weighing 1e4 against the CoM task's 1e10 lets the QP buy CoM acceleration
  /// with contact accelerations the closed chain cannot realise.
  double contact_weight = 0.0;
  /// The pose task's target while the link is a support contact: the plan's placement
  /// (kPlanned, the paper's) or the link's estimated pose when its F/T sensor registered the
  /// contact (kTouchdown), held until the contact is released: a contact that landed off its
  /// plan is then not pulled towards it (issue 11.3; docs/control.md, "Section 5.2 in closed
  /// loop").
  ContactAnchor support_target = ContactAnchor::kPlanned;
  /// The weight the link's pose task is built with: max(pose.weight, contact_weight).
  double poseTaskWeight() const {
    return contact_weight > pose.weight ? contact_weight : pose.weight;
  }
};

struct ContactTransitionParams {
  double ramp_time = 0.05;              ///< s: activation ramp of a contact in and out
  double contact_force_threshold = 50;  ///< N of normal force for touchdown detection (feet)
  /// N of normal force for a hand's touchdown detection. A palm lands at σ = 0 (Table 3's
  /// quadruple support loads it from 0), so it rests on its plate with 10-30 N and never reaches
  /// the feet's 50 N: every palm landing would hold the plan clock to its timeout (issue 10.5).
  double hand_contact_force_threshold = 50;
  double max_phase_shift = 0.2;  ///< s: contact-detection adjustment of a phase (5.1)
  double catch_up_time = 0.1;    ///< s of wall time over which an early landing is caught up
  /// m/s: a late landing's target moves on into the surface while plan time holds (0: stays)
  double descent_speed = 0.0;
  /// The measured ZMP (DCM feedback) is updated only while the sensed vertical force exceeds this
  /// fraction of the robot's weight; below it (e.g. in the air) it keeps its last value.
  double measured_zmp_min_weight_fraction = 0.1;
  /// The centroidal reference re-planned for the clock's holds and catch-ups (issue 10.5;
  /// off: the plan sampled at plan time).
  CentroidalReplanSettings centroidal_replan;
};

struct ControllerParams {
  std::string preset = "bipedal";
  /// s: the period the controller is called at (the harness sets it from its control rate). The
  /// QP's default time budget is a fraction of it; a tick longer than it is a deadline miss.
  double control_period = 1e-3;
  PostureTaskParams posture;
  /// The posture task's target: the joint positions measured at start() (true) or the robot's
  /// default posture (false).
  bool posture_from_start = true;
  FrameTaskParams base{{500.0, 100.0}, 4000.0, (Vector6d() << 0, 0, 1, 1, 1, 1).finished()};
  FrameTaskParams chest{{100.0, 100.0}, 1000.0, (Vector6d() << 0, 0, 0, 1, 1, 1).finished()};
  /// The chest task's frame (the robot's torso link): robot-specific, set by the preset.
  std::string chest_frame;
  /// The base and chest orientation targets: upright with the plan's yaw (false), or leaning as
  /// at start() (roll and pitch as measured then, the plan's yaw), e.g. for a start with the
  /// hands already on plates in front.
  bool base_lean_from_start = false;
  bool chest_lean_from_start = false;
  ContactLinkParams feet;
  ContactLinkParams hands{{{40.0, 10.0}, 1000.0, Vector6d::Ones()},
                          {true, {5e-3, 1e-7}, {1e-2, 1e-6}, 2000.0, Vector6d::Ones(), 20.0},
                          {10.0}};
  ZmpComTaskParams com;
  ZmpTaskParams zmp;
  ForceDistributionTaskParams force_distribution;
  AngularMomentumTaskParams angular_momentum;
  TorqueLawParams torque_law;
  AntiWindupParams anti_windup;
  DcmBalanceParams dcm;
  FloatingBaseEstimatorParams estimator;
  JointLimitParams joint_limits;
  SelfCollisionParams self_collision;
  QpFormulationParams qp;
  /// The QP chain's time budget when qp.settings.time_limit_us is 0: this fraction of
  /// control_period (0: no budget).
  double qp_time_limit_fraction = 0.0;
  ContactTransitionParams transitions;
  MeasurementCheckParams measurement_check;
  SafeCommandParams safe_command;
  /// Fraction of the URDF effort limits the QP may command (eq. 21).
  double torque_limit_fraction = 1.0;
  /// Joints whose QP reference torque is split into one share per task every tick and logged as
  /// share_<joint>_<task> (diagnostics.task_shares; task_shares.hpp). Off (empty) by default: the
  /// split allocates and costs a dense LU per tick.
  std::vector<std::string> task_share_joints;
};

/// The QP chain's time budget, µs, that `params` give (0: none).
double qpTimeLimitUs(const ControllerParams& params);

}  // namespace mcid
