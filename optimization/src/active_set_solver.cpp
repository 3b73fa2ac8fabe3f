// Goldfarb–Idnani dual active-set method (Math. Programming 27, 1983), range-space form:
// with H = LLᵀ and the active normals N, Y = L⁻¹N = Q₁R. For a candidate normal n, y = L⁻¹n,
// the primal step is z = L⁻ᵀ(I − Q₁Q₁ᵀ)y and the dual step r = R⁻¹Q₁ᵀy. Constraints are kept in
// the form nᵀx ≥ b with multiplier λ ≥ 0 (equalities: any sign, never released).
#include "mcid/optimization/active_set_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "qp_input_check.hpp"
#include <Eigen/Cholesky>

#include "mcid/model/errors.hpp"
#include "mcid/optimization/kkt.hpp"

namespace mcid {

namespace {

using Eigen::Index;
using Clock = std::chrono::steady_clock;

double elapsedUs(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

}  // namespace

struct ActiveSetSolver::Workspace {
  QpSettings settings;
  Index N = 0, Me = 0, Mi = 0;  // sizes fixed at setup

  // Reduced problem (free variables only), rebuilt each solve.
  Index nf = 0;
  std::vector<Index> free_vars;  // free position → variable
  std::vector<Index> position;   // variable → free position, −1 when fixed
  Eigen::MatrixXd L;             // H_ff, factorised in place (lower)
  Eigen::VectorXd gf, lbf, ubf;
  Eigen::MatrixXd Aeq, Ain;     // rows restricted to the free columns
  Eigen::VectorXd beq, lo, hi;  // right-hand sides shifted by the fixed variables
  Eigen::VectorXd row_l1;       // Σ|a_ij| of each row (equalities then inequalities)
  Eigen::VectorXd x_full;       // fixed values, then the solution

  // Iterates.
  Eigen::VectorXd x0, x, Ax;
  // Active set: constraint ids (0..Me: equalities, Me..Me+Mi: rows, then bounds by free
  // position), sides (+1: nᵀ = a, x ≥ lo; −1: nᵀ = −a, x ≤ hi), multipliers.
  Index q = 0;
  std::vector<Index> act_id;
  std::vector<int> act_side;
  std::vector<char> is_active;
  Eigen::VectorXd lambda;
  Eigen::MatrixXd Q1, R;
  Eigen::VectorXd y, w, v, z, r, u, d;
  Index y_first = 0;  // y = L⁻¹n is zero above this index (bounds: their position)

  // Warm start memory, in full-space ids (rows: Me + i, bounds: Me + Mi + variable).
  Index prev_q = 0;
  bool have_prev = false;
  std::vector<Index> prev_id;
  std::vector<int> prev_side;
  // Bounds pinned for this solve (variable → +1 at lb, −1 at ub, 0 free): the previous tick's
  // active bounds, eliminated like fixed variables and released if their multiplier is wrong.
  std::vector<int> pin;
  Index num_pinned = 0;

  QpResult result;

  Index numConstraints() const { return Me + Mi + nf; }
  bool isEquality(Index c) const { return c < Me; }
  bool isRow(Index c) const { return c < Me + Mi; }

  void allocate(const QpStructure& s, const QpSettings& st) {
    settings = st;
    N = s.num_variables;
    Me = s.num_equalities;
    Mi = s.num_inequalities;
    free_vars.assign(N, 0);
    position.assign(N, -1);
    L.resize(N, N);
    gf.resize(N);
    lbf.resize(N);
    ubf.resize(N);
    Aeq.resize(Me, N);
    Ain.resize(Mi, N);
    beq.resize(Me);
    lo.resize(Mi);
    hi.resize(Mi);
    row_l1.resize(Me + Mi);
    x_full.resize(N);
    x0.resize(N);
    x.resize(N);
    Ax.resize(std::max<Index>(Me, Mi));
    act_id.assign(N, 0);
    act_side.assign(N, 1);
    is_active.assign(Me + Mi + N, 0);
    lambda.resize(N);
    Q1.resize(N, N);
    R.resize(N, N);
    y.resize(N);
    w.resize(N);
    v.resize(N);
    z.resize(N);
    r.resize(N);
    u.resize(N);
    d.resize(N);
    prev_id.assign(N, 0);
    prev_side.assign(N, 1);
    pin.assign(N, 0);
    prev_q = 0;
    have_prev = false;
    result.x.resize(N);
    result.y_eq.resize(Me);
    result.y_A.resize(Mi);
    result.y_bounds.resize(N);
  }

