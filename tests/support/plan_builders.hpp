#pragma once
// Small contact plans built in code, shared by the planning tests: feet, then a hand that joins
// with σ_x > 0 (so its virtual height and the CoM height vary, and ω with them), a foot that
// lifts and lands elsewhere, and all back on the feet.
#include <array>
#include <string>

#include <Eigen/Core>

#include "mcid/planning/contact_plan.hpp"

namespace mcid::test {

inline PhaseContact phaseContact(int contact,
                                 const Eigen::Vector3d& p_WS,
                                 const Eigen::Vector3d& ratio) {
  PhaseContact x;
  x.contact = contact;
  x.p_WS = p_WS;
  x.ratio = ratio;
  return x;
}

/// What differs between the tests' three-contact plans.
struct HandPlanShape {
  std::string name;
  std::array<double, 6> durations;  ///< s, per phase
  double right_sole_height = 0.0;   ///< m: a foot on a step makes the virtual height vary too
  Eigen::Vector3d left_landing;     ///< where the left foot lands after its swing
};

/// Contacts "left", "right", "hand" (0.2 × 0.1 m, μ 0.7); six phases: both feet, the hand joins,
/// the left foot unloads, lifts, lands at `left_landing` while the hand lets go, both feet.
inline ContactPlan handPlan(const HandPlanShape& shape) {
  ContactPlan plan;
  plan.name = shape.name;
  const std::vector<Eigen::Vector2d> sole = {
      {0.1, 0.05}, {-0.1, 0.05}, {-0.1, -0.05}, {0.1, -0.05}};
  plan.contacts = {{"left", sole, 0.7, {}}, {"right", sole, 0.7, {}}, {"hand", sole, 0.7, {}}};
  const auto& d = shape.durations;
  const Eigen::Vector3d L(0, 0.1, 0), R(0.05, -0.1, shape.right_sole_height), H(0.4, 0.3, 0.9);
  const Eigen::Vector3d& landed = shape.left_landing;
  const auto pc = phaseContact;
  plan.phases = {
      {d[0], 0.85, {pc(0, L, {0.5, 0.5, 0.5}), pc(1, R, {0.5, 0.5, 0.5})}},
      {d[1],
       0.95,
       {pc(0, L, {0.3, 0.2, 0.3}), pc(1, R, {0.4, 0.5, 0.4}), pc(2, H, {0.3, 0.3, 0.3})}},
      {d[2],
       0.90,
       {pc(0, L, {0.0, 0.0, 0.0}), pc(1, R, {0.7, 0.7, 0.8}), pc(2, H, {0.3, 0.3, 0.2})}},
      {d[3], 0.90, {pc(1, R, {0.7, 0.7, 0.8}), pc(2, H, {0.3, 0.3, 0.2})}},
      {d[4],
       0.88,
       {pc(0, landed, {0.5, 0.5, 0.5}), pc(1, R, {0.5, 0.5, 0.5}), pc(2, H, {0, 0, 0})}},
      {d[5], 0.88, {pc(0, landed, {0.5, 0.5, 0.5}), pc(1, R, {0.5, 0.5, 0.5})}},
  };
  return plan;
}

}  // namespace mcid::test
