#pragma once
// Parameters of the shipped worlds (paper section 5). The robot starts with its mid-feet point at
// the world origin, facing +x; the floor's top face is z = 0.

#include <vector>

#include <Eigen/Core>

#include "mcid/bullet_sim/world_geometry.hpp"
#include "mcid/core/enum_names.hpp"

namespace mcid {

enum class WorldKind {
  kFlat,       ///< the floor only
  kScaffold,   ///< 5.1 b: a narrow corridor along +x with guardrails at arm height
  kUneven,     ///< 5.1 c: seeded uneven tiles and a narrow scaffold entrance
  kGuardrail,  ///< 5.2: a guardrail in front carrying a plate slanted at 45 deg for palm contact
};
MCID_ENUM_NAMES(WorldKind,
                {WorldKind::kFlat, "flat"},
                {WorldKind::kScaffold, "scaffold"},
                {WorldKind::kUneven, "uneven"},
                {WorldKind::kGuardrail, "guardrail"});

/// 5.1 b. Inner width between the guardrails' inner faces; the corridor runs along +x.
struct ScaffoldParams {
  double width = 0.866;          ///< m, inner width (paper: 0.866 m)
  double rail_height = 1.05;     ///< m, centre height of the guardrails (the robot's arm height:
                                 ///< config/worlds/ sets it per scenario)
  double rail_thickness = 0.05;  ///< m, square section of rails and posts
  double start_x = -1.0;         ///< m, where the corridor begins
  double length = 5.0;           ///< m
  double post_spacing = 1.5;     ///< m, between the vertical posts carrying the rails
};

/// 5.1 c. Tiles of random height in [0, amplitude] over a strip ahead of the robot, and (with
/// `entrance`) the entrance of a scaffold: two posts with an inner gap of `entrance_width` and a
/// top beam.
struct UnevenParams {
  double amplitude = 0.01;       ///< m, maximum tile height above the floor
  double tile_size = 0.25;       ///< m, square tiles
  double start_x = 0.3;          ///< m, first tile row (the start stance stays flat)
  double length = 3.0;           ///< m, along x
  double half_width = 0.75;      ///< m, tiles cover |y| <= half_width
  bool entrance = true;          ///< the scaffold entrance (false: the tiles only)
  double entrance_x = 1.8;       ///< m, x of the entrance posts' centre line
  double entrance_width = 0.62;  ///< m, inner gap between the posts (paper: 0.62 m)
  double entrance_height = 2.0;  ///< m, height of the posts / bottom of the top beam
  double post_thickness = 0.08;  ///< m
};

/// 5.2. The plate's surface (normal into the hand (−sin β, 0, cos β), β = slope_deg, the paper's
/// 45° by default) passes through the palm contact points (contact_x, ±contact_y, contact_z) and
/// runs along y.
struct GuardrailParams {
  double contact_x = 0.45;        ///< m
  double contact_y = 0.25;        ///< m, palms at y = ±contact_y at the start
  double contact_z = 1.25;        ///< m
  double slope_deg = 45.0;        ///< plate slope about y, rising away from the robot (0: level)
  double y_min = -1.0;            ///< m, plate extent along y (the robot moves along +y)
  double y_max = 3.0;             ///< m
  double plate_width = 0.30;      ///< m, along the slope
  double plate_thickness = 0.02;  ///< m
  double rail_thickness = 0.05;   ///< m, the rail under the plate and its posts
  double post_spacing = 1.0;      ///< m
  double plate_friction = 1.0;
};

struct WorldConfig {
  WorldKind kind = WorldKind::kFlat;
  double floor_friction = 1.0;
  /// Coulomb coefficient of the obstacles (guardrails, posts, the entrance frame) with the robot:
  /// a steel scaffold tube against the robot's cover, whose friction the paper does not give.
  double obstacle_friction = 0.5;
  ScaffoldParams scaffold;
  UnevenParams uneven;
  GuardrailParams guardrail;
  std::vector<StaticBox> extra_boxes;  ///< user boxes added to any world
};

}  // namespace mcid
