// Joint friction (eq. 50, Table 1) as simulated in Bullet, on hand-built one-link btMultiBody rigs:
// sticking below tau_S, the eq. 50 acceleration above it, no chattering, no drift, no sign flips;
// the same row with a drive's reflected rotor inertia (armature): the closed-form pendulum period
// with I + Ia, eq. 50 on I + Ia, sticking and stopping.
#include <cmath>
#include <memory>
#include <vector>

#include "bullet_world.hpp"
#include "joint_constraint.hpp"
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include "mcid/bullet_sim/joint_friction.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::test {
namespace {

constexpr double kDt = 1e-3;

/// One revolute link on a fixed base, a collider so that it lives in a simulation island.
struct PendulumRig {
  detail::BulletWorld world{Eigen::Vector3d(0, 0, -9.81), 10};
  std::unique_ptr<btMultiBody> body;
  std::unique_ptr<btBoxShape> shape;
  std::unique_ptr<btMultiBodyLinkCollider> collider;
  std::unique_ptr<detail::JointConstraint> friction;
  double inertia_about_axis = 0.0;

  PendulumRig(const btVector3& axis,
              double mass,
              double com_offset,
              double inertia_com,
              const JointFrictionParams& params,
              double armature = 0.0,
              bool with_friction = true) {
    body = std::make_unique<btMultiBody>(1, 1.0, btVector3(0.1, 0.1, 0.1), true, false);
    const btVector3 inertia(inertia_com, inertia_com, inertia_com);
    body->setupRevolute(0, mass, inertia, -1, btQuaternion::getIdentity(), axis, btVector3(0, 0, 0),
                        btVector3(com_offset, 0, 0), true);
    body->finalizeMultiDof();
    body->setLinearDamping(0);
    body->setAngularDamping(0);
    body->setMaxCoordinateVelocity(1000);
    body->setCanSleep(false);
    body->setHasSelfCollision(false);
    world.world().addMultiBody(body.get());
    shape = std::make_unique<btBoxShape>(btVector3(0.01, 0.01, 0.01));
    collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), 0);
    collider->setCollisionShape(shape.get());
    world.world().addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                                     btBroadphaseProxy::AllFilter);
    body->getLink(0).m_collider = collider.get();
    btAlignedObjectArray<btQuaternion> scratch_q;
    btAlignedObjectArray<btVector3> scratch_v;
    body->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
    friction =
        std::make_unique<detail::JointConstraint>(body.get(), 0, with_friction ? &params : nullptr,
                                                  -INFINITY, INFINITY, world.solver(), armature);
    world.world().addMultiBodyConstraint(friction.get());
    inertia_about_axis = inertia_com + mass * com_offset * com_offset;
  }
  ~PendulumRig() {
    world.world().removeMultiBodyConstraint(friction.get());
    world.world().removeCollisionObject(collider.get());
    world.world().removeMultiBody(body.get());
  }

  /// One step with the applied joint torque; returns the friction torque that acted.
  double step(double torque) {
    friction->beginStep();
    body->addJointTorque(0, torque);
    world.step(kDt);
    return friction->frictionTorque(kDt);
  }
  double q() const { return body->getJointPos(0); }
  double qd() const { return body->getJointVel(0); }
};

