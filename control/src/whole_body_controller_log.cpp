// The whole-body controller's logged signals: registered once, written every tick without
// allocating. Run metrics are not the controller's: the harness derives them from these signals
// (bullet_sim/run_evaluator.hpp).
#include <algorithm>
#include <cmath>

#include "whole_body_controller_impl.hpp"

#include "mcid/control/log_registry.hpp"

namespace mcid {

void WholeBodyController::Impl::logTaskResiduals(bool solved) {
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Task& t = *tasks[i];
    double& out = log_task_residual[static_cast<Eigen::Index>(i)];
    out = 0.0;
    if (!solved || !t.active()) {
      tasks[i]->recordResidual(nullptr);
      continue;
    }
    const TaskBlock& b = t.block();
    auto r = task_residual_scratch.head(b.A.rows());
    if (t.space() == TaskSpace::kAcceleration)
      r.noalias() = b.A * formulation->acceleration();
    else
      r.noalias() = b.A * formulation->generators();
    r -= b.b;
    double sum = 0.0;
    for (Eigen::Index k = 0; k < r.size(); ++k)
      if (b.weights[k] > 0.0) sum += r[k] * r[k];
    out = std::sqrt(sum);
    tasks[i]->recordResidual(&task_residual_scratch);
  }
}

void WholeBodyController::Impl::logSignals() {
  const MotionReference& ref = follower.reference();
  const ContactPlan& plan = follower.plan();
  log_plan_time = ref.plan_time;
  log_plan_time_left = std::max(0.0, plan.duration() - ref.plan_time);
  log_phase = ref.phase;
  log_phase_time_left =
      plan.phaseStart(ref.phase) + plan.phases[ref.phase].duration - ref.plan_time;
  log_clock_rate = ref.rate;
  com_desired = ref.centroidal.com;
  // Ratios: desired (plan), reference (QP wrenches), measured (F/T), per axis.
  Eigen::Vector3d sum_ref = Eigen::Vector3d::Zero(), sum_meas = Eigen::Vector3d::Zero();
  for (int c = 0; c < contacts.size(); ++c) {
    const ContactState& s = contacts.state(c);
    if (!s.enabled) continue;
    sum_ref += s.wrench_reference.head<3>();
    sum_meas += s.wrench_measured.head<3>();
  }
  force_qp = sum_ref;
  force_meas = sum_meas;
  if (status.safety == SafetyReason::kNone) {
    com_acc_qp.noalias() = data->J_com * formulation->acceleration();
    com_acc_qp += data->Jdot_com_v;
  } else {
    com_acc_qp.setZero();
  }
  auto ratio = [](double f, double total) { return std::abs(total) > 1e-6 ? f / total : 0.0; };
  for (int c = 0; c < contacts.size(); ++c) {
    const ContactState& s = contacts.state(c);
    for (int k = 0; k < 3; ++k) {
      log_ratios(k, c) = s.ratio[k];
      log_ratios(3 + k, c) = s.enabled ? ratio(s.wrench_reference[k], sum_ref[k]) : 0.0;
      log_ratios(6 + k, c) = s.enabled ? ratio(s.wrench_measured[k], sum_meas[k]) : 0.0;
    }
    log_contact(0, c) = s.enabled ? 1.0 : 0.0;
    log_contact(1, c) = s.activation;
    log_wrench_ref.col(c) = s.wrench_reference;
    log_wrench_meas.col(c) = s.wrench_measured;
  }
  for (std::size_t e = 0; e < effectors.size(); ++e) {
    const auto slot = static_cast<std::size_t>(effectors[e].slot.slot);
    log_effector_des.col(static_cast<Eigen::Index>(e)) = references.frames[slot].pose.translation;
    log_effector_est.col(static_cast<Eigen::Index>(e)) = data->frames[slot].pose.translation;
  }
  zmpOfWrench(contacts.totalReferenceWrench(),
              0.5 * (ref.centroidal.virtual_height.x() + ref.centroidal.virtual_height.y()), 1.0,
              zmp_qp);
  const Eigen::VectorXd& uc = torque_law.integralTerm();
  log_integral_base_norm = uc.head<6>().norm();
  log_integral_joint_norm = uc.tail(uc.size() - 6).norm();
  log_antiwindup = torque_law.antiWindupFactor();
  const Eigen::VectorXd& sv = torque_law.velocityError();
  log_velocity_error_norm = sv.tail(sv.size() - 6).norm();
}

