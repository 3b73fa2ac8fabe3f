#include "mcid/control/qp_formulation.hpp"

#include <algorithm>

#include "mcid/core/errors.hpp"
#include "mcid/optimization/fallback_solver.hpp"

namespace mcid {

namespace {

QpPattern buildPattern(int nv,
                       int nrho,
                       int nj,
                       const std::vector<const Task*>& tasks,
                       int collision_rows,
                       int contact_rows,
                       std::vector<Eigen::Index>& task_ids,
                       Eigen::Index& release,
                       Eigen::Index& eq,
                       Eigen::Index& torque,
                       Eigen::Index& collision,
                       Eigen::Index& contact) {
  QpPattern p(nv + nrho);
  const auto acc = QpPattern::range(0, nv), gen = QpPattern::range(nv, nrho),
             all = QpPattern::range(0, nv + nrho);
  for (const Task* t : tasks) {
    MCID_THROW_UNLESS(t->cols() == (t->space() == TaskSpace::kAcceleration ? nv : nrho), InputError,
                      "QP formulation: task '", t->name(), "' has ", t->cols(),
                      " columns, expected ", t->space() == TaskSpace::kAcceleration ? nv : nrho);
    task_ids.push_back(
        p.addTask(t->name(), t->rows(), t->space() == TaskSpace::kAcceleration ? acc : gen));
  }
  release = p.addTask("contact_release", nrho, gen);
  eq = p.addEqualities("underactuation", 6, all);        // eq. 26
  torque = p.addInequalities("torque_limits", nj, all);  // eq. 21
  if (collision_rows > 0) collision = p.addInequalities("self_collision", collision_rows, acc);
  if (contact_rows > 0) contact = p.addInequalities("contact_consistency", contact_rows, acc);
  return p;
}

}  // namespace

QpFormulation::QpFormulation(const Model& model,
                             const ContactSet& contacts,
                             std::vector<const Task*> tasks,
                             int self_collision_rows,
                             const QpFormulationParams& params,
                             std::vector<ContactLevelTask> contact_tasks)
    : nv_(model.nv()),
      nrho_(contacts.totalGenerators()),
      nj_(model.jointCount()),
      tasks_(std::move(tasks)),
      params_(params),
      problem_(buildPattern(
          nv_,
          nrho_,
          nj_,
          tasks_,
          self_collision_rows,
          params.contact_consistency != ContactConsistency::kTasks ? 6 * contacts.size() : 0,
          task_ids_,
          release_task_,
          eq_id_,
          torque_id_,
          collision_id_,
          contact_id_)),
      qp_(problem_.makeDenseQp()),
      solver_(params.make_solver ? params.make_solver() : makeQpSolver(params.solver)),
      D_(Eigen::MatrixXd::Zero(nv_, nrho_)),
      D_rho_(Eigen::VectorXd::Zero(nv_)),
      x_(Eigen::VectorXd::Zero(nv_ + nrho_)) {
  MCID_THROW_UNLESS(model.hasFloatingBase(), InputError,
                    "QP formulation: the robot must have a floating base");
  MCID_THROW_UNLESS(solver_ != nullptr, InputError,
                    "QP formulation: make_solver returned no solver");
  const bool bounded = params.contact_consistency == ContactConsistency::kBoundedSlack;
  MCID_THROW_UNLESS(
      bounded ? params.contact_acceleration_bound > 0.0 : params.contact_acceleration_bound == 0.0,
      InputError, "QP formulation: contact_acceleration_bound (", params.contact_acceleration_bound,
      ") must be > 0 with contact_consistency ",
      "bounded_slack and 0 otherwise (contact_consistency is ",
      toString(params.contact_consistency), ")");
  MCID_THROW_UNLESS(params.contact_hold_min_force >= 0.0, InputError,
                    "QP formulation: contact_hold_min_force must be >= 0, got ",
                    params.contact_hold_min_force);
  MCID_THROW_UNLESS(params.contact_hold_tolerance > 0.0, InputError,
                    "QP formulation: contact_hold_tolerance must be > 0, got ",
                    params.contact_hold_tolerance);
  problem_.setRegularization(params.regularization);
  problem_.taskMatrix(release_task_).setIdentity();
  problem_.taskTarget(release_task_).setZero();
  problem_.taskWeights(release_task_).setZero();
  solver_->setup(problem_.pattern().structure(), params.settings);
  auto* chain = dynamic_cast<FallbackSolver*>(solver_.get());
  rows_solver_ = chain != nullptr ? &chain->primary() : solver_.get();
  if (params.contact_consistency == ContactConsistency::kHierarchical)
    first_level_ = std::make_unique<ContactConsistencyLevel>(
        nv_, nrho_, nj_, contacts.size(), self_collision_rows, std::move(contact_tasks),
        params.regularization, params.settings);
}

QpFormulation::~QpFormulation() = default;

void QpFormulation::writeTasks() {
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    const TaskBlock& block = tasks_[i]->block();
    const Eigen::Index id = task_ids_[i];
    problem_.taskMatrix(id) = block.A;
    problem_.taskTarget(id) = block.b;
    problem_.taskWeights(id) = block.weights;
  }
}

