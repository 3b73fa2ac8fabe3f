#include "joint_row_solver.hpp"

#include <algorithm>
#include <cmath>

#include "joint_constraint.hpp"
#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace mcid::detail {

btScalar JointRowSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies,
                                                      int numBodies,
                                                      btPersistentManifold** manifolds,
                                                      int numManifolds,
                                                      btTypedConstraint** constraints,
                                                      int numConstraints,
                                                      const btContactSolverInfo& info,
                                                      btIDebugDraw* draw) {
  rows_.clear();  // keeps its capacity: no allocation after the first steps
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, draw);
}

btScalar JointRowSolver::solveSingleIteration(int iteration,
                                              btCollisionObject** bodies,
                                              int numBodies,
                                              btPersistentManifold** manifolds,
                                              int numManifolds,
                                              btTypedConstraint** constraints,
                                              int numConstraints,
                                              const btContactSolverInfo& info,
                                              btIDebugDraw* draw) {
  btScalar residual = 0;
  for (JointRow& r : rows_) {
    double* dv = &m_data.m_deltaVelocities[r.velocity_index];
    const double w0 = r.free_velocity + dv[r.column] - r.inv_mass * r.impulse;  // without this row
    const double b = w0 + r.inv_mass * r.rotor * r.rotor_velocity;              // = w0 when Ia = 0
    double w = 0.0;
    const double stick_range = r.inv_mass * r.stick;
    if (std::abs(b) > stick_range)
      w = (b - std::copysign(stick_range, b)) /
          (1.0 + r.inv_mass * r.viscous + r.inv_mass * r.rotor);
    w = std::clamp(w, r.min_velocity, r.max_velocity);
    const double impulse = (w - w0) / r.inv_mass;
    const double delta = impulse - r.impulse;
    r.impulse = impulse;
    r.velocity = w;
    for (int i = 0; i < r.dofs; ++i) dv[i] += r.response[i] * delta;
    residual = std::max(residual, delta * delta * r.inv_mass);
  }
  return std::max(residual, btMultiBodyConstraintSolver::solveSingleIteration(
                                iteration, bodies, numBodies, manifolds, numManifolds, constraints,
                                numConstraints, info, draw));
}

btScalar JointRowSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies,
                                                       int numBodies,
                                                       const btContactSolverInfo& info) {
  for (const JointRow& r : rows_) {
    r.body->applyDeltaVeeMultiDof(r.response, r.impulse);
    r.owner->finishStep(r);
  }
  for (const JointRow& r : rows_) r.body->setCompanionId(-1);
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, numBodies, info);
}

}  // namespace mcid::detail
