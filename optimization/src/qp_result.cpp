#include "mcid/optimization/qp_result.hpp"

namespace mcid {

std::string_view toString(QpStatus status) {
  switch (status) {
    case QpStatus::solved:
      return "solved";
    case QpStatus::infeasible:
      return "infeasible";
    case QpStatus::max_iterations:
      return "max_iterations";
    case QpStatus::time_limit:
      return "time_limit";
    case QpStatus::numerical_error:
      return "numerical_error";
    case QpStatus::invalid_input:
      return "invalid_input";
  }
  return "unknown";
}

std::string_view toString(QpBackend backend) {
  switch (backend) {
    case QpBackend::none:
      return "none";
    case QpBackend::active_set:
      return "active-set";
    case QpBackend::ipopt:
      return "ipopt";
  }
  return "unknown";
}

}  // namespace mcid
