#pragma once
// Seeded Gaussian noise and fixed biases for the sensors (allocation-free per draw).

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mcid/bullet_sim/sensor_noise.hpp"
#include "mcid/core/random.hpp"

namespace mcid::detail {

class NoiseSource {
 public:
  /// `force_sensors`: the F/T sensor names, in RobotConfig order (each gets its figures).
  NoiseSource(const SensorNoiseConfig& config,
              std::uint64_t seed,
              const std::vector<std::string>& force_sensors)
      : config_(config), rng_(seed) {
    for (int i = 0; i < 3; ++i) {
      gyro_bias_[i] = config.gyro_bias * uniformReal(rng_, -1.0, 1.0);
      accelerometer_bias_[i] = config.accelerometer_bias * uniformReal(rng_, -1.0, 1.0);
    }
    for (const auto& name : force_sensors) {
      ForceTorqueChannel channel;
      channel.noise = config.forceTorqueFor(name);
      for (int i = 0; i < 3; ++i)
        channel.force_bias[i] = channel.noise.force_bias * uniformReal(rng_, -1.0, 1.0);
      for (int i = 0; i < 3; ++i)
        channel.torque_bias[i] = channel.noise.torque_bias * uniformReal(rng_, -1.0, 1.0);
      ft_.push_back(channel);
    }
  }

  const SensorNoiseConfig& config() const { return config_; }

  double gaussian(double stddev) { return stddev > 0.0 ? stddev * standardNormal(rng_) : 0.0; }
  Eigen::Vector3d gaussian3(double stddev) {
    return {gaussian(stddev), gaussian(stddev), gaussian(stddev)};
  }
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }
  const Eigen::Vector3d& accelerometerBias() const { return accelerometer_bias_; }
  const ForceTorqueNoise& forceTorque(std::size_t sensor) const { return ft_[sensor].noise; }
  const Eigen::Vector3d& forceBias(std::size_t sensor) const { return ft_[sensor].force_bias; }
  const Eigen::Vector3d& torqueBias(std::size_t sensor) const { return ft_[sensor].torque_bias; }

 private:
  struct ForceTorqueChannel {
    ForceTorqueNoise noise;
    Eigen::Vector3d force_bias = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque_bias = Eigen::Vector3d::Zero();
  };
  SensorNoiseConfig config_;
  std::mt19937_64 rng_;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accelerometer_bias_ = Eigen::Vector3d::Zero();
  std::vector<ForceTorqueChannel> ft_;
};

}  // namespace mcid::detail
