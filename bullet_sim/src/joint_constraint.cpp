#include "joint_constraint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace mcid::detail {

namespace {

// A limit enters the row once the joint is this close to the bound (plus one step of motion).
constexpr double kLimitReach = 0.05;

int islandOf(const btMultiBody* body) {
  if (const auto* col = body->getBaseCollider()) return col->getIslandTag();
  for (int i = 0; i < body->getNumLinks(); ++i)
    if (const auto* col = body->getLink(i).m_collider) return col->getIslandTag();
  return -1;
}

}  // namespace

JointConstraint::JointConstraint(btMultiBody* body,
                                 int link,
                                 const JointFrictionParams* friction,
                                 double lower,
                                 double upper,
                                 JointRowSolver& solver,
                                 double armature)
    : btMultiBodyConstraint(body,
                            body,
                            link,
                            body->getLink(link).m_parent,
                            1,
                            false,
                            MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR),
      has_friction_(friction != nullptr),
      friction_(friction ? *friction : JointFrictionParams{}),
      lower_(lower),
      upper_(upper),
      solver_(solver),
      armature_(armature),
      level_(friction_.static_torque) {
  finalizeMultiDof();
}

void JointConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointConstraint::getIslandIdA() const { return islandOf(m_bodyA); }
int JointConstraint::getIslandIdB() const { return islandOf(m_bodyB); }

void JointConstraint::beginStep(const double* response) {
  if (has_friction_) level_ = stribeckLevel(friction_, m_bodyA->getJointVel(m_linkA));
  rotor_velocity_ = m_bodyA->getJointVel(m_linkA);
  response_ = response;
}

void JointConstraint::createConstraintRows(btMultiBodyConstraintArray&,
                                           btMultiBodyJacobianData& data,
                                           const btContactSolverInfo& info) {
  friction_impulse_ = 0.0;
  const double dt = info.m_timeStep;
  const double q = m_bodyA->getJointPos(m_linkA);
  const double w = m_bodyA->getJointVel(m_linkA);  // includes this step's applied forces
  const double reach = kLimitReach + std::abs(w) * dt;
  const bool near_lower = std::isfinite(lower_) && q - lower_ < reach;
  const bool near_upper = std::isfinite(upper_) && upper_ - q < reach;
  if (!has_friction_ && armature_ == 0.0 && !near_lower && !near_upper) return;

  JointRow row;
  row.owner = this;
  row.body = m_bodyA;
  row.dofs = m_bodyA->getNumDofs() + 6;
  row.column = 6 + m_bodyA->getLink(m_linkA).m_dofOffset;
  row.velocity_index = m_bodyA->getCompanionId();
  if (row.velocity_index < 0) {
    row.velocity_index = data.m_deltaVelocities.size();
    m_bodyA->setCompanionId(row.velocity_index);
    data.m_deltaVelocities.resize(row.velocity_index + row.dofs, 0.0);
  }
  if (response_ == nullptr) {  // one articulated-body pass for M⁻¹ e_k
    unit_.resize(row.dofs, 0.0);
    own_response_.resize(row.dofs, 0.0);
    std::fill(&unit_[0], &unit_[0] + row.dofs, 0.0);
    unit_[row.column] = 1.0;
    m_bodyA->calcAccelerationDeltasMultiDof(&unit_[0], &own_response_[0], data.scratch_r,
                                            data.scratch_v);
    row.response = &own_response_[0];
  } else {
    row.response = response_;
  }
  row.inv_mass = row.response[row.column];
  if (!(row.inv_mass > SIMD_EPSILON)) return;
  row.free_velocity = w;
  row.rotor = armature_;
  row.rotor_velocity = rotor_velocity_;
  if (has_friction_) {
    row.stick = level_ * dt;
    row.viscous = friction_.viscous * dt;
  }
  const double erp = info.m_erp;
  if (near_lower) {
    const double gap = q - lower_;
    row.min_velocity = gap >= 0.0 ? -gap / dt : -erp * gap / dt;
  }
  if (near_upper) {
    const double gap = upper_ - q;
    row.max_velocity = gap >= 0.0 ? gap / dt : erp * gap / dt;
  }
  if (row.min_velocity > row.max_velocity) row.min_velocity = row.max_velocity;  // both violated
  solver_.addJointRow(row);
}

void JointConstraint::finishStep(const JointRow& row) {
  // The friction part of the row's impulse: sliding, eq. 50 at the final velocity; sticking, up
  // to S; the rotor took -Ia (ω - ω_p) of it and the limits supply the rest.
  if (!has_friction_) return;
  const double rotor_impulse = -row.rotor * (row.velocity - row.rotor_velocity);
  friction_impulse_ = row.velocity != 0.0
                          ? -(std::copysign(row.stick, row.velocity) + row.viscous * row.velocity)
                          : std::clamp(row.impulse - rotor_impulse, -row.stick, row.stick);
}

}  // namespace mcid::detail
