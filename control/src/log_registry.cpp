#include "mcid/control/log_registry.hpp"

#include "mcid/core/errors.hpp"

namespace mcid {

void LogRegistry::addScalar(const std::string& name, const double* value) {
  MCID_THROW_UNLESS(value != nullptr, InputError, "LogRegistry: signal '", name, "' is null");
  names_.push_back(name);
  sources_.push_back(value);
}

void LogRegistry::addVector(const std::string& name,
                            const double* data,
                            int size,
                            const std::vector<std::string>& labels) {
  MCID_THROW_UNLESS(labels.empty() || static_cast<int>(labels.size()) == size, InputError,
                    "LogRegistry: signal '", name, "': expected ", size, " labels, got ",
                    labels.size());
  for (int i = 0; i < size; ++i) {
    const std::string suffix =
        labels.empty() ? std::to_string(i) : labels[static_cast<std::size_t>(i)];
    addScalar(name + "_" + suffix, data + i);
  }
}

void LogRegistry::sample(double* row) const {
  for (std::size_t i = 0; i < sources_.size(); ++i) row[i] = *sources_[i];
}

}  // namespace mcid