void WholeBodyController::registerLogSignals(LogRegistry& r) {
  Impl& s = *impl_;
  const std::vector<std::string> xy{"x", "y"}, xyz{"x", "y", "z"};
  const std::vector<std::string> wrench{"fx", "fy", "fz", "nx", "ny", "nz"};
  r.addScalar("plan_time", &s.log_plan_time);
  r.addScalar("plan_time_left", &s.log_plan_time_left);
  r.addScalar("plan_phase", &s.log_phase);
  r.addScalar("plan_phase_time_left", &s.log_phase_time_left);
  r.addScalar("plan_clock_rate", &s.log_clock_rate);
  r.addVector("zmp_des", s.follower.reference().centroidal.zmp.data(), 2, xy);
  r.addVector("zmp_ref", s.dcm.zmpReference().data(), 2, xy);
  r.addVector("zmp_qp", s.zmp_qp.data(), 2, xy);
  r.addVector("zmp_est", s.zmp_measured.data(), 2, xy);
  r.addVector("com_des", s.com_desired.data(), 3, xyz);
  r.addVector("com_est", s.data->com_position.data(), 3, xyz);
  r.addVector("com_acc_qp", s.com_acc_qp.data(), 3, xyz);
  r.addVector("force_qp", s.force_qp.data(), 3, xyz);
  r.addVector("force_meas", s.force_meas.data(), 3, xyz);
  r.addVector("dcm_des", s.dcm.dcmDesired().data(), 2, xy);
  r.addVector("dcm_est", s.dcm.dcm().data(), 2, xy);
  // The plan sampled at plan time, which the re-planned reference (issue 10.5) steers back to.
  r.addVector("dcm_plan", s.follower.reference().plan_centroidal.dcm.data(), 2, xy);
  r.addVector("zmp_plan", s.follower.reference().plan_centroidal.zmp.data(), 2, xy);
  r.addVector("base_est", s.estimator.configuration().data(), 7,
              {"x", "y", "z", "qx", "qy", "qz", "qw"});
  for (int c = 0; c < s.contacts.size(); ++c) {
    const std::string n = s.contacts.description(c).name;
    r.addScalar(n + "_enabled", &s.log_contact(0, c));
    r.addScalar(n + "_activation", &s.log_contact(1, c));
    r.addVector(n + "_ratio_des", &s.log_ratios(0, c), 3, xyz);
    r.addVector(n + "_ratio_ref", &s.log_ratios(3, c), 3, xyz);
    r.addVector(n + "_ratio_meas", &s.log_ratios(6, c), 3, xyz);
    r.addVector(n + "_wrench_ref", &s.log_wrench_ref(0, c), 6, wrench);
    r.addVector(n + "_wrench_meas", &s.log_wrench_meas(0, c), 6, wrench);
  }
  for (std::size_t e = 0; e < s.effectors.size(); ++e) {
    const auto col = static_cast<Eigen::Index>(e);
    r.addVector(s.effectors[e].slot.name + "_pos_des", &s.log_effector_des(0, col), 3, xyz);
    r.addVector(s.effectors[e].slot.name + "_pos_est", &s.log_effector_est(0, col), 3, xyz);
  }
  for (auto& t : s.tasks) t->registerLogSignals(r);
  for (std::size_t i = 0; i < s.tasks.size(); ++i)
    r.addScalar("residual_" + s.tasks[i]->name(),
                &s.log_task_residual[static_cast<Eigen::Index>(i)]);
  if (s.task_shares) {
    const auto width = static_cast<int>(s.task_shares->labels().size());
    for (std::size_t k = 0; k < s.task_shares->joints().size(); ++k)
      r.addVector("share_" + s.task_shares->joints()[k],
                  s.task_shares->values().data() + static_cast<Eigen::Index>(k) * width, width,
                  s.task_shares->labels());
  }
  r.addScalar("integral_base_norm", &s.log_integral_base_norm);
  r.addScalar("integral_joint_norm", &s.log_integral_joint_norm);
  r.addVector("integral_term", s.torque_law.integralTerm());
  r.addScalar("antiwindup_factor", &s.log_antiwindup);
  r.addScalar("velocity_error_norm", &s.log_velocity_error_norm);  // |s| of the joints (eq. 23)
  r.addScalar("qp_status", &s.log_qp_status);
  r.addScalar("qp_backend", &s.log_qp_backend);
  r.addScalar("qp_fallback", &s.log_qp_fallback);
  r.addScalar("qp_iterations", &s.log_qp_iterations);
  r.addScalar("qp_solve_us", &s.log_qp_us);
  r.addScalar("tick_us", &s.log_tick_us);
  r.addScalar("deadline_miss", &s.log_deadline_miss);
  r.addScalar("safety_reason", &s.log_safety);
  r.addScalar("measurement_fault", &s.log_fault);
}

}  // namespace mcid
