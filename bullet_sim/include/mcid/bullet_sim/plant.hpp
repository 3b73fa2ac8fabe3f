#pragma once
// The simulated robot: a Model in a Bullet world, driven by joint torques only, with eq. 50
// joint friction, compliant contact surfaces, and the sensors a robot without joint torque
// sensors has (encoders, 6-axis F/T, IMU). Bullet stays behind the pimpl.
//
//   Plant plant(model, robot, plant_config, buildWorld(world_config, seed), options);
//   plant.reset(q0);
//   loop: plant.measure(m); controller.update(m, tau); plant.setJointTorques(tau); plant.step();

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mcid/bullet_sim/disturbance.hpp"
#include "mcid/bullet_sim/plant_config.hpp"
#include "mcid/bullet_sim/sensor_noise.hpp"
#include "mcid/bullet_sim/world_geometry.hpp"
#include "mcid/control/robot_measurements.hpp"
#include "mcid/model/fwd.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"

namespace mcid {

/// Settings of one simulation run (the robot's physics is in PlantConfig).
struct PlantOptions {
  double time_step = 1e-3;  ///< s, one Bullet step
  std::uint64_t seed = 0;   ///< sensor noise
  SensorNoiseConfig noise;
  JointVelocitySensing joint_velocity;  ///< exact, or from the encoders as a driver does
  /// Plant steps between a torque command and the step it first acts in (0: the next step).
  /// A command sent in control tick k acts from tick k + n with n × (plant steps per tick) here.
  int actuation_latency_steps = 0;
  bool ft_weight_compensation = true;  ///< see Plant::measure
  /// URDF link pairs allowed to collide with each other (self-collision is off otherwise).
  std::vector<std::pair<std::string, std::string>> self_collision_pairs;
  std::vector<Disturbance> disturbances;
  /// The robot surfaces whose contacts are expected (the plan's); a contact of the robot with the
  /// world anywhere else is unexpected (PlantState::unexpected_*). Empty: every robot surface.
  std::vector<std::string> expected_surfaces;
};

/// Ground truth after the last step, in the model's conventions. For logging, fall detection and
/// tests only: a controller never sees it.
struct PlantState {
  double time = 0.0;
  Eigen::VectorXd q;                ///< nq
  Eigen::VectorXd v;                ///< nv
  Eigen::VectorXd joint_torque;     ///< applied torques after clamping, model joint order
  Eigen::VectorXd friction_torque;  ///< eq. 50 torque that acted on each joint (opposes motion)
  Eigen::VectorXd surface_contact;  ///< per RobotConfig surface: 1 in contact, 0 not
  /// Per surface: how many contact points (Bullet manifold points with a positive normal impulse)
  /// carried it in the last step: the plant's real support, against the surface's polygon.
  Eigen::VectorXd surface_contact_points;
  std::vector<Vector6d>
      surface_wrench;      ///< per surface: [f; n about the surface frame origin], world axes
  int clamped_joints = 0;  ///< commands beyond the effort limit (or non-finite) in the last command
  /// A body carrying no contact surface was pressed against a `ground` box in the last step.
  BodyIndex foreign_ground_contact = -1;
  /// Unexpected contacts in the last step, per body: contact points with the world that lie on
  /// no expected surface of the body (PlantOptions::expected_surfaces). The total force (world,
  /// N), the sum of the points' |f| (N), their force-weighted point (world) and the WorldGeometry
  /// box index of the strongest point (-1: no unexpected contact).
  std::vector<Eigen::Vector3d> unexpected_force;
  Eigen::VectorXd unexpected_magnitude;
  std::vector<Eigen::Vector3d> unexpected_point;
  std::vector<int> unexpected_box;
};

class Plant {
 public:
  /// Builds the Bullet world from `world` and the robot from `model` (its URDF parse) and
  /// `robot` (surfaces, sensors). Throws ModelError/ConfigError naming an unknown joint, frame,
  /// surface or link, InputError on bad options.
  Plant(const Model& model,
        const RobotConfig& robot,
        const PlantConfig& config,
        const WorldGeometry& world,
        const PlantOptions& options = {});
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  const Model& model() const;
  const RobotConfig& robotConfig() const;
  const WorldGeometry& world() const;
  double timeStep() const;
  int jointCount() const;

  /// Puts the robot at q (nq) with velocity v (nv; zero if empty) at time 0; zero torques.
  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& v = Eigen::VectorXd());

  /// Joint torque commands (model joint order), held until the next call. Clamped to the URDF
  /// effort limits (non-finite entries become 0); state().clamped_joints counts them. With
  /// actuation latency the command acts `actuation_latency_steps` steps later (the first command
  /// after reset() also stands for the ones before it, so the robot is never left unpowered).
  void setJointTorques(const Eigen::Ref<const Eigen::VectorXd>& tau);

  /// Advances one time step. Allocation-free.
  void step();

  /// The sensors now: encoders (q quantised to counts, q̇ exact or differenced from the counts),
  /// one wrench per RobotConfig::force_sensors entry and the
  /// IMU at RobotConfig::imu.frame, with the configured noise. `out` must be sized
  /// RobotMeasurements(jointCount(), force sensor count). Allocation-free.
  /// F/T: the wrench the part beyond the sensor receives from the environment, about the sensor
  /// origin in the sensor frame, as a robot's F/T driver reports it with the part's static weight
  /// removed: contact wrench minus the part's momentum rate (ft_weight_compensation = false adds
  /// the part's weight back, the raw transmitted wrench).
  void measure(RobotMeasurements& out);

  const PlantState& state() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcid
