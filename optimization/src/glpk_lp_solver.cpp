#include "mcid/optimization/glpk_lp_solver.hpp"

#include <cmath>
#include <vector>

#include "lp_input_check.hpp"
#include <glpk.h>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {

// GLPK bound type for [lower, upper]; crossed or NaN bounds are rejected before reaching GLPK,
// whose own error handler would abort the process.
int boundType(double lower, double upper, const char* what, int index) {
  detail::checkLpBounds(lower, upper, what, index);
  const bool has_lower = std::isfinite(lower);
  const bool has_upper = std::isfinite(upper);
  if (has_lower && has_upper) return lower == upper ? GLP_FX : GLP_DB;
  if (has_lower) return GLP_LO;
  if (has_upper) return GLP_UP;
  return GLP_FR;
}

double finiteOrZero(double v) { return std::isfinite(v) ? v : 0.0; }

// Bixby's crash basis; GLPK prints while building it whatever msg_lev says, so silence it.
void freshBasis(glp_prob* lp) {
  const int previous = glp_term_out(GLP_OFF);
  glp_adv_basis(lp, 0);
  glp_term_out(previous);
}

}  // namespace

struct GlpkLpSolver::Impl {
  LpSettings settings;
  glp_prob* lp = nullptr;
  glp_smcp parm{};
  int rows = 0;
  int cols = 0;
  LpResult result;

  ~Impl() {
    if (lp != nullptr) glp_delete_prob(lp);
  }
};

GlpkLpSolver::GlpkLpSolver(const LpSettings& settings) : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
  glp_init_smcp(&impl_->parm);
  impl_->parm.msg_lev = GLP_MSG_OFF;
  impl_->parm.presolve = settings.presolve ? GLP_ON : GLP_OFF;
  impl_->parm.it_lim = settings.iteration_limit;
  // Dantzig pricing: on the small LPs of the feasible regions (≤ ~100 columns, a few pivots per
  // warm-started solve) it is ~15 % faster than the default projected steepest edge.
  impl_->parm.pricing = GLP_PT_STD;
}

GlpkLpSolver::~GlpkLpSolver() = default;

void GlpkLpSolver::setup(const LpProblem& p) {
  detail::checkLpProblem(p);
  const Eigen::Index m = p.A.rows();
  const Eigen::Index n = p.A.cols();
  Impl& d = *impl_;
  if (d.lp != nullptr) glp_delete_prob(d.lp);
  d.lp = glp_create_prob();
  d.rows = static_cast<int>(m);
  d.cols = static_cast<int>(n);
  if (m > 0) glp_add_rows(d.lp, d.rows);
  glp_add_cols(d.lp, d.cols);
  for (int i = 0; i < d.rows; ++i) {
    const int type = boundType(p.row_lower[i], p.row_upper[i], "row", i);
    glp_set_row_bnds(d.lp, i + 1, type, finiteOrZero(p.row_lower[i]), finiteOrZero(p.row_upper[i]));
  }
  for (int j = 0; j < d.cols; ++j) {
    const int type = boundType(p.col_lower[j], p.col_upper[j], "column", j);
    glp_set_col_bnds(d.lp, j + 1, type, finiteOrZero(p.col_lower[j]), finiteOrZero(p.col_upper[j]));
  }
  // GLPK's triplet arrays are 1-based; entry 0 is unused.
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int j = 0; j < d.cols; ++j)
    for (int i = 0; i < d.rows; ++i)
      if (p.A(i, j) != 0.0) {
        ia.push_back(i + 1);
        ja.push_back(j + 1);
        ar.push_back(p.A(i, j));
      }
  glp_load_matrix(d.lp, static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  d.result = LpResult{};
  d.result.x = Eigen::VectorXd::Zero(n);
  setObjective(p.objective, p.sense);
  freshBasis(d.lp);
}

void GlpkLpSolver::setObjective(const Eigen::Ref<const Eigen::VectorXd>& c, LpSense sense) {
  Impl& d = *impl_;
  MCID_THROW_UNLESS(d.lp != nullptr, InputError, "LP: setObjective before setup");
  MCID_CHECK_SIZE("LP objective", c.size(), d.cols);
  MCID_THROW_UNLESS(c.allFinite(), InputError, "LP: objective must be finite");
  glp_set_obj_dir(d.lp, sense == LpSense::kMinimize ? GLP_MIN : GLP_MAX);
  for (int j = 0; j < d.cols; ++j) glp_set_obj_coef(d.lp, j + 1, c[j]);
}

void GlpkLpSolver::setColumnBounds(int col, double lower, double upper) {
  Impl& d = *impl_;
  MCID_THROW_UNLESS(d.lp != nullptr, InputError, "LP: setColumnBounds before setup");
  MCID_THROW_UNLESS(col >= 0 && col < d.cols, InputError, "LP column index: expected 0..",
                    d.cols - 1, ", got ", col);
  glp_set_col_bnds(d.lp, col + 1, boundType(lower, upper, "column", col), finiteOrZero(lower),
                   finiteOrZero(upper));
}

void GlpkLpSolver::setRowBounds(int row, double lower, double upper) {
  Impl& d = *impl_;
  MCID_THROW_UNLESS(d.lp != nullptr, InputError, "LP: setRowBounds before setup");
  MCID_THROW_UNLESS(row >= 0 && row < d.rows, InputError, "LP row index: expected 0..", d.rows - 1,
                    ", got ", row);
  glp_set_row_bnds(d.lp, row + 1, boundType(lower, upper, "row", row), finiteOrZero(lower),
                   finiteOrZero(upper));
}

const LpResult& GlpkLpSolver::solve() {
  Impl& d = *impl_;
  LpResult& r = d.result;
  if (d.lp == nullptr) {
    r.status = LpStatus::kNotSetUp;
    return r;
  }
  const int iterations_before = glp_get_it_cnt(d.lp);
  int ret = glp_simplex(d.lp, &d.parm);
  if (ret == GLP_EBADB || ret == GLP_ESING || ret == GLP_ECOND) {
    // The kept basis became unusable (e.g. after bound changes): restart from a fresh one.
    freshBasis(d.lp);
    ret = glp_simplex(d.lp, &d.parm);
  }
  r.iterations = glp_get_it_cnt(d.lp) - iterations_before;
  if (ret == GLP_EITLIM) {
    r.status = LpStatus::kIterationLimit;
    return r;
  }
  if (ret != 0) {
    r.status = LpStatus::kNumericalError;
    return r;
  }
  switch (glp_get_status(d.lp)) {
    case GLP_OPT:
      r.status = LpStatus::kOptimal;
      break;
    case GLP_NOFEAS:
      r.status = LpStatus::kInfeasible;
      break;
    case GLP_UNBND:
      r.status = LpStatus::kUnbounded;
      break;
    default:
      r.status = LpStatus::kNumericalError;
      break;
  }
  if (r.status != LpStatus::kOptimal) return r;
  r.objective_value = glp_get_obj_val(d.lp);
  for (int j = 0; j < d.cols; ++j) r.x[j] = glp_get_col_prim(d.lp, j + 1);
  return r;
}

}  // namespace mcid
