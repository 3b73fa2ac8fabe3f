#include "mcid/bullet_sim/world_builders.hpp"

#include <cmath>
#include <random>
#include <string>

#include "mcid/core/errors.hpp"
#include "mcid/core/random.hpp"

namespace mcid {

namespace {

StaticBox box(std::string name,
              const Eigen::Vector3d& size,
              const Eigen::Vector3d& centre,
              double friction,
              bool ground) {
  StaticBox b;
  b.name = std::move(name);
  b.size = size;
  b.pose = Eigen::Isometry3d::Identity();
  b.pose.translation() = centre;
  b.friction = friction;
  b.ground = ground;
  return b;
}

void requirePositive(double value, const char* what) {
  MCID_THROW_UNLESS(std::isfinite(value) && value > 0.0, InputError, "world: ", what,
                    ": expected a positive number, got ", value);
}

void addFloor(const WorldConfig& cfg, WorldGeometry& w) {
  // A thick box rather than a plane: Bullet's box-box contacts are the best behaved.
  w.boxes.push_back(box("floor", {200.0, 200.0, 1.0}, {0.0, 0.0, -0.5}, cfg.floor_friction, true));
}

void addScaffold(const WorldConfig& cfg, WorldGeometry& w) {
  const ScaffoldParams& p = cfg.scaffold;
  requirePositive(p.width, "scaffold.width");
  requirePositive(p.rail_height, "scaffold.rail_height");
  requirePositive(p.rail_thickness, "scaffold.rail_thickness");
  requirePositive(p.length, "scaffold.length");
  requirePositive(p.post_spacing, "scaffold.post_spacing");
  const double t = p.rail_thickness;
  const double post_height = p.rail_height + 0.5 * t;
  const int posts = static_cast<int>(std::floor(p.length / p.post_spacing)) + 1;
  for (int side = -1; side <= 1; side += 2) {
    const double y = side * 0.5 * (p.width + t);
    const std::string suffix = side < 0 ? "right" : "left";
    w.boxes.push_back(box("guardrail_" + suffix, {p.length, t, t},
                          {p.start_x + 0.5 * p.length, y, p.rail_height}, cfg.obstacle_friction,
                          false));
    for (int k = 0; k < posts; ++k)
      w.boxes.push_back(box("post_" + suffix + "_" + std::to_string(k), {t, t, post_height},
                            {p.start_x + k * p.post_spacing, y, 0.5 * post_height},
                            cfg.obstacle_friction, false));
  }
  w.passages.push_back({"guardrails", p.start_x, p.start_x + p.length, p.rail_height - 0.5 * t,
                        p.rail_height + 0.5 * t, 0.5 * p.width, -0.5 * p.width});
}

void addUneven(const WorldConfig& cfg, std::uint64_t seed, WorldGeometry& w) {
  const UnevenParams& p = cfg.uneven;
  MCID_THROW_UNLESS(std::isfinite(p.amplitude) && p.amplitude >= 0.0, InputError,
                    "world: uneven.amplitude: expected a number >= 0, got ", p.amplitude);
  requirePositive(p.tile_size, "uneven.tile_size");
  requirePositive(p.length, "uneven.length");
  requirePositive(p.half_width, "uneven.half_width");
  requirePositive(p.entrance_width, "uneven.entrance_width");
  requirePositive(p.entrance_height, "uneven.entrance_height");
  requirePositive(p.post_thickness, "uneven.post_thickness");
  std::mt19937_64 rng(seed);
  const int nx = static_cast<int>(std::ceil(p.length / p.tile_size - 1e-9));
  const int ny = static_cast<int>(std::ceil(2.0 * p.half_width / p.tile_size - 1e-9));
  const double sink = 0.05;  // tiles reach into the floor so that no gap opens under them
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const double h = p.amplitude > 0.0 ? uniformReal(rng, 0.0, p.amplitude) : 0.0;
      const double x = p.start_x + (i + 0.5) * p.tile_size;
      const double y = -p.half_width + (j + 0.5) * p.tile_size;
      w.boxes.push_back(box("tile_" + std::to_string(i) + "_" + std::to_string(j),
                            {p.tile_size, p.tile_size, h + sink}, {x, y, 0.5 * (h - sink)},
                            cfg.floor_friction, true));
    }
  }
  if (!p.entrance) return;
  const double t = p.post_thickness;
  for (int side = -1; side <= 1; side += 2)
    w.boxes.push_back(
        box(side < 0 ? "entrance_post_right" : "entrance_post_left", {t, t, p.entrance_height},
            {p.entrance_x, side * 0.5 * (p.entrance_width + t), 0.5 * p.entrance_height},
            cfg.obstacle_friction, false));
  w.boxes.push_back(box("entrance_beam", {t, p.entrance_width + 2.0 * t, t},
                        {p.entrance_x, 0.0, p.entrance_height + 0.5 * t}, cfg.obstacle_friction,
                        false));
  w.passages.push_back({"entrance", p.entrance_x - 0.5 * t, p.entrance_x + 0.5 * t, 0.0,
                        p.entrance_height, 0.5 * p.entrance_width, -0.5 * p.entrance_width});
}

