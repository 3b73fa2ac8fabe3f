#include "mcid/bullet_sim/plant.hpp"

#include <algorithm>
#include <cmath>

#include "bullet_robot.hpp"
#include "bullet_world.hpp"
#include "contact_sensing.hpp"
#include "noise_source.hpp"
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include "mcid/core/errors.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"

namespace mcid {

namespace {

struct ForceSensor {
  FrameIndex frame = 0;
  BodyIndex body = 0;  // the part beyond the sensor is approximated by the sensor frame's body
  Vector6d previous_momentum = Vector6d::Zero();
  Vector6d momentum_rate = Vector6d::Zero();  // world, about the world origin
};

struct ResolvedDisturbance {
  Disturbance spec;
  BodyIndex body = 0;
  FrameIndex frame = 0;
};

}  // namespace

struct Plant::Impl {
  Impl(const Model& m,
       const RobotConfig& r,
       const PlantConfig& c,
       const WorldGeometry& w,
       const PlantOptions& o)
      : model(m),
        robot(r),
        config(c),
        options(o),
        world(w),
        bullet(m.gravity(), c.solver_iterations, w),
        robot_bt(bullet, m, r, c, o.self_collision_pairs),
        data(m),
        contacts(m.bodyCount(), static_cast<int>(r.surfaces.size())),
        noise(o.noise, o.seed, forceSensorNames(r)) {
    MCID_THROW_UNLESS(std::isfinite(o.time_step) && o.time_step > 0.0, InputError,
                      "plant: time_step: expected a positive number, got ", o.time_step);
    MCID_THROW_UNLESS(o.actuation_latency_steps >= 0 && o.actuation_latency_steps <= 1000,
                      InputError, "plant: actuation_latency_steps: expected 0..1000, got ",
                      o.actuation_latency_steps);
    MCID_THROW_UNLESS(std::isfinite(o.joint_velocity.cutoff_hz) && o.joint_velocity.cutoff_hz >= 0,
                      InputError, "plant: joint velocity cutoff_hz: expected a number >= 0, got ",
                      o.joint_velocity.cutoff_hz);
    MCID_THROW_UNLESS(std::isfinite(o.noise.encoder_resolution) && o.noise.encoder_resolution >= 0,
                      InputError, "plant: encoder_resolution: expected a number >= 0, got ",
                      o.noise.encoder_resolution);
    body_has_surface.assign(static_cast<std::size_t>(m.bodyCount()), 0);
    for (const std::string& name : o.expected_surfaces)
      MCID_THROW_UNLESS(r.surfaceIndex(name) >= 0, InputError, "plant: expected surface '", name,
                        "' is not a surface of robot '", r.name, "'");
    for (const auto& s : r.surfaces) {
      const FrameIndex f = m.frameIndex(s.frame, "robot surface '" + s.name + "'");
      const bool expected = o.expected_surfaces.empty() ||
                            std::find(o.expected_surfaces.begin(), o.expected_surfaces.end(),
                                      s.name) != o.expected_surfaces.end();
      surfaces.push_back({m.frame(f).body, {}, expected});
      surface_frames.push_back(f);
      body_has_surface[static_cast<std::size_t>(m.frame(f).body)] = 1;
    }
    for (const auto& s : r.force_sensors) {
      ForceSensor fs;
      fs.frame = m.frameIndex(s.frame, "force sensor '" + s.name + "'");
      fs.body = m.frame(fs.frame).body;
      force_sensors.push_back(fs);
    }
    imu_frame = m.frameIndex(r.imu.frame, "imu");
    for (std::size_t i = 0; i < o.disturbances.size(); ++i) {
      const Disturbance& d = o.disturbances[i];
      MCID_THROW_UNLESS(d.force.allFinite() && std::isfinite(d.start) && std::isfinite(d.duration),
                        InputError, "disturbances[", i, "]: expected finite numbers");
      const FrameIndex f = m.frameIndex(d.link, "disturbances[" + std::to_string(i) + "].link");
      disturbances.push_back({d, m.frame(f).body, f});
    }
    const int nj = m.jointCount();
    tau.setZero(nj);
    command.setZero(nj);
    command_ring.assign(static_cast<std::size_t>(o.actuation_latency_steps) + 1,
                        Eigen::VectorXd::Zero(nj));
    encoder_position.setZero(nj);
    encoder_previous.setZero(nj);
    encoder_velocity.setZero(nj);
    state.q = neutralConfiguration(m);
    state.v.setZero(m.nv());
    state.joint_torque.setZero(nj);
    state.friction_torque.setZero(nj);
    state.surface_contact.setZero(static_cast<Eigen::Index>(r.surfaces.size()));
    state.surface_contact_points.setZero(static_cast<Eigen::Index>(r.surfaces.size()));
    state.surface_wrench.assign(r.surfaces.size(), Vector6d::Zero());
    const auto bodies = static_cast<std::size_t>(m.bodyCount());
    state.unexpected_force.assign(bodies, Eigen::Vector3d::Zero());
    state.unexpected_magnitude.setZero(m.bodyCount());
    state.unexpected_point.assign(bodies, Eigen::Vector3d::Zero());
    state.unexpected_box.assign(bodies, -1);
  }

