#include "mcid/optimization/dense_simplex_lp_solver.hpp"

#include <algorithm>
#include <cmath>

#include "lp_input_check.hpp"
#include <Eigen/LU>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {

// Tolerances on the row-scaled problem (every row of A has max-norm 1).
constexpr double kFeasibilityTol = 1e-9;  // a basic value this far outside its bounds is infeasible
// Bound relaxation of the ratio test's first pass (Harris).
constexpr double kHarrisTol = 0.5 * kFeasibilityTol;
constexpr double kOptimalityTol = 1e-9;  // reduced costs below this do not price
constexpr double kPivotTol = 1e-9;       // smallest tableau entry used as a pivot
constexpr double kMinRcond = 1e-13;      // a basis worse than this is dropped for the slack basis
constexpr int kPivotsPerInversion = 48;  // rebuild the tableau from a fresh LU this often
constexpr int kDegenerateRunForBland = 30;

enum class VarState : unsigned char { kBasic, kAtLower, kAtUpper, kFreeAtZero };

}  // namespace

// Variables j < n are the columns x, j = n + i is row i's value r_i = (A x)_i / s_i; the
// constraints are M v = 0 with M = [A_s, −I]. T = B⁻¹ M is the tableau of the basis B = M[:, head].
struct DenseSimplexLpSolver::Impl {
  LpSettings settings;
  bool ready = false;
  int m = 0, n = 0, N = 0;
  Eigen::MatrixXd M;
  Eigen::VectorXd row_scale;
  Eigen::VectorXd lower, upper;            // true bounds (row bounds scaled)
  Eigen::VectorXd work_lower, work_upper;  // phase 1 relaxes the violated side of basic variables
  Eigen::VectorXd cost;                    // minimised: ±objective on the columns, 0 on the rows
  Eigen::VectorXd objective;               // as given
  Eigen::VectorXd phase_cost;              // phase 1: +1 above, −1 below the bounds
  Eigen::MatrixXd T;
  Eigen::VectorXi head;  // basic variable of each tableau row
  std::vector<VarState> state;
  Eigen::VectorXd x;  // values of all N variables
  Eigen::VectorXd d;  // reduced costs
  Eigen::VectorXd basic_cost, column, pivot_row, residual, correction;
  Eigen::MatrixXd basis;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  int pivots_since_inversion = 0;
  int degenerate_run = 0;
  bool values_stale = false;
  LpResult result;

  bool isBasic(int j) const { return state[j] == VarState::kBasic; }

  // A nonbasic variable sits on a bound (or at 0 when free); `prefer_upper` keeps its side.
  void placeNonbasic(int j, bool prefer_upper) {
    const bool lo = std::isfinite(lower[j]), up = std::isfinite(upper[j]);
    if (lo && (!prefer_upper || !up)) {
      state[j] = VarState::kAtLower;
      x[j] = lower[j];
    } else if (up) {
      state[j] = VarState::kAtUpper;
      x[j] = upper[j];
    } else {
      state[j] = VarState::kFreeAtZero;
      x[j] = 0.0;
    }
  }

  void slackBasis() {
    for (int j = 0; j < n; ++j) placeNonbasic(j, false);
    for (int i = 0; i < m; ++i) {
      head[i] = n + i;
      state[n + i] = VarState::kBasic;
    }
    // B = −I: T = −M.
    T = -M;
    pivots_since_inversion = 0;
    computeBasicValues();
  }

  // x_B from the nonbasic values: B x_B = −N x_N, then refined against the original rows.
  void computeBasicValues() {
    for (int i = 0; i < m; ++i) x[head[i]] = 0.0;
    refineBasicValues();
    values_stale = false;
  }

  // Iterative refinement, x_B −= B⁻¹ (M x) with −B⁻¹ = T's row-variable block (B⁻¹ M with M's
  // row block −I), until a step is negligible (at most three).
  void refineBasicValues() {
    if (m == 0) return;
    for (int pass = 0; pass < 3; ++pass) {
      residual.noalias() = M * x;
      correction.noalias() = T.rightCols(m) * residual;
      for (int i = 0; i < m; ++i) x[head[i]] += correction[i];
      if (correction.cwiseAbs().maxCoeff() <= 1e-15 * (1.0 + x.cwiseAbs().maxCoeff())) break;
    }
  }

