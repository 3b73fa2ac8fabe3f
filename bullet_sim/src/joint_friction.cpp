#include "mcid/bullet_sim/joint_friction.hpp"

#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

double stribeckLevel(const JointFrictionParams& p, double omega) {
  return p.kinetic_torque +
         (p.static_torque - p.kinetic_torque) * std::exp(-std::abs(omega / p.breakaway_velocity));
}

double frictionTorque(const JointFrictionParams& p, double omega) {
  if (omega == 0.0) return 0.0;
  const double sign = omega > 0.0 ? 1.0 : -1.0;
  return stribeckLevel(p, omega) * sign + p.viscous * omega;  // eq. 50
}

void validateFriction(const JointFrictionParams& p, const char* what) {
  const bool finite = std::isfinite(p.static_torque) && std::isfinite(p.kinetic_torque) &&
                      std::isfinite(p.viscous) && std::isfinite(p.breakaway_velocity);
  MCID_THROW_UNLESS(finite, InputError, what, ": friction parameters must be finite");
  MCID_THROW_UNLESS(p.kinetic_torque >= 0.0 && p.kinetic_torque <= p.static_torque, InputError,
                    what, ": expected 0 <= kinetic_torque <= static_torque, got kinetic ",
                    p.kinetic_torque, ", static ", p.static_torque);
  MCID_THROW_UNLESS(p.viscous >= 0.0, InputError, what, ": expected viscous >= 0, got ", p.viscous);
  MCID_THROW_UNLESS(p.breakaway_velocity > 0.0, InputError, what,
                    ": expected breakaway_velocity > 0, got ", p.breakaway_velocity);
}

}  // namespace mcid