void QpFormulation::writeDynamics(const Data& data,
                                  const ContactSet& contacts,
                                  const Eigen::Ref<const Eigen::VectorXd>& u_c,
                                  const Eigen::Ref<const Eigen::VectorXd>& tau_lo,
                                  const Eigen::Ref<const Eigen::VectorXd>& tau_hi) {
  // D = [J_1ᵀ W_1 … J_Lᵀ W_L] (eq. 5), generators of every contact (disabled ones are fixed to 0).
  for (int c = 0; c < contacts.size(); ++c)
    D_.middleCols(contacts.generatorOffset(c), contacts.generatorCount(c)).noalias() =
        contacts.state(c).J.transpose() * contacts.state(c).W;
  auto Aeq = problem_.equalityMatrix(eq_id_);
  Aeq.leftCols(nv_) = data.M.topRows<6>();
  Aeq.rightCols(nrho_) = -D_.topRows<6>();
  problem_.equalityTarget(eq_id_) = -data.h.head<6>() - u_c.head<6>();  // eq. 26
  auto Ain = problem_.inequalityMatrix(torque_id_);
  Ain.leftCols(nv_) = data.M.bottomRows(nj_);
  Ain.rightCols(nrho_) = -D_.bottomRows(nj_);
  // eq. 21 with the integral term: τ = M_j α̇ − D_j ρ + h_j + u_c,j within [τ_lo, τ_hi].
  problem_.inequalityLower(torque_id_) = tau_lo - data.h.tail(nj_) - u_c.tail(nj_);
  problem_.inequalityUpper(torque_id_) = tau_hi - data.h.tail(nj_) - u_c.tail(nj_);
}

void QpFormulation::writeBounds(const ContactSet& contacts,
                                const Eigen::Ref<const Eigen::VectorXd>& acc_lo,
                                const Eigen::Ref<const Eigen::VectorXd>& acc_hi) {
  auto lb = problem_.lowerBounds();
  auto ub = problem_.upperBounds();
  lb.head(6).setConstant(-kQpInfinity);
  ub.head(6).setConstant(kQpInfinity);
  lb.segment(6, nj_) = acc_lo;
  ub.segment(6, nj_) = acc_hi;
  auto release = problem_.taskWeights(release_task_);
  for (int c = 0; c < contacts.size(); ++c) {
    const ContactState& s = contacts.state(c);
    const auto off = nv_ + contacts.generatorOffset(c);
    const auto n = contacts.generatorCount(c);
    lb.segment(off, n).setZero();  // ρ ≥ 0 (section 3.3.2)
    ub.segment(off, n).setConstant(s.enabled ? kQpInfinity : 0.0);
    const double a = std::clamp(s.activation, 0.0, 1.0);
    release.segment(contacts.generatorOffset(c), n)
        .setConstant(s.enabled ? params_.release_regularization * (1.0 - a) * (1.0 - a) : 0.0);
  }
}

void QpFormulation::writeContactConsistency(const ContactSet& contacts) {
  if (contact_id_ < 0) return;
  auto A = problem_.inequalityMatrix(contact_id_);
  auto lo = problem_.inequalityLower(contact_id_);
  auto hi = problem_.inequalityUpper(contact_id_);
  const double bound = params_.contact_acceleration_bound;
  for (int c = 0; c < contacts.size(); ++c) {
    const ContactState& s = contacts.state(c);
    A.middleRows<6>(6 * c) = s.J;
    // Only a contact that fully bears load is held: a ramping contact may still land or lift.
    if (contacts.bearsLoad(c, params_.contact_hold_min_force) && first_level_ == nullptr) {
      lo.segment<6>(6 * c) = -s.Jdot_v.array() - bound;
      hi.segment<6>(6 * c) = -s.Jdot_v.array() + bound;
    } else {
      // The prioritised solve sets its rows from the first level's optimum, in solve().
      lo.segment<6>(6 * c).setConstant(-kQpInfinity);
      hi.segment<6>(6 * c).setConstant(kQpInfinity);
    }
  }
  if (first_level_ != nullptr)
    first_level_->write(problem_, ContactLevelSource{eq_id_, torque_id_, collision_id_}, contacts,
                        params_.contact_hold_min_force);
}

