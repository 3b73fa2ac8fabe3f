#include "mcid/config/controller_params_loader.hpp"

#include <filesystem>

#include "controller_params_reader.hpp"
#include "yaml_node.hpp"

#include "mcid/config/paths.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::config {

namespace {

void readGains(const YamlNode& n, PdGains& g) {
  n.allowOnly({"kp", "kd"});
  g.kp = n.getDouble("kp", g.kp);
  g.kd = n.getDouble("kd", g.kd);
  if (g.kp < 0.0 || g.kd < 0.0) n.fail("gains must be >= 0");
}

double readWeight(const YamlNode& n, double fallback) {
  const double w = n.getDouble("weight", fallback);
  if (w < 0.0) n["weight"].fail("weight must be >= 0");
  return w;
}

template <int N>
void readMask(const YamlNode& n, Eigen::Matrix<double, N, 1>& mask) {
  if (!n.has("mask")) return;
  const Eigen::VectorXd m = n["mask"].asVector(N);
  if ((m.array() < 0.0).any()) n["mask"].fail("mask entries must be >= 0");
  mask = m;
}

void readFrameTask(const YamlNode& n, FrameTaskParams& p, bool allow_frame = false) {
  if (allow_frame)
    n.allowOnly({"kp", "kd", "weight", "mask", "frame", "orientation"});
  else
    n.allowOnly({"kp", "kd", "weight", "mask", "orientation"});
  p.gains.kp = n.getDouble("kp", p.gains.kp);
  p.gains.kd = n.getDouble("kd", p.gains.kd);
  p.weight = readWeight(n, p.weight);
  readMask<6>(n, p.mask);
}

void readContactLink(const YamlNode& n, ContactLinkParams& p) {
  n.allowOnly({"pose", "contact_weight", "support_target", "admittance", "local_cop"});
  if (n.has("pose")) readFrameTask(n["pose"], p.pose);
  p.contact_weight = n.getDouble("contact_weight", p.contact_weight);
  if (p.contact_weight < 0.0) n["contact_weight"].fail("contact_weight must be >= 0");
  p.support_target = n.getEnum("support_target", p.support_target);
  if (n.has("admittance")) {
    const YamlNode a = n["admittance"];
    a.allowOnly({"null_space", "force", "moment", "weight", "mask", "derivative_cutoff_hz",
                 "tangential_force_scale"});
    p.admittance.null_space = a.getBool("null_space", p.admittance.null_space);
    if (a.has("force")) readGains(a["force"], p.admittance.force);
    if (a.has("moment")) readGains(a["moment"], p.admittance.moment);
    p.admittance.weight = readWeight(a, p.admittance.weight);
    readMask<6>(a, p.admittance.mask);
    p.admittance.derivative_cutoff_hz =
        a.getDouble("derivative_cutoff_hz", p.admittance.derivative_cutoff_hz);
    p.admittance.tangential_force_scale =
        a.getDouble("tangential_force_scale", p.admittance.tangential_force_scale);
  }
  if (n.has("local_cop")) {
    const YamlNode c = n["local_cop"];
    c.allowOnly({"weight"});
    p.local_cop.weight = readWeight(c, p.local_cop.weight);
  }
}

void readTasks(const YamlNode& n, ControllerParams& p) {
  n.allowOnly({"posture", "base", "chest", "feet", "hands", "com", "zmp", "force_distribution",
               "angular_momentum"});
  if (n.has("posture")) {
    const YamlNode t = n["posture"];
    t.allowOnly({"kp", "kd", "weight", "target", "joint_masks", "joint_gains"});
    if (t.has("joint_masks")) {
      const YamlNode masks = t["joint_masks"];
      if (!masks.isMap()) masks.fail("expected a map joint name (or prefix*) -> mask value");
      for (const auto& joint : masks.keys())
        p.posture.joint_masks.emplace_back(joint, masks[joint].asDouble());
    }
    if (t.has("joint_gains")) {
      const YamlNode gains = t["joint_gains"];
      if (!gains.isMap()) gains.fail("expected a map joint name (or prefix*) -> {kp, kd}");
      for (const auto& joint : gains.keys()) {
        const YamlNode g = gains[joint];
        g.allowOnly({"kp", "kd"});
        if (!g.has("kp") || !g.has("kd")) g.fail("expected both kp and kd");
        p.posture.joint_gains.emplace_back(joint,
                                           PdGains{g.getDouble("kp", 0.0), g.getDouble("kd", 0.0)});
      }
    }
    const std::string target = t.getString("target", p.posture_from_start ? "start" : "default");
    if (target != "start" && target != "default")
      t["target"].fail("expected 'start' or 'default', got '" + target + "'");
    p.posture_from_start = target == "start";
    p.posture.gains.kp = t.getDouble("kp", p.posture.gains.kp);
    p.posture.gains.kd = t.getDouble("kd", p.posture.gains.kd);
    p.posture.weight = readWeight(t, p.posture.weight);
  }
  // orientation: upright (the plan's yaw) or start (the lean measured at start).
  auto readLean = [](const YamlNode& t, bool& from_start) {
    const std::string o = t.getString("orientation", from_start ? "start" : "upright");
    if (o != "start" && o != "upright")
      t["orientation"].fail("expected 'upright' or 'start', got '" + o + "'");
    from_start = o == "start";
  };
  if (n.has("base")) {
    readFrameTask(n["base"], p.base);
    readLean(n["base"], p.base_lean_from_start);
  }
  if (n.has("chest")) {
    readFrameTask(n["chest"], p.chest, true);
    p.chest_frame = n["chest"].getString("frame", p.chest_frame);
    readLean(n["chest"], p.chest_lean_from_start);
  }
  if (n.has("feet")) readContactLink(n["feet"], p.feet);
  if (n.has("hands")) readContactLink(n["hands"], p.hands);
  if (n.has("com")) {
    const YamlNode t = n["com"];
    t.allowOnly({"weight", "mask", "height_kp", "height_kd"});
    p.com.weight = readWeight(t, p.com.weight);
    readMask<3>(t, p.com.mask);
    p.com.height_gains.kp = t.getDouble("height_kp", p.com.height_gains.kp);
    p.com.height_gains.kd = t.getDouble("height_kd", p.com.height_gains.kd);
  }
  if (n.has("zmp")) {
    const YamlNode t = n["zmp"];
    t.allowOnly({"weight", "mask"});
    p.zmp.weight = readWeight(t, p.zmp.weight);
    readMask<3>(t, p.zmp.mask);
  }
  if (n.has("force_distribution")) {
    const YamlNode t = n["force_distribution"];
    t.allowOnly({"weight"});
    p.force_distribution.weight = readWeight(t, p.force_distribution.weight);
  }
  if (n.has("angular_momentum")) {
    const YamlNode t = n["angular_momentum"];
    t.allowOnly({"gain", "weight", "mask"});
    p.angular_momentum.gain = t.getDouble("gain", p.angular_momentum.gain);
    p.angular_momentum.weight = readWeight(t, p.angular_momentum.weight);
    readMask<3>(t, p.angular_momentum.mask);
  }
}

void readTorqueLaw(const YamlNode& n, TorqueLawParams& p) {
  n.allowOnly({"gain", "lambda", "integral", "rotor_inertia", "rotor_inertia_joints"});
  p.gain = n.getEnum("gain", p.gain);
  p.lambda = n.getDouble("lambda", p.lambda);
  if (p.lambda <= 0.0) n["lambda"].fail("lambda must be > 0");
  p.integral_enabled = n.getBool("integral", p.integral_enabled);
  p.rotor_inertia = n.getDouble("rotor_inertia", p.rotor_inertia);
  if (p.rotor_inertia < 0.0) n["rotor_inertia"].fail("rotor_inertia must be >= 0");
  if (n.has("rotor_inertia_joints")) {
    const YamlNode joints = n["rotor_inertia_joints"];
    if (!joints.isMap()) joints.fail("expected a map joint name (or prefix*) -> kg·m²");
    p.rotor_inertia_joints.clear();
    for (const auto& joint : joints.keys()) {
      const double value = joints[joint].asDouble();
      if (value < 0.0) joints[joint].fail("rotor inertia must be >= 0");
      p.rotor_inertia_joints.emplace_back(joint, value);
    }
  }
}

void readAntiWindup(const YamlNode& n, AntiWindupParams& p) {
  n.allowOnly({"enabled", "torque_fraction", "max_base_linear_acceleration",
               "max_base_angular_acceleration_deg", "rescale_velocity_error"});
  p.enabled = n.getBool("enabled", p.enabled);
  p.rescale_velocity_error = n.getBool("rescale_velocity_error", p.rescale_velocity_error);
  p.torque_fraction = n.getDouble("torque_fraction", p.torque_fraction);
  if (!(p.torque_fraction > 0.0 && p.torque_fraction <= 1.0))
    n["torque_fraction"].fail("torque_fraction must be in (0, 1]");
  if (n.has("max_base_linear_acceleration"))
    p.max_base_linear_acceleration = n["max_base_linear_acceleration"].asVector(3);
  if (n.has("max_base_angular_acceleration_deg"))
    p.max_base_angular_acceleration_deg = n["max_base_angular_acceleration_deg"].asVector(3);
}

void readDcm(const YamlNode& n, DcmBalanceParams& p) {
  n.allowOnly({"enabled", "poles", "zmp_response_rate", "integral_limit", "max_zmp_modification"});
  p.enabled = n.getBool("enabled", p.enabled);
  if (n.has("poles")) {
    p.poles = n["poles"].asVector(3);
    if ((p.poles.array() <= 0.0).any()) n["poles"].fail("poles must be > 0 (placed at -pole)");
  }
  p.zmp_response_rate = n.getDouble("zmp_response_rate", p.zmp_response_rate);
  p.integral_limit = n.getDouble("integral_limit", p.integral_limit);
  p.max_zmp_modification = n.getDouble("max_zmp_modification", p.max_zmp_modification);
}

void readSelfCollision(const YamlNode& n, SelfCollisionParams& p) {
  n.allowOnly({"pairs", "influence_distance", "safety_distance", "damping", "horizon"});
  if (n.has("pairs")) {
    const YamlNode pairs = n["pairs"];
    p.pairs.clear();
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const YamlNode pair = pairs.at(i);
      if (pair.size() != 2) pair.fail("expected a pair [body_a, body_b]");
      p.pairs.emplace_back(pair.at(0).asString(), pair.at(1).asString());
    }
  }
  p.influence_distance = n.getDouble("influence_distance", p.influence_distance);
  p.safety_distance = n.getDouble("safety_distance", p.safety_distance);
  p.damping = n.getDouble("damping", p.damping);
  p.horizon = n.getDouble("horizon", p.horizon);
}

}  // namespace