  // --- Constraint evaluation in the reduced space ------------------------------------------

  /// nᵀx for constraint c on side s.
  double normalDot(Index c, int s, const Eigen::VectorXd& p) const {
    double val;
    if (c < Me)
      val = Aeq.row(c).head(nf).dot(p.head(nf));
    else if (c < Me + Mi)
      val = Ain.row(c - Me).head(nf).dot(p.head(nf));
    else
      val = p[c - Me - Mi];
    return s * val;
  }

  /// b of nᵀx ≥ b for constraint c on side s.
  double rhs(Index c, int s) const {
    if (c < Me) return s * beq[c];
    if (c < Me + Mi) return s > 0 ? lo[c - Me] : -hi[c - Me];
    const Index p = c - Me - Mi;
    return s > 0 ? lbf[p] : -ubf[p];
  }

  /// Floating-point scale of constraint c at the current point (for the violation test).
  double scale(Index c, double b, double x_inf) const {
    const double l1 = c < Me + Mi ? row_l1[c] : 1.0;
    return std::max({1.0, std::abs(b), l1 * x_inf});
  }

  /// y = L⁻¹ n for constraint c on side s.
  void solveNormal(Index c, int s) {
    auto yv = y.head(nf);
    const auto Lf = L.topLeftCorner(nf, nf);
    y_first = 0;
    if (c < Me + Mi) {
      if (c < Me)
        yv = Aeq.row(c).head(nf).transpose();
      else
        yv = Ain.row(c - Me).head(nf).transpose();
      if (s < 0) yv = -yv;
      Lf.triangularView<Eigen::Lower>().solveInPlace(yv);
    } else {
      // A bound: L⁻¹e_p is zero above p, so solve only the trailing block.
      const Index p = c - Me - Mi;
      y_first = p;
      yv.head(p).setZero();
      auto tail = y.segment(p, nf - p);
      tail.setZero();
      tail[0] = s;
      L.block(p, p, nf - p, nf - p).triangularView<Eigen::Lower>().solveInPlace(tail);
    }
  }

  /// Splits y into Q₁w + v with v ⊥ Q₁ (Gram–Schmidt, re-orthogonalised when cancellation is
  /// large: "twice is enough"). Returns |v|.
  double project() {
    auto yv = y.head(nf);
    auto wv = w.head(q);
    auto vv = v.head(nf);
    if (q == 0) {
      vv = yv;
      return vv.norm();
    }
    const auto Q = Q1.topLeftCorner(nf, q);
    const Index m = nf - y_first;
    wv.noalias() = Q.bottomRows(m).transpose() * yv.tail(m);
    vv = yv;
    vv.noalias() -= Q * wv;
    const double y_norm = yv.norm();
    double v_norm = vv.norm();
    if (v_norm < 0.7071 * y_norm) {
      auto dv = d.head(q);
      dv.noalias() = Q.transpose() * vv;
      vv.noalias() -= Q * dv;
      wv += dv;
      v_norm = vv.norm();
    }
    return v_norm;
  }

  /// Appends the constraint whose projection (w, v, |v|) was just computed.
  void appendActive(Index c, int s, double v_norm, double lam) {
    Q1.col(q).head(nf) = v.head(nf) / v_norm;
    R.col(q).head(q) = w.head(q);
    R(q, q) = v_norm;
    act_id[q] = c;
    act_side[q] = s;
    lambda[q] = lam;
    is_active[c] = 1;
    ++q;
  }

  /// Removes active constraint k: shifts R's columns, restores its triangle with Givens
  /// rotations applied to Q₁ as well.
  void removeActive(Index k) {
    is_active[act_id[k]] = 0;
    for (Index j = k; j + 1 < q; ++j) {
      R.col(j).head(j + 2) = R.col(j + 1).head(j + 2);
      act_id[j] = act_id[j + 1];
      act_side[j] = act_side[j + 1];
      lambda[j] = lambda[j + 1];
    }
    for (Index j = k; j + 1 < q; ++j) {
      const double a = R(j, j), b = R(j + 1, j);
      const double h = std::hypot(a, b);
      if (h == 0.0) continue;
      const double c = a / h, s = b / h;
      for (Index col = j; col + 1 < q; ++col) {
        const double r1 = R(j, col), r2 = R(j + 1, col);
        R(j, col) = c * r1 + s * r2;
        R(j + 1, col) = -s * r1 + c * r2;
      }
      auto qa = Q1.col(j).head(nf);
      auto qb = Q1.col(j + 1).head(nf);
      for (Index i = 0; i < nf; ++i) {
        const double t1 = qa[i], t2 = qb[i];
        qa[i] = c * t1 + s * t2;
        qb[i] = -s * t1 + c * t2;
      }
    }
    --q;
  }