  // Rebuilds T from a fresh LU of B. False when B is (near) singular.
  bool reinvert() {
    pivots_since_inversion = 0;
    if (m == 0) return true;
    for (int i = 0; i < m; ++i) basis.col(i) = M.col(head[i]);
    lu.compute(basis);
    // The pivots' spread stands in for the condition number (Eigen's rcond() allocates).
    const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
    if (!(pivots.minCoeff() > kMinRcond * pivots.maxCoeff())) return false;
    T.noalias() = lu.solve(M);
    for (int i = 0; i < m; ++i) {
      T.col(head[i]).setZero();
      T(i, head[i]) = 1.0;
    }
    computeBasicValues();
    return true;
  }

  void computeReducedCosts(const Eigen::VectorXd& c) {
    for (int i = 0; i < m; ++i) basic_cost[i] = c[head[i]];
    d = c;
    d.noalias() -= T.transpose() * basic_cost;
    for (int i = 0; i < m; ++i) d[head[i]] = 0.0;
  }

  // Entering variable and its direction (+1 up, −1 down); −1 when none prices.
  int price(bool bland, double& direction) const {
    int best = -1;
    double best_score = kOptimalityTol;
    for (int j = 0; j < N; ++j) {
      double score = 0.0, dir = 0.0;
      switch (state[j]) {
        case VarState::kBasic:
          continue;
        case VarState::kAtLower:
          if (upper[j] > lower[j] && d[j] < -kOptimalityTol) {
            score = -d[j];
            dir = 1.0;
          }
          break;
        case VarState::kAtUpper:
          if (upper[j] > lower[j] && d[j] > kOptimalityTol) {
            score = d[j];
            dir = -1.0;
          }
          break;
        case VarState::kFreeAtZero:
          if (std::abs(d[j]) > kOptimalityTol) {
            score = std::abs(d[j]);
            dir = d[j] < 0.0 ? 1.0 : -1.0;
          }
          break;
      }
      if (dir == 0.0) continue;
      if (bland) {
        direction = dir;
        return j;
      }
      if (score > best_score) {
        best_score = score;
        best = j;
        direction = dir;
      }
    }
    return best;
  }

  enum class Step { kPivoted, kFlipped, kUnbounded };

