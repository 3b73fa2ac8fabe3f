#pragma once
// Seeded Gaussian noise and fixed biases for the sensors (allocation-free per draw).

#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mcid/bullet_sim/sensor_noise.hpp"
#include "mcid/core/random.hpp"

namespace mcid::detail {

class NoiseSource {
 public:
  NoiseSource(const SensorNoiseConfig& config, std::uint64_t seed, int force_sensor_count)
      : config_(config), rng_(seed) {
    for (int i = 0; i < 3; ++i) {
      gyro_bias_[i] = config.gyro_bias * uniformReal(rng_, -1.0, 1.0);
      accelerometer_bias_[i] = config.accelerometer_bias * uniformReal(rng_, -1.0, 1.0);
    }
    force_bias_.resize(static_cast<std::size_t>(force_sensor_count));
    for (auto& b : force_bias_)
      for (int i = 0; i < 3; ++i) b[i] = config.force_bias * uniformReal(rng_, -1.0, 1.0);
  }

  const SensorNoiseConfig& config() const { return config_; }

  double gaussian(double stddev) { return stddev > 0.0 ? stddev * standardNormal(rng_) : 0.0; }
  Eigen::Vector3d gaussian3(double stddev) {
    return {gaussian(stddev), gaussian(stddev), gaussian(stddev)};
  }
  const Eigen::Vector3d& gyroBias() const { return gyro_bias_; }
  const Eigen::Vector3d& accelerometerBias() const { return accelerometer_bias_; }
  const Eigen::Vector3d& forceBias(std::size_t sensor) const { return force_bias_[sensor]; }

 private:
  SensorNoiseConfig config_;
  std::mt19937_64 rng_;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accelerometer_bias_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> force_bias_;
};

}  // namespace mcid::detail