  /// Tries to add constraint c (side s) without a step, as when re-imposing a known active set.
  /// Skips it (returns false) when it depends on the active ones.
  bool seedActive(Index c, int s) {
    if (is_active[c]) return false;
    solveNormal(c, s);
    const double y_norm = y.head(nf).norm();
    const double v_norm = project();
    if (!(v_norm > settings.dependency_tolerance * y_norm)) return false;
    appendActive(c, s, v_norm, 0.0);
    return true;
  }

  /// Minimiser over the active constraints held as equalities, and its multipliers:
  /// u = R⁻ᵀ(b_W − N_Wᵀx₀), x = x₀ + L⁻ᵀQ₁u, λ = R⁻¹u.
  void solveEqualityQp() {
    auto xv = x.head(nf);
    xv = x0.head(nf);
    if (q == 0) return;
    auto uv = u.head(q);
    for (Index j = 0; j < q; ++j)
      uv[j] = rhs(act_id[j], act_side[j]) - normalDot(act_id[j], act_side[j], x0);
    const auto Rq = R.topLeftCorner(q, q);
    Rq.triangularView<Eigen::Upper>().transpose().solveInPlace(uv);
    auto zv = z.head(nf);
    zv.noalias() = Q1.topLeftCorner(nf, q) * uv;
    L.topLeftCorner(nf, nf).triangularView<Eigen::Lower>().transpose().solveInPlace(zv);
    xv += zv;
    auto lam = lambda.head(q);
    lam = uv;
    Rq.triangularView<Eigen::Upper>().solveInPlace(lam);
  }

