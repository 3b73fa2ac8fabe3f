// Ipopt as the reference and fallback QP backend. What it is handed differs from the DenseQp in
// three ways, each for a true answer:
// - The least-squares rows (A_ls, b_ls) become variables t = A_ls x − b_ls with objective ½‖t‖²
//   and one constraint row each, scaled to unit size: a x − t/ν = b/ν with ν = max|A_ls row|.
//   H + A_lsᵀA_ls is never formed, and MUMPS factorises a KKT matrix in which the 1e10 weights
//   appear as 1/ν² beside unit entries, not as 1e10 beside γ.
// - Dependent equality rows are found first (column-pivoted QR of the rows, over the free
//   variables): consistent ones are dropped (their multipliers are 0), an inconsistent one makes
//   the QP `infeasible` without Ipopt.
// - When Ipopt stops without a solution, a phase-1 LP (qp_phase_one.hpp) decides whether the
//   constraints can hold at all: if not, the status is `infeasible`, not Ipopt's iteration cap.
#include "mcid/optimization/ipopt_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "qp_input_check.hpp"
#include "qp_phase_one.hpp"
#include <Eigen/QR>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "mcid/core/errors.hpp"
#include "mcid/optimization/kkt.hpp"

namespace mcid {

namespace {

using Eigen::Index;
constexpr double kIpoptInfinity = 1e20;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (±1e19)

double clampInf(double v) {
  if (v >= kIpoptInfinity) return kIpoptInfinity;
  if (v <= -kIpoptInfinity) return -kIpoptInfinity;
  return v;
}

/// The QP as an Ipopt NLP over z = [x; t]. Structural nonzeros come from the QpStructure
/// patterns; the equality rows passed are `eq_rows` (the independent ones).
class QpTnlp final : public Ipopt::TNLP {
 public:
  QpTnlp(const QpStructure& s, std::vector<Index> eq_rows)
      : n_(s.num_variables),
        mi_(s.num_inequalities),
        mls_(s.num_ls_rows),
        eq_rows_(std::move(eq_rows)) {
    me_ = static_cast<Index>(eq_rows_.size());
    for (Index j = 0; j < n_; ++j)
      for (Index i = j; i < n_; ++i)
        if (i == j || s.H_pattern(i, j) || s.H_pattern(j, i)) {
          h_row_.push_back(static_cast<int>(i));
          h_col_.push_back(static_cast<int>(j));
        }
    for (Index k = 0; k < mls_; ++k) {  // ½‖t‖²
      h_row_.push_back(static_cast<int>(n_ + k));
      h_col_.push_back(static_cast<int>(n_ + k));
    }
    auto entry = [&](Index row, Index col) {
      j_row_.push_back(static_cast<int>(row));
      j_col_.push_back(static_cast<int>(col));
    };
    for (Index r = 0; r < me_; ++r)
      for (Index j = 0; j < n_; ++j)
        if (s.A_eq_pattern(eq_rows_[r], j)) entry(r, j);
    for (Index i = 0; i < mi_; ++i)
      for (Index j = 0; j < n_; ++j)
        if (s.A_pattern(i, j)) entry(me_ + i, j);
    for (Index k = 0; k < mls_; ++k) {
      for (Index j = 0; j < n_; ++j)
        if (s.A_ls_pattern(k, j)) entry(me_ + mi_ + k, j);
      entry(me_ + mi_ + k, n_ + k);
    }
    x.setZero(n_ + mls_);
    z_l.setZero(n_ + mls_);
    z_u.setZero(n_ + mls_);
    lambda.setZero(numRows());
    ls_norm.setOnes(mls_);
  }

  Index numRows() const { return me_ + mi_ + mls_; }
  const std::vector<Index>& eqRows() const { return eq_rows_; }

  const DenseQp* qp = nullptr;
  bool warm = false;
  double deadline_us = 0.0;  // steady clock (µs) past which the solve stops; 0 = none
  bool stopped_at_deadline = false;
  Eigen::VectorXd x, z_l, z_u, lambda;  // warm-start input, then the solution ([x; t])
  Eigen::VectorXd ls_norm;              // ν of each least-squares row
  double objective = 0.0;

