#include "mcid/bullet_sim/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"
#include "mcid/model/com.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"

namespace mcid {

namespace {
/// Heading of the base frame's x axis about the world z axis (q: model convention).
double baseYaw(const Eigen::VectorXd& q) {
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}
}  // namespace

ClosedLoop::ClosedLoop(Plant& plant, Controller& controller, const ClosedLoopOptions& options)
    : plant_(plant),
      controller_(controller),
      options_(options),
      measurements_(plant.jointCount(), static_cast<int>(plant.robotConfig().force_sensors.size())),
      output_(plant.jointCount()),
      unexpected_(plant.model(), plant.world()) {
  MCID_THROW_UNLESS(std::isfinite(options.duration) && options.duration > 0.0, InputError,
                    "closed loop: duration: expected a positive number, got ", options.duration);
  MCID_THROW_UNLESS(std::isfinite(options.control_hz) && options.control_hz > 0.0, InputError,
                    "closed loop: control_hz: expected a positive number, got ",
                    options.control_hz);
  const double ratio = 1.0 / (plant.timeStep() * options.control_hz);
  MCID_THROW_UNLESS(ratio >= 1.0 - 1e-9 && std::abs(ratio - std::round(ratio)) < 1e-6, InputError,
                    "closed loop: the plant rate (", 1.0 / plant.timeStep(),
                    " Hz) must be an integer multiple of control_hz (", options.control_hz, " Hz)");
  steps_per_tick_ = static_cast<int>(std::round(ratio));
  total_ticks_ = static_cast<long>(std::llround(options.duration * options.control_hz));
}

void ClosedLoop::registerPlantSignals() {
  const Model& model = plant_.model();
  const PlantState& s = plant_.state();
  const RobotConfig& robot = plant_.robotConfig();
  const std::vector<std::string>& joints = model.jointNames();
  const int nj = model.jointCount();
  const int base_q = model.hasFloatingBase() ? 7 : 0, base_v = model.hasFloatingBase() ? 6 : 0;
  registry_.addScalar("time", &time_);
  if (model.hasFloatingBase()) {
    registry_.addVector("base", s.q.data(), 7, {"x", "y", "z", "qx", "qy", "qz", "qw"});
    registry_.addVector("base_vel", s.v.data(), 6, {"vx", "vy", "vz", "wx", "wy", "wz"});
  }
  registry_.addVector("q", s.q.data() + base_q, nj, joints);
  registry_.addVector("qd", s.v.data() + base_v, nj, joints);
  registry_.addVector("tau", s.joint_torque.data(), nj, joints);
  registry_.addVector("tau_friction", s.friction_torque.data(), nj, joints);
  for (std::size_t i = 0; i < robot.force_sensors.size(); ++i) {
    const std::string& name = robot.force_sensors[i].name;
    registry_.addVector(name, measurements_.wrenches[i].force.data(), 3, {"fx", "fy", "fz"});
    registry_.addVector(name, measurements_.wrenches[i].torque.data(), 3, {"tx", "ty", "tz"});
  }
  registry_.addVector("imu_quat", measurements_.imu.orientation.coeffs().data(), 4,
                      {"x", "y", "z", "w"});
  registry_.addVector("imu_gyro", measurements_.imu.angular_velocity.data(), 3, {"x", "y", "z"});
  registry_.addVector("imu_acc", measurements_.imu.linear_acceleration.data(), 3, {"x", "y", "z"});
  std::vector<std::string> surfaces;
  for (const auto& surface : robot.surfaces) surfaces.push_back(surface.name);
  registry_.addVector("contact", s.surface_contact.data(), static_cast<int>(surfaces.size()),
                      surfaces);
  registry_.addVector("contact_points", s.surface_contact_points.data(),
                      static_cast<int>(surfaces.size()), surfaces);
  registry_.addVector("true_com", true_com_.data(), 3, {"x", "y", "z"});
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    registry_.addVector("true_" + surfaces[i],
                        true_surface_position_.col(static_cast<Eigen::Index>(i)).data(), 3,
                        {"x", "y", "z"});
    registry_.addVector("true_" + surfaces[i],
                        true_surface_rpy_.col(static_cast<Eigen::Index>(i)).data(), 3,
                        {"roll", "pitch", "yaw"});
    // The plant's contact wrench on the surface (world axes, about the surface frame's origin):
    // the replay's force arrows, and a ground truth for the F/T-based estimates.
    registry_.addVector("true_" + surfaces[i], s.surface_wrench[i].data(), 6,
                        {"fx", "fy", "fz", "nx", "ny", "nz"});
  }
  registry_.addScalar("clamped_joints", &clamped_joints_);
  // Unexpected contacts in the tick's last plant step: how many links, their summed |f|, and the
  // strongest one (model body index as `mcid inspect --json` lists bodies, -1: none) and where.
  registry_.addScalar("unexpected_links", &log_unexpected_links_);
  registry_.addScalar("unexpected_force", &log_unexpected_force_);
  registry_.addScalar("unexpected_link", &log_unexpected_link_);
  registry_.addVector("unexpected_point", log_unexpected_point_.data(), 3, {"x", "y", "z"});
}