/// Reference: I w' = tau - tau_f(w) from rest (sliding from the first instant since tau > tau_S),
/// integrated with RK4 at 1e-5 s.
std::vector<double> referenceVelocity(const JointFrictionParams& p,
                                      double inertia,
                                      double tau,
                                      int steps) {
  auto f = [&](double w) { return (tau - frictionTorque(p, w)) / inertia; };
  const int sub = 100;
  const double h = kDt / sub;
  std::vector<double> out;
  double w = 0.0;
  for (int k = 0; k < steps; ++k) {
    for (int s = 0; s < sub; ++s) {
      const double w_eval = (w == 0.0) ? 1e-300 : w;  // start on the sliding branch
      const double k1 = f(w_eval), k2 = f(w_eval + 0.5 * h * k1), k3 = f(w_eval + 0.5 * h * k2),
                   k4 = f(w_eval + h * k3);
      w = w_eval + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    out.push_back(w);
  }
  return out;
}

const JointFrictionParams kTable1{};  // tau_S 5, tau_K 0.3, v 4, w_S 0.05

/// The largest errors of a rig driven by a constant `tau` about a vertical axis for `steps` ticks
/// against eq. 50's continuous solution for the joint's total inertia `inertia`.
struct SlideErrors {
  double timing_excess = 0.0;  ///< |w − w_ref| beyond two ticks of the motion, rad/s
  double balance = 0.0;        ///< |I dw/dt − (τ + τ_f)|, Newton on the joint, N·m
  double torque = 0.0;         ///< |τ_f + eq. 50 at w| once broken away (k ≥ settle), N·m
};

SlideErrors slideAgainstEq50(PendulumRig& rig, double inertia, double tau, int steps, int settle) {
  const auto reference = referenceVelocity(kTable1, inertia, tau, steps);
  SlideErrors e;
  double previous = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double tau_f = rig.step(tau);
    const double w = rig.qd();
    // Newton on the joint: I dw/dt = tau + friction torque reported for the step.
    e.balance = std::max(e.balance, std::abs(inertia * (w - previous) / kDt - (tau + tau_f)));
    previous = w;
    // A first-order scheme at 1 kHz (Stribeck level at the start-of-step speed, implicit viscous
    // term) may lag the continuous solution by up to two ticks of its motion.
    const double slope = (tau - frictionTorque(kTable1, reference[k])) / inertia;
    e.timing_excess =
        std::max(e.timing_excess, std::abs(w - reference[k]) - 2.0 * kDt * std::abs(slope));
    // After the breakaway (w passes w_S within a few ms) the torque is eq. 50 at the new speed.
    if (k >= settle) e.torque = std::max(e.torque, std::abs(tau_f + frictionTorque(kTable1, w)));
  }
  return e;
}

TEST(JointFriction, Eq50Function) {
  EXPECT_DOUBLE_EQ(stribeckLevel(kTable1, 0.0), 5.0);
  EXPECT_NEAR(stribeckLevel(kTable1, 10.0), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(frictionTorque(kTable1, 0.0), 0.0);
  // At w = w_S: (5 - 0.3) e^-1 + 0.3 + 4 * 0.05.
  EXPECT_NEAR(frictionTorque(kTable1, 0.05), 4.7 * std::exp(-1.0) + 0.3 + 0.2, 1e-12);
  EXPECT_NEAR(frictionTorque(kTable1, -0.05), -(4.7 * std::exp(-1.0) + 0.3 + 0.2), 1e-12);
}

TEST(JointFriction, ValidateRejectsBadParameters) {
  JointFrictionParams p;
  p.kinetic_torque = 6.0;  // above tau_S
  EXPECT_THROW(validateFriction(p, "joint 'j'"), InputError);
  p = {};
  p.breakaway_velocity = 0.0;
  EXPECT_THROW(validateFriction(p, "joint 'j'"), InputError);
  EXPECT_NO_THROW(validateFriction(kTable1, "joint 'j'"));
}

TEST(JointFriction, SticksBelowStaticTorque) {
  // Vertical axis: no gravity torque, a constant 4 N·m < tau_S = 5 N·m for 5 s.
  PendulumRig rig(btVector3(0, 0, 1), 1.0, 0.3, 0.01, kTable1);
  double max_drift = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double tau_f = rig.step(4.0);
    EXPECT_NEAR(tau_f, -4.0, 1e-9) << "tick " << k;
    max_drift = std::max(max_drift, std::abs(rig.q()));
  }
  RecordProperty("max_drift_rad", ::testing::PrintToString(max_drift));
  EXPECT_LT(max_drift, 1e-4);  // the bound; measured: 0
}