Eigen::Ref<Eigen::MatrixXd> QpFormulation::selfCollisionMatrix() {
  MCID_THROW_UNLESS(collision_id_ >= 0, InputError, "QP formulation: no self-collision rows");
  return problem_.inequalityMatrix(collision_id_);
}

Eigen::Ref<Eigen::VectorXd> QpFormulation::selfCollisionLower() {
  MCID_THROW_UNLESS(collision_id_ >= 0, InputError, "QP formulation: no self-collision rows");
  return problem_.inequalityLower(collision_id_);
}

const QpResult& QpFormulation::solveWithContactRows(WarmStart warm, double start_us) {
  // The chain's primary, warm then once cold (the chain's own retry), and no secondary: a
  // fallback that allocates is for the QP the controller cannot do without, not for an option
  // that can be dropped.
  const double budget = params_.settings.time_limit_us;
  rows_solver_->setTimeLimit(budget);
  if (first_level_ != nullptr) {
    // The prioritised solve: the second level holds the first level's contact accelerations.
    if (!first_level_->solve(budget)) return *first_level_->lastResult();
    auto lo = problem_.inequalityLower(contact_id_);
    auto hi = problem_.inequalityUpper(contact_id_);
    const Eigen::VectorXd& a = first_level_->heldAcceleration();
    const double tol = params_.contact_hold_tolerance;
    for (int c = 0; c < static_cast<int>(a.size() / 6); ++c) {
      if (!first_level_->held(c)) continue;
      lo.segment<6>(6 * c) = a.segment<6>(6 * c).array() - tol;
      hi.segment<6>(6 * c) = a.segment<6>(6 * c).array() + tol;
    }
    if (budget > 0.0) rows_solver_->setTimeLimit(remainingBudget(start_us));
  }
  problem_.form(qp_);
  const QpResult* r = &rows_solver_->solve(qp_, warm);
  if (!r->solved() && r->status != QpStatus::kTimeLimit && warm == WarmStart::kFromPrevious)
    r = &rows_solver_->solve(qp_, WarmStart::kNone);
  return *r;
}

double QpFormulation::remainingBudget(double start_us) const {
  return std::max(params_.settings.time_limit_us - (steadyClockUs() - start_us), 1.0);
}

const QpResult& QpFormulation::solve() {
  const WarmStart warm = warm_ ? WarmStart::kFromPrevious : WarmStart::kNone;
  const bool budgeted = params_.settings.time_limit_us > 0.0;
  const double start = budgeted ? steadyClockUs() : 0.0;
  contact_rows_released_ = false;
  if (contact_id_ < 0) {
    problem_.form(qp_);
    result_ = &solver_->solve(qp_, warm);
  } else {
    solver_->setTimeLimit(params_.settings.time_limit_us);
    result_ = &solveWithContactRows(warm, start);
    if (!result_->solved() && result_->status != QpStatus::kTimeLimit) {
      // Held contacts, torque limits and the joint bounds can leave no solution: solve again
      // with the contacts as Table 2's tasks only (the slack unbounded), by the whole chain,
      // within what is left of the budget, rather than send the safe command.
      problem_.inequalityLower(contact_id_).setConstant(-kQpInfinity);
      problem_.inequalityUpper(contact_id_).setConstant(kQpInfinity);
      problem_.form(qp_);
      if (budgeted) solver_->setTimeLimit(remainingBudget(start));
      result_ = &solver_->solve(qp_, WarmStart::kNone);
      contact_rows_released_ = true;
    }
  }
  if (result_->solved()) {
    warm_ = true;
    x_ = result_->x;
    D_rho_.noalias() = D_ * x_.tail(nrho_);
  } else {
    warm_ = false;
  }
  return *result_;
}

Eigen::Ref<const Eigen::VectorXd> QpFormulation::acceleration() const { return x_.head(nv_); }
Eigen::Ref<const Eigen::VectorXd> QpFormulation::generators() const { return x_.tail(nrho_); }

}  // namespace mcid
