#include "mcid/control/whole_body_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "whole_body_controller_impl.hpp"
#include <Eigen/Geometry>

#include "mcid/control/admittance_task.hpp"
#include "mcid/control/frame_task.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/all_terms.hpp"
#include "mcid/planning/centroidal_reference.hpp"
#include "mcid/planning/contact_plan.hpp"

namespace mcid {

double qpTimeLimitUs(const ControllerParams& p) {
  if (p.qp.settings.time_limit_us > 0.0) return p.qp.settings.time_limit_us;
  return std::max(0.0, p.qp_time_limit_fraction) * p.control_period * 1e6;
}

namespace {

using Clock = std::chrono::steady_clock;
double microseconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

bool isHand(const RobotConfig& robot, const std::string& surface_name) {
  const int s = robot.surfaceIndex(surface_name);
  return s >= 0 && robot.surfaces[s].kind == ContactSurfaceConfig::Kind::kHand;
}

std::vector<ContactDescription> describeContacts(const Model& model,
                                                 const RobotConfig& robot,
                                                 const ContactPlan& plan,
                                                 const ContactTransitionParams& transitions) {
  std::vector<ContactDescription> out;
  for (const PlanContact& pc : plan.contacts) {
    const int s = robot.surfaceIndex(pc.name);
    MCID_THROW_UNLESS(s >= 0, InputError, "controller: plan '", plan.name, "' uses contact '",
                      pc.name, "', which is not a surface of robot '", robot.name, "'");
    ContactDescription d;
    d.name = pc.name;
    d.frame = model.frameIndex(robot.surfaces[s].frame);
    d.vertices = pc.vertices;
    d.friction = pc.friction;
    d.touchdown_force_threshold = isHand(robot, pc.name) ? transitions.hand_contact_force_threshold
                                                         : transitions.contact_force_threshold;
    for (std::size_t f = 0; f < robot.force_sensors.size(); ++f) {
      if (robot.force_sensors[f].surface != pc.name) continue;
      d.force_sensor = static_cast<int>(f);
      d.sensor_frame = model.frameIndex(robot.force_sensors[f].frame);
    }
    out.push_back(std::move(d));
  }
  return out;
}

/// The controller's parameters with the QP chain's time budget resolved (qpTimeLimitUs).
ControllerParams withQpBudget(ControllerParams p) {
  MCID_THROW_UNLESS(std::isfinite(p.control_period) && p.control_period > 0.0, InputError,
                    "controller: control_period must be > 0 s, got ", p.control_period);
  p.qp.settings.time_limit_us = qpTimeLimitUs(p);
  return p;
}

}  // namespace

WholeBodyController::Impl::Impl(const Model& m,
                                const RobotConfig& r,
                                ContactPlan plan,
                                CentroidalReference centroidal,
                                const ControllerParams& p)
    : model(m),
      robot(r),
      params(withQpBudget(p)),
      contacts(m, describeContacts(m, r, plan, p.transitions)),
      follower(std::move(plan),
               std::move(centroidal),
               contacts,
               p.transitions.ramp_time,
               PlanClockSettings{p.transitions.max_phase_shift, p.transitions.catch_up_time,
                                 p.transitions.descent_speed},
               p.transitions.centroidal_replan),
      estimator(m, m.frameIndex(r.imu.frame), p.estimator),
      joint_limits(m, p.joint_limits),
      self_collision(m, p.self_collision, r.urdf_path, r.meshes),
      torque_law(p.torque_law, m.nv(), BaseKind::kFloating, jointRotorInertia(m, p.torque_law)),
      anti_windup(p.anti_windup, m.nv()),
      dcm(p.dcm),
      check(p.measurement_check,
            m.lowerPositionLimits(),
            m.upperPositionLimits(),
            m.velocityLimits(),
            static_cast<int>(r.force_sensors.size())),
      safe(p.safe_command, m.effortLimits()) {
  const int nj = m.jointCount();
  tau_hi = p.torque_limit_fraction * m.effortLimits();
  tau_lo = -tau_hi;
  acc_lo = acc_hi = Eigen::VectorXd::Zero(nj);
  qp_time_limit_us = params.qp.settings.time_limit_us;
  measured_zmp_min_force =
      p.transitions.measured_zmp_min_weight_fraction * m.totalMass() * m.gravity().norm();
  for (int c = 0; c < contacts.size(); ++c)
    contact_is_hand.push_back(isHand(r, contacts.description(c).name));
  trackFrames();
  references = TaskReferences(nj, static_cast<int>(data->frames.size()));
  for (const auto& [joint, angle] : r.default_posture)
    references.joint_position[m.jointIndex(joint)] = angle;
  std::vector<EffectorSlot> slots;
  for (const auto& e : effectors) slots.push_back(e.slot);
  tasks = makeControllerTasks(m, contacts, contact_is_hand, slots, params);
  std::vector<const Task*> task_views;
  for (const auto& t : tasks) task_views.push_back(t.get());
  formulation = std::make_unique<QpFormulation>(m, contacts, std::move(task_views),
                                                self_collision.rows(), params.qp, contactTasks());
  if (!p.task_share_joints.empty()) {
    std::vector<std::string> names;
    for (const auto& t : tasks) {
      names.push_back(t->name());
      share_blocks.push_back(&t->block());
      share_spaces.push_back(t->space());
    }
    task_shares = std::make_unique<TaskShares>(m, p.task_share_joints, std::move(names));
  }
  estimator_contacts.resize(static_cast<std::size_t>(contacts.size()));
  touchdown_anchor.assign(static_cast<std::size_t>(contacts.size()), Eigen::Vector3d::Zero());
  touchdown_anchored.assign(static_cast<std::size_t>(contacts.size()), 0);
  for (int c = 0; c < contacts.size(); ++c)
    estimator_contacts[c].frame = contacts.description(c).frame;
  log_ratios = Eigen::MatrixXd::Zero(9, contacts.size());
  log_contact = Eigen::MatrixXd::Zero(2, contacts.size());
  log_wrench_ref = log_wrench_meas = Eigen::MatrixXd::Zero(6, contacts.size());
  log_effector_des = log_effector_est =
      Eigen::MatrixXd::Zero(3, static_cast<Eigen::Index>(effectors.size()));
  log_task_residual = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tasks.size()));
  int max_rows = 0;
  for (const auto& t : tasks) max_rows = std::max(max_rows, t->rows());
  task_residual_scratch = Eigen::VectorXd::Zero(max_rows);
}

