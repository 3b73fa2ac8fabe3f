#pragma once
// A contact plan: a sequence of phases, each with its active contacts (placement, desired local
// CoP, force distribution ratio σ_l = diag(σ_x, σ_y, σ_z) at the phase end, eq. 10) and the CoM
// height at the phase end. Within a phase every quantity moves from its value at the previous
// phase end to its own end value along a quintic smoothstep (C2), so a support phase with equal
// ends holds it and a transfer phase interpolates. A contact that touches down starts at σ = 0;
// one that is released must end at σ = 0, so the distributed force never jumps.
//
// Plain data, immutable once validated; every query below is allocation-free.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/core/constants.hpp"
#include "mcid/planning/contact_surface.hpp"
#include "mcid/planning/smooth_step.hpp"

namespace mcid {

/// How a contact moves between two placements (see swing_trajectory.hpp).
struct SwingParameters {
  double apex_height = 0.08;       ///< m, lift at mid-swing along the mean surface normal
  double toe_lift_angle = 0.0;     ///< rad, peak pitch (toe down) after take-off, about surface y
  double heel_strike_angle = 0.0;  ///< rad, peak pitch (toe up) before landing
};

/// A contact surface the plan uses (shape in its own frame; placements are per phase).
struct PlanContact {
  std::string name;                       ///< e.g. "left_sole": a surface of the robot config
  std::vector<Eigen::Vector2d> vertices;  ///< surface frame, counter-clockwise
  double friction = 0.7;
  SwingParameters swing;
};

/// An active contact within a phase.
struct PhaseContact {
  int contact = 0;  ///< index into ContactPlan::contacts
  Eigen::Vector3d p_WS = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();
  Eigen::Vector2d local_cop = Eigen::Vector2d::Zero();  ///< desired CoP (surface frame), phase end
  Eigen::Vector3d ratio = Eigen::Vector3d::Zero();      ///< σ_l at the end of the phase

  /// The desired CoP at the phase end, in the world.
  Eigen::Vector3d copInWorld() const { return p_WS + R_WS.leftCols<2>() * local_cop; }
};

struct ContactPhase {
  double duration = 1.0;    ///< s
  double com_height = 0.9;  ///< world z of the CoM at the end of the phase (m)
  std::vector<PhaseContact> contacts;

  /// Position of contact `contact` in `contacts`, or -1 if it is not active in this phase.
  int find(int contact) const;
};

struct ContactPlan {
  std::string name;
  double gravity = kDefaultGravity;  ///< m/s², along −z
  std::vector<PlanContact> contacts;
  std::vector<ContactPhase> phases;

  double duration() const;
  /// Start time of phase k (sum of the earlier durations).
  double phaseStart(int k) const;
  /// Phase active at plan time t (clamped to the first / last phase).
  int phaseAt(double t) const;
  int contactIndex(const std::string& name) const;  ///< -1 if unknown
  /// The contact placed as in phase k, as a world surface (for feasible regions).
  ContactSurface surface(int phase, int index_in_phase) const;
};

/// Throws InputError naming the phase and contact unless the plan is consistent: at least one
/// phase; durations > 0; every phase has ≥ 1 contact, no duplicates, known indices; contact
/// polygons valid (see validateContactSurface); ratios in [0, 1] summing to 1 per axis at every
/// phase end; a contact released by the next phase ends at σ = 0; a contact active in two
/// consecutive phases keeps its placement; finite values; CoM above every active contact.
void validatePlan(const ContactPlan& plan);

/// σ_l(t) of the contact at `index_in_phase` of phase `phase`, with its time derivatives
/// (value, first, second per axis), t clamped to the phase.
struct RatioSample {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};
RatioSample ratioAt(const ContactPlan& plan, int phase, int index_in_phase, double t);

/// σ of every plan contact at t as columns (zero for inactive contacts). `ratios` must have
/// plan.contacts.size() columns.
void ratiosAt(const ContactPlan& plan, double t, Eigen::Ref<Eigen::Matrix3Xd> ratios);

/// CoM height profile z(t) with ż, z̈.
Profile comHeightAt(const ContactPlan& plan, double t);

/// The desired ZMP of eq. 12 with k̇_G = 0: the local CoPs weighted by σ_z, and the virtual
/// heights Σ σ_{l,x} p_{l,z} (for the x axis) and Σ σ_{l,y} p_{l,z} (for the y axis), where
/// p_l is the desired CoP of contact l (so its contact moment n_l is folded into p_l).
struct ZmpSample {
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  Eigen::Vector2d virtual_height = Eigen::Vector2d::Zero();  ///< (for x, for y)
};
ZmpSample desiredZmpAt(const ContactPlan& plan, double t);

}  // namespace mcid
