#include "mcid/planning/com_trajectory_optimizer.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>
#include <nlopt.h>

namespace mcid {

namespace {

// Scaled variables y = Lᵀ x with L Lᵀ ≈ the cost's Hessian (Gauss-Newton, banded): the
// least-squares cost is nearly isotropic in y, which the smoothing term's 1e-10 s⁴ weight makes
// it anything but in x. Natural ordering keeps the band (no fill).
class Scaling {
 public:
  explicit Scaling(const Eigen::SparseMatrix<double>& H) { llt_.compute(H); }
  bool ok() const { return llt_.info() == Eigen::Success; }
  Eigen::VectorXd toX(const Eigen::VectorXd& y) const { return llt_.matrixU().solve(y); }
  Eigen::VectorXd toY(const Eigen::VectorXd& x) const { return llt_.matrixU() * x; }
  /// ∂f/∂y = L⁻¹ ∂f/∂x.
  Eigen::VectorXd gradientToY(const Eigen::VectorXd& g) const { return llt_.matrixL().solve(g); }

 private:
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> llt_;
};

struct Run {
  const ComTrajectoryProblem* problem = nullptr;
  const Scaling* scaling = nullptr;
  const std::vector<int>* working = nullptr;
  int evaluations = 0;
};

double nloptCost(unsigned n, const double* y, double* grad, void* data) {
  Run& run = *static_cast<Run*>(data);
  ++run.evaluations;
  const Eigen::VectorXd x = run.scaling->toX(Eigen::Map<const Eigen::VectorXd>(y, n));
  if (grad == nullptr) return run.problem->cost(x);
  Eigen::VectorXd g;
  const double c = run.problem->cost(x, &g);
  Eigen::Map<Eigen::VectorXd>(grad, n) = run.scaling->gradientToY(g);
  return c;
}

void nloptConstraints(
    unsigned m, double* result, unsigned n, const double* y, double* grad, void* data) {
  Run& run = *static_cast<Run*>(data);
  const Eigen::VectorXd x = run.scaling->toX(Eigen::Map<const Eigen::VectorXd>(y, n));
  Eigen::VectorXd values;
  run.problem->constraints(x, *run.working, values, grad);
  Eigen::Map<Eigen::VectorXd>(result, m) = values;
  if (grad == nullptr) return;
  for (unsigned k = 0; k < m; ++k) {  // each row: (L⁻¹ ∂g/∂xᵀ)ᵀ
    Eigen::Map<Eigen::VectorXd> row(grad + static_cast<std::size_t>(k) * n, n);
    row = run.scaling->gradientToY(Eigen::VectorXd(row));
  }
}

const char* resultName(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "stopval reached";
    case NLOPT_FTOL_REACHED:
      return "ftol reached";
    case NLOPT_XTOL_REACHED:
      return "xtol reached";
    case NLOPT_MAXEVAL_REACHED:
      return "maxeval reached";
    case NLOPT_MAXTIME_REACHED:
      return "maxtime reached";
    case NLOPT_FAILURE:
      return "failure";
    case NLOPT_INVALID_ARGS:
      return "invalid arguments";
    case NLOPT_OUT_OF_MEMORY:
      return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff limited";
    case NLOPT_FORCED_STOP:
      return "forced stop";
    default:
      return "unknown";
  }
}

bool converged(nlopt_result r) {
  return r == NLOPT_SUCCESS || r == NLOPT_FTOL_REACHED || r == NLOPT_XTOL_REACHED ||
         r == NLOPT_ROUNDOFF_LIMITED;
}

nlopt_opt lbfgs(int n, const ComTrajectorySettings& settings) {
  nlopt_opt opt = nlopt_create(NLOPT_LD_LBFGS, static_cast<unsigned>(n));
  nlopt_set_ftol_rel(opt, settings.relative_tolerance);
  nlopt_set_maxeval(opt, settings.max_evaluations);
  nlopt_set_vector_storage(opt, static_cast<unsigned>(settings.lbfgs_memory));
  return opt;
}

// Unconstrained L-BFGS from x, in the scaled variables (NLopt leaves the best point found in y,
// also when it stops on roundoff).
nlopt_result solveUnconstrained(Run& run,
                                const ComTrajectorySettings& settings,
                                Eigen::VectorXd& x) {
  Eigen::VectorXd y = run.scaling->toY(x);
  nlopt_opt opt = lbfgs(run.problem->variableCount(), settings);
  nlopt_set_min_objective(opt, nloptCost, &run);
  double cost = 0.0;
  const nlopt_result r = nlopt_optimize(opt, y.data(), &cost);
  nlopt_destroy(opt);
  x = run.scaling->toX(y);
  return r;
}

// The working set's constraints g ≤ 0 by NLopt's constrained algorithm, from x.
nlopt_result solveConstrained(Run& run, const ComTrajectorySettings& settings, Eigen::VectorXd& x) {
  const int n = run.problem->variableCount();
  using Algorithm = ComTrajectorySettings::ConstrainedAlgorithm;
  const Algorithm a = settings.constrained_algorithm;
  nlopt_opt opt = nlopt_create(a == Algorithm::kMma     ? NLOPT_LD_MMA
                               : a == Algorithm::kCcsaq ? NLOPT_LD_CCSAQ
                                                        : NLOPT_AUGLAG,
                               static_cast<unsigned>(n));
  if (a == Algorithm::kAugmentedLagrangian) {
    nlopt_opt local = lbfgs(n, settings);
    nlopt_set_ftol_rel(local, 1e-10);
    nlopt_set_local_optimizer(opt, local);
    nlopt_destroy(local);  // the outer optimiser keeps its own copy
  }
  nlopt_set_min_objective(opt, nloptCost, &run);
  const std::vector<double> tol(run.working->size(), 0.1 * settings.constraint_tolerance);
  nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(run.working->size()),
                                   nloptConstraints, &run, tol.data());
  nlopt_set_ftol_rel(opt, settings.relative_tolerance);
  nlopt_set_maxeval(opt, settings.max_evaluations);
  Eigen::VectorXd y = run.scaling->toY(x);
  double cost = 0.0;
  const nlopt_result r = nlopt_optimize(opt, y.data(), &cost);
  nlopt_destroy(opt);
  x = run.scaling->toX(y);
  return r;
}

}  // namespace