std::vector<ContactLevelTask> WholeBodyController::Impl::contactTasks() const {
  // The first level of the prioritised solve (issue 11.3): each contact's admittance task, and
  // the pose task of the surface it is on.
  std::vector<ContactLevelTask> out;
  for (const auto& t : tasks) {
    if (const auto* a = dynamic_cast<const AdmittanceTask*>(t.get()); a != nullptr)
      out.push_back({a, a->contact()});
    if (const auto* f = dynamic_cast<const FrameTask*>(t.get()); f != nullptr)
      for (const EndEffector& e : effectors)
        if (e.slot.slot == f->slot() && e.contact >= 0) out.push_back({f, e.contact});
  }
  return out;
}

void WholeBodyController::Impl::trackFrames() {
  // data.frames: [base, chest, end effectors..., contact surfaces..., self-collision bodies...];
  // the base and chest slots are kBaseSlot and kChestSlot.
  MCID_THROW_UNLESS(!params.chest_frame.empty(), InputError,
                    "controller params: tasks.chest.frame is not set (name the robot's torso link "
                    "in the preset)");
  std::vector<FrameIndex> frames{model.frameIndex(model.body(0).name),
                                 model.frameIndex(params.chest_frame, "tasks.chest.frame")};
  for (std::size_t s = 0; s < robot.surfaces.size(); ++s) {
    EndEffector e;
    e.slot.name = robot.surfaces[s].name;
    e.slot.hand = isHand(robot, e.slot.name);
    for (int c = 0; c < contacts.size(); ++c)
      if (contacts.description(c).name == e.slot.name) e.contact = c;
    e.slot.slot = static_cast<int>(frames.size());
    frames.push_back(model.frameIndex(robot.surfaces[s].frame));
    effectors.push_back(std::move(e));
  }
  contact_first_slot = static_cast<int>(frames.size());
  for (FrameIndex f : contacts.trackedFrames()) frames.push_back(f);
  contacts.setFrameSlots(contact_first_slot);
  collision_first_slot = static_cast<int>(frames.size());
  for (FrameIndex f : self_collision.trackedFrames(model)) frames.push_back(f);
  self_collision.setFrameSlots(collision_first_slot);
  data = std::make_unique<Data>(model, frames);
}

