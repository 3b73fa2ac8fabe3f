// 02: solve a QP with mcid's in-house active-set solver, and the same QP with Ipopt:
//   min ½ xᵀHx + gᵀx  s.t.  A_eq x = b_eq,  lb_A ≤ A x ≤ ub_A,  lb ≤ x ≤ ub.
// Here: the point of the plane x0 + x1 + x2 = 1 closest to (1, 2, 1), with x1 ≤ 0.2 and x2 ≥ 0.3.
#include <cmath>
#include <iostream>

#include "mcid/optimization/dense_qp.hpp"
#include "mcid/optimization/qp_solver.hpp"

int main() {
  mcid::DenseQp qp = mcid::DenseQp::zeros(3, 1, 0);
  qp.H = Eigen::Matrix3d::Identity();
  qp.g = Eigen::Vector3d(-1.0, -2.0, -1.0);  // ½|x|² − (1, 2, 1)·x
  qp.A_eq << 1.0, 1.0, 1.0;
  qp.b_eq << 1.0;
  qp.ub[1] = 0.2;
  qp.lb[2] = 0.3;
  mcid::validateDenseQp(qp, "example QP");  // throws mcid::InputError naming what is wrong

  Eigen::VectorXd x_active_set;
  for (const char* name : {"active-set", "ipopt"}) {
    const auto solver = mcid::makeQpSolver(name);
    solver->setup(mcid::QpStructure::dense(3, 1, 0), mcid::QpSettings{});
    const mcid::QpResult& r = solver->solve(qp, mcid::WarmStart::kNone);
    std::cout << name << ": " << mcid::toString(r.status) << ", x = " << r.x.transpose()
              << ", objective " << r.objective << ", " << r.iterations << " iterations, KKT "
              << r.kkt.primal << " / " << r.kkt.dual << "\n";
    if (!r.solved()) return 1;
    if (x_active_set.size() == 0)
      x_active_set = r.x;
    else if ((r.x - x_active_set).norm() > 1e-6)
      return 1;
  }
  // By hand: without the bounds the answer is (0, 1, 0); x1 ≤ 0.2 becomes active and x0, x2
  // share the rest equally: (0.4, 0.2, 0.4), where x2 ≥ 0.3 holds without being active.
  return (x_active_set - Eigen::Vector3d(0.4, 0.2, 0.4)).norm() < 1e-8 ? 0 : 1;
}
