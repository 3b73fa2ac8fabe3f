#include "mcid/bullet_sim/model_error.hpp"

#include <cmath>
#include <random>

#include "mcid/core/errors.hpp"
#include "mcid/core/random.hpp"

namespace mcid {

Model perturbedModel(const Model& model, const ModelErrorConfig& error, std::uint64_t seed) {
  for (const double e : {error.mass, error.com, error.inertia})
    MCID_THROW_UNLESS(std::isfinite(e) && e >= 0.0 && e < 1.0, InputError,
                      "model error: expected relative errors in [0, 1), got ", e);
  // Its own stream (not the sensor noise's): a run's robot does not change with its noise.
  std::mt19937_64 rng(seed ^ 0x6d6f64656c457272ULL);
  auto unit = [&rng] { return uniformReal(rng, -1.0, 1.0); };
  std::vector<Body> bodies = model.bodies();
  for (Body& b : bodies) {
    SpatialInertia& I = b.inertia;
    const double mass_factor = 1.0 + error.mass * unit();
    const double inertia_factor = 1.0 + error.inertia * unit();
    const Eigen::Vector3d com_offset(unit(), unit(), unit());
    if (I.mass <= 0.0) continue;
    const double gyration = std::sqrt(std::max(0.0, I.inertia.trace()) / (2.0 * I.mass));
    I.com += error.com * gyration * com_offset;
    I.mass *= mass_factor;
    I.inertia *= inertia_factor;  // the same factor on every principal moment keeps I_c valid
  }
  return Model(model.name(), std::move(bodies), model.frames(), model.gravity());
}

}  // namespace mcid