  /// ν = max|A_ls row| (1 for a zero row), from the current QP.
  void scaleLeastSquaresRows() {
    for (Index k = 0; k < mls_; ++k) {
      const double v = qp->A_ls.row(k).cwiseAbs().maxCoeff();
      ls_norm[k] = v > 0.0 ? v : 1.0;
    }
  }

  bool get_nlp_info(Ipopt::Index& n,
                    Ipopt::Index& m,
                    Ipopt::Index& nnz_jac,
                    Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<int>(n_ + mls_);
    m = static_cast<int>(numRows());
    nnz_jac = static_cast<int>(j_row_.size());
    nnz_h = static_cast<int>(h_row_.size());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index,
                       Ipopt::Number* x_l,
                       Ipopt::Number* x_u,
                       Ipopt::Index,
                       Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (Index j = 0; j < n_; ++j) {
      x_l[j] = clampInf(qp->lb[j]);
      x_u[j] = clampInf(qp->ub[j]);
    }
    for (Index k = 0; k < mls_; ++k) {
      x_l[n_ + k] = -kIpoptInfinity;
      x_u[n_ + k] = kIpoptInfinity;
    }
    for (Index r = 0; r < me_; ++r) g_l[r] = g_u[r] = qp->b_eq[eq_rows_[r]];
    for (Index i = 0; i < mi_; ++i) {
      g_l[me_ + i] = clampInf(qp->lb_A[i]);
      g_u[me_ + i] = clampInf(qp->ub_A[i]);
    }
    for (Index k = 0; k < mls_; ++k)
      g_l[me_ + mi_ + k] = g_u[me_ + mi_ + k] = qp->b_ls[k] / ls_norm[k];
    return true;
  }

  bool get_starting_point(Ipopt::Index,
                          bool init_x,
                          Ipopt::Number* x0,
                          bool init_z,
                          Ipopt::Number* zl0,
                          Ipopt::Number* zu0,
                          Ipopt::Index,
                          bool init_lambda,
                          Ipopt::Number* lambda0) override {
    for (Index j = 0; j < n_ + mls_; ++j) {
      if (init_x) x0[j] = warm ? x[j] : 0.0;
      if (init_z) {
        zl0[j] = z_l[j];
        zu0[j] = z_u[j];
      }
    }
    if (init_x && !warm)  // t consistent with x = 0
      for (Index k = 0; k < mls_; ++k) x0[n_ + k] = -qp->b_ls[k];
    if (init_lambda)
      for (Index i = 0; i < numRows(); ++i) lambda0[i] = lambda[i];
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* zp, bool, Ipopt::Number& f) override {
    const Eigen::Map<const Eigen::VectorXd> xv(zp, n_), tv(zp + n_, mls_);
    double quad = 0.0;
    for (Index j = 0; j < n_; ++j) quad += xv[j] * qp->H.col(j).dot(xv);
    f = 0.5 * (quad + tv.squaredNorm()) + qp->g.dot(xv);
    return true;
  }

  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* zp, bool, Ipopt::Number* grad) override {
    const Eigen::Map<const Eigen::VectorXd> xv(zp, n_);
    Eigen::Map<Eigen::VectorXd> gv(grad, n_);
    gv.noalias() = qp->H * xv;
    gv += qp->g;
    for (Index k = 0; k < mls_; ++k) grad[n_ + k] = zp[n_ + k];
    return true;
  }

  bool eval_g(
      Ipopt::Index, const Ipopt::Number* zp, bool, Ipopt::Index, Ipopt::Number* gp) override {
    const Eigen::Map<const Eigen::VectorXd> xv(zp, n_);
    for (Index r = 0; r < me_; ++r) gp[r] = qp->A_eq.row(eq_rows_[r]).dot(xv);
    if (mi_ > 0) Eigen::Map<Eigen::VectorXd>(gp + me_, mi_).noalias() = qp->A * xv;
    for (Index k = 0; k < mls_; ++k)
      gp[me_ + mi_ + k] = (qp->A_ls.row(k).dot(xv) - zp[n_ + k]) / ls_norm[k];
    return true;
  }