  /// Most violated inactive constraint at x; returns false when none exceeds the tolerance.
  bool mostViolated(Index& best_c, int& best_s, double& best_viol) {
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

  // --- Input handling ------------------------------------------------------------------------

  /// Eliminates the fixed variables (lb = ub) and builds the reduced data.
  void reduce(const DenseQp& qp) {
    nf = 0;
    for (Index j = 0; j < N; ++j) {
      if (qp.lb[j] == qp.ub[j] || pin[j] != 0) {
        position[j] = -1;
        x_full[j] = pin[j] < 0 ? qp.ub[j] : qp.lb[j];
      } else {
        position[j] = nf;
        free_vars[nf++] = j;
        x_full[j] = 0.0;
      }
    }
    const bool all_free = nf == N;
    if (all_free) {
      L = qp.H;
      gf = qp.g;
      Aeq = qp.A_eq;
      Ain = qp.A;
      beq = qp.b_eq;
      lo = qp.lb_A;
      hi = qp.ub_A;
      lbf = qp.lb;
      ubf = qp.ub;
    } else {
      for (Index k = 0; k < nf; ++k) {
        const Index jk = free_vars[k];
        // Lower triangle only: the Cholesky factorisation reads nothing else.
        for (Index i = k; i < nf; ++i) L(i, k) = qp.H(free_vars[i], jk);
        for (Index i = 0; i < Me; ++i) Aeq(i, k) = qp.A_eq(i, jk);
        for (Index i = 0; i < Mi; ++i) Ain(i, k) = qp.A(i, jk);
        lbf[k] = qp.lb[jk];
        ubf[k] = qp.ub[jk];
        // g_f = g_F + H_F,fixed x_fixed (H symmetric: read column jk, contiguous).
        double gk = qp.g[jk];
        const auto Hcol = qp.H.col(jk);
        for (Index j = 0; j < N; ++j)
          if (position[j] < 0) gk += Hcol[j] * x_full[j];
        gf[k] = gk;
      }
      beq = qp.b_eq;
      lo = qp.lb_A;
      hi = qp.ub_A;
      for (Index j = 0; j < N; ++j) {
        if (position[j] >= 0 || x_full[j] == 0.0) continue;
        const double xj = x_full[j];
        for (Index i = 0; i < Me; ++i) beq[i] -= qp.A_eq(i, j) * xj;
        for (Index i = 0; i < Mi; ++i) {
          lo[i] -= qp.A(i, j) * xj;
          hi[i] -= qp.A(i, j) * xj;
        }
      }
    }
    for (Index i = 0; i < Me; ++i) row_l1[i] = Aeq.row(i).head(nf).cwiseAbs().sum();
    for (Index i = 0; i < Mi; ++i) row_l1[Me + i] = Ain.row(i).head(nf).cwiseAbs().sum();
  }

  /// Full-space x and multipliers from the reduced solution.
  void assembleResult(const DenseQp& qp) {
    for (Index k = 0; k < nf; ++k) x_full[free_vars[k]] = x[k];
    result.x = x_full;
    result.y_eq.setZero();
    result.y_A.setZero();
    result.y_bounds.setZero();
    // GI: H x + g = Σ λ_j n_j; ours: H x + g + Σ y a = 0 → y = −side·λ.
    for (Index j = 0; j < q; ++j) {
      const Index c = act_id[j];
      const double yv = -act_side[j] * lambda[j];
      if (c < Me)
        result.y_eq[c] = yv;
      else if (c < Me + Mi)
        result.y_A[c - Me] = yv;
      else
        result.y_bounds[free_vars[c - Me - Mi]] = yv;
    }
    if (nf < N) {
      // Multipliers of the fixed and pinned variables close the stationarity equations.
      for (Index j = 0; j < N; ++j) {
        if (position[j] >= 0) continue;
        double s = qp.g[j] + qp.H.col(j).dot(result.x);
        if (Me > 0) s += qp.A_eq.col(j).dot(result.y_eq);
        if (Mi > 0) s += qp.A.col(j).dot(result.y_A);
        result.y_bounds[j] = -s;
      }
    }
  }

  /// Releases pinned bounds whose multiplier has the wrong sign; returns how many.
  Index releaseWrongPins(const DenseQp& qp) {
    Index released = 0;
    for (Index j = 0; j < N; ++j) {
      if (pin[j] == 0) continue;
      // Lower bound (pin +1) needs y ≤ 0, upper (pin −1) y ≥ 0, to this row's rounding scale.
      const double scale =
          std::max(1.0, std::abs(qp.g[j]) + qp.H.col(j).cwiseAbs().dot(result.x.cwiseAbs()));
      if (pin[j] * result.y_bounds[j] > 1e-12 * scale) {
        pin[j] = 0;
        --num_pinned;
        ++released;
      }
    }
    return released;
  }

  void clearPins() {
    std::fill(pin.begin(), pin.end(), 0);
    num_pinned = 0;
  }

  void finalize(const DenseQp& qp, Clock::time_point start) {
    result.objective = qp.objective(result.x);
    if (settings.compute_kkt) result.kkt = computeKktResiduals(qp, result);
    if (result.status == QpStatus::solved && !result.x.allFinite()) {
      result.status = QpStatus::numerical_error;
      detail::setQpMessage(result, "non-finite solution");
    }
    rememberActiveSet();
    have_prev = result.status == QpStatus::solved;
    result.solve_us = elapsedUs(start);
  }

  /// Records the active set (full-space ids: active rows and bounds, and the pins that held) as
  /// the seed of the next pass or tick.
  void rememberActiveSet() {
    prev_q = 0;
    for (Index j = 0; j < q; ++j) {
      const Index c = act_id[j];
      if (c < Me) continue;
      prev_id[prev_q] = c < Me + Mi ? c : Me + Mi + free_vars[c - Me - Mi];
      prev_side[prev_q] = act_side[j];
      ++prev_q;
    }
    for (Index j = 0; j < N && prev_q < N; ++j)
      if (pin[j] != 0) {
        prev_id[prev_q] = Me + Mi + j;
        prev_side[prev_q] = pin[j];
        ++prev_q;
      }
  }

  const QpResult& run(const DenseQp& qp, WarmStart warm) {
    const auto start = Clock::now();
    result.status = QpStatus::solved;
    result.backend = QpBackend::active_set;
    result.message[0] = '\0';
    result.iterations = 0;
    result.kkt = KktResiduals{};
    q = 0;
    nf = 0;
    if (!detail::qpSizesMatch(qp, N, Me, Mi, result) ||
        (settings.check_input && !detail::qpValuesUsable(qp, result))) {
      result.status = QpStatus::invalid_input;
      result.solve_us = elapsedUs(start);
      return result;
    }
    const bool use_warm = warm == WarmStart::from_previous && have_prev;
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
      if (result.status == QpStatus::solved) {
        assembleResult(qp);
        if (num_pinned == 0 || releaseWrongPins(qp) == 0) break;
        ++result.iterations;
        rememberActiveSet();  // the next pass starts from this pass's active set
        continue;
      }
      if ((result.status == QpStatus::infeasible || result.status == QpStatus::numerical_error) &&
          num_pinned > 0) {
        // The pins may be what makes it infeasible: solve again without them.
        clearPins();
        result.status = QpStatus::solved;
        result.message[0] = '\0';
        continue;
      }
      assembleResult(qp);
      break;
    }
    finalize(qp, start);
    return result;
  }