void WholeBodyController::Impl::applyContactReferences() {
  const MotionReference& ref = follower.reference();
  for (int c = 0; c < contacts.size(); ++c) {
    const ContactReference& cr = ref.contacts[c];
    ContactState& s = contacts.state(c);
    s.enabled = cr.enabled;
    s.activation = cr.activation;
    s.ratio = cr.ratio;
    s.local_cop = cr.local_cop;
    estimator_contacts[c].ratio = cr.ratio;
    estimator_contacts[c].desired_position = cr.target.pose.translation;
    estimator_contacts[c].desired_rotation = cr.target.pose.rotation;
    if (params.estimator.anchor == ContactAnchor::kTouchdown && estimator_started)
      anchorAtTouchdown(c, cr, s);
  }
}

void WholeBodyController::Impl::anchorAtTouchdown(int c,
                                                  const ContactReference& cr,
                                                  const ContactState& s) {
  // Eq. 13 with the contact's horizontal position taken where the estimate saw it touch down
  // (the F/T sensor above threshold, last tick's kinematics) instead of the plan's: a foot that
  // lands 2-5 cm off its plan after an arm hit then does not move the base estimate by as much.
  const auto k = static_cast<std::size_t>(c);
  const bool weighted = cr.ratio.maxCoeff() > params.estimator.min_ratio;
  if (!weighted) {
    touchdown_anchored[k] = 0;
    return;
  }
  if (!touchdown_anchored[k] && s.force_sensor_in_contact) {
    touchdown_anchor[k] = cr.target.pose.translation;
    touchdown_anchor[k].head<2>() = s.surface_pose.translation.head<2>();
    touchdown_anchored[k] = 1;
  }
  if (touchdown_anchored[k]) estimator_contacts[c].desired_position = touchdown_anchor[k];
}

void WholeBodyController::Impl::holdSupportAtTouchdown(EndEffector& e,
                                                       const ContactLinkParams& link,
                                                       const ContactReference& cr) {
  // Issue 11.3: a support contact's pose task pulls the link towards the plan's placement; one
  // that landed off it (or slid) is held by friction, and the PD's unrealisable acceleration
  // becomes an internal force the QP did not plan. support_target: touchdown holds the pose the
  // estimate saw when the F/T sensor registered the contact, until the plan releases it.
  if (link.support_target != ContactAnchor::kTouchdown || !cr.enabled || cr.swinging) {
    e.support_held = false;
    return;
  }
  if (!e.support_held && contacts.state(e.contact).force_sensor_in_contact) {
    e.support_pose = data->frames[static_cast<std::size_t>(e.slot.slot)].pose;
    e.support_held = true;
  }
}

void WholeBodyController::Impl::estimate(const RobotMeasurements& meas, double dt, bool reset) {
  applyContactReferences();
  const double yaw = follower.reference().base_yaw;
  if (reset) {
    estimator.reset(meas, estimator_contacts, yaw);
  } else {
    estimator.update(meas, estimator_contacts, yaw, dt);
    estimator_started = true;
  }
}

void WholeBodyController::Impl::updateModel(const RobotMeasurements& meas) {
  computeAllTerms(model, *data, estimator.configuration(), estimator.velocity());
  contacts.updateKinematics(model, *data);
  contacts.updateMeasuredWrenches(model, *data, meas);
}