  bool eval_jac_g(Ipopt::Index,
                  const Ipopt::Number*,
                  bool,
                  Ipopt::Index,
                  Ipopt::Index nele,
                  Ipopt::Index* rows,
                  Ipopt::Index* cols,
                  Ipopt::Number* values) override {
    if (values == nullptr) {
      for (int k = 0; k < nele; ++k) {
        rows[k] = j_row_[k];
        cols[k] = j_col_[k];
      }
      return true;
    }
    for (int k = 0; k < nele; ++k) {
      const Index r = j_row_[k], c = j_col_[k];
      if (r < me_) {
        values[k] = qp->A_eq(eq_rows_[r], c);
      } else if (r < me_ + mi_) {
        values[k] = qp->A(r - me_, c);
      } else {
        const Index l = r - me_ - mi_;
        values[k] = (c < n_ ? qp->A_ls(l, c) : -1.0) / ls_norm[l];
      }
    }
    return true;
  }

  bool eval_h(Ipopt::Index,
              const Ipopt::Number*,
              bool,
              Ipopt::Number obj_factor,
              Ipopt::Index,
              const Ipopt::Number*,
              bool,
              Ipopt::Index nele,
              Ipopt::Index* rows,
              Ipopt::Index* cols,
              Ipopt::Number* values) override {
    if (values == nullptr) {
      for (int k = 0; k < nele; ++k) {
        rows[k] = h_row_[k];
        cols[k] = h_col_[k];
      }
      return true;
    }
    for (int k = 0; k < nele; ++k)
      values[k] = obj_factor * (h_row_[k] < n_ ? qp->H(h_row_[k], h_col_[k]) : 1.0);
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode,
                             Ipopt::Index,
                             Ipopt::Number,
                             Ipopt::Number,
                             Ipopt::Number,
                             Ipopt::Number,
                             Ipopt::Number,
                             Ipopt::Number,
                             Ipopt::Number,
                             Ipopt::Number,
                             Ipopt::Index,
                             const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    // Ipopt's max_cpu_time counts CPU time; the budget is wall-clock time.
    if (deadline_us > 0.0 && steadyClockUs() > deadline_us) {
      stopped_at_deadline = true;
      return false;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn,
                         Ipopt::Index,
                         const Ipopt::Number* zp,
                         const Ipopt::Number* zl,
                         const Ipopt::Number* zu,
                         Ipopt::Index,
                         const Ipopt::Number*,
                         const Ipopt::Number* lam,
                         Ipopt::Number obj,
                         const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x = Eigen::Map<const Eigen::VectorXd>(zp, n_ + mls_);
    z_l = Eigen::Map<const Eigen::VectorXd>(zl, n_ + mls_);
    z_u = Eigen::Map<const Eigen::VectorXd>(zu, n_ + mls_);
    lambda = Eigen::Map<const Eigen::VectorXd>(lam, numRows());
    objective = obj;
  }

 private:
  Index n_, me_ = 0, mi_, mls_;
  std::vector<Index> eq_rows_;
  std::vector<int> h_row_, h_col_, j_row_, j_col_;
};

QpStatus mapStatus(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return QpStatus::kSolved;
    case Ipopt::Infeasible_Problem_Detected:
      return QpStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
      return QpStatus::kMaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return QpStatus::kTimeLimit;
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Invalid_Option:
    case Ipopt::Invalid_Number_Detected:
      return QpStatus::kInvalidInput;
    default:
      return QpStatus::kNumericalError;
  }
}

/// The independent equality rows over the free variables (lb < ub), in their original order;
/// `inconsistent` is a dependent row whose target contradicts them (−1: none). Rows are scaled
/// to unit size before a column-pivoted QR of their transpose ranks them.
std::vector<Index> independentEqualityRows(const DenseQp& qp,
                                           double tolerance,
                                           Index& inconsistent) {
  inconsistent = -1;
  const Index n = qp.numVariables(), me = qp.numEqualities();
  std::vector<Index> rows;
  if (me == 0) return rows;
  std::vector<Index> free_cols;
  Eigen::VectorXd x_fixed = Eigen::VectorXd::Zero(n);
  for (Index j = 0; j < n; ++j) {
    if (qp.lb[j] == qp.ub[j])
      x_fixed[j] = qp.lb[j];
    else
      free_cols.push_back(j);
  }
  const Index nf = static_cast<Index>(free_cols.size());
  Eigen::MatrixXd At(nf, me);  // scaled rows, transposed, over the free columns
  Eigen::VectorXd b = qp.b_eq - qp.A_eq * x_fixed, row_scale(me);
  for (Index i = 0; i < me; ++i) {
    for (Index k = 0; k < nf; ++k) At(k, i) = qp.A_eq(i, free_cols[k]);
    const double s = nf > 0 ? At.col(i).cwiseAbs().maxCoeff() : 0.0;
    row_scale[i] = s > 0.0 ? s : 1.0;
    At.col(i) /= row_scale[i];
    b[i] /= row_scale[i];
  }
  Index rank = 0;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr;
  if (nf > 0) {
    qr.setThreshold(tolerance);
    qr.compute(At);
    rank = qr.rank();
  }
  std::vector<char> kept(static_cast<std::size_t>(me), 0);
  for (Index k = 0; k < rank; ++k) kept[qr.colsPermutation().indices()[k]] = 1;
  for (Index i = 0; i < me; ++i)
    if (kept[i]) rows.push_back(i);
  if (rank == me) return rows;
  // Consistency: x_p = Q₁R₁⁻ᵀb_K solves the kept rows; every dropped row must hold at x_p.
  Eigen::VectorXd x_p = Eigen::VectorXd::Zero(nf);
  if (rank > 0) {
    Eigen::VectorXd bk(rank);
    for (Index k = 0; k < rank; ++k) bk[k] = b[qr.colsPermutation().indices()[k]];
    const auto R1 = qr.matrixR().topLeftCorner(rank, rank).triangularView<Eigen::Upper>();
    R1.transpose().solveInPlace(bk);
    Eigen::VectorXd w = Eigen::VectorXd::Zero(nf);
    w.head(rank) = bk;
    x_p = qr.householderQ() * w;
  }
  for (Index i = 0; i < me; ++i) {
    if (kept[i]) continue;
    const double residual = At.col(i).dot(x_p) - b[i];
    const double scale = std::max({1.0, std::abs(b[i]), At.col(i).cwiseAbs().dot(x_p.cwiseAbs())});
    if (std::abs(residual) > 1e3 * tolerance * scale) {
      inconsistent = i;
      break;
    }
  }
  return rows;
}

}  // namespace