  // Ratio test for entering q moving in `dir`, then the step: a bound flip of q or a pivot.
  Step step(int q, double dir, bool bland) {
    const double range = upper[q] - lower[q];  // inf for a one-sided or free variable
    // Pass 1 (Harris): the longest step that keeps every basic value within kHarrisTol.
    double theta_max = kLpInfinity;
    for (int i = 0; i < m; ++i) {
      const double alpha = -dir * T(i, q);  // rate of change of basic variable i
      const int b = head[i];
      if (alpha > kPivotTol && std::isfinite(work_upper[b]))
        theta_max =
            std::min(theta_max, (work_upper[b] - x[b] + (bland ? 0.0 : kHarrisTol)) / alpha);
      else if (alpha < -kPivotTol && std::isfinite(work_lower[b]))
        theta_max =
            std::min(theta_max, (x[b] - work_lower[b] + (bland ? 0.0 : kHarrisTol)) / -alpha);
    }
    if (range <= theta_max) {
      if (!std::isfinite(range)) return Step::kUnbounded;
      // q runs to its other bound before any basic variable blocks.
      state[q] = dir > 0.0 ? VarState::kAtUpper : VarState::kAtLower;
      x[q] = dir > 0.0 ? upper[q] : lower[q];
      for (int i = 0; i < m; ++i) x[head[i]] -= dir * range * T(i, q);
      degenerate_run = 0;
      return Step::kFlipped;
    }
    // Pass 2: among the rows blocking within theta_max, the largest pivot (Bland: first index).
    int r = -1;
    double best = 0.0, theta = 0.0;
    for (int i = 0; i < m; ++i) {
      const double alpha = -dir * T(i, q);
      const int b = head[i];
      double ratio;
      if (alpha > kPivotTol && std::isfinite(work_upper[b]))
        ratio = (work_upper[b] - x[b]) / alpha;
      else if (alpha < -kPivotTol && std::isfinite(work_lower[b]))
        ratio = (x[b] - work_lower[b]) / -alpha;
      else
        continue;
      if (ratio > theta_max) continue;
      const bool better = bland ? (r < 0 || ratio < theta || (ratio == theta && b < head[r]))
                                : std::abs(alpha) > best;
      if (better) {
        r = i;
        best = std::abs(alpha);
        theta = ratio;
      }
    }
    theta = std::max(theta, 0.0);
    degenerate_run = theta > 0.0 ? 0 : degenerate_run + 1;
    // Move along the edge.
    const double alpha_r = -dir * T(r, q);
    x[q] += dir * theta;
    for (int i = 0; i < m; ++i) x[head[i]] -= dir * theta * T(i, q);
    // The leaving variable lands exactly on the bound it hit; phase 1's relaxed bound is then
    // the true bound on the violated side, so its true bounds come back.
    const int leaving = head[r];
    x[leaving] = alpha_r > 0.0 ? work_upper[leaving] : work_lower[leaving];
    work_lower[leaving] = lower[leaving];
    work_upper[leaving] = upper[leaving];
    phase_cost[leaving] = 0.0;
    state[leaving] = x[leaving] == lower[leaving] ? VarState::kAtLower : VarState::kAtUpper;
    // Pivot on T(r, q).
    pivot_row = T.row(r) / T(r, q);
    column = T.col(q);
    column[r] -= 1.0;
    // Rank-one update column by column, skipping the pivot row's zeros (the basic columns and
    // the rows' structural zeros).
    for (int j = 0; j < N; ++j)
      if (pivot_row[j] != 0.0) T.col(j) -= pivot_row[j] * column;
    T.col(q).setZero();
    T(r, q) = 1.0;
    const double dq = d[q];
    d.noalias() -= dq * pivot_row;
    head[r] = q;
    state[q] = VarState::kBasic;
    d[q] = 0.0;
    ++pivots_since_inversion;
    return Step::kPivoted;
  }

  // Relaxes each violated basic variable's bounds to [upper, ∞) or (−∞, lower] and prices the
  // violation; false when the basis is feasible.
  bool markInfeasibilities() {
    bool any = false;
    phase_cost.setZero();
    work_lower = lower;
    work_upper = upper;
    for (int i = 0; i < m; ++i) {
      const int b = head[i];
      if (x[b] > upper[b] + kFeasibilityTol) {
        work_lower[b] = upper[b];
        work_upper[b] = kLpInfinity;
        phase_cost[b] = 1.0;
        any = true;
      } else if (x[b] < lower[b] - kFeasibilityTol) {
        work_lower[b] = -kLpInfinity;
        work_upper[b] = lower[b];
        phase_cost[b] = -1.0;
        any = true;
      }
    }
    return any;
  }

  // Basic variables that reached their true bounds get them back. True if any did.
  bool restoreReached() {
    bool any = false;
    for (int i = 0; i < m; ++i) {
      const int b = head[i];
      if (phase_cost[b] == 0.0) continue;
      if (x[b] <= upper[b] + kFeasibilityTol && x[b] >= lower[b] - kFeasibilityTol) {
        work_lower[b] = lower[b];
        work_upper[b] = upper[b];
        phase_cost[b] = 0.0;
        any = true;
      }
    }
    return any;
  }

  bool maintain() {
    if (pivots_since_inversion >= kPivotsPerInversion && !reinvert()) {
      slackBasis();
      return false;
    }
    return true;
  }

