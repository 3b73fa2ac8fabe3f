// The in-house active-set solver's input and output: allocation at setup, elimination of fixed
// and pinned variables, full-space results and multipliers, and the warm-start memory.
#include "active_set_workspace.hpp"
#include "qp_input_check.hpp"

#include "mcid/optimization/kkt.hpp"

namespace mcid {

using Eigen::Index;
using Clock = ActiveSetClock;

void ActiveSetSolver::Workspace::allocate(const QpStructure& s, const QpSettings& st) {
  settings = st;
  N = s.num_variables;
  Me = s.num_equalities;
  Mi = s.num_inequalities;
  Mls = s.num_ls_rows;
  free_vars.assign(N, 0);
  position.assign(N, -1);
  L.resize(N, N);
  Als.resize(Mls, N);
  bls.resize(Mls);
  ls_residual.resize(Mls);
  ls_scale.resize(Mls);
  ls_row.resize(N);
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

void ActiveSetSolver::Workspace::reduce(const DenseQp& qp) {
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
    Als = qp.A_ls;
    bls = qp.b_ls;
  } else {
    for (Index k = 0; k < nf; ++k) {
      const Index jk = free_vars[k];
      // Lower triangle only: the Cholesky factorisation reads nothing else.
      for (Index i = k; i < nf; ++i) L(i, k) = qp.H(free_vars[i], jk);
      for (Index i = 0; i < Me; ++i) Aeq(i, k) = qp.A_eq(i, jk);
      for (Index i = 0; i < Mi; ++i) Ain(i, k) = qp.A(i, jk);
      for (Index i = 0; i < Mls; ++i) Als(i, k) = qp.A_ls(i, jk);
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
    bls = qp.b_ls;
    for (Index j = 0; j < N; ++j) {
      if (position[j] >= 0 || x_full[j] == 0.0) continue;
      const double xj = x_full[j];
      for (Index i = 0; i < Me; ++i) beq[i] -= qp.A_eq(i, j) * xj;
      for (Index i = 0; i < Mls; ++i) bls[i] -= qp.A_ls(i, j) * xj;
      for (Index i = 0; i < Mi; ++i) {
        lo[i] -= qp.A(i, j) * xj;
        hi[i] -= qp.A(i, j) * xj;
      }
    }
  }
  for (Index i = 0; i < Me; ++i) row_l1[i] = Aeq.row(i).head(nf).cwiseAbs().sum();
  for (Index i = 0; i < Mi; ++i) row_l1[Me + i] = Ain.row(i).head(nf).cwiseAbs().sum();
}

void ActiveSetSolver::Workspace::assembleResult(const DenseQp& qp) {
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
  // The least-squares rows' residuals and their rounding scales, for the closures below.
  for (Index i = 0; i < Mls; ++i) {
    ls_residual[i] = qp.A_ls.row(i).dot(result.x) - qp.b_ls[i];
    ls_scale[i] = qp.A_ls.row(i).cwiseAbs().dot(result.x.cwiseAbs()) + std::abs(qp.b_ls[i]);
  }
  if (nf < N) {
    // Multipliers of the fixed and pinned variables close the stationarity equations.
    for (Index j = 0; j < N; ++j) {
      if (position[j] >= 0) continue;
      double s = qp.g[j] + qp.H.col(j).dot(result.x);
      if (Mls > 0) s += qp.A_ls.col(j).dot(ls_residual);
      if (Me > 0) s += qp.A_eq.col(j).dot(result.y_eq);
      if (Mi > 0) s += qp.A.col(j).dot(result.y_A);
      result.y_bounds[j] = -s;
    }
  }
}

Index ActiveSetSolver::Workspace::releaseWrongPins(const DenseQp& qp) {
  Index released = 0;
  for (Index j = 0; j < N; ++j) {
    if (pin[j] == 0) continue;
    // Lower bound (pin +1) needs y ≤ 0, upper (pin −1) y ≥ 0, to this row's rounding scale.
    double scale =
        std::max(1.0, std::abs(qp.g[j]) + qp.H.col(j).cwiseAbs().dot(result.x.cwiseAbs()));
    if (Mls > 0) scale += qp.A_ls.col(j).cwiseAbs().dot(ls_scale);
    if (pin[j] * result.y_bounds[j] > 1e-12 * scale) {
      pin[j] = 0;
      --num_pinned;
      ++released;
    }
  }
  return released;
}

void ActiveSetSolver::Workspace::clearPins() {
  std::fill(pin.begin(), pin.end(), 0);
  num_pinned = 0;
}

void ActiveSetSolver::Workspace::finalize(const DenseQp& qp, Clock::time_point start) {
  result.objective = qp.objective(result.x);
  if (settings.compute_kkt) result.kkt = computeKktResiduals(qp, result);
  if (result.status == QpStatus::kSolved && !result.x.allFinite()) {
    result.status = QpStatus::kNumericalError;
    detail::setQpMessage(result, "non-finite solution");
  }
  rememberActiveSet();
  have_prev = result.status == QpStatus::kSolved;
  result.solve_us = elapsedUs(start);
}

void ActiveSetSolver::Workspace::rememberActiveSet() {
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

}  // namespace mcid