struct IpoptSolver::Impl {
  QpSettings settings;
  QpStructure structure;
  Index n = 0, me = 0, mi = 0, mls = 0;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<QpTnlp> nlp;
  bool first = true;
  bool have_prev = false;
  double time_limit_us = 0.0;
  Eigen::VectorXd gradient;
  QpResult result;
};

IpoptSolver::IpoptSolver() : impl_(std::make_unique<Impl>()) {}
IpoptSolver::~IpoptSolver() = default;
IpoptSolver::IpoptSolver(IpoptSolver&&) noexcept = default;
IpoptSolver& IpoptSolver::operator=(IpoptSolver&&) noexcept = default;

void IpoptSolver::setup(const QpStructure& structure, const QpSettings& settings) {
  MCID_THROW_UNLESS(structure.num_variables > 0, InputError,
                    "ipopt setup: expected at least one variable, got ", structure.num_variables);
  auto& m = *impl_;
  m.settings = settings;
  m.structure = structure;
  m.n = structure.num_variables;
  m.me = structure.num_equalities;
  m.mi = structure.num_inequalities;
  m.mls = structure.num_ls_rows;
  m.nlp = nullptr;
  m.app = IpoptApplicationFactory();
  auto opts = m.app->Options();
  opts->SetIntegerValue("print_level", 0);
  opts->SetStringValue("sb", "yes");
  opts->SetStringValue("print_user_options", "no");
  opts->SetNumericValue("tol", settings.ipopt_tolerance);
  // Ipopt's `tol` is scaled by the multipliers' size, which with weights up to 1e10 lets it stop
  // with a complementarity of 1e-5 in directions held only by γ: bound the unscaled errors too.
  opts->SetNumericValue("compl_inf_tol", settings.ipopt_tolerance);
  opts->SetNumericValue("constr_viol_tol", settings.ipopt_tolerance);
  opts->SetNumericValue("dual_inf_tol", 1e-6);
  // No gradient-based scaling: it shrinks the objective (|f| ~ 1e5 at Table 2's weights) until
  // γ = 1e-6 falls below MUMPS's pivot tolerance, and Ipopt then regularises the Hessian and
  // stalls ~10 % off along the directions γ holds. And no "acceptable" exits: a reference
  // answers at its tolerance or says it could not.
  opts->SetStringValue("nlp_scaling_method", "none");
  opts->SetIntegerValue("acceptable_iter", 0);
  opts->SetIntegerValue("max_iter", settings.ipopt_max_iterations);
  opts->SetStringValue("mehrotra_algorithm", "yes");
  opts->SetNumericValue("bound_relax_factor", 0.0);
  opts->SetStringValue("hessian_constant", "yes");
  opts->SetStringValue("jac_c_constant", "yes");
  opts->SetStringValue("jac_d_constant", "yes");
  opts->SetStringValue("linear_solver", "mumps");
  MCID_THROW_UNLESS(m.app->Initialize() == Ipopt::Solve_Succeeded, InputError,
                    "ipopt setup: Ipopt failed to initialise");
  m.first = true;
  m.have_prev = false;
  m.time_limit_us = settings.time_limit_us;
  m.gradient.setZero(m.n);
  m.result.x.setZero(m.n);
  m.result.y_eq.setZero(m.me);
  m.result.y_A.setZero(m.mi);
  m.result.y_bounds.setZero(m.n);
}