  // Phase 1: minimise the sum of violations. Each round is an LP whose optimum either restores
  // a variable (and a new round starts) or leaves every violation strictly positive, in which
  // case no point satisfies the true bounds: at that optimum the relaxed bounds are inactive,
  // so it also minimises the violation sum over the unrelaxed set, which any feasible point
  // would beat.
  LpStatus phaseOne(int& iterations) {
    if (!markInfeasibilities()) return LpStatus::kOptimal;
    computeReducedCosts(phase_cost);
    while (true) {
      if (iterations >= settings.iteration_limit) return LpStatus::kIterationLimit;
      const bool bland = degenerate_run > kDegenerateRunForBland;
      double dir = 0.0;
      const int q = price(bland, dir);
      if (q < 0) {
        for (int i = 0; i < m; ++i)
          if (phase_cost[head[i]] != 0.0) return LpStatus::kInfeasible;
        return LpStatus::kOptimal;
      }
      ++iterations;
      if (step(q, dir, bland) == Step::kUnbounded) return LpStatus::kNumericalError;
      if (!maintain()) {
        if (!markInfeasibilities()) return LpStatus::kOptimal;
      } else {
        restoreReached();
      }
      bool left = false;
      for (int i = 0; i < m && !left; ++i) left = phase_cost[head[i]] != 0.0;
      if (!left) {
        work_lower = lower;
        work_upper = upper;
        return LpStatus::kOptimal;
      }
      computeReducedCosts(phase_cost);
    }
  }

  LpStatus phaseTwo(int& iterations) {
    work_lower = lower;
    work_upper = upper;
    phase_cost.setZero();
    computeReducedCosts(cost);
    while (true) {
      if (iterations >= settings.iteration_limit) return LpStatus::kIterationLimit;
      const bool bland = degenerate_run > kDegenerateRunForBland;
      double dir = 0.0;
      const int q = price(bland, dir);
      if (q < 0) return LpStatus::kOptimal;
      ++iterations;
      const Step s = step(q, dir, bland);
      if (s == Step::kUnbounded) return LpStatus::kUnbounded;
      if (pivots_since_inversion >= kPivotsPerInversion) {
        if (!reinvert()) {
          slackBasis();
          return LpStatus::kNumericalError;  // the caller restarts from phase 1
        }
        computeReducedCosts(cost);
      }
    }
  }

  double maxViolation() const {
    double v = 0.0;
    for (int i = 0; i < m; ++i) {
      const int b = head[i];
      v = std::max({v, x[b] - upper[b], lower[b] - x[b]});
    }
    return v;
  }
};

DenseSimplexLpSolver::DenseSimplexLpSolver(const LpSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
}

DenseSimplexLpSolver::~DenseSimplexLpSolver() = default;

void DenseSimplexLpSolver::setup(const LpProblem& p) {
  detail::checkLpProblem(p);
  Impl& d = *impl_;
  d.m = static_cast<int>(p.A.rows());
  d.n = static_cast<int>(p.A.cols());
  d.N = d.n + d.m;
  const int m = d.m, n = d.n, N = d.N;
  d.row_scale.resize(m);
  d.M.resize(m, N);
  d.lower.resize(N);
  d.upper.resize(N);
  d.lower.head(n) = p.col_lower;
  d.upper.head(n) = p.col_upper;
  for (int i = 0; i < m; ++i) {
    const double s = p.A.row(i).cwiseAbs().maxCoeff();
    d.row_scale[i] = s > 0.0 ? s : 1.0;
    d.lower[n + i] = p.row_lower[i] / d.row_scale[i];
    d.upper[n + i] = p.row_upper[i] / d.row_scale[i];
  }
  d.M.leftCols(n) = d.row_scale.cwiseInverse().asDiagonal() * p.A;
  d.M.rightCols(m) = -Eigen::MatrixXd::Identity(m, m);
  d.work_lower = d.lower;
  d.work_upper = d.upper;
  d.cost = Eigen::VectorXd::Zero(N);
  d.objective = Eigen::VectorXd::Zero(n);
  d.phase_cost = Eigen::VectorXd::Zero(N);
  d.T.resize(m, N);
  d.head.resize(m);
  d.state.assign(N, VarState::kAtLower);
  d.x = Eigen::VectorXd::Zero(N);
  d.d = Eigen::VectorXd::Zero(N);
  d.basic_cost.resize(m);
  d.column.resize(m);
  d.pivot_row.resize(N);
  d.residual.resize(m);
  d.correction.resize(m);
  d.basis.resize(m, m);
  d.lu = Eigen::PartialPivLU<Eigen::MatrixXd>(m);
  d.degenerate_run = 0;
  d.result = LpResult{};
  d.result.x = Eigen::VectorXd::Zero(n);
  d.ready = true;
  setObjective(p.objective, p.sense);
  d.slackBasis();
}