  /// One pass: eliminate fixed and pinned variables, factorise, re-impose the previous active
  /// rows (warm), then dual active-set iterations.
  void solveReduced(const DenseQp& qp, bool use_warm, Clock::time_point start) {
    q = 0;
    reduce(qp);
    std::fill(is_active.begin(), is_active.begin() + numConstraints(), 0);
    if (nf == 0) {
      solveAllFixed(qp);
      return;
    }
    auto Lf = L.topLeftCorner(nf, nf);
    if (Eigen::internal::llt_inplace<double, Eigen::Lower>::blocked(Lf) >= 0) {
      result.status = QpStatus::numerical_error;
      detail::setQpMessage(result, "H is not positive definite on the %ld free variables",
                           static_cast<long>(nf));
      x.head(nf).setZero();
      return;
    }
    // Unconstrained minimiser x₀ = −H⁻¹g.
    auto x0v = x0.head(nf);
    x0v = -gf.head(nf);
    Lf.triangularView<Eigen::Lower>().solveInPlace(x0v);
    Lf.triangularView<Eigen::Lower>().transpose().solveInPlace(x0v);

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
    if (result.status == QpStatus::solved) solveEqualityQp();  // polish x and λ
  }

  /// Every variable fixed: nothing to optimise, only feasibility to check. The shifted
  /// right-hand sides are the residuals; the original ones give the scale.
  void solveAllFixed(const DenseQp& qp) {
    const double tol = settings.primal_tolerance;
    for (Index i = 0; i < Me; ++i)
      if (std::abs(beq[i]) > tol * (1.0 + std::abs(qp.b_eq[i]))) {
        result.status = QpStatus::infeasible;
        detail::setQpMessage(result, "equality row %ld cannot hold with every variable fixed",
                             static_cast<long>(i));
      }
    for (Index i = 0; i < Mi; ++i) {
      const bool low = std::isfinite(lo[i]) && lo[i] > tol * (1.0 + std::abs(qp.lb_A[i]));
      const bool high = std::isfinite(hi[i]) && hi[i] < -tol * (1.0 + std::abs(qp.ub_A[i]));
      if (low || high) {
        result.status = QpStatus::infeasible;
        detail::setQpMessage(result, "row %ld cannot hold with every variable fixed",
                             static_cast<long>(i));
      }
    }
  }

  void mainLoop(Clock::time_point start) {
    const int max_iter = settings.max_iterations;
    const double time_limit = settings.time_limit_us;
    for (;;) {
      Index p;
      int sp = 1;
      double viol = 0.0;
      if (!mostViolated(p, sp, viol)) return;  // optimal (checked before the caps)
      if (result.iterations >= max_iter) {
        result.status = QpStatus::max_iterations;
        detail::setQpMessage(result, "stopped after %d active-set changes", result.iterations);
        return;
      }
      if (time_limit > 0.0 && elapsedUs(start) > time_limit) {
        result.status = QpStatus::time_limit;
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
          result.status = QpStatus::max_iterations;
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
          result.status = QpStatus::infeasible;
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
};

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

Eigen::Index ActiveSetSolver::lastFreeVariables() const { return ws_->nf; }
Eigen::Index ActiveSetSolver::lastActiveSetSize() const { return ws_->q; }

}  // namespace mcid