std::string controllerPresetPath(const std::string& name) {
  return (std::filesystem::path(dataRoot()) / "config" / "controllers" / (name + ".yaml")).string();
}

ControllerParams loadControllerParams(const std::string& yaml_path,
                                      const std::vector<std::string>& overrides) {
  YamlNode root = YamlNode::loadFile(yaml_path);
  applyOverrides(root, overrides);
  return readControllerParams(root);
}

ControllerParams readControllerParams(const YamlNode& root) {
  root.allowOnly({"preset", "tasks", "torque_law", "anti_windup", "dcm", "estimator",
                  "joint_limits", "self_collision", "qp", "transitions", "safety",
                  "measurement_check", "torque_limit_fraction", "diagnostics"});
  ControllerParams p;
  p.preset = root.getString("preset", p.preset);
  if (root.has("tasks")) readTasks(root["tasks"], p);
  if (root.has("torque_law")) readTorqueLaw(root["torque_law"], p.torque_law);
  if (root.has("anti_windup")) readAntiWindup(root["anti_windup"], p.anti_windup);
  if (root.has("dcm")) readDcm(root["dcm"], p.dcm);
  if (root.has("estimator")) {
    const YamlNode e = root["estimator"];
    e.allowOnly({"alpha1", "alpha2", "gamma", "anchor", "yaw", "accelerometer_calibration_time"});
    p.estimator.tilt.alpha1 = e.getDouble("alpha1", p.estimator.tilt.alpha1);
    p.estimator.tilt.alpha2 = e.getDouble("alpha2", p.estimator.tilt.alpha2);
    p.estimator.tilt.gamma = e.getDouble("gamma", p.estimator.tilt.gamma);
    p.estimator.yaw_source = e.getEnum("yaw", p.estimator.yaw_source);
    p.estimator.anchor = e.getEnum("anchor", p.estimator.anchor);
    p.estimator.accelerometer_calibration_time =
        e.getDouble("accelerometer_calibration_time", p.estimator.accelerometer_calibration_time);
    if (!(p.estimator.accelerometer_calibration_time >= 0.0))
      e["accelerometer_calibration_time"].fail("expected a number of seconds >= 0");
  }
  if (root.has("joint_limits")) {
    const YamlNode j = root["joint_limits"];
    j.allowOnly({"position_margin", "position_horizon", "velocity_horizon", "velocity_fraction"});
    p.joint_limits.position_margin = j.getDouble("position_margin", p.joint_limits.position_margin);
    p.joint_limits.position_horizon =
        j.getDouble("position_horizon", p.joint_limits.position_horizon);
    p.joint_limits.velocity_horizon =
        j.getDouble("velocity_horizon", p.joint_limits.velocity_horizon);
    p.joint_limits.velocity_fraction =
        j.getDouble("velocity_fraction", p.joint_limits.velocity_fraction);
  }
  if (root.has("self_collision")) readSelfCollision(root["self_collision"], p.self_collision);
  if (root.has("diagnostics")) {
    const YamlNode d = root["diagnostics"];
    d.allowOnly({"task_shares"});
    if (d.has("task_shares")) {
      const YamlNode joints = d["task_shares"];
      for (std::size_t i = 0; i < joints.size(); ++i)
        p.task_share_joints.push_back(joints.at(i).asString());
    }
  }
  if (root.has("qp")) {
    const YamlNode q = root["qp"];
    q.allowOnly({"solver", "regularization", "release_regularization", "max_iterations",
                 "time_limit_us", "time_limit_fraction", "secondary_min_us", "ipopt_tolerance",
                 "contact_consistency", "contact_acceleration_bound", "contact_hold_tolerance",
                 "contact_hold_min_force"});
    p.qp.solver = q.getString("solver", p.qp.solver);
    if (p.qp.solver != "auto" && p.qp.solver != "active-set" && p.qp.solver != "ipopt")
      q["solver"].fail("expected auto, active-set or ipopt, got '" + p.qp.solver + "'");
    p.qp.regularization = q.getDouble("regularization", p.qp.regularization);
    p.qp.release_regularization =
        q.getDouble("release_regularization", p.qp.release_regularization);
    p.qp.contact_consistency = q.getEnum("contact_consistency", p.qp.contact_consistency);
    p.qp.contact_acceleration_bound =
        q.getDouble("contact_acceleration_bound", p.qp.contact_acceleration_bound);
    if (p.qp.contact_consistency == ContactConsistency::kBoundedSlack
            ? !(p.qp.contact_acceleration_bound > 0.0)
            : p.qp.contact_acceleration_bound != 0.0)
      q[q.has("contact_acceleration_bound") ? "contact_acceleration_bound" : "contact_consistency"]
          .fail(
              "contact_acceleration_bound must be > 0 with contact_consistency: bounded_slack "
              "and 0 otherwise (contact_consistency is " +
              std::string(toString(p.qp.contact_consistency)) + ")");
    p.qp.contact_hold_tolerance =
        q.getDouble("contact_hold_tolerance", p.qp.contact_hold_tolerance);
    if (!(p.qp.contact_hold_tolerance > 0.0))
      q["contact_hold_tolerance"].fail("contact_hold_tolerance must be > 0");
    p.qp.contact_hold_min_force =
        q.getDouble("contact_hold_min_force", p.qp.contact_hold_min_force);
    if (!(p.qp.contact_hold_min_force >= 0.0))
      q["contact_hold_min_force"].fail("contact_hold_min_force must be >= 0 (N)");
    p.qp.settings.max_iterations = q.getInt("max_iterations", p.qp.settings.max_iterations);
    p.qp.settings.time_limit_us = q.getDouble("time_limit_us", p.qp.settings.time_limit_us);
    if (p.qp.settings.time_limit_us < 0.0)
      q["time_limit_us"].fail("time_limit_us must be >= 0 (0: time_limit_fraction applies)");
    p.qp_time_limit_fraction = q.getDouble("time_limit_fraction", p.qp_time_limit_fraction);
    if (!(p.qp_time_limit_fraction >= 0.0))
      q["time_limit_fraction"].fail("time_limit_fraction must be >= 0 (0: no budget)");
    p.qp.settings.secondary_min_us =
        q.getDouble("secondary_min_us", p.qp.settings.secondary_min_us);
    if (!(p.qp.settings.secondary_min_us >= 0.0))
      q["secondary_min_us"].fail("secondary_min_us must be >= 0");
    p.qp.settings.ipopt_tolerance = q.getDouble("ipopt_tolerance", p.qp.settings.ipopt_tolerance);
    if (!(p.qp.settings.ipopt_tolerance > 0.0))
      q["ipopt_tolerance"].fail("ipopt_tolerance must be > 0");
  }
  if (root.has("transitions")) {
    const YamlNode t = root["transitions"];
    t.allowOnly({"ramp_time", "contact_force_threshold", "hand_contact_force_threshold",
                 "max_phase_shift", "catch_up_time", "descent_speed",
                 "measured_zmp_min_weight_fraction", "centroidal_replan"});
    p.transitions.ramp_time = t.getDouble("ramp_time", p.transitions.ramp_time);
    p.transitions.contact_force_threshold =
        t.getDouble("contact_force_threshold", p.transitions.contact_force_threshold);
    p.transitions.hand_contact_force_threshold =
        t.getDouble("hand_contact_force_threshold", p.transitions.hand_contact_force_threshold);
    if (!(p.transitions.contact_force_threshold > 0.0))
      t["contact_force_threshold"].fail("contact_force_threshold must be > 0 N");
    if (!(p.transitions.hand_contact_force_threshold > 0.0))
      t["hand_contact_force_threshold"].fail("hand_contact_force_threshold must be > 0 N");
    p.transitions.max_phase_shift = t.getDouble("max_phase_shift", p.transitions.max_phase_shift);
    p.transitions.catch_up_time = t.getDouble("catch_up_time", p.transitions.catch_up_time);
    if (!(p.transitions.catch_up_time > 0.0))
      t["catch_up_time"].fail("catch_up_time must be > 0 s");
    p.transitions.descent_speed = t.getDouble("descent_speed", p.transitions.descent_speed);
    if (!(p.transitions.descent_speed >= 0.0))
      t["descent_speed"].fail("descent_speed must be >= 0 m/s");
    p.transitions.measured_zmp_min_weight_fraction = t.getDouble(
        "measured_zmp_min_weight_fraction", p.transitions.measured_zmp_min_weight_fraction);
    if (!(p.transitions.measured_zmp_min_weight_fraction >= 0.0 &&
          p.transitions.measured_zmp_min_weight_fraction <= 1.0))
      t["measured_zmp_min_weight_fraction"].fail("must be in [0, 1]");
    if (t.has("centroidal_replan")) {
      const YamlNode r = t["centroidal_replan"];
      r.allowOnly({"enabled", "dcm_time_constant", "max_zmp_shift", "zmp_smoothing_time",
                   "height_bandwidth", "support_bound", "support_margin", "dcm_follows_clock"});
      CentroidalReplanSettings& c = p.transitions.centroidal_replan;
      c.enabled = r.getBool("enabled", c.enabled);
      c.dcm_time_constant = r.getDouble("dcm_time_constant", c.dcm_time_constant);
      if (!(c.dcm_time_constant > 0.0)) r["dcm_time_constant"].fail("must be > 0 s");
      c.max_zmp_shift = r.getDouble("max_zmp_shift", c.max_zmp_shift);
      if (!(c.max_zmp_shift >= 0.0)) r["max_zmp_shift"].fail("must be >= 0 m");
      c.zmp_smoothing_time = r.getDouble("zmp_smoothing_time", c.zmp_smoothing_time);
      if (!(c.zmp_smoothing_time > 0.0)) r["zmp_smoothing_time"].fail("must be > 0 s");
      c.height_bandwidth = r.getDouble("height_bandwidth", c.height_bandwidth);
      if (!(c.height_bandwidth > 0.0)) r["height_bandwidth"].fail("must be > 0 1/s");
      c.support_bound = r.getBool("support_bound", c.support_bound);
      c.support_margin = r.getDouble("support_margin", c.support_margin);
      c.dcm_follows_clock = r.getBool("dcm_follows_clock", c.dcm_follows_clock);
      if (!(c.support_margin >= 0.0)) r["support_margin"].fail("must be >= 0 m");
    }
  }
  if (root.has("safety")) {
    const YamlNode s = root["safety"];
    s.allowOnly({"decay_time", "joint_damping"});
    p.safe_command.decay_time = s.getDouble("decay_time", p.safe_command.decay_time);
    p.safe_command.joint_damping = s.getDouble("joint_damping", p.safe_command.joint_damping);
  }
  if (root.has("measurement_check")) {
    const YamlNode m = root["measurement_check"];
    m.allowOnly({"position_margin", "velocity_factor", "max_force", "max_torque",
                 "max_acceleration", "max_angular_velocity", "max_time_step"});
    auto& c = p.measurement_check;
    c.position_margin = m.getDouble("position_margin", c.position_margin);
    c.velocity_factor = m.getDouble("velocity_factor", c.velocity_factor);
    c.max_force = m.getDouble("max_force", c.max_force);
    c.max_torque = m.getDouble("max_torque", c.max_torque);
    c.max_acceleration = m.getDouble("max_acceleration", c.max_acceleration);
    c.max_angular_velocity = m.getDouble("max_angular_velocity", c.max_angular_velocity);
    c.max_time_step = m.getDouble("max_time_step", c.max_time_step);
  }
  p.torque_limit_fraction = root.getDouble("torque_limit_fraction", p.torque_limit_fraction);
  if (!(p.torque_limit_fraction > 0.0 && p.torque_limit_fraction <= 1.0))
    root["torque_limit_fraction"].fail("must be in (0, 1]");
  return p;
}

}  // namespace mcid::config