void IpoptSolver::setTimeLimit(double time_limit_us) { impl_->time_limit_us = time_limit_us; }

const QpResult& IpoptSolver::solve(const DenseQp& qp, WarmStart warm) {
  const auto start = std::chrono::steady_clock::now();
  auto& m = *impl_;
  auto& r = m.result;
  r.backend = QpBackend::kIpopt;
  r.message[0] = '\0';
  r.iterations = 0;
  r.kkt = KktResiduals{};
  auto elapsedUs = [&] {
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
        .count();
  };
  auto finish = [&]() -> const QpResult& {
    r.solve_us = elapsedUs();
    return r;
  };
  if (!detail::qpSizesMatch(qp, m.n, m.me, m.mi, m.mls, r) ||
      (m.settings.check_input && !detail::qpValuesUsable(qp, r))) {
    r.status = QpStatus::kInvalidInput;
    return finish();
  }

  // Dependent equality rows: dropped when consistent, a certificate of infeasibility when not.
  Index inconsistent = -1;
  std::vector<Index> eq_rows =
      independentEqualityRows(qp, m.settings.dependency_tolerance, inconsistent);
  if (inconsistent >= 0) {
    r.status = QpStatus::kInfeasible;
    detail::setQpMessage(r, "equality row %ld contradicts the other equality rows",
                         static_cast<long>(inconsistent));
    m.have_prev = false;
    return finish();
  }
  if (!Ipopt::IsValid(m.nlp) || eq_rows != m.nlp->eqRows()) {
    // A new set of rows is a new NLP: solve it from scratch.
    m.nlp = new QpTnlp(m.structure, std::move(eq_rows));
    m.first = true;
    m.have_prev = false;
  }
  m.nlp->qp = &qp;
  m.nlp->scaleLeastSquaresRows();
  const bool use_warm = warm == WarmStart::kFromPrevious && m.have_prev;
  m.nlp->warm = use_warm;
  auto opts = m.app->Options();
  opts->SetStringValue("warm_start_init_point", use_warm ? "yes" : "no");
  if (use_warm) {
    opts->SetNumericValue("warm_start_bound_push", 1e-9);
    opts->SetNumericValue("warm_start_mult_bound_push", 1e-9);
    opts->SetNumericValue("warm_start_slack_bound_push", 1e-9);
    opts->SetNumericValue("mu_init", 1e-6);
  } else {
    opts->SetNumericValue("mu_init", 0.1);
  }
  // The budget: Ipopt's own CPU-time cap, and the wall-clock deadline checked every iteration.
  const double limit_us = m.time_limit_us;
  opts->SetNumericValue("max_cpu_time", limit_us > 0.0 ? std::max(limit_us, 1.0) * 1e-6 : 1e6);
  m.nlp->deadline_us = limit_us > 0.0 ? steadyClockUs() + limit_us - elapsedUs() : 0.0;
  m.nlp->stopped_at_deadline = false;
  Ipopt::ApplicationReturnStatus status;
  try {
    status = m.first ? m.app->OptimizeTNLP(m.nlp) : m.app->ReOptimizeTNLP(m.nlp);
  } catch (...) {
    status = Ipopt::Internal_Error;
  }
  m.first = false;
  r.status = mapStatus(status);
  if (status == Ipopt::User_Requested_Stop && m.nlp->stopped_at_deadline)
    r.status = QpStatus::kTimeLimit;
  auto stats = m.app->Statistics();
  if (Ipopt::IsValid(stats)) r.iterations = stats->IterationCount();
  if (r.status == QpStatus::kTimeLimit) {
    detail::setQpMessage(r, "Ipopt stopped at the time limit of %g us", limit_us);
  } else if (status == Ipopt::Not_Enough_Degrees_Of_Freedom) {
    detail::setQpMessage(r,
                         "Ipopt refuses more independent equality rows (%ld) than free variables",
                         static_cast<long>(m.nlp->eqRows().size()));
  } else if (r.status != QpStatus::kSolved && r.status != QpStatus::kInvalidInput) {
    // Ipopt has no answer: can the constraints hold at all? (An LP, if time is left.)
    const bool time_left = limit_us <= 0.0 || elapsedUs() < limit_us;
    detail::PhaseOne phase_one;
    if (time_left && detail::minimumViolation(qp, phase_one) && phase_one.infeasible) {
      r.status = QpStatus::kInfeasible;
      detail::setQpMessage(r,
                           "constraints cannot hold (Ipopt status %d; %s %ld is violated by "
                           "at least %.3g)",
                           static_cast<int>(status),
                           phase_one.worst_is_equality ? "equality row" : "row",
                           static_cast<long>(phase_one.worst_row), phase_one.violation);
    } else {
      detail::setQpMessage(r, "Ipopt returned status %d", static_cast<int>(status));
    }
  } else if (r.status == QpStatus::kInfeasible) {
    detail::setQpMessage(r, "Ipopt detected infeasible constraints");
  }

  // Ipopt: ∇f + ∇gᵀλ − z_L + z_U = 0; ours: Hx + g + Aᵀy + y_bounds = 0.
  r.x = m.nlp->x.head(m.n);
  r.y_eq.setZero();
  const auto& kept = m.nlp->eqRows();
  for (std::size_t k = 0; k < kept.size(); ++k) r.y_eq[kept[k]] = m.nlp->lambda[k];
  r.y_A = m.nlp->lambda.segment(static_cast<Index>(kept.size()), m.mi);
  r.y_bounds = m.nlp->z_u.head(m.n) - m.nlp->z_l.head(m.n);
  // Ipopt turns fixed variables (lb = ub) into parameters and reports no multiplier for them:
  // close their stationarity equations instead.
  qp.gradient(r.x, m.gradient);
  for (Index j = 0; j < m.n; ++j) {
    if (qp.lb[j] != qp.ub[j]) continue;
    double s = m.gradient[j];
    if (m.me > 0) s += qp.A_eq.col(j).dot(r.y_eq);
    if (m.mi > 0) s += qp.A.col(j).dot(r.y_A);
    r.y_bounds[j] = -s;
  }
  r.objective = qp.objective(r.x);
  if (m.settings.compute_kkt) r.kkt = computeKktResiduals(qp, r);
  m.have_prev = r.status == QpStatus::kSolved;
  return finish();
}

}  // namespace mcid