  /// Kinematics and finite differences after the state changed by `dt` (0 on reset).
  void refresh(double dt) {
    robot_bt.getState(state.q, state.v);
    forwardKinematics(model, data, state.q, state.v);
    for (std::size_t s = 0; s < surfaces.size(); ++s)
      surfaces[s].pose = framePose(model, data, surface_frames[s]);
    const Eigen::Vector3d imu_velocity = frameVelocity(model, data, imu_frame).head<3>();
    imu_acceleration = dt > 0.0 ? Eigen::Vector3d((imu_velocity - imu_previous_velocity) / dt)
                                : Eigen::Vector3d::Zero();
    imu_previous_velocity = imu_velocity;
    sampleEncoders(dt);
    for (auto& fs : force_sensors) {
      const std::size_t b = static_cast<std::size_t>(fs.body);
      const Vector6d momentum = data.body_inertia[b] * data.body_velocity[b];
      fs.momentum_rate =
          dt > 0.0 ? Vector6d((momentum - fs.previous_momentum) / dt) : Vector6d::Zero();
      fs.previous_momentum = momentum;
    }
  }

  /// The encoders' counts after the state changed by `dt`, and the velocity a joint driver makes
  /// of them: backward difference, first-order low-pass (0 on reset: the exact velocity).
  void sampleEncoders(double dt) {
    const SensorNoiseConfig& n = noise.config();
    const int base_q = model.hasFloatingBase() ? 7 : 0, base_v = model.hasFloatingBase() ? 6 : 0;
    const double resolution = n.encoder_resolution;
    const double cutoff = options.joint_velocity.cutoff_hz;
    const double alpha = cutoff > 0.0 && dt > 0.0 ? dt / (dt + 1.0 / (2.0 * M_PI * cutoff)) : 1.0;
    for (Eigen::Index j = 0; j < encoder_position.size(); ++j) {
      double reading = state.q[base_q + j] + noise.gaussian(n.joint_position_std);
      if (resolution > 0.0) reading = resolution * std::round(reading / resolution);
      encoder_position[j] = reading;
      if (dt > 0.0)
        encoder_velocity[j] += alpha * ((reading - encoder_previous[j]) / dt - encoder_velocity[j]);
      else
        encoder_velocity[j] = state.v[base_v + j];
      encoder_previous[j] = reading;
    }
  }

  static std::vector<std::string> forceSensorNames(const RobotConfig& r) {
    std::vector<std::string> names;
    for (const auto& s : r.force_sensors) names.push_back(s.name);
    return names;
  }

  /// The colliding self-collision pairs must start apart: an overlap would be resolved by one
  /// violent depenetration impulse (coarse boxes, e.g. a torso box around the shoulders).
  void checkSelfCollisionPairsApart() {
    if (options.self_collision_pairs.empty()) return;
    btMultiBodyDynamicsWorld& w = bullet.world();
    w.performDiscreteCollisionDetection();
    btDispatcher& dispatcher = *w.getDispatcher();
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const BodyIndex a = robot_bt.bodyOf(manifold->getBody0());
      const BodyIndex b = robot_bt.bodyOf(manifold->getBody1());
      if (a < 0 || b < 0) continue;
      double depth = 0.0;
      for (int i = 0; i < manifold->getNumContacts(); ++i)
        depth = std::min(depth, static_cast<double>(manifold->getContactPoint(i).getDistance()));
      MCID_THROW_UNLESS(depth > -1e-3, InputError, "plant: self-collision pair (",
                        model.body(a).name, ", ", model.body(b).name, ") overlaps by ",
                        -1e3 * depth,
                        " mm at the start posture: drop the pair or move the limbs apart");
    }
  }