CentroidalReference optimizeComTrajectory(const ContactPlan& plan,
                                          const ComTrajectorySettings& settings,
                                          ComTrajectoryReport* report) {
  const ComTrajectoryProblem problem(plan, settings);
  ComTrajectoryReport local;
  local.variables = problem.variableCount();
  local.constraints = problem.constraintCount();
  Eigen::VectorXd x = problem.initialGuess();
  std::vector<int> working;
  if (settings.optimise_height) {
    // The height enters eq. 12 nonlinearly: start from the x/y optimum at the plan's heights
    // (a linear least-squares problem, exactly preconditioned), then free z.
    ComTrajectorySettings planar = settings;
    planar.optimise_height = false;
    planar.com_region_margin = -1.0;
    const ComTrajectoryProblem first(plan, planar);
    Eigen::VectorXd xy = first.initialGuess();
    const Scaling scaling_xy(first.gaussNewtonHessian(xy));
    Run run_xy{&first, &scaling_xy, &working, 0};
    const nlopt_result r = solveUnconstrained(run_xy, planar, xy);
    local.stop_reason = std::string("x/y: ") + resultName(r) + ", ";
    local.evaluations += run_xy.evaluations;
    x.head(xy.size()) = xy;
  }
  const Scaling scaling(problem.gaussNewtonHessian(x));
  Run run{&problem, &scaling, &working, 0};
  nlopt_result r = solveUnconstrained(run, settings, x);
  local.stop_reason += std::string("unconstrained: ") + resultName(r);
  bool ok = converged(r);
  // Working set: constraints violated, or within 10 tolerances of it, join; repeat until every
  // constraint sample holds (the constrained optimum may lean on samples outside the set).
  Eigen::VectorXd g;
  problem.constraints(x, {}, g);
  for (int round = 0; round < settings.max_constraint_rounds; ++round) {
    if (g.size() == 0 || g.maxCoeff() <= settings.constraint_tolerance) break;
    for (int k = 0; k < g.size(); ++k)
      if (g[k] > -10.0 * settings.constraint_tolerance &&
          std::find(working.begin(), working.end(), k) == working.end())
        working.push_back(k);
    std::sort(working.begin(), working.end());
    r = solveConstrained(run, settings, x);
    local.stop_reason +=
        std::string(", constrained (") + std::to_string(working.size()) + "): " + resultName(r);
    ok = converged(r);
    ++local.constraint_rounds;
    problem.constraints(x, {}, g);
  }
  local.active_constraints = static_cast<int>(working.size());
  local.max_constraint_violation = g.size() > 0 ? g.maxCoeff() : 0.0;
  local.converged = ok && local.max_constraint_violation <= settings.constraint_tolerance;
  local.evaluations += run.evaluations;
  CentroidalReference ref = problem.reference(x, &local.max_zmp_error, &local.rms_zmp_error);
  if (report != nullptr) *report = local;
  return ref;
}

}  // namespace mcid
