#pragma once
// Ipopt (interior point, MUMPS) as the robust reference and fallback QP backend. Tuned for QPs:
// constant Hessian and Jacobians, Mehrotra predictor-corrector, no bound relaxation, warm start
// of primal and dual variables on request; silent on stdout. Ipopt allocates inside solve():
// use it as reference or fallback, not as the per-tick solver.

#include <memory>

#include "mcid/optimization/qp_solver.hpp"

namespace mcid {

class IpoptSolver final : public QpSolver {
 public:
  IpoptSolver();
  ~IpoptSolver() override;
  IpoptSolver(IpoptSolver&&) noexcept;
  IpoptSolver& operator=(IpoptSolver&&) noexcept;

  std::string_view name() const override { return "ipopt"; }
  QpBackend backend() const override { return QpBackend::kIpopt; }
  void setup(const QpStructure& structure, const QpSettings& settings) override;
  const QpResult& solve(const DenseQp& qp, WarmStart warm) override;
  /// Per solve, Ipopt's max_cpu_time is set to this budget, and an iteration callback stops it
  /// once the wall-clock budget is spent (status time_limit).
  void setTimeLimit(double time_limit_us) override;

 private:
  struct Impl;  // Ipopt types stay in src/
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcid
