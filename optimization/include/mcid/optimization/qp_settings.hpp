#pragma once
// Settings shared by the QP backends. Tolerances are set against the smallest task weight (1),
// not the largest (1e10): they are relative to each row's own floating-point scale.

namespace mcid {

struct QpSettings {
  int max_iterations = 1000;       ///< active-set changes (in-house) or interior-point iterations
  double time_limit_us = 0.0;      ///< wall-clock cap per solve; 0 = none
  double primal_tolerance = 1e-9;  ///< constraint violation, relative to max(1, |b|, Σ|a_j x_j|)
  double dependency_tolerance = 1e-10;  ///< a row is dependent when its new direction is this
                                        ///< small relative to itself (redundant rows)
  double ipopt_tolerance = 1e-10;       ///< Ipopt's `tol` (scaled NLP error)
  int ipopt_max_iterations = 200;  ///< Mehrotra needs 10–40 on feasible QPs; more means trouble
  bool check_input = true;         ///< reject NaN / lb > ub per solve (status invalid_input)
  bool compute_kkt = true;         ///< fill QpResult::kkt after each solve
};

}  // namespace mcid
