#include "mcid/bullet_sim/scenario.hpp"

#include <cmath>

#include "mcid/bullet_sim/model_error.hpp"

namespace mcid {

PlantOptions plantOptionsFor(const Scenario& s) {
  PlantOptions o;
  o.time_step = 1.0 / s.plant_hz;
  o.seed = s.seed;
  o.noise = s.sensor_noise.scaled(s.noise_scale);
  o.joint_velocity = s.joint_velocity;
  o.ft_weight_compensation = s.ft_weight_compensation;
  o.self_collision_pairs = s.self_collision_pairs;
  o.disturbances = s.disturbances;
  const int steps_per_tick = static_cast<int>(std::lround(s.plant_hz / s.control_hz));
  o.actuation_latency_steps = s.plant.actuation_latency_ticks * steps_per_tick;
  return o;
}

Model plantModelFor(const Scenario& s, const Model& controller_model) {
  if (!s.plant.model_error.any()) return controller_model;
  return perturbedModel(controller_model, s.plant.model_error, s.seed);
}

}  // namespace mcid
