// mcid.solve_qp (the dense QP of `mcid qp solve`) and mcid.feasible_region (`mcid cfr`).
#include <chrono>
#include <optional>
#include <string>

#include "bindings.hpp"
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "mcid/config/stance_loader.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/optimization/dense_qp.hpp"
#include "mcid/optimization/qp_solver.hpp"
#include "mcid/planning/feasible_region.hpp"

namespace py = pybind11;

namespace mcid::python {

namespace {

using OptionalMatrix = std::optional<Eigen::MatrixXd>;
using OptionalVector = std::optional<Eigen::VectorXd>;

Eigen::VectorXd orConstant(const OptionalVector& v, Eigen::Index size, double value) {
  return v ? *v : Eigen::VectorXd::Constant(size, value);
}

py::dict solveQp(const Eigen::MatrixXd& H,
                 const OptionalVector& g,
                 const OptionalMatrix& A_eq,
                 const OptionalVector& b_eq,
                 const OptionalMatrix& A,
                 const OptionalVector& lb_A,
                 const OptionalVector& ub_A,
                 const OptionalVector& lb,
                 const OptionalVector& ub,
                 const std::string& solver_name) {
  const Eigen::Index n = H.rows();
  MCID_THROW_UNLESS(n > 0, InputError, "QP: H: expected a non-empty square matrix");
  if (solver_name != "active-set" && solver_name != "ipopt" && solver_name != "auto")
    throw InputError("solver: expected active-set, ipopt or auto, got '" + solver_name + "'");
  DenseQp qp;
  qp.H = H;
  qp.g = orConstant(g, n, 0.0);
  qp.A_eq = A_eq ? *A_eq : Eigen::MatrixXd::Zero(0, n);
  qp.b_eq = orConstant(b_eq, qp.A_eq.rows(), 0.0);
  qp.A = A ? *A : Eigen::MatrixXd::Zero(0, n);
  qp.lb_A = orConstant(lb_A, qp.A.rows(), -kQpInfinity);
  qp.ub_A = orConstant(ub_A, qp.A.rows(), kQpInfinity);
  qp.lb = orConstant(lb, n, -kQpInfinity);
  qp.ub = orConstant(ub, n, kQpInfinity);
  validateDenseQp(qp, "QP");
  auto solver = makeQpSolver(solver_name);
  solver->setup(QpStructure::dense(qp.numVariables(), qp.numEqualities(), qp.numInequalities()),
                QpSettings{});
  QpResult r;
  {
    py::gil_scoped_release release;
    r = solver->solve(qp, WarmStart::kNone);
  }
  py::dict out;
  out["status"] = std::string(toString(r.status));
  out["solved"] = r.solved();
  out["x"] = r.x;
  out["objective"] = r.objective;
  out["iterations"] = r.iterations;
  out["solve_us"] = r.solve_us;
  out["kkt"] = py::dict(py::arg("primal") = r.kkt.primal, py::arg("dual") = r.kkt.dual,
                        py::arg("complementarity") = r.kkt.complementarity);
  out["backend"] = std::string(toString(r.backend));
  out["y_eq"] = r.y_eq;
  out["y_A"] = r.y_A;
  out["y_bounds"] = r.y_bounds;
  out["message"] = std::string(r.messageView());
  return out;
}

Eigen::MatrixXd polygonArray(const Polygon2d& polygon) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(polygon.size()), 2);
  for (std::size_t k = 0; k < polygon.size(); ++k)
    out.row(static_cast<Eigen::Index>(k)) = polygon[k].transpose();
  return out;
}

py::dict feasibleRegion(const std::string& stance_file) {
  const StaticStance stance = config::loadStance(stance_file);
  FeasibleRegion region;
  double time_us = 0.0;
  {
    py::gil_scoped_release release;
    const auto t0 = std::chrono::steady_clock::now();
    region = computeFeasibleRegion(stance);
    time_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  py::dict out;
  out["status"] = std::string(toString(region.status));
  out["vertices"] = polygonArray(region.vertices);
  out["outer"] = polygonArray(region.outer);
  out["area"] = region.area();
  out["lps"] = region.lp_count;
  out["time_us"] = time_us;
  return out;
}

}  // namespace

void bindSolvers(py::module_& m) {
  m.def("solve_qp", &solveQp, py::arg("H"), py::arg("g") = py::none(), py::arg("A_eq") = py::none(),
        py::arg("b_eq") = py::none(), py::arg("A") = py::none(), py::arg("lb_A") = py::none(),
        py::arg("ub_A") = py::none(), py::arg("lb") = py::none(), py::arg("ub") = py::none(),
        py::arg("solver") = "active-set",
        R"doc(Solves min ½ xᵀHx + gᵀx  s.t.  A_eq x = b_eq,  lb_A ≤ A x ≤ ub_A,  lb ≤ x ≤ ub.

Missing rows or bounds: none (±inf bounds mean unbounded). solver: "active-set" (in-house),
"ipopt", or "auto" (active-set, then Ipopt). Returns a dict: status, solved, x, objective,
iterations, solve_us, kkt {primal, dual, complementarity}, backend, y_eq, y_A, y_bounds,
message. An infeasible QP is a status, not an exception; malformed data (sizes, NaN,
H not PSD) raises mcid.InputError with the message of `mcid qp solve`.)doc");
  m.def("feasible_region", &feasibleRegion, py::arg("stance"),
        R"doc(The CoM feasible region of a stance file (the STANCE.yaml of `mcid cfr`, e.g.
config/stances/*.yaml): dict with status, vertices (k × 2, counter-clockwise, world xy),
outer, area (m²), lps, time_us.)doc");
}

}  // namespace mcid::python
