// The solver library on its own (mcid::optimization without mcid::model): a tiny QP,
// min ½‖x − (1, 2)‖² s.t. x0 + x1 = 1, solved by the in-house active-set method.
#include <cmath>
#include <iostream>

#include "mcid/optimization/dense_qp.hpp"
#include "mcid/optimization/qp_settings.hpp"
#include "mcid/optimization/qp_solver.hpp"
#include "mcid/optimization/qp_structure.hpp"

int main() {
  mcid::DenseQp qp = mcid::DenseQp::zeros(2, 1, 0);
  qp.H.setIdentity();
  qp.g << -1.0, -2.0;
  qp.A_eq << 1.0, 1.0;
  qp.b_eq << 1.0;
  const auto solver = mcid::makeQpSolver("active-set");
  solver->setup(mcid::QpStructure::dense(2, 1, 0), mcid::QpSettings{});
  const mcid::QpResult& result = solver->solve(qp, mcid::WarmStart::kNone);
  std::cout << "solver only: " << solver->name() << " x = " << result.x.transpose() << "\n";
  // Solution: x = (0, 1).
  return result.solved() && std::abs(result.x[0]) < 1e-9 && std::abs(result.x[1] - 1.0) < 1e-9 ? 0
                                                                                               : 1;
}
