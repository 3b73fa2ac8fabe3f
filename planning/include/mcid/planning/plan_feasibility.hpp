#pragma once
// Per-phase feasibility of a contact plan for a given robot, offline: is the plan's force
// distribution something this robot can hold at the posture the plan implies?
//
// For every phase, at the end of the phase:
//  - the posture: the stance IK (solveStancePosture) puts the active contacts at their
//    placements and the CoM above the planned CoM, starting from (and pulled towards) the
//    previous phase's posture, as the motion would; its pose error and its closest joint-range
//    limit;
//  - the closed chain's CoM mobility at that posture: per world axis, how fast the CoM can move
//    along it per unit generalised velocity that keeps every active contact fixed (a free robot
//    has about 1 on each axis; near 0, the contacts lock the CoM along that axis, and a CoM task
//    asking for motion there can only be met by contact motions the plant cannot make);
//  - the torque-limited CoM feasible region at that posture (stanceAtPosture) and the margin of
//    the planned CoM inside it over the whole phase;
//  - the joint torques at the plan's own wrenches, the ones the force-distribution task asks for
//    (eq. 11 without internal forces, F_l = σ_l ⊙ f_0 at the desired local CoP, no couple);
//  - the joint torques of the best wrenches that keep the plan's vertical shares σ_z: static
//    equilibrium at the planned CoM and CoM acceleration (k̇_G = 0), each contact's vertical force
//    σ_z,l m (g + z̈), inside the friction pyramids, internal forces free, minimising the worst
//    |τ_j| / τ̄_j over the joints (one LP). Worst ratio ≤ 1: this robot can carry the plan's
//    ratios at this posture; > 1: it cannot, whatever the internal forces.
// Joint torques are the statics τ_θ = g_θ(q) − Σ_l J_l,θᵀ F_l (eq. 2 at rest, the convention
// of joint_torque_limits.hpp).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"
#include "mcid/model/spatial.hpp"
#include "mcid/planning/centroidal_reference.hpp"
#include "mcid/planning/contact_plan.hpp"
#include "mcid/planning/feasible_region.hpp"
#include "mcid/planning/stance_posture.hpp"

namespace mcid {

struct PlanFeasibilitySettings {
  double effort_fraction = 1.0;        ///< share of each rated effort available (region and LPs)
  double margin_sample_period = 0.02;  ///< s: CoM samples checked against the phase's region
  StancePostureSettings ik;            ///< tolerance etc. of the stance IK
};

/// Joint torques of one wrench set at the phase's posture.
struct JointLoad {
  bool valid = false;              ///< false: no such wrench set (LP infeasible)
  Eigen::VectorXd torque;          ///< per joint (model order), N·m
  double worst_ratio = 0.0;        ///< max_j |τ_j| / τ̄_j over joints with a finite limit
  int worst_joint = -1;            ///< its index
  std::vector<Vector6d> wrenches;  ///< per active contact, world-aligned about p_WS, [f; n]
  Eigen::VectorXd vertical_share;  ///< per active contact: f_z / (m (g + z̈))
};

struct PhaseFeasibility {
  int phase = 0;
  double start = 0.0, duration = 0.0;
  std::vector<int> contacts;  ///< plan contact indices active in the phase (phase order)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< planned CoM at the phase end
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
  Eigen::VectorXd q;                ///< the stance IK's posture
  bool reached = false;             ///< the IK met its tolerance
  double ik_error = 0.0;            ///< worst pose (m or rad) / CoM (m) error left
  double joint_range_margin = 0.0;  ///< smallest distance of a joint to its range limit (rad)
  int joint_range_joint = -1;       ///< that joint
  /// Per world axis a: |e_aᵀ J_G N| with N the projector onto the null space of the active
  /// contacts' stacked frame Jacobians (6 rows each) at q.
  Eigen::Vector3d com_mobility = Eigen::Vector3d::Zero();
  FeasibleRegion region;              ///< torque-limited CoM feasible region at q
  double friction_region_area = 0.0;  ///< the same contacts without the torque rows (m²)
  double com_margin = 0.0;  ///< min over the phase's CoM samples of the signed distance inside
                            ///< `region` (m, negative outside)
  bool planned_in_pyramids = false;  ///< every planned force inside its friction pyramid
  JointLoad planned;                 ///< at the plan's wrenches σ_l ⊙ f_0
  JointLoad best;                    ///< the minimax LP above
};

/// Throws InputError if a plan contact is not a surface of the robot (by name) or the model has
/// no floating base; validates the plan.
std::vector<PhaseFeasibility> analysePlanFeasibility(const Model& model,
                                                     const RobotConfig& robot,
                                                     const ContactPlan& plan,
                                                     const CentroidalReference& reference,
                                                     const PlanFeasibilitySettings& settings = {});

}  // namespace mcid
