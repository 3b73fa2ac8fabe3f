#pragma once
// The eq. 50 friction and the position limits of one 1-DoF joint, as one row of JointRowSolver
// (see joint_row_solver.hpp for the exact 1-D problem it solves each Gauss-Seidel visit):
// - friction: sticking while the impulse needed stays within level·dt, where level = tau_K +
//   (tau_S - tau_K) e^{-|w/w_S|} is taken at the velocity at the start of the step; sliding
//   with the Coulomb/Stribeck torque and the viscous torque both at the post-step velocity
//   (implicit: no chattering, no sign flips, stable for any link inertia);
// - limits: the joint never moves past a bound within a step; if already past, it comes back
//   at Baumgarte erp per step;
// - the drive's reflected rotor inertia (armature): a rotor geared rigidly to the joint, whose
//   momentum the row carries from the step's start (joint_row_solver.hpp).
// A btMultiBodyConstraint only so that Bullet calls it at the solver's setup, island by island.

#include "joint_row_solver.hpp"
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include "mcid/bullet_sim/joint_friction.hpp"

namespace mcid::detail {

class JointConstraint : public btMultiBodyConstraint {
 public:
  /// `link`: Bullet link of a revolute or prismatic joint. Friction off if `friction` is null;
  /// infinite bounds mean no limit; `armature` (kg·m², or kg) >= 0, 0: no rotor. `solver` must
  /// be the world's solver.
  JointConstraint(btMultiBody* body,
                  int link,
                  const JointFrictionParams* friction,
                  double lower,
                  double upper,
                  JointRowSolver& solver,
                  double armature = 0.0);

  /// Call before each step (before the step's torques are applied): latches the Stribeck level
  /// and the rotor's velocity at the current joint velocity.
  /// `response` (6 + dofs doubles, Bullet's velocity layout) is M⁻¹ e_k, the velocity change of
  /// the whole tree under a unit impulse on this joint; null: computed by Bullet (one
  /// articulated-body pass). It must stay valid until the step ends.
  void beginStep(const double* response = nullptr);
  /// Friction torque that acted on the joint during the last step of length dt (N·m); the rest
  /// of the row's impulse came from the limits.
  double frictionTorque(double dt) const { return friction_impulse_ / dt; }

  /// Called by the solver at the end of a step with the row's final impulse.
  void finishStep(const JointRow& row);

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows,
                            btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  bool has_friction_;
  JointFrictionParams friction_;
  double lower_, upper_;
  JointRowSolver& solver_;
  double armature_;
  double rotor_velocity_ = 0.0;  // the joint velocity at the step's start
  double level_;                 // Coulomb/Stribeck bound for the coming step, N·m
  const double* response_ = nullptr;
  btAlignedObjectArray<btScalar> own_response_, unit_;  // when the caller gives none
  double friction_impulse_ = 0.0;
};

}  // namespace mcid::detail