void ClosedLoop::updateGroundTruth() {
  forwardKinematics(plant_.model(), *truth_, plant_.state().q);
  computeCenterOfMass(plant_.model(), *truth_);
  true_com_ = truth_->com_position;
  for (std::size_t i = 0; i < surface_frames_.size(); ++i) {
    const Transform X = framePose(plant_.model(), *truth_, surface_frames_[i]);
    const auto col = static_cast<Eigen::Index>(i);
    true_surface_position_.col(col) = X.translation;
    const Eigen::Matrix3d& R = X.rotation;
    true_surface_rpy_.col(col) << std::atan2(R(2, 1), R(2, 2)),
        std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0));
  }
}

void ClosedLoop::start() {
  MCID_THROW_UNLESS(!started_, InputError, "closed loop: start() called twice");
  truth_ = std::make_unique<Data>(plant_.model());
  for (const auto& surface : plant_.robotConfig().surfaces)
    surface_frames_.push_back(plant_.model().frameIndex(surface.frame));
  true_surface_position_ =
      Eigen::MatrixXd::Zero(3, static_cast<Eigen::Index>(surface_frames_.size()));
  true_surface_rpy_ = true_surface_position_;
  updateGroundTruth();
  plant_.measure(measurements_);
  controller_.start(measurements_);
  registerPlantSignals();
  controller_.registerLogSignals(registry_);
  log_ = LogBuffer(registry_.size(), std::max(1, options_.log_chunk_rows));
  evaluator_ = RunEvaluator(registry_.names());
  row_.assign(static_cast<std::size_t>(registry_.size()), 0.0);
  const Eigen::VectorXd& q = plant_.state().q;
  if (plant_.model().hasFloatingBase()) {
    start_xy_ = q.head<2>();
    start_yaw_ = baseYaw(q);
  }
  time_ = plant_.state().time;
  started_ = true;
}

void ClosedLoop::checkFall() {
  if (fell_) return;
  const PlantState& s = plant_.state();
  if (plant_.model().hasFloatingBase() && s.q[2] < options_.fall.min_base_height) {
    fell_ = true;
    fall_reason_ = "base height " + std::to_string(s.q[2]) + " m below " +
                   std::to_string(options_.fall.min_base_height) + " m";
  } else if (options_.fall.link_contact && s.foreign_ground_contact >= 0) {
    fell_ = true;
    fall_reason_ =
        "link '" + plant_.model().body(s.foreign_ground_contact).name + "' touched the ground";
  }
  if (fell_) fall_time_ = s.time;
}

bool ClosedLoop::tick() {
  MCID_THROW_UNLESS(started_, InputError, "closed loop: tick() before start()");
  if (fell_ || ticks_ >= total_ticks_) return false;
  plant_.measure(measurements_);
  status_ = controller_.update(measurements_, output_);
  plant_.setJointTorques(output_.joint_torques);
  const PlantState& s = plant_.state();
  time_ = s.time;
  clamped_joints_ = s.clamped_joints;
  if (s.clamped_joints > 0) ++clamped_ticks_;
  if (plant_.model().hasFloatingBase()) updateGroundTruth();
  log_.push(registry_);
  registry_.sample(row_.data());
  evaluator_.observe(row_.data(), status_);
  for (int i = 0; i < steps_per_tick_ && !fell_; ++i) {
    plant_.step();
    unexpected_.update(s, plant_.timeStep());
    checkFall();
  }
  log_unexpected_links_ = unexpected_.linksInContact();
  log_unexpected_force_ = unexpected_.force();
  log_unexpected_link_ = unexpected_.strongestLink();
  if (log_unexpected_link_ >= 0.0) log_unexpected_point_ = unexpected_.strongestPoint();
  if (plant_.model().hasFloatingBase()) {
    const Eigen::Vector3d p = s.q.head<3>();
    const Eigen::Quaterniond quat(s.q[6], s.q[3], s.q[4], s.q[5]);
    const double cos_tilt = quat.normalized().toRotationMatrix()(2, 2);
    max_drift_ = std::max(max_drift_, (p.head<2>() - start_xy_).norm());
    max_tilt_ = std::max(max_tilt_, std::acos(std::clamp(cos_tilt, -1.0, 1.0)));
    yaw_deviation_ = std::remainder(baseYaw(s.q) - start_yaw_, 2.0 * M_PI);
    max_yaw_deviation_ = std::max(max_yaw_deviation_, std::abs(yaw_deviation_));
    min_base_height_ = std::min(min_base_height_, p.z());
  }
  ++ticks_;
  time_ = s.time;
  return !fell_ && ticks_ < total_ticks_;
}

