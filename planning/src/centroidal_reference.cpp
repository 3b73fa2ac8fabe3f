#include "mcid/planning/centroidal_reference.hpp"

#include <algorithm>
#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

CentroidalReference::CentroidalReference(double sample_period, std::vector<CentroidalState> samples)
    : sample_period_(sample_period), samples_(std::move(samples)) {
  MCID_THROW_UNLESS(sample_period > 0.0 && std::isfinite(sample_period), InputError,
                    "CentroidalReference: sample period must be > 0, got ", sample_period);
  MCID_THROW_UNLESS(!samples_.empty(), InputError, "CentroidalReference: expected samples, got 0");
  for (std::size_t k = 0; k < samples_.size(); ++k)
    MCID_THROW_UNLESS(std::abs(samples_[k].time - static_cast<double>(k) * sample_period) <
                          1e-9 * (1.0 + static_cast<double>(k) * sample_period),
                      InputError, "CentroidalReference: sample ", k, " at t = ", samples_[k].time,
                      ", expected ", static_cast<double>(k) * sample_period);
}

void CentroidalReference::sample(double t, CentroidalState& out) const {
  if (samples_.empty()) {
    out = CentroidalState{};
    return;
  }
  const double u = std::clamp(t, 0.0, duration()) / sample_period_;
  const std::size_t k = std::min(static_cast<std::size_t>(u), samples_.size() - 1);
  if (k + 1 >= samples_.size()) {
    out = samples_.back();
    return;
  }
  const double a = u - static_cast<double>(k);
  const CentroidalState& s0 = samples_[k];
  const CentroidalState& s1 = samples_[k + 1];
  out.time = std::clamp(t, 0.0, duration());
  out.com = s0.com + a * (s1.com - s0.com);
  out.com_velocity = s0.com_velocity + a * (s1.com_velocity - s0.com_velocity);
  out.com_acceleration = s0.com_acceleration + a * (s1.com_acceleration - s0.com_acceleration);
  out.zmp = s0.zmp + a * (s1.zmp - s0.zmp);
  out.virtual_height = s0.virtual_height + a * (s1.virtual_height - s0.virtual_height);
  out.omega = s0.omega + a * (s1.omega - s0.omega);
  out.dcm = s0.dcm + a * (s1.dcm - s0.dcm);
  out.dcm_velocity = s0.dcm_velocity + a * (s1.dcm_velocity - s0.dcm_velocity);
}

}  // namespace mcid