void addGuardrail(const WorldConfig& cfg, WorldGeometry& w) {
  const GuardrailParams& p = cfg.guardrail;
  requirePositive(p.contact_z, "guardrail.contact_z");
  requirePositive(p.plate_width, "guardrail.plate_width");
  requirePositive(p.plate_thickness, "guardrail.plate_thickness");
  requirePositive(p.rail_thickness, "guardrail.rail_thickness");
  requirePositive(p.post_spacing, "guardrail.post_spacing");
  MCID_THROW_UNLESS(p.y_max > p.y_min, InputError, "world: guardrail.y_max: expected > y_min, got ",
                    p.y_max);
  MCID_THROW_UNLESS(std::isfinite(p.slope_deg) && p.slope_deg >= 0.0 && p.slope_deg < 90.0,
                    InputError, "world: guardrail.slope_deg: expected a number in [0, 90), got ",
                    p.slope_deg);
  const Eigen::Vector3d n = guardrailPlateNormal(p.slope_deg);
  const Eigen::Vector3d up_slope(n.z(), 0.0,
                                 -n.x());  // along the plate, rising away from the robot
  Eigen::Matrix3d axes;
  axes << up_slope, Eigen::Vector3d::UnitY(), n;  // box z axis = surface normal
  const double length = p.y_max - p.y_min;
  const Eigen::Vector3d surface_mid(p.contact_x, 0.5 * (p.y_min + p.y_max), p.contact_z);

  StaticBox plate;
  plate.name = "slanted_plate";
  plate.size = {p.plate_width, length, p.plate_thickness};
  plate.pose = Eigen::Isometry3d::Identity();
  plate.pose.linear() = axes;
  plate.pose.translation() = surface_mid - 0.5 * p.plate_thickness * n;
  plate.friction = p.plate_friction;
  w.boxes.push_back(plate);

  // The rail carrying the plate, right behind its centre line, and posts down to the floor.
  const double r = p.rail_thickness;
  const Eigen::Vector3d rail_centre = surface_mid - (p.plate_thickness + 0.5 * r) * n;
  w.boxes.push_back(box("guardrail", {r, length, r}, rail_centre, cfg.obstacle_friction, false));
  const double post_height = rail_centre.z() - 0.5 * r;
  const int posts = static_cast<int>(std::floor(length / p.post_spacing)) + 1;
  for (int k = 0; k < posts; ++k)
    w.boxes.push_back(box("guardrail_post_" + std::to_string(k), {r, r, post_height},
                          {rail_centre.x(), p.y_min + k * p.post_spacing, 0.5 * post_height},
                          cfg.obstacle_friction, false));
}

}  // namespace

Eigen::Vector3d guardrailPlateNormal(double slope_deg) {
  const double beta = slope_deg * M_PI / 180.0;
  return {-std::sin(beta), 0.0, std::cos(beta)};
}

WorldGeometry buildWorld(const WorldConfig& config, std::uint64_t seed) {
  WorldGeometry w;
  MCID_THROW_UNLESS(std::isfinite(config.floor_friction) && config.floor_friction >= 0.0,
                    InputError, "world: floor_friction: expected a number >= 0, got ",
                    config.floor_friction);
  MCID_THROW_UNLESS(std::isfinite(config.obstacle_friction) && config.obstacle_friction >= 0.0,
                    InputError, "world: obstacle_friction: expected a number >= 0, got ",
                    config.obstacle_friction);
  addFloor(config, w);
  switch (config.kind) {
    case WorldKind::kFlat:
      break;
    case WorldKind::kScaffold:
      addScaffold(config, w);
      break;
    case WorldKind::kUneven:
      addUneven(config, seed, w);
      break;
    case WorldKind::kGuardrail:
      addGuardrail(config, w);
      break;
  }
  for (const auto& b : config.extra_boxes) {
    MCID_THROW_UNLESS(b.size.allFinite() && b.size.minCoeff() > 0.0, InputError, "world: box '",
                      b.name, "': expected a positive size");
    w.boxes.push_back(b);
  }
  return w;
}

}  // namespace mcid