  const Model& model;
  RobotConfig robot;
  PlantConfig config;
  PlantOptions options;
  WorldGeometry world;
  detail::BulletWorld bullet;
  detail::BulletRobot robot_bt;
  Data data;
  detail::ContactSensing contacts;
  detail::NoiseSource noise;
  std::vector<detail::SensedSurface> surfaces;
  std::vector<FrameIndex> surface_frames;
  std::vector<char> body_has_surface;
  std::vector<ForceSensor> force_sensors;
  FrameIndex imu_frame = 0;
  std::vector<ResolvedDisturbance> disturbances;
  Eigen::Vector3d imu_previous_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d imu_acceleration = Eigen::Vector3d::Zero();
  Eigen::VectorXd tau;      // acting in the current step
  Eigen::VectorXd command;  // the last command (clamped)
  // Actuation latency: the commands of the last n + 1 steps; the oldest acts.
  std::vector<Eigen::VectorXd> command_ring;
  std::size_t ring_head = 0;
  bool command_seen = false;  // since reset()
  Eigen::VectorXd encoder_position, encoder_previous, encoder_velocity;
  PlantState state;
};

Plant::Plant(const Model& model,
             const RobotConfig& robot,
             const PlantConfig& config,
             const WorldGeometry& world,
             const PlantOptions& options)
    : impl_(std::make_unique<Impl>(model, robot, config, world, options)) {
  reset(impl_->state.q);
}

Plant::~Plant() = default;

const Model& Plant::model() const { return impl_->model; }
const RobotConfig& Plant::robotConfig() const { return impl_->robot; }
const WorldGeometry& Plant::world() const { return impl_->world; }
double Plant::timeStep() const { return impl_->options.time_step; }
int Plant::jointCount() const { return impl_->model.jointCount(); }
const PlantState& Plant::state() const { return impl_->state; }

void Plant::reset(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  Impl& p = *impl_;
  checkConfiguration(p.model, q, "plant: q");
  const Eigen::VectorXd v0 = v.size() == 0 ? Eigen::VectorXd::Zero(p.model.nv()) : v;
  checkVelocity(p.model, v0, "plant: v");
  p.robot_bt.setState(q, v0);
  p.tau.setZero();
  p.command.setZero();
  for (auto& c : p.command_ring) c.setZero();
  p.ring_head = 0;
  p.command_seen = false;
  p.state.time = 0.0;
  p.state.joint_torque.setZero();
  p.state.friction_torque.setZero();
  p.state.surface_contact.setZero();
  p.state.surface_contact_points.setZero();
  for (auto& w : p.state.surface_wrench) w.setZero();
  p.state.clamped_joints = 0;
  p.state.foreign_ground_contact = -1;
  for (auto& f : p.state.unexpected_force) f.setZero();
  p.state.unexpected_magnitude.setZero();
  std::fill(p.state.unexpected_box.begin(), p.state.unexpected_box.end(), -1);
  p.refresh(0.0);
  for (auto& w : p.contacts.body_wrench) w.setZero();
  p.checkSelfCollisionPairsApart();
}

void Plant::setJointTorques(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  Impl& p = *impl_;
  MCID_CHECK_SIZE("plant: joint torques", tau.size(), p.model.jointCount());
  const Eigen::VectorXd& effort = p.model.effortLimits();
  int clamped = 0;
  for (Eigen::Index j = 0; j < tau.size(); ++j) {
    double t = tau[j];
    if (!std::isfinite(t)) {
      t = 0.0;
      ++clamped;
    } else if (std::abs(t) > effort[j]) {
      t = std::copysign(effort[j], t);
      ++clamped;
    }
    p.command[j] = t;
  }
  if (!p.command_seen)
    for (auto& c : p.command_ring) c = p.command;
  p.command_seen = true;
  p.command_ring[p.ring_head] = p.command;
  // What the next step applies: the command of actuation_latency_steps steps ago.
  p.state.joint_torque = p.command_ring[(p.ring_head + 1) % p.command_ring.size()];
  p.state.clamped_joints = clamped;
}