TEST(JointFriction, SlidesAsEq50PredictsAboveStaticTorque) {
  PendulumRig rig(btVector3(0, 0, 1), 1.0, 0.3, 0.01, kTable1);
  const double tau = 8.0, inertia = rig.inertia_about_axis;
  const int steps = 2000;
  const double terminal = referenceVelocity(kTable1, inertia, tau, steps).back();
  ASSERT_NEAR(terminal, (tau - 0.3) / 4.0, 1e-3);  // tau = tau_f(w*), w* ~ (8 - 0.3) / 4
  const SlideErrors e = slideAgainstEq50(rig, inertia, tau, steps, 20);
  RecordProperty("max_torque_error_Nm", ::testing::PrintToString(e.torque));
  RecordProperty("max_timing_excess_rad_s", ::testing::PrintToString(e.timing_excess));
  EXPECT_LT(e.timing_excess, 1e-3);  // rad/s
  EXPECT_LT(e.balance, 1e-4);        // N·m
  EXPECT_LT(e.torque, 0.02);         // N·m
  EXPECT_NEAR(rig.qd(), terminal, 1e-6);
}

TEST(JointFriction, HoldsAgainstGravityWithoutSignFlips) {
  // Horizontal axis, COM 0.3 m out: gravity torque 1 kg * 9.81 * 0.3 = 2.94 N·m < tau_S.
  PendulumRig rig(btVector3(0, 1, 0), 1.0, 0.3, 0.01, kTable1);
  const double gravity_torque = 9.81 * 0.3;
  int flips = 0;
  double previous = 0.0, max_drift = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double tau_f = rig.step(0.0);
    if (k > 0 && tau_f * previous < 0.0) ++flips;
    previous = tau_f;
    EXPECT_NEAR(tau_f, -gravity_torque, 1e-6) << "tick " << k;
    max_drift = std::max(max_drift, std::abs(rig.q()));
  }
  RecordProperty("gravity_hold_max_drift_rad", ::testing::PrintToString(max_drift));
  EXPECT_EQ(flips, 0);
  EXPECT_LT(max_drift, 1e-4);
}

TEST(JointFriction, LightLinkSlidesWithoutChattering) {
  // I = 1e-4 kg·m²: v dt / I = 40, where explicit viscous friction would diverge.
  PendulumRig rig(btVector3(0, 0, 1), 0.01, 0.0, 1e-4, kTable1);
  const double tau = 5.5;
  double previous = 0.0;
  int decreases = 0;
  for (int k = 0; k < 1000; ++k) {
    rig.step(tau);
    if (rig.qd() < previous - 1e-12) ++decreases;
    previous = rig.qd();
  }
  // Steady state of eq. 50: tau = tau_f(w*).
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (frictionTorque(kTable1, mid) < tau ? lo : hi) = mid;
  }
  EXPECT_EQ(decreases, 0);  // monotone speed-up, no oscillation
  EXPECT_NEAR(rig.qd(), lo, 0.01 * lo);
}

TEST(JointFriction, StopsAndStaysStoppedWhenTorqueIsRemoved) {
  PendulumRig rig(btVector3(0, 0, 1), 1.0, 0.3, 0.01, kTable1);
  for (int k = 0; k < 500; ++k) rig.step(8.0);
  ASSERT_GT(rig.qd(), 1.0);
  int stop_tick = -1;
  for (int k = 0; k < 3000; ++k) {
    rig.step(0.0);
    if (stop_tick < 0 && rig.qd() == 0.0) stop_tick = k;
  }
  ASSERT_GE(stop_tick, 0) << "the joint never came to rest";
  const double q_stop = rig.q();
  for (int k = 0; k < 2000; ++k) rig.step(1.0);  // below tau_S
  EXPECT_NEAR(rig.q(), q_stop, 1e-12);
  EXPECT_NEAR(rig.qd(), 0.0, 1e-12);
}

