#pragma once
// CoM feasible region (CFR) of a multi-contact stance: the horizontal positions of the CoM at
// which the robot can stand still, i.e. the contact forces inside the friction pyramids (eq. 3)
// can balance gravity. Computed exactly by Bretl–Lall iterative projection of the
// static-equilibrium polytope onto the CoM plane, one LP per support query.

#include <vector>

#include <Eigen/Core>

#include "mcid/core/constants.hpp"
#include "mcid/core/enum_names.hpp"
#include "mcid/optimization/lp_solver.hpp"
#include "mcid/planning/contact_surface.hpp"
#include "mcid/planning/polygon.hpp"

namespace mcid {

/// Extra linear rows on the stacked contact wrenches F = [F_1; …; F_L], each F_l = [f_l; n_l]
/// world-aligned about p_WS of contact l, in N and N·m: lower ≤ A F ≤ upper (A: rows × 6L).
/// Joint-torque limits at a fixed posture take this form (see joint_torque_limits.hpp).
struct WrenchLimits {
  Eigen::MatrixXd A;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  bool empty() const { return A.rows() == 0; }
};

/// What the robot stands on. Gravity acts along −z of the world.
struct StaticStance {
  double mass = 1.0;                 ///< kg
  double gravity = kDefaultGravity;  ///< m/s²
  std::vector<ContactSurface> contacts;
  /// Optional cap on each contact's normal force (N), one per contact; empty means no caps,
  /// +infinity leaves that contact uncapped.
  std::vector<double> max_normal_force;
  WrenchLimits wrench_limits;
};

/// Throws InputError naming the culprit: no contacts, a bad contact (see
/// validateContactSurface), mass or gravity not positive, caps of the wrong count or negative,
/// wrench-limit rows of the wrong width.
void validateStance(const StaticStance& stance);

/// Which open edge of the inner polygon the next support LP refines.
enum class EdgeOrder {
  kAutomatic,           ///< kAngularSweep in exact mode, kLargestUncertainty with an area tolerance
  kAngularSweep,        ///< the edges in turn around the polygon: each LP's direction lies next to
                        ///< the previous one, so a warm-started engine needs few pivots
  kLargestUncertainty,  ///< the edge of largest uncertainty area first: the best early stop
};
MCID_ENUM_NAMES(EdgeOrder,
                {EdgeOrder::kAutomatic, "automatic"},
                {EdgeOrder::kAngularSweep, "angular_sweep"},
                {EdgeOrder::kLargestUncertainty, "largest_uncertainty"});

struct FeasibleRegionSettings {
  /// An edge is final when the support in its outward normal exceeds it by at most this (m).
  double tolerance = 1e-7;
  /// 0: exact polygon. > 0: stop once the area between inner and outer polygon is below it (m²).
  double area_tolerance = 0.0;
  int max_lps = 2000;
  /// Exact mode refines every edge until it is final, so the order does not change the polygon
  /// (nor the LP count), only the LPs' warm starts.
  EdgeOrder edge_order = EdgeOrder::kAutomatic;
  /// Half-size (m) of the CoM search box around the contacts; a region touching it is reported
  /// `unbounded`.
  double max_extent = 10.0;
  /// The LP engine of the support queries. The region's LPs share their rows and differ in the
  /// objective, so mcid's dense simplex answers each from the previous vertex in a few pivots
  /// (bench_planning times both on a humanoid's torque-limited region); GLPK stays available as
  /// the independent engine.
  LpBackend lp_backend = LpBackend::kDenseSimplex;
  LpSettings lp;
};

enum class RegionStatus {
  kOk,          ///< polygon found
  kDegenerate,  ///< found, but with (near) zero area: a segment or a point
  kEmpty,       ///< no CoM position admits static equilibrium
  kUnbounded,   ///< the region reaches the search box (e.g. opposing walls with friction)
  kLpLimit,     ///< max_lps reached before convergence; the inner polygon is still valid
  kLpFailure,   ///< an LP failed numerically
};
MCID_ENUM_NAMES(RegionStatus,
                {RegionStatus::kOk, "ok"},
                {RegionStatus::kDegenerate, "degenerate"},
                {RegionStatus::kEmpty, "empty"},
                {RegionStatus::kUnbounded, "unbounded"},
                {RegionStatus::kLpLimit, "lp_limit"},
                {RegionStatus::kLpFailure, "lp_failure"});

struct FeasibleRegion {
  RegionStatus status = RegionStatus::kEmpty;
  Polygon2d vertices;  ///< counter-clockwise, in the world xy plane (inner polygon)
  Polygon2d outer;     ///< intersection of the support half-planes found (⊇ the region)
  int lp_count = 0;    ///< LPs solved
  double area() const { return signedArea(vertices); }
};

/// The CFR of `stance` (throws InputError on a bad stance, see validateStance).
FeasibleRegion computeFeasibleRegion(const StaticStance& stance,
                                     const FeasibleRegionSettings& settings = {});

/// True if the robot can stand still with its CoM above `com_xy` (one fixed-CoM LP).
bool isStaticallyFeasible(const StaticStance& stance,
                          const Eigen::Vector2d& com_xy,
                          const LpSettings& settings = {},
                          LpBackend backend = LpBackend::kDenseSimplex);

}  // namespace mcid
