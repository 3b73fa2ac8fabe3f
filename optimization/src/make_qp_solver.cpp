#include <string>

#include "mcid/core/errors.hpp"
#include "mcid/optimization/active_set_solver.hpp"
#include "mcid/optimization/fallback_solver.hpp"
#include "mcid/optimization/ipopt_solver.hpp"

namespace mcid {

std::unique_ptr<QpSolver> makeQpSolver(std::string_view name) {
  if (name == "active-set") return std::make_unique<ActiveSetSolver>();
  if (name == "ipopt") return std::make_unique<IpoptSolver>();
  if (name == "auto")
    return std::make_unique<FallbackSolver>(std::make_unique<ActiveSetSolver>(),
                                            std::make_unique<IpoptSolver>());
  throw InputError("unknown QP solver '" + std::string(name) +
                   "', expected active-set, ipopt or auto");
}

}  // namespace mcid