/// Time of the `n`-th sign change of the joint velocity (linear interpolation between ticks).
double velocityZeroCrossing(PendulumRig& rig, int n, int max_steps) {
  double previous = 0.0;
  for (int k = 0; k < max_steps; ++k) {
    rig.step(0.0);
    const double w = rig.qd();
    if (k > 0 && w * previous < 0.0 && --n == 0)
      return kDt * (k + 1) - kDt * w / (w - previous);  // (k + 1) dt at w, k dt at previous
    previous = w;
  }
  return -1.0;
}

TEST(JointRotor, PendulumPeriodIsTheClosedFormWithTheReflectedInertia) {
  // A pendulum released at rest with its COM level with the axis swings ±π/2 about the vertical:
  // T = 4 sqrt((I + Ia) / (m g l)) K(sin(π/4)), K the complete elliptic integral of the first
  // kind, K(1/√2) = 1.8540746773. The rotor enters only through I + Ia: a rotor with 3 I
  // doubles the period.
  constexpr double kEllipticK = 1.8540746773013719, m = 1.0, l = 0.3;
  double period[2] = {0.0, 0.0};
  const double rotors[2] = {0.0, 0.3};
  for (int i = 0; i < 2; ++i) {
    PendulumRig rig(btVector3(0, 1, 0), m, l, 0.01, kTable1, rotors[i], false);
    const double inertia = rig.inertia_about_axis + rotors[i];  // 0.1 + Ia
    period[i] = velocityZeroCrossing(rig, 2, 10000);
    const double expected = 4.0 * std::sqrt(inertia / (m * 9.81 * l)) * kEllipticK;
    RecordProperty(i == 0 ? "period_no_rotor_s" : "period_rotor_s",
                   ::testing::PrintToString(period[i]));
    EXPECT_NEAR(period[i], expected, 2e-3 * expected) << "Ia = " << rotors[i];
  }
  EXPECT_NEAR(period[1] / period[0], 2.0, 2e-3);  // sqrt((0.1 + 0.3) / 0.1)
}

TEST(JointRotor, SlidesAsEq50PredictsOnTheLinkAndRotorInertia) {
  // Vertical axis: (I + Ia) dw/dt = tau - tau_f(w); the friction the row reports is eq. 50's.
  const double rotor = 0.2;
  PendulumRig rig(btVector3(0, 0, 1), 1.0, 0.3, 0.01, kTable1, rotor);
  const double tau = 8.0, inertia = rig.inertia_about_axis + rotor;
  const SlideErrors e = slideAgainstEq50(rig, inertia, tau, 4000, 60);
  RecordProperty("max_torque_error_Nm", ::testing::PrintToString(e.torque));
  EXPECT_LT(e.timing_excess, 1e-3);  // rad/s
  EXPECT_LT(e.balance, 1e-4);        // N·m
  EXPECT_LT(e.torque, 0.02);         // N·m
}

TEST(JointRotor, SticksBelowAndStopsWithTheRotorsMomentum) {
  const double rotor = 0.2;
  PendulumRig rig(btVector3(0, 0, 1), 1.0, 0.3, 0.01, kTable1, rotor);
  for (int k = 0; k < 1000; ++k) EXPECT_NEAR(rig.step(4.0), -4.0, 1e-9) << "tick " << k;
  EXPECT_LT(std::abs(rig.q()), 1e-12);
  for (int k = 0; k < 500; ++k) rig.step(8.0);
  ASSERT_GT(rig.qd(), 0.5);
  // Released, link and rotor coast down under eq. 50 alone: (I + Ia) dw/dt = -tau_f(w), and
  // stop for good (the rotor's momentum does not push the joint through the stiction).
  int stop_tick = -1;
  for (int k = 0; k < 5000; ++k) {
    rig.step(0.0);
    if (stop_tick < 0 && rig.qd() == 0.0) stop_tick = k;
  }
  ASSERT_GE(stop_tick, 0) << "the joint never came to rest";
  const double q_stop = rig.q();
  for (int k = 0; k < 2000; ++k) EXPECT_NEAR(rig.step(1.0), -1.0, 1e-9);
  EXPECT_NEAR(rig.q(), q_stop, 1e-12);
}

}  // namespace
}  // namespace mcid::test