void Plant::step() {
  Impl& p = *impl_;
  const double dt = p.options.time_step;
  p.command_ring[p.ring_head] = p.command;  // held (zero-order) until the next command
  p.ring_head = (p.ring_head + 1) % p.command_ring.size();
  p.tau = p.command_ring[p.ring_head];  // the oldest: written actuation_latency_steps steps ago
  p.state.joint_torque = p.tau;
  computeMassMatrix(p.model, p.data);  // kinematics are those of the current state (refresh)
  p.robot_bt.beginStep(p.tau, p.data.M);
  for (const auto& d : p.disturbances)
    if (d.spec.activeAt(p.state.time))
      p.robot_bt.addForce(d.body, d.spec.force, framePose(p.model, p.data, d.frame).translation);
  p.bullet.step(dt);
  p.state.time += dt;
  p.refresh(dt);
  p.contacts.sense(*p.bullet.world().getDispatcher(), p.robot_bt, p.world, p.surfaces, dt);
  p.robot_bt.frictionTorques(dt, p.state.friction_torque);
  p.state.foreign_ground_contact = -1;
  for (BodyIndex b = 0; b < p.model.bodyCount(); ++b) {
    const std::size_t i = static_cast<std::size_t>(b);
    if (p.contacts.body_touches_ground[i] && !p.body_has_surface[i] &&
        p.state.foreign_ground_contact < 0)
      p.state.foreign_ground_contact = b;
    p.state.unexpected_force[i] = p.contacts.unexpected_force[i];
    p.state.unexpected_magnitude[b] = p.contacts.unexpected_magnitude[i];
    p.state.unexpected_point[i] = p.contacts.unexpected_point[i];
    p.state.unexpected_box[i] = p.contacts.unexpected_box[i];
  }
  for (std::size_t s = 0; s < p.surfaces.size(); ++s) {
    p.state.surface_contact[static_cast<Eigen::Index>(s)] = p.contacts.surface_in_contact[s];
    p.state.surface_contact_points[static_cast<Eigen::Index>(s)] = p.contacts.surface_points[s];
    const Vector6d& W = p.contacts.body_wrench[static_cast<std::size_t>(p.surfaces[s].body)];
    Vector6d& out = p.state.surface_wrench[s];
    out.head<3>() = W.head<3>();
    out.tail<3>() = W.tail<3>() - p.surfaces[s].pose.translation.cross(W.head<3>());
  }
}

void Plant::measure(RobotMeasurements& out) {
  Impl& p = *impl_;
  const int nj = p.model.jointCount();
  const int base_v = p.model.hasFloatingBase() ? 6 : 0;
  MCID_CHECK_SIZE("measurements: joint_position", out.joint_position.size(), nj);
  MCID_CHECK_SIZE("measurements: joint_velocity", out.joint_velocity.size(), nj);
  MCID_CHECK_SIZE("measurements: wrenches", out.wrenches.size(), p.force_sensors.size());
  detail::NoiseSource& noise = p.noise;
  const SensorNoiseConfig& n = noise.config();
  out.time = p.state.time;
  const bool differenced = p.options.joint_velocity.from_encoders;
  for (int j = 0; j < nj; ++j) {
    out.joint_position[j] = p.encoder_position[j];
    out.joint_velocity[j] = (differenced ? p.encoder_velocity[j] : p.state.v[base_v + j]) +
                            noise.gaussian(n.joint_velocity_std);
  }
  // IMU: orientation, gyro and specific force in the IMU frame.
  const Transform X_WI = framePose(p.model, p.data, p.imu_frame);
  const Vector6d V_I = frameVelocity(p.model, p.data, p.imu_frame);
  Eigen::Quaterniond R_WI(X_WI.rotation);
  if (n.orientation_std > 0.0) {
    const Eigen::Vector3d e = noise.gaussian3(n.orientation_std);
    if (e.norm() > 0.0) R_WI = Eigen::AngleAxisd(e.norm(), e.normalized()) * R_WI;
  }
  out.imu.orientation = R_WI.normalized();
  out.imu.angular_velocity =
      X_WI.rotation.transpose() * V_I.tail<3>() + noise.gyroBias() + noise.gaussian3(n.gyro_std);
  out.imu.linear_acceleration =
      X_WI.rotation.transpose() * (p.imu_acceleration - p.model.gravity()) +
      noise.accelerometerBias() + noise.gaussian3(n.accelerometer_std);
  // F/T: environment wrench on the part beyond the sensor minus its momentum rate (its weight
  // compensated), moved to the sensor origin and expressed in the sensor frame.
  for (std::size_t s = 0; s < p.force_sensors.size(); ++s) {
    const ForceSensor& fs = p.force_sensors[s];
    const std::size_t b = static_cast<std::size_t>(fs.body);
    Vector6d W = p.contacts.body_wrench[b] - fs.momentum_rate;  // about the world origin
    if (!p.options.ft_weight_compensation) {
      const double m = p.model.body(fs.body).inertia.mass;
      const Eigen::Vector3d weight = m * p.model.gravity();
      W.head<3>() += weight;
      W.tail<3>() += p.data.body_com[b].cross(weight);
    }
    const Transform X_WS = framePose(p.model, p.data, fs.frame);
    const Eigen::Vector3d moment_at_sensor = W.tail<3>() - X_WS.translation.cross(W.head<3>());
    const ForceTorqueNoise& ft = noise.forceTorque(s);
    out.wrenches[s].force = X_WS.rotation.transpose() * W.head<3>() + noise.forceBias(s) +
                            noise.gaussian3(ft.force_std);
    out.wrenches[s].torque = X_WS.rotation.transpose() * moment_at_sensor + noise.torqueBias(s) +
                             noise.gaussian3(ft.torque_std);
  }
}

}  // namespace mcid