void DenseSimplexLpSolver::setObjective(const Eigen::Ref<const Eigen::VectorXd>& c, LpSense sense) {
  Impl& d = *impl_;
  MCID_THROW_UNLESS(d.ready, InputError, "LP: setObjective before setup");
  MCID_CHECK_SIZE("LP objective", c.size(), d.n);
  MCID_THROW_UNLESS(c.allFinite(), InputError, "LP: objective must be finite");
  d.objective = c;
  d.cost.head(d.n) = (sense == LpSense::kMinimize ? 1.0 : -1.0) * c;
}

void DenseSimplexLpSolver::setColumnBounds(int col, double lower, double upper) {
  Impl& d = *impl_;
  MCID_THROW_UNLESS(d.ready, InputError, "LP: setColumnBounds before setup");
  MCID_THROW_UNLESS(col >= 0 && col < d.n, InputError, "LP column index: expected 0..", d.n - 1,
                    ", got ", col);
  detail::checkLpBounds(lower, upper, "column", col);
  d.lower[col] = lower;
  d.upper[col] = upper;
  if (!d.isBasic(col)) d.placeNonbasic(col, d.state[col] == VarState::kAtUpper);
  d.values_stale = true;
}

void DenseSimplexLpSolver::setRowBounds(int row, double lower, double upper) {
  Impl& d = *impl_;
  MCID_THROW_UNLESS(d.ready, InputError, "LP: setRowBounds before setup");
  MCID_THROW_UNLESS(row >= 0 && row < d.m, InputError, "LP row index: expected 0..", d.m - 1,
                    ", got ", row);
  detail::checkLpBounds(lower, upper, "row", row);
  const int j = d.n + row;
  d.lower[j] = lower / d.row_scale[row];
  d.upper[j] = upper / d.row_scale[row];
  if (!d.isBasic(j)) d.placeNonbasic(j, d.state[j] == VarState::kAtUpper);
  d.values_stale = true;
}

const LpResult& DenseSimplexLpSolver::solve() {
  Impl& d = *impl_;
  LpResult& r = d.result;
  r.iterations = 0;
  if (!d.ready) {
    r.status = LpStatus::kNotSetUp;
    return r;
  }
  if (d.values_stale) d.computeBasicValues();
  d.degenerate_run = 0;
  int iterations = 0;
  LpStatus status = LpStatus::kNumericalError;
  // Normally one round; another follows when the refined vertex turns out slightly infeasible
  // or a singular basis forced a restart from the slack basis.
  for (int round = 0; round < 4; ++round) {
    status = d.phaseOne(iterations);
    if (status != LpStatus::kOptimal) break;
    status = d.phaseTwo(iterations);
    if (status == LpStatus::kNumericalError) continue;  // restarted from the slack basis
    if (status != LpStatus::kOptimal) break;
    d.refineBasicValues();
    if (d.maxViolation() <= kFeasibilityTol) break;
    status = LpStatus::kNumericalError;
  }
  r.status = status;
  r.iterations = iterations;
  if (status != LpStatus::kOptimal) return r;
  r.x = d.x.head(d.n);
  r.objective_value = d.objective.dot(r.x);
  return r;
}

}  // namespace mcid
