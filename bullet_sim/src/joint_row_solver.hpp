#pragma once
// Bullet's multibody sequential-impulse solver plus one row per actuated joint that carries the
// joint's eq. 50 friction and its position limits together (joint_constraint.hpp).
//
// A joint row has a unit Jacobian, so each Gauss-Seidel visit reads one entry of the accumulated
// velocity change, solves its 1-D problem exactly, and spreads the impulse change with the
// joint's response M⁻¹ e_k: one O(dofs) update per joint and iteration, where Bullet's generic
// rows (a bounded row for Coulomb, a soft row for viscous friction, one per limit) would take
// four. The 1-D problem, for ω the joint velocity after the step and ω₀ the velocity the rest of
// the system leaves it:
//   min ½ (ω - ω₀)² / A + ½ Ia (ω - ω_p)² + S |ω| + ½ V ω²   s.t.  ω_min <= ω <= ω_max,
// A the joint's inverse effective inertia (Bullet's links only), Ia the drive's reflected rotor
// inertia (Joint::armature) and ω_p the joint velocity at the step's start (the rotor, geared
// rigidly to the joint, keeps its momentum Ia ω_p unless the row's impulse changes it), S =
// level·dt (Coulomb/Stribeck), V = v·dt (viscous), [ω_min, ω_max] the velocities the limits
// allow. It is convex, so its solution is the unconstrained minimiser — with b = ω₀ + A Ia ω_p:
// 0 if |b| <= A S (sticking), else (b - sgn(b) A S) / (1 + A V + A Ia) — clamped to [ω_min,
// ω_max]; the row's link-side impulse is (ω - ω₀) / A, of which -Ia (ω - ω_p) moved the rotor.
// With Ia = 0 this is the rows' problem without a rotor, bit for bit. Up to the rotors'
// gyroscopic terms (neglected, as MuJoCo's `armature` does) the rows make the tree's joint-space
// inertia M + diag(Ia), implicitly: stable for any Ia against the link inertia.

#include <vector>

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

namespace mcid::detail {

class JointConstraint;

/// What a JointConstraint hands to the solver for one step.
struct JointRow {
  JointConstraint* owner = nullptr;
  btMultiBody* body = nullptr;
  int velocity_index = 0;            // of the body in the solver's accumulated velocity changes
  int column = 0;                    // of the joint in the body's velocity vector
  int dofs = 0;                      // 6 + the body's joint dofs
  const double* response = nullptr;  // M⁻¹ e_k in Bullet's velocity layout (dofs entries)
  double inv_mass = 0.0;             // A = response[column]
  double free_velocity = 0.0;        // before any constraint impulse of this step
  double stick = 0.0;                // S = Coulomb/Stribeck level * dt
  double viscous = 0.0;              // V = v * dt
  double rotor = 0.0;                // Ia, the drive's reflected rotor inertia
  double rotor_velocity = 0.0;       // ω_p, the joint velocity at the step's start
  double min_velocity = -1e300, max_velocity = 1e300;  // allowed by the limits
  double impulse = 0.0;                                // accumulated over the iterations
  double velocity = 0.0;  // the row's solution ω at its last visit (exactly 0 when sticking)
};

class JointRowSolver : public btMultiBodyConstraintSolver {
 public:
  /// Called by JointConstraint::createConstraintRows during the solver's setup.
  void addJointRow(const JointRow& row) { rows_.push_back(row); }

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies,
                                        int numBodies,
                                        btPersistentManifold** manifolds,
                                        int numManifolds,
                                        btTypedConstraint** constraints,
                                        int numConstraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* draw) override;
  btScalar solveSingleIteration(int iteration,
                                btCollisionObject** bodies,
                                int numBodies,
                                btPersistentManifold** manifolds,
                                int numManifolds,
                                btTypedConstraint** constraints,
                                int numConstraints,
                                const btContactSolverInfo& info,
                                btIDebugDraw* draw) override;
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies,
                                         int numBodies,
                                         const btContactSolverInfo& info) override;

 private:
  std::vector<JointRow> rows_;
};

}  // namespace mcid::detail