void WholeBodyController::Impl::updateReferences(double dt) {
  const MotionReference& ref = follower.reference();
  const CentroidalState& cs = ref.centroidal;
  const Eigen::VectorXd& q = estimator.configuration();

  // Base: height following the CoM height plan, upright (or the start lean), desired yaw
  // (mask 001111). Chest: orientation only.
  const Eigen::Matrix3d R_yaw =
      Eigen::AngleAxisd(ref.base_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  FrameTarget& base = references.frames[kBaseSlot];
  base = FrameTarget{};
  base.pose.translation = q.head<3>();
  base.pose.translation.z() = base_height0 + (cs.com.z() - com_height0);
  base.pose.rotation = R_yaw * base_lean;
  base.velocity[2] = cs.com_velocity.z();
  base.acceleration[2] = cs.com_acceleration.z();
  FrameTarget& chest = references.frames[kChestSlot];
  chest = FrameTarget{};
  chest.pose.rotation = R_yaw * chest_lean;

  // End effectors: plan contacts follow their placement or swing; other hands hold their pose
  // relative to the base (compliant, low gains).
  const Transform X_WB{R_yaw, q.head<3>()};
  for (auto& e : effectors) {
    FrameTarget& t = references.frames[static_cast<std::size_t>(e.slot.slot)];
    const ContactLinkParams& link = e.slot.hand ? params.hands : params.feet;
    // The contact weight while in support, ramped with the contact's activation (no weight step
    // at touchdown or release); pose.weight otherwise.
    const double built = link.poseTaskWeight();
    const double swing = built > 0.0 ? link.pose.weight / built : 1.0;
    double support = 0.0;
    if (e.contact >= 0) {
      const ContactReference& cr = ref.contacts[e.contact];
      t = cr.target;
      if (cr.enabled && !cr.swinging) support = cr.activation;
      holdSupportAtTouchdown(e, link, cr);
      if (e.support_held) t.pose = e.support_pose;
    } else {
      t = FrameTarget{};
      t.pose = X_WB * e.hold_in_base;
    }
    t.activity = swing + (1.0 - swing) * support;
  }

  // Balance: DCM feedback on the desired ZMP gives the reference ZMP of the CoM and ZMP tasks.
  const Vector6d total = contacts.totalMeasuredWrench();
  const double zmp_height = 0.5 * (cs.virtual_height.x() + cs.virtual_height.y());
  zmpOfWrench(total, zmp_height, measured_zmp_min_force, zmp_measured);
  DcmBalanceInput in;
  in.com_desired = cs.com.head<2>();
  in.com_velocity_desired = cs.com_velocity.head<2>();
  in.zmp_desired = cs.zmp;
  in.com = data->com_position.head<2>();
  in.com_velocity = data->com_velocity.head<2>();
  in.zmp_measured = zmp_measured;
  in.omega = cs.omega;
  dcm.update(in, dt);
  CentroidalTaskReference& c = references.centroidal;
  c.omega = cs.omega;
  c.zmp = dcm.zmpReference();
  c.zmp_height = zmp_height;
  c.com = cs.com;
  c.com_velocity = cs.com_velocity;
  c.com_acceleration = cs.com_acceleration;
}

void WholeBodyController::Impl::updateTasks(double dt) {
  updateReferences(dt);
  const TaskContext context{
      model, *data, estimator.configuration(), estimator.velocity(), contacts, references, dt};
  for (auto& t : tasks) t->update(context);
}

TickStatus& WholeBodyController::Impl::sendSafe(SafetyReason reason,
                                                const RobotMeasurements& m,
                                                double dt,
                                                Eigen::Ref<Eigen::VectorXd> tau) {
  status.safety = reason;
  safe.compute(m.joint_velocity, dt, tau);
  log_safety = static_cast<double>(reason);
  log_fault = static_cast<double>(status.fault);
  return status;
}

WholeBodyController::WholeBodyController(const Model& model,
                                         const RobotConfig& robot,
                                         ContactPlan plan,
                                         CentroidalReference centroidal,
                                         const ControllerParams& params)
    : impl_(std::make_unique<Impl>(model, robot, std::move(plan), std::move(centroidal), params)) {}

WholeBodyController::~WholeBodyController() = default;

void WholeBodyController::start(const RobotMeasurements& m) {
  Impl& s = *impl_;
  const MeasurementFault fault = s.check.check(m);
  MCID_THROW_UNLESS(fault == MeasurementFault::kNone, InputError,
                    "controller start: first measurements rejected (", toString(fault), ", index ",
                    s.check.culprit(), ")");
  s.check.reset();  // the first update may carry the same time stamp
  s.follower.reset(0.0);
  s.estimate(m, 0.0, true);
  s.updateModel(m);
  s.base_height0 = s.estimator.configuration().z();
  CentroidalState c0;
  s.follower.centroidal().sample(0.0, c0);
  s.com_height0 = c0.com.z();
  // Hands outside the plan hold their initial pose in the (yaw-aligned) base frame.
  const Eigen::Matrix3d R_yaw =
      Eigen::AngleAxisd(s.follower.reference().base_yaw, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  const Transform X_WB{R_yaw, s.estimator.configuration().head<3>()};
  for (auto& e : s.effectors) {
    e.hold_in_base = X_WB.inverse() * s.data->frames[e.slot.slot].pose;
    e.support_held = false;
  }
  // Contacts the plan adds later (hands reaching for plates) start from where they are.
  std::vector<Transform> start_poses(static_cast<std::size_t>(s.contacts.size()));
  for (const auto& e : s.effectors)
    if (e.contact >= 0)
      start_poses[static_cast<std::size_t>(e.contact)] = s.data->frames[e.slot.slot].pose;
  s.follower.planApproaches(start_poses);
  if (s.params.base_lean_from_start)
    s.base_lean = R_yaw.transpose() * s.data->frames[kBaseSlot].pose.rotation;
  if (s.params.chest_lean_from_start)
    s.chest_lean = R_yaw.transpose() * s.data->frames[kChestSlot].pose.rotation;
  if (s.params.posture_from_start) s.references.joint_position = m.joint_position;
  s.torque_law.reset(s.estimator.velocity());
  s.dcm.reset();
  for (auto& t : s.tasks) t->reset();
  s.formulation->resetWarmStart();
  s.last_time = m.time;
  s.started = true;
}

TickStatus WholeBodyController::update(const RobotMeasurements& m,
                                       ControllerOutput& output) noexcept {
  Impl& s = *impl_;
  const auto t0 = Clock::now();
  s.status = TickStatus{};
  if (output.joint_torques.size() != s.model.jointCount()) {
    s.status.safety = SafetyReason::kOutputWrongSize;  // nothing can be written
    s.log_safety = static_cast<double>(s.status.safety);
    return s.status;
  }
  Eigen::Ref<Eigen::VectorXd> tau(output.joint_torques);
  const double dt = s.started && std::isfinite(m.time)
                        ? std::clamp(m.time - s.last_time, 1e-5, 0.05)
                        : s.params.control_period;
  if (!s.started) return s.sendSafe(SafetyReason::kNotStarted, m, dt, tau);
  s.status.fault = s.check.check(m);
  s.status.fault_index = s.check.culprit();
  if (s.status.fault != MeasurementFault::kNone)
    return s.sendSafe(SafetyReason::kMeasurementRejected, m, dt, tau);
  s.last_time = m.time;
  s.follower.update(dt, s.contacts);
  s.estimate(m, dt, false);
  const auto t1 = Clock::now();
  s.updateModel(m);
  const auto t2 = Clock::now();
  const Data& d = *s.data;
  s.anti_windup.updateLimits(d.mass, d.com_inertia, s.tau_hi);
  s.torque_law.computeIntegralTerm(d.M, d.C, s.estimator.velocity(), s.anti_windup);
  s.updateTasks(dt);
  const int nj = s.model.jointCount();
  s.joint_limits.compute(s.estimator.configuration().tail(nj), s.estimator.velocity().tail(nj),
                         s.acc_lo, s.acc_hi);
  if (s.self_collision.rows() > 0)
    s.self_collision.compute(d, s.formulation->selfCollisionMatrix(),
                             s.formulation->selfCollisionLower());
  s.formulation->writeTasks();
  s.formulation->writeDynamics(d, s.contacts, s.torque_law.integralTerm(), s.tau_lo, s.tau_hi);
  s.formulation->writeBounds(s.contacts, s.acc_lo, s.acc_hi);
  s.formulation->writeContactConsistency(s.contacts);
  const auto t3 = Clock::now();
  const QpResult& result = s.formulation->solve();
  const auto t4 = Clock::now();
  TickStatus& st = s.status;
  st.qp_attempted = true;
  st.qp_status = result.status;
  st.qp_backend = result.backend;
  st.qp_fallback = result.used_fallback;
  st.qp_solve_us = result.solve_us;
  s.log_qp_status = static_cast<double>(result.status);
  s.log_qp_iterations = result.iterations;
  s.log_qp_us = result.solve_us;
  s.log_qp_backend = static_cast<double>(result.backend);
  s.log_qp_fallback = result.used_fallback ? 1.0 : 0.0;
  s.log_fault = 0.0;
  if (!result.solved()) {
    // The defined safe command for every status but `solved`; the budget running out is its own
    // reason (and a deadline miss).
    s.sendSafe(result.status == QpStatus::kTimeLimit ? SafetyReason::kQpTimeLimit
                                                     : SafetyReason::kQpFailed,
               m, dt, tau);
  } else {
    s.contacts.updateReferenceWrenches(s.formulation->generators());
    if (s.task_shares) s.splitReferenceTorque(result);
    s.torque_law.computeTorques(d.M, d.h, s.formulation->contactGeneralizedForce(),
                                s.formulation->acceleration(), dt, tau);
    if (!s.safe.clampToLimits(tau)) {
      s.sendSafe(SafetyReason::kNonFiniteTorque, m, dt, tau);
    } else {
      st.safety = SafetyReason::kNone;
      s.safe.recordGood(tau);
      s.safe.leave();
    }
  }
  s.log_safety = static_cast<double>(st.safety);
  s.logTaskResiduals(result.solved());
  s.logSignals();
  const auto t5 = Clock::now();
  s.timing = {microseconds(t0, t1), microseconds(t1, t2), microseconds(t2, t3),
              microseconds(t3, t4), microseconds(t4, t5), microseconds(t0, t5)};
  st.tick_us = s.timing.total;
  st.deadline_miss =
      result.status == QpStatus::kTimeLimit || st.tick_us > 1e6 * s.params.control_period;
  s.log_tick_us = st.tick_us;
  s.log_deadline_miss = st.deadline_miss ? 1.0 : 0.0;
  return st;
}

void WholeBodyController::Impl::splitReferenceTorque(const QpResult& result) noexcept {
  // A diagnosis only (params.task_share_joints): it allocates; a failure leaves NaN shares.
  try {
    task_shares->compute(formulation->denseQp(), result, share_blocks, share_spaces, data->M,
                         formulation->contactMap(), data->h);
  } catch (const std::exception&) {
    task_shares->invalidate();
  }
}

const TickStatus& WholeBodyController::lastStatus() const { return impl_->status; }
const TaskShares* WholeBodyController::taskShares() const { return impl_->task_shares.get(); }
const QpResult& WholeBodyController::lastQpResult() const {
  const QpResult* r = impl_->formulation->lastResult();
  return r != nullptr ? *r : impl_->empty_result;
}
const TickTiming& WholeBodyController::lastTiming() const { return impl_->timing; }
int WholeBodyController::qpVariables() const { return impl_->formulation->numVariables(); }
bool WholeBodyController::qpContactRowsReleased() const {
  return impl_->formulation->contactRowsReleased();
}
const DenseQp& WholeBodyController::lastQp() const { return impl_->formulation->denseQp(); }
double WholeBodyController::planTime() const { return impl_->follower.reference().plan_time; }
bool WholeBodyController::planFinished() const { return impl_->follower.finished(); }
const Eigen::VectorXd& WholeBodyController::estimatedConfiguration() const {
  return impl_->estimator.configuration();
}
const Eigen::VectorXd& WholeBodyController::estimatedVelocity() const {
  return impl_->estimator.velocity();
}
const ControllerParams& WholeBodyController::params() const { return impl_->params; }

}  // namespace mcid
