#include "mcid/control/contact_consistency_level.hpp"

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {

constexpr double kFirstLevelRegularizationFraction = 1e-3;

QpPattern levelPattern(int nv,
                       int nrho,
                       int nj,
                       int contacts,
                       int collision_rows,
                       const std::vector<ContactLevelTask>& tasks,
                       std::vector<Eigen::Index>& task_ids,
                       Eigen::Index& eq,
                       Eigen::Index& torque,
                       Eigen::Index& collision) {
  MCID_THROW_UNLESS(contacts > 0, InputError,
                    "contact consistency level: a prioritised solve needs contacts");
  std::vector<int> per_contact(static_cast<std::size_t>(contacts), 0);
  QpPattern p(nv + nrho);
  const auto acc = QpPattern::range(0, nv), all = QpPattern::range(0, nv + nrho);
  for (const ContactLevelTask& t : tasks) {
    MCID_THROW_UNLESS(t.task != nullptr && t.contact >= 0 && t.contact < contacts &&
                          t.task->space() == TaskSpace::kAcceleration && t.task->cols() == nv,
                      InputError, "contact consistency level: task '",
                      t.task != nullptr ? t.task->name() : std::string("null"),
                      "' is no acceleration task of a contact in [0, ", contacts, ")");
    ++per_contact[static_cast<std::size_t>(t.contact)];
    task_ids.push_back(p.addTask(t.task->name(), t.task->rows(), acc));
  }
  for (int c = 0; c < contacts; ++c)
    MCID_THROW_UNLESS(per_contact[static_cast<std::size_t>(c)] > 0, InputError,
                      "contact consistency level: contact ", c, " has no task");
  eq = p.addEqualities("underactuation", 6, all);        // eq. 26
  torque = p.addInequalities("torque_limits", nj, all);  // eq. 21
  if (collision_rows > 0) collision = p.addInequalities("self_collision", collision_rows, acc);
  return p;
}

}  // namespace

ContactConsistencyLevel::ContactConsistencyLevel(int nv,
                                                 int nrho,
                                                 int nj,
                                                 int contacts,
                                                 int self_collision_rows,
                                                 std::vector<ContactLevelTask> tasks,
                                                 double regularization,
                                                 const QpSettings& settings)
    : nv_(nv),
      tasks_(std::move(tasks)),
      problem_(levelPattern(nv,
                            nrho,
                            nj,
                            contacts,
                            self_collision_rows,
                            tasks_,
                            task_ids_,
                            eq_,
                            torque_,
                            collision_)),
      J_(Eigen::MatrixXd::Zero(6 * contacts, nv)),
      qp_(problem_.makeDenseQp()),
      solver_(makeQpSolver("active-set")),
      held_(Eigen::VectorXd::Zero(6 * contacts)),
      held_mask_(Eigen::VectorXi::Zero(contacts)) {
  // γ' here only makes the optimum unique (ρ has no task at this level). At the second level's
  // γ its pull on ρ (the weight, ~1e2–1e3 N per generator set) would buy contact accelerations
  // of ~1e-3 m/s² for smaller forces; a thousandth of it leaves ~1e-6 (the first level's H stays
  // within the active-set solver's conditioning, issue 10.1).
  problem_.setRegularization(kFirstLevelRegularizationFraction * regularization);
  solver_->setup(problem_.pattern().structure(), settings);
}

ContactConsistencyLevel::~ContactConsistencyLevel() = default;

void ContactConsistencyLevel::write(QpProblem& second,
                                    const ContactLevelSource& source,
                                    const ContactSet& contacts,
                                    double hold_min_force) {
  MCID_THROW_UNLESS(contacts.size() == held_mask_.size(), InputError,
                    "contact consistency level: sized for ", held_mask_.size(), " contacts, got ",
                    contacts.size());
  problem_.equalityMatrix(eq_) = second.equalityMatrix(source.underactuation);
  problem_.equalityTarget(eq_) = second.equalityTarget(source.underactuation);
  problem_.inequalityMatrix(torque_) = second.inequalityMatrix(source.torque);
  problem_.inequalityLower(torque_) = second.inequalityLower(source.torque);
  problem_.inequalityUpper(torque_) = second.inequalityUpper(source.torque);
  if (collision_ >= 0) {
    problem_.inequalityMatrix(collision_) = second.inequalityMatrix(source.self_collision);
    problem_.inequalityLower(collision_) = second.inequalityLower(source.self_collision);
    problem_.inequalityUpper(collision_) = second.inequalityUpper(source.self_collision);
  }
  problem_.lowerBounds() = second.lowerBounds();
  problem_.upperBounds() = second.upperBounds();
  for (int c = 0; c < contacts.size(); ++c) {
    // Only a contact that fully bears load is held: a ramping contact may still land or lift.
    held_mask_[c] = contacts.bearsLoad(c, hold_min_force) ? 1 : 0;
    J_.middleRows<6>(6 * c) = contacts.state(c).J;
  }
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    const TaskBlock& block = tasks_[i].task->block();
    const Eigen::Index id = task_ids_[i];
    problem_.taskMatrix(id) = block.A;
    problem_.taskTarget(id) = block.b;
    if (held_mask_[tasks_[i].contact] != 0)
      problem_.taskWeights(id) = block.weights;
    else
      problem_.taskWeights(id).setZero();
  }
}

bool ContactConsistencyLevel::solve(double time_limit_us) {
  problem_.form(qp_);
  solver_->setTimeLimit(time_limit_us);
  result_ = &solver_->solve(qp_, warm_ ? WarmStart::kFromPrevious : WarmStart::kNone);
  if (!result_->solved() && result_->status != QpStatus::kTimeLimit && warm_)
    result_ = &solver_->solve(qp_, WarmStart::kNone);
  warm_ = result_->solved();
  if (!warm_) return false;
  held_.noalias() = J_ * result_->x.head(nv_);
  return true;
}

}  // namespace mcid
