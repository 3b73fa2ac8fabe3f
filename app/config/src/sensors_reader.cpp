#include "sensors_reader.hpp"

#include "plant_config_reader.hpp"

namespace mcid::config {

namespace {

void readForceTorque(const YamlNode& n, ForceTorqueNoise& f) {
  f.force_std = nonNegative(n, "force_std", f.force_std);
  f.torque_std = nonNegative(n, "torque_std", f.torque_std);
  f.force_bias = nonNegative(n, "force_bias", f.force_bias);
  f.torque_bias = nonNegative(n, "torque_bias", f.torque_bias);
}

void readEncoders(const YamlNode& n, SensorNoiseConfig& noise, JointVelocitySensing& velocity) {
  n.allowOnly(
      {"resolution", "position_std", "velocity_std", "velocity_from", "velocity_cutoff_hz"});
  noise.encoder_resolution = nonNegative(n, "resolution", noise.encoder_resolution);
  noise.joint_position_std = nonNegative(n, "position_std", noise.joint_position_std);
  noise.joint_velocity_std = nonNegative(n, "velocity_std", noise.joint_velocity_std);
  const std::string from =
      n.getString("velocity_from", velocity.from_encoders ? "encoders" : "simulator");
  if (from == "encoders")
    velocity.from_encoders = true;
  else if (from == "simulator")
    velocity.from_encoders = false;
  else
    n["velocity_from"].fail("expected 'encoders' or 'simulator', got '" + from + "'");
  velocity.cutoff_hz = nonNegative(n, "velocity_cutoff_hz", velocity.cutoff_hz);
}

void readImu(const YamlNode& n, SensorNoiseConfig& c) {
  n.allowOnly(
      {"gyro_std", "gyro_bias", "accelerometer_std", "accelerometer_bias", "orientation_std"});
  c.gyro_std = nonNegative(n, "gyro_std", c.gyro_std);
  c.gyro_bias = nonNegative(n, "gyro_bias", c.gyro_bias);
  c.accelerometer_std = nonNegative(n, "accelerometer_std", c.accelerometer_std);
  c.accelerometer_bias = nonNegative(n, "accelerometer_bias", c.accelerometer_bias);
  c.orientation_std = nonNegative(n, "orientation_std", c.orientation_std);
}

}  // namespace

void readSensors(const YamlNode& n, const RobotConfig& robot, Scenario& s) {
  if (n.isNull()) return;
  if (n.isScalar()) {
    if (n.asString() != "ideal")
      n.fail(
          "expected 'ideal' or a map (ft_weight_compensation, noise_scale, encoders, "
          "force_torque, imu), got '" +
          n.asString() + "'");
    s.sensor_noise = {};
    s.joint_velocity = {};
    s.ideal_sensors = true;
    return;
  }
  if (n.has("noise"))
    n["noise"].fail(
        "replaced by sensors.encoders, sensors.force_torque and sensors.imu "
        "(docs/bullet_sim.md, Sensors)");
  n.allowOnly({"ft_weight_compensation", "noise_scale", "encoders", "force_torque", "imu"});
  s.ideal_sensors = false;
  s.ft_weight_compensation = n.getBool("ft_weight_compensation", s.ft_weight_compensation);
  s.noise_scale = nonNegative(n, "noise_scale", s.noise_scale);
  SensorNoiseConfig& c = s.sensor_noise;
  if (n.has("encoders")) readEncoders(n["encoders"], c, s.joint_velocity);
  if (n.has("imu")) readImu(n["imu"], c);
  if (n.has("force_torque")) {
    const YamlNode ft = n["force_torque"];
    ft.allowOnly({"force_std", "torque_std", "force_bias", "torque_bias", "sensors"});
    readForceTorque(ft, c.force_torque);
    if (ft.has("sensors")) {
      const YamlNode sensors = ft["sensors"];
      if (!sensors.isMap()) sensors.fail("expected a map F/T sensor name -> noise figures");
      for (const auto& name : sensors.keys()) {
        const YamlNode one = sensors[name];
        bool known = false;
        for (const auto& f : robot.force_sensors) known = known || f.name == name;
        if (!known) one.fail("unknown force sensor '" + name + "'");
        one.allowOnly({"force_std", "torque_std", "force_bias", "torque_bias"});
        ForceTorqueNoise f = c.forceTorqueFor(name);  // unspecified keys: the default's
        readForceTorque(one, f);
        bool replaced = false;
        for (auto& [sensor, value] : c.force_torque_overrides)
          if (sensor == name) value = f, replaced = true;
        if (!replaced) c.force_torque_overrides.emplace_back(name, f);
      }
    }
  }
}

}  // namespace mcid::config
