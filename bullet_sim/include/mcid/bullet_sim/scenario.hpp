#pragma once
// A closed-loop run as plain data, read from config/scenarios/*.yaml by mcid::config::loadScenario.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mcid/bullet_sim/disturbance.hpp"
#include "mcid/bullet_sim/plant.hpp"
#include "mcid/bullet_sim/plant_config.hpp"
#include "mcid/bullet_sim/sensor_noise.hpp"
#include "mcid/bullet_sim/world_config.hpp"
#include "mcid/control/controller_params.hpp"
#include "mcid/control/joint_hold_controller.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"

namespace mcid {

/// Which controller runs and its parameters. `type` selects the factory entry (cmd_run.cpp);
/// each type keeps its own parameter struct here.
struct ControllerConfig {
  std::string type = "hold";
  JointHoldParams hold;
  /// type "wbc": the whole-body controller with a preset (and the scenario's overrides on it),
  /// following a plan file, or holding `support_surfaces` where the initial posture puts them.
  ControllerParams wbc;
  std::string plan_file;  ///< absolute; empty: hold plan
  /// The plan's phases before this one are dropped (e.g. a reach the start posture has done).
  int plan_first_phase = 0;
  std::vector<std::string> support_surfaces;  ///< for the hold plan
  /// Hold plan: σ per support surface (eq. 10), in their order; empty: shared equally.
  std::vector<Eigen::Vector3d> ratios;
};

/// Where the start puts a contact surface (world frame), e.g. a palm on a plate.
struct SurfacePose {
  std::string surface;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

struct InitialState {
  /// Base-frame height above the floor; NaN: the robot's default_base_height.
  double base_height = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector2d base_xy = Eigen::Vector2d::Zero();  ///< m, world
  double yaw = 0.0;                                   ///< rad
  /// Joint name -> angle, on top of the robot's default posture.
  std::vector<std::pair<std::string, double>> posture;
  /// Surfaces to reach by the stance IK (solveStancePosture) from that posture, the soles held
  /// where it puts them; empty: no IK.
  std::vector<SurfacePose> surface_poses;
  /// With surface_poses: where the IK puts the CoM (xy), e.g. over the ZMP that the plan's
  /// ratios ask for; none: wherever the posture puts it.
  std::optional<Eigen::Vector2d> com_xy;
  /// With surface_poses: rad the IK keeps every joint inside its range (see StancePostureSettings).
  double limit_margin = 0.0;
};

struct FallConfig {
  double min_base_height = 0.5;  ///< m: the base-frame origin below this height is a fall
  bool link_contact = true;  ///< a link other than the soles/palms touching the ground is a fall
};

/// The scenario's own success criteria, checked over the whole run (infinite = not checked).
struct SuccessCriteria {
  double max_base_drift = std::numeric_limits<double>::infinity();  ///< m, horizontal, from start
  double max_tilt = std::numeric_limits<double>::infinity();  ///< rad, base z axis vs vertical
  /// Metrics of the summary (the harness's or the controller's) that must not exceed a value,
  /// e.g. {"final_com_error", 0.05}; a metric that is not reported fails the criterion.
  std::vector<std::pair<std::string, double>> metric_limits;
  /// Metrics that must reach a value, e.g. {"unexpected_contacts", 1} for a walk that is there to
  /// meet obstacles; a metric that is not reported fails the criterion.
  std::vector<std::pair<std::string, double>> metric_minimums;
};

struct Scenario {
  std::string name;
  std::string file;        ///< the YAML it was read from
  std::string robot_file;  ///< config/robots/<robot>.yaml, absolute
  RobotConfig robot;
  PlantConfig plant;  ///< the robot's `plant:` section with the scenario's overrides
  WorldConfig world;
  ControllerConfig controller;
  double duration = 10.0;  ///< s
  double plant_hz = 1000.0;
  double control_hz = 1000.0;
  std::uint64_t seed = 0;  ///< terrain and sensor noise
  InitialState initial_state;
  std::vector<Disturbance> disturbances;
  /// The robot configuration's `sensors:` with the scenario's over it (docs/bullet_sim.md);
  /// all zero with `sensors: ideal`.
  SensorNoiseConfig sensor_noise;
  double noise_scale = 1.0;  ///< multiplies every std and bias of sensor_noise
  JointVelocitySensing joint_velocity;
  bool ideal_sensors = false;  ///< the scenario said `sensors: ideal`
  /// F/T readings with the static weight of the part beyond the sensor removed, as a robot's
  /// F/T driver does (docs/bullet_sim.md, sensor conventions); false: the raw transmitted wrench.
  bool ft_weight_compensation = true;
  FallConfig fall;
  SuccessCriteria criteria;
  /// Link pairs that may collide with each other (self-collision is off otherwise).
  std::vector<std::pair<std::string, std::string>> self_collision_pairs;
  /// The preset's QP time budget (qp.time_limit_us, qp.time_limit_fraction) on the wall clock,
  /// as on the robot. false (the default): a simulated run solves every QP to its end, so the
  /// machine's load never changes the physics (an over-budget tick would get the safe command);
  /// its deadline misses are still counted. The budget's own behaviour is proven in closed loop
  /// by tests/control/test_qp_budget_closed_loop.cpp.
  bool wall_clock_qp_budget = false;
};

/// The plant options a scenario asks for: time step, seed, noise (scaled), joint velocities,
/// F/T convention, self-collision pairs, disturbances, and the actuation latency in plant steps.
PlantOptions plantOptionsFor(const Scenario& s);

/// The robot the plant simulates: `controller_model` itself, or with the scenario's model error
/// drawn from its seed (plant.model_error).
Model plantModelFor(const Scenario& s, const Model& controller_model);

}  // namespace mcid