RunSummary ClosedLoop::run(const std::function<void(double)>& on_progress,
                           const std::function<void(const LogBuffer&)>& on_log) {
  if (!started_) start();
  const auto begin = std::chrono::steady_clock::now();
  const long report_every = std::max(1L, total_ticks_ / 100);
  bool running = ticks_ < total_ticks_ && !fell_;
  while (running) {
    if (log_.full()) {
      if (on_log) on_log(log_);
      log_.clear();
    }
    running = tick();
    if (on_progress && (ticks_ % report_every == 0 || !running))
      on_progress(static_cast<double>(ticks_) / static_cast<double>(total_ticks_));
  }
  if (on_log && log_.rows() > 0) on_log(log_);
  log_.clear();
  wall_time_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return summary();
}

RunSummary ClosedLoop::summary() const {
  RunSummary r;
  r.fell = fell_;
  r.fall_time = fall_time_;
  r.fall_reason = fall_reason_;
  r.sim_time = plant_.state().time;
  r.wall_time = wall_time_;
  if (max_drift_ > options_.criteria.max_base_drift) {
    r.criteria_met = false;
    r.criteria_failure = "base drifted " + std::to_string(max_drift_) + " m > " +
                         std::to_string(options_.criteria.max_base_drift) + " m";
  } else if (max_tilt_ > options_.criteria.max_tilt) {
    r.criteria_met = false;
    r.criteria_failure = "base tilted " + std::to_string(max_tilt_ * 180.0 / M_PI) + " deg > " +
                         std::to_string(options_.criteria.max_tilt * 180.0 / M_PI) + " deg";
  }
  const PlantState& s = plant_.state();
  r.metrics = {
      {"real_time_factor", wall_time_ > 0.0 ? r.sim_time / wall_time_ : 0.0},
      {"control_hz", options_.control_hz},
      {"plant_hz", 1.0 / plant_.timeStep()},
      {"ticks", static_cast<double>(ticks_)},
      {"max_base_drift", max_drift_},
      {"max_tilt_deg", max_tilt_ * 180.0 / M_PI},
      {"min_base_height", plant_.model().hasFloatingBase() ? min_base_height_ : 0.0},
      {"final_base_height", plant_.model().hasFloatingBase() ? s.q[2] : 0.0},
      {"clamped_ticks", static_cast<double>(clamped_ticks_)},
      // The heading change of the base from the start (the paper's yaw deviation after the
      // unexpected contacts, section 5.1; the shipped walks keep their heading).
      {"max_yaw_deviation_deg", max_yaw_deviation_ * 180.0 / M_PI},
      {"final_yaw_deviation_deg", yaw_deviation_ * 180.0 / M_PI},
      {"unexpected_contacts", static_cast<double>(unexpected_.episodes())},
      {"unexpected_contact_first_time",
       unexpected_.firstTime() >= 0.0 ? unexpected_.firstTime() : std::nan("")},
      {"unexpected_contact_impulse", unexpected_.impulse()},
      {"unexpected_contact_max_force", unexpected_.maxForce()},
  };
  r.unexpected_contacts = unexpected_.records();
  evaluator_.appendMetrics(r.metrics);
  auto find = [&](const std::string& name) {
    return std::find_if(r.metrics.begin(), r.metrics.end(),
                        [&](const auto& m) { return m.first == name; });
  };
  for (const auto& [name, limit] : options_.criteria.metric_limits) {
    if (!r.criteria_met) break;
    const auto it = find(name);
    if (it == r.metrics.end()) {
      r.criteria_met = false;
      r.criteria_failure = "metric '" + name + "' was not reported";
    } else if (!(it->second <= limit)) {
      r.criteria_met = false;
      r.criteria_failure =
          name + " = " + std::to_string(it->second) + " > " + std::to_string(limit);
    }
  }
  for (const auto& [name, minimum] : options_.criteria.metric_minimums) {
    if (!r.criteria_met) break;
    const auto it = find(name);
    if (it == r.metrics.end()) {
      r.criteria_met = false;
      r.criteria_failure = "metric '" + name + "' was not reported";
    } else if (!(it->second >= minimum)) {
      r.criteria_met = false;
      r.criteria_failure =
          name + " = " + std::to_string(it->second) + " < " + std::to_string(minimum);
    }
  }
  return r;
}

}  // namespace mcid
