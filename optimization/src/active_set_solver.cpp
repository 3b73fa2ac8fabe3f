// Goldfarb–Idnani dual active-set method (Math. Programming 27, 1983), range-space form:
// with H = LLᵀ and the active normals N, Y = L⁻¹N = Q₁R. For a candidate normal n, y = L⁻¹n,
// the primal step is z = L⁻ᵀ(I − Q₁Q₁ᵀ)y and the dual step r = R⁻¹Q₁ᵀy. Constraints are kept in
// the form nᵀx ≥ b with multiplier λ ≥ 0 (equalities: any sign, never released).
// This file: the iterations (most violated constraint, partial dual steps, pins held and
// released) and the public API.
#include "active_set_workspace.hpp"
#include "qp_input_check.hpp"
#include <Eigen/Cholesky>

#include "mcid/core/errors.hpp"

namespace mcid {

using Eigen::Index;
using Clock = ActiveSetClock;

bool ActiveSetSolver::Workspace::mostViolated(Index& best_c, int& best_s, double& best_viol) {
  const double x_inf = nf > 0 ? x.head(nf).cwiseAbs().maxCoeff() : 0.0;
  const double tol = settings.primal_tolerance;
  double best = 0.0;
  best_c = -1;
  auto consider = [&](Index c, int s, double violation, double b) {
    const double scaled = violation / scale(c, b, x_inf);
    if (scaled > tol && scaled > best) {
      best = scaled;
      best_c = c;
      best_s = s;
      best_viol = violation;
    }
  };
  for (Index i = 0; i < Me; ++i) {
    if (is_active[i]) continue;
    const double val = Aeq.row(i).head(nf).dot(x.head(nf));
    if (val < beq[i])
      consider(i, 1, beq[i] - val, beq[i]);
    else if (val > beq[i])
      consider(i, -1, val - beq[i], beq[i]);
  }
  if (Mi > 0) {
    auto ax = Ax.head(Mi);
    ax.noalias() = Ain.topLeftCorner(Mi, nf) * x.head(nf);
    for (Index i = 0; i < Mi; ++i) {
      const Index c = Me + i;
      if (is_active[c]) continue;
      if (ax[i] < lo[i])
        consider(c, 1, lo[i] - ax[i], lo[i]);
      else if (ax[i] > hi[i])
        consider(c, -1, ax[i] - hi[i], hi[i]);
    }
  }
  for (Index p = 0; p < nf; ++p) {
    const Index c = Me + Mi + p;
    if (is_active[c]) continue;
    if (x[p] < lbf[p])
      consider(c, 1, lbf[p] - x[p], lbf[p]);
    else if (x[p] > ubf[p])
      consider(c, -1, x[p] - ubf[p], ubf[p]);
  }
  return best_c >= 0;
}

const QpResult& ActiveSetSolver::Workspace::run(const DenseQp& qp, WarmStart warm) {
  const auto start = Clock::now();
  result.status = QpStatus::kSolved;
  result.backend = QpBackend::kActiveSet;
  result.message[0] = '\0';
  result.iterations = 0;
  result.kkt = KktResiduals{};
  q = 0;
  nf = 0;
  if (!detail::qpSizesMatch(qp, N, Me, Mi, Mls, result) ||
      (settings.check_input && !detail::qpValuesUsable(qp, result))) {
    result.status = QpStatus::kInvalidInput;
    result.solve_us = elapsedUs(start);
    return result;
  }
  const bool use_warm = warm == WarmStart::kFromPrevious && have_prev;
  clearPins();
  if (use_warm) {
    for (Index k = 0; k < prev_q; ++k) {
      if (prev_id[k] < Me + Mi) continue;
      const Index j = prev_id[k] - Me - Mi;
      const double bound = prev_side[k] > 0 ? qp.lb[j] : qp.ub[j];
      if (!std::isfinite(bound) || qp.lb[j] == qp.ub[j]) continue;
      pin[j] = prev_side[k];
      ++num_pinned;
    }
  }
  // Outer loop over pinned bounds: each pass solves the QP with the pins held, then frees the
  // pins whose multiplier has the wrong sign. The optimal value strictly decreases from pass
  // to pass, so the loop ends; with no pins left it is a plain dual active-set solve.
  for (;;) {
    solveReduced(qp, use_warm, start);
    if (result.status == QpStatus::kSolved) {
      assembleResult(qp);
      if (num_pinned == 0 || releaseWrongPins(qp) == 0) break;
      ++result.iterations;
      rememberActiveSet();  // the next pass starts from this pass's active set
      continue;
    }
    if ((result.status == QpStatus::kInfeasible || result.status == QpStatus::kNumericalError) &&
        num_pinned > 0) {
      // The pins may be what makes it infeasible: solve again without them.
      clearPins();
      result.status = QpStatus::kSolved;
      result.message[0] = '\0';
      continue;
    }
    assembleResult(qp);
    break;
  }
  finalize(qp, start);
  return result;
}

void ActiveSetSolver::Workspace::solveReduced(const DenseQp& qp,
                                              bool use_warm,
                                              Clock::time_point start) {
  q = 0;
  reduce(qp);
  std::fill(is_active.begin(), is_active.begin() + numConstraints(), 0);
  if (nf == 0) {
    solveAllFixed(qp);
    return;
  }
  if (!factorize()) {
    result.status = QpStatus::kNumericalError;
    detail::setQpMessage(result, "H is not positive definite on the %ld free variables",
                         static_cast<long>(nf));
    x.head(nf).setZero();
    return;
  }

  // Re-impose equalities, then (warm) the previous active set, as one equality-constrained QP.
  for (Index i = 0; i < Me; ++i) seedActive(i, 1);
  if (use_warm) {
    for (Index k = 0; k < prev_q; ++k) {
      Index c = prev_id[k];
      const int s = prev_side[k];
      if (c >= Me + Mi) {
        const Index p = position[c - Me - Mi];
        if (p < 0) continue;  // fixed or pinned
        c = Me + Mi + p;
      }
      if (!std::isfinite(rhs(c, s))) continue;  // that side is no longer bounded
      if (q >= nf) break;
      seedActive(c, s);
    }
  }
  solveEqualityQp();
  // Release wrong-signed multipliers one at a time (most negative first).
  for (;;) {
    Index worst = -1;
    double lam_max = 1.0;
    for (Index j = 0; j < q; ++j) lam_max = std::max(lam_max, std::abs(lambda[j]));
    double most = -1e-13 * lam_max;
    for (Index j = 0; j < q; ++j)
      if (!isEquality(act_id[j]) && lambda[j] < most) {
        most = lambda[j];
        worst = j;
      }
    if (worst < 0) break;
    removeActive(worst);
    solveEqualityQp();
    ++result.iterations;
  }
  mainLoop(start);
  if (result.status == QpStatus::kSolved) solveEqualityQp();  // polish x and λ
}

void ActiveSetSolver::Workspace::solveAllFixed(const DenseQp& qp) {
  const double tol = settings.primal_tolerance;
  for (Index i = 0; i < Me; ++i)
    if (std::abs(beq[i]) > tol * (1.0 + std::abs(qp.b_eq[i]))) {
      result.status = QpStatus::kInfeasible;
      detail::setQpMessage(result, "equality row %ld cannot hold with every variable fixed",
                           static_cast<long>(i));
    }
  for (Index i = 0; i < Mi; ++i) {
    const bool low = std::isfinite(lo[i]) && lo[i] > tol * (1.0 + std::abs(qp.lb_A[i]));
    const bool high = std::isfinite(hi[i]) && hi[i] < -tol * (1.0 + std::abs(qp.ub_A[i]));
    if (low || high) {
      result.status = QpStatus::kInfeasible;
      detail::setQpMessage(result, "row %ld cannot hold with every variable fixed",
                           static_cast<long>(i));
    }
  }
}

void ActiveSetSolver::Workspace::mainLoop(Clock::time_point start) {
  const int max_iter = settings.max_iterations;
  const double time_limit = settings.time_limit_us;
  for (;;) {
    Index p;
    int sp = 1;
    double viol = 0.0;
    if (!mostViolated(p, sp, viol)) return;  // optimal (checked before the caps)
    if (result.iterations >= max_iter) {
      result.status = QpStatus::kMaxIterations;
      detail::setQpMessage(result, "stopped after %d active-set changes", result.iterations);
      return;
    }
    if (time_limit > 0.0 && elapsedUs(start) > time_limit) {
      result.status = QpStatus::kTimeLimit;
      detail::setQpMessage(result, "stopped at the time limit of %g us", time_limit);
      return;
    }
    const bool p_equality = isEquality(p);
    double lambda_p = 0.0;
    // y = L⁻¹n_p does not change while constraints are released for p: solve once.
    solveNormal(p, sp);
    const double y_norm = y.head(nf).norm();
    // Add p, releasing blocking constraints with partial (dual) steps on the way.
    for (;;) {
      if (result.iterations >= max_iter) {
        result.status = QpStatus::kMaxIterations;
        detail::setQpMessage(result, "stopped after %d active-set changes", result.iterations);
        return;
      }
      const double v_norm = project();
      const bool independent = v_norm > settings.dependency_tolerance * y_norm;
      // Dual step direction r = R⁻¹w and the ratio test over the releasable constraints.
      auto rv = r.head(q);
      rv = w.head(q);
      if (q > 0) R.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(rv);
      const double r_floor = q > 0 ? 1e-12 * rv.cwiseAbs().maxCoeff() : 0.0;
      double t1 = kQpInfinity;
      Index k = -1;
      for (Index j = 0; j < q; ++j) {
        if (isEquality(act_id[j]) || !(rv[j] > r_floor)) continue;
        const double ratio = std::max(0.0, lambda[j]) / rv[j];
        if (ratio < t1) {
          t1 = ratio;
          k = j;
        }
      }
      double t2 = kQpInfinity;
      if (independent) {
        const double slack = rhs(p, sp) - normalDot(p, sp, x);
        t2 = std::max(0.0, slack) / (v_norm * v_norm);
      }
      if (k < 0 && !independent) {
        result.status = QpStatus::kInfeasible;
        detail::setQpMessage(
            result, "%s %ld conflicts with the active constraints",
            p_equality ? "equality row" : (isRow(p) ? "row" : "bound of variable"),
            static_cast<long>(isRow(p) ? (p_equality ? p : p - Me) : free_vars[p - Me - Mi]));
        return;
      }
      ++result.iterations;
      const double t = std::min(t1, t2);
      if (independent) {
        // z = L⁻ᵀv, the primal direction in the null space of the active normals.
        auto zv = z.head(nf);
        zv = v.head(nf);
        L.topLeftCorner(nf, nf).triangularView<Eigen::Lower>().transpose().solveInPlace(zv);
        x.head(nf) += t * zv;
      }
      lambda.head(q) -= t * rv;
      lambda_p += t;
      if (independent && t2 <= t1) {
        appendActive(p, sp, v_norm, lambda_p);
        break;
      }
      removeActive(k);
    }
  }
}

ActiveSetSolver::ActiveSetSolver() : ws_(std::make_unique<Workspace>()) {}
ActiveSetSolver::~ActiveSetSolver() = default;
ActiveSetSolver::ActiveSetSolver(ActiveSetSolver&&) noexcept = default;
ActiveSetSolver& ActiveSetSolver::operator=(ActiveSetSolver&&) noexcept = default;

void ActiveSetSolver::setup(const QpStructure& structure, const QpSettings& settings) {
  MCID_THROW_UNLESS(structure.num_variables > 0, InputError,
                    "active-set setup: expected at least one variable, got ",
                    structure.num_variables);
  MCID_THROW_UNLESS(structure.num_equalities >= 0 && structure.num_inequalities >= 0, InputError,
                    "active-set setup: negative row count");
  ws_->allocate(structure, settings);
}

const QpResult& ActiveSetSolver::solve(const DenseQp& qp, WarmStart warm) {
  return ws_->run(qp, warm);
}

void ActiveSetSolver::setTimeLimit(double time_limit_us) {
  ws_->settings.time_limit_us = time_limit_us;
}

Eigen::Index ActiveSetSolver::lastFreeVariables() const { return ws_->nf; }
Eigen::Index ActiveSetSolver::lastActiveSetSize() const { return ws_->q; }

}  // namespace mcid
