// The prioritised solve of issue 11.3 (qp.contact_consistency: hierarchical,
// contact_consistency_level.hpp): level 1 solves the contacts' own tasks (here: each sole at
// rest, J α̇ + J̇ v = 0, at Table 2's contact weight 1e4) under the QP's constraints; level 2 is
// the whole QP with those contact accelerations held. Held against a second solver and a
// certificate:
// - level 1: Ipopt's optimum of the same first-level QP has the same contact accelerations;
// - level 2: the in-house solution's KKT residuals, and Ipopt's optimum of the same QP with the
//   held rows as equalities (where Ipopt converges; where the held face is degenerate it must at
//   least not find a better point);
// - with wide torque limits the soles are held at rest, and the target task pays for it (the
//   weighted QP, where the target outweighs the contacts 1e6 to 1e4, moves the soles at 8.7 m/s²);
// - where torque limits forbid rest, level 1 gives the least contact acceleration, less than the
//   weighted QP's under the same limits.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "two_soles_fixture.hpp"
#include <gtest/gtest.h>

#include "mcid/control/contact_consistency_level.hpp"
#include "mcid/control/qp_formulation.hpp"
#include "mcid/optimization/ipopt_solver.hpp"
#include "mcid/optimization/kkt.hpp"

namespace mcid::test {
namespace {

/// A contact at rest: J α̇ + J̇ v ≈ 0 (a stand-in for the contact's pose task at zero error).
class ContactAtRest final : public Task {
 public:
  ContactAtRest(int contact, int nv)
      : Task("rest_" + std::to_string(contact),
             TaskSpace::kAcceleration,
             6,
             nv,
             1e4,
             Eigen::VectorXd::Ones(6)),
        contact_(contact) {}

 protected:
  double compute(const TaskContext& context) override {
    A() = context.contacts.state(contact_).J;
    b() = -context.contacts.state(contact_).Jdot_v;
    return 1.0;
  }

 private:
  int contact_;
};

/// Both soles' stacked J α̇ + J̇ v.
Eigen::VectorXd contactAcceleration(const ContactSet& contacts, const Eigen::VectorXd& acc) {
  Eigen::VectorXd a(6 * contacts.size());
  for (int c = 0; c < contacts.size(); ++c)
    a.segment<6>(6 * c) = contacts.state(c).J * acc + contacts.state(c).Jdot_v;
  return a;
}

QpResult solveWithIpopt(const DenseQp& qp, const QpStructure& structure) {
  IpoptSolver ipopt;
  QpSettings settings;
  settings.ipopt_tolerance = 1e-10;
  settings.ipopt_max_iterations = 1000;
  ipopt.setup(structure, settings);
  return ipopt.solve(qp, WarmStart::kNone);
}

/// The same QP with its two-sided rows narrower than `width` as equalities at their midpoint: the
/// second level's held accelerations as an interior-point method wants them.
DenseQp withNarrowRowsAsEqualities(const DenseQp& qp, double width) {
  std::vector<Eigen::Index> narrow, wide;
  for (Eigen::Index i = 0; i < qp.numInequalities(); ++i)
    (qp.ub_A[i] - qp.lb_A[i] < width ? narrow : wide).push_back(i);
  const auto n_narrow = static_cast<Eigen::Index>(narrow.size());
  DenseQp out = DenseQp::zeros(qp.numVariables(), qp.numEqualities() + n_narrow,
                               static_cast<Eigen::Index>(wide.size()), qp.numLeastSquaresRows());
  out.H = qp.H;
  out.g = qp.g;
  out.lb = qp.lb;
  out.ub = qp.ub;
  out.A_ls = qp.A_ls;
  out.b_ls = qp.b_ls;
  out.A_eq.topRows(qp.numEqualities()) = qp.A_eq;
  out.b_eq.head(qp.numEqualities()) = qp.b_eq;
  for (Eigen::Index k = 0; k < n_narrow; ++k) {
    out.A_eq.row(qp.numEqualities() + k) = qp.A.row(narrow[k]);
    out.b_eq[qp.numEqualities() + k] = 0.5 * (qp.lb_A[narrow[k]] + qp.ub_A[narrow[k]]);
  }
  for (std::size_t k = 0; k < wide.size(); ++k) {
    out.A.row(static_cast<Eigen::Index>(k)) = qp.A.row(wide[k]);
    out.lb_A[static_cast<Eigen::Index>(k)] = qp.lb_A[wide[k]];
    out.ub_A[static_cast<Eigen::Index>(k)] = qp.ub_A[wide[k]];
  }
  return out;
}

class ContactPriorityTest : public TwoSolesFixture {
 protected:
  // The target outweighs the contacts (1e6 against their 1e4), as Table 2's CoM task does.
  explicit ContactPriorityTest(bool sensed = false) : TwoSolesFixture(31, 1e6, sensed) {
    for (int c = 0; c < contacts_.size(); ++c) {
      rest_.push_back(std::make_unique<ContactAtRest>(c, model_.nv()));
      rest_.back()->update(context());
    }
  }

  /// A formulation of `mode` solved with torque limits [lo, hi] (the in-house solver only).
  std::unique_ptr<QpFormulation> solve(ContactConsistency mode,
                                       const Eigen::VectorXd& lo,
                                       const Eigen::VectorXd& hi) {
    QpFormulationParams params;
    params.solver = "active-set";
    params.contact_consistency = mode;
    if (mode == ContactConsistency::kBoundedSlack) params.contact_acceleration_bound = kBound;
    params.contact_hold_min_force = kHoldMinForce;
    // The weighted QP has the contacts' tasks at Table 2's 1e4 against the target's 1e6; the
    // prioritised one solves them first.
    std::vector<const Task*> tasks{task_.get()};
    std::vector<ContactLevelTask> first_level;
    for (int c = 0; c < contacts_.size(); ++c) {
      tasks.push_back(rest_[c].get());
      first_level.push_back({rest_[c].get(), c});
    }
    auto f = std::make_unique<QpFormulation>(
        model_, contacts_, tasks, 0, params,
        mode == ContactConsistency::kHierarchical ? first_level : std::vector<ContactLevelTask>{});
    f->writeTasks();
    f->writeDynamics(*data_, contacts_, Eigen::VectorXd::Zero(model_.nv()), lo, hi);
    f->writeBounds(contacts_, Eigen::VectorXd::Constant(nj_, -1e3),
                   Eigen::VectorXd::Constant(nj_, 1e3));
    f->writeContactConsistency(contacts_);
    const QpResult& r = f->solve();
    EXPECT_TRUE(r.solved()) << toString(mode) << ": " << toString(r.status);
    EXPECT_FALSE(f->contactRowsReleased());
    return f;
  }

  Eigen::VectorXd jointTorques(const QpFormulation& f) const {
    return (data_->M * f.acceleration() - f.contactGeneralizedForce() + data_->h).tail(nj_);
  }

  /// Checks both levels of a prioritised solve against Ipopt; returns the held accelerations.
  Eigen::VectorXd checkBothLevels(QpFormulation& f) {
    const ContactConsistencyLevel& level = *f.firstLevel();
    // Level 1: Ipopt's optimum of the same QP has the same contact accelerations.
    const QpResult first = solveWithIpopt(level.denseQp(), level.structure());
    EXPECT_TRUE(first.solved()) << toString(first.status);
    const Eigen::VectorXd a_ipopt = contactAcceleration(contacts_, first.x.head(model_.nv()));
    const Eigen::VectorXd a = contactAcceleration(contacts_, f.acceleration());
    EXPECT_LT((a - a_ipopt).cwiseAbs().maxCoeff(), 1e-4 * std::max(1.0, a_ipopt.norm()))
        << "level 2 holds\n"
        << a.transpose() << "\nIpopt's level 1 optimum\n"
        << a_ipopt.transpose();
    // Level 2: its KKT residuals at the in-house solution, and Ipopt on the same second-level
    // QP with the held accelerations as equalities (the in-house rows are ± contact_hold_tolerance
    // wide): where Ipopt converges it is the same optimum; where the held face is degenerate (the
    // torque rows that made level 1 move the contacts are active again) and it does not, its best
    // point is no better than the in-house one.
    const KktResiduals kkt = computeKktResiduals(f.denseQp(), *f.lastResult());
    EXPECT_LT(kkt.primal, 1e-8);
    EXPECT_LT(kkt.dual, 1e-8);
    EXPECT_LT(kkt.complementarity, 1e-8);
    const DenseQp held = withNarrowRowsAsEqualities(f.denseQp(), 1e-5);
    EXPECT_EQ(held.numEqualities(), f.denseQp().numEqualities() + 6 * contacts_.size());
    const QpResult second = solveWithIpopt(held, QpStructure::of(held));
    const double ours = f.denseQp().objective(f.lastResult()->x);
    const double tolerance = 1e-6 * std::max(1.0, std::abs(ours));
    if (second.solved()) {
      EXPECT_NEAR(ours, held.objective(second.x), tolerance);
      EXPECT_LT((f.acceleration() - second.x.head(model_.nv())).cwiseAbs().maxCoeff(), 1e-4);
    } else {
      EXPECT_GT(held.objective(second.x), ours - tolerance);
    }
    std::printf("level 2: Ipopt %s, objective %.10g (in-house %.10g)\n",
                second.solved() ? "solved" : "did not converge", held.objective(second.x), ours);
    return a;
  }

  static constexpr double kBound = 0.05;         // bounded slack's B, m/s² and rad/s²
  static constexpr double kHoldMinForce = 10.0;  // qp.contact_hold_min_force, N
  std::vector<std::unique_ptr<ContactAtRest>> rest_;
};

TEST_F(ContactPriorityTest, WithWideTorqueLimitsTheSolesAreHeldAtRestAndTheTaskPaysForIt) {
  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(nj_, 1e4);
  const auto weighted = solve(ContactConsistency::kTasks, -wide, wide);
  const auto prioritised = solve(ContactConsistency::kHierarchical, -wide, wide);
  const Eigen::VectorXd a_w = contactAcceleration(contacts_, weighted->acceleration());
  const Eigen::VectorXd a = checkBothLevels(*prioritised);
  // The weighted QP moves the soles to serve the task; the prioritised one holds them (within
  // the hold tolerance and γ's pull on level 1).
  EXPECT_GT(a_w.cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT(a.cwiseAbs().maxCoeff(), 1e-4);
  // The task's residual is what the priority costs.
  const double r_w = (weighted->acceleration() - task_->block().b).squaredNorm();
  const double r_p = (prioritised->acceleration() - task_->block().b).squaredNorm();
  EXPECT_GT(r_p, r_w);
  std::printf("soles' acceleration: weighted %.3g, prioritised %.3g; task residual² %.4g -> %.4g\n",
              a_w.cwiseAbs().maxCoeff(), a.cwiseAbs().maxCoeff(), r_w, r_p);
}

TEST_F(ContactPriorityTest, WhereATorqueLimitForbidsRestLevelOneGivesTheLeastContactAcceleration) {
  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(nj_, 1e4);
  // The torques of the rest solution, then every joint limited to a fifth of its torque there:
  // internal forces cannot unload every joint at once, so no rest solution is left and the soles
  // must accelerate (a falling robot needs no torque: the QP stays feasible).
  const auto at_rest = solve(ContactConsistency::kHierarchical, -wide, wide);
  const Eigen::VectorXd cap = 0.2 * jointTorques(*at_rest).cwiseAbs();
  const Eigen::VectorXd lo = -cap, hi = cap;
  const auto limited = solve(ContactConsistency::kHierarchical, lo, hi);
  const Eigen::VectorXd a = checkBothLevels(*limited);
  EXPECT_GT(a.norm(), 0.1) << "the limits should forbid rest";
  const Eigen::VectorXd tau = jointTorques(*limited);
  EXPECT_TRUE(((tau.array() >= lo.array() - 1e-6) && (tau.array() <= hi.array() + 1e-6)).all());
  // The weighted QP under the same limit accelerates the soles more: it trades them for the task.
  const auto weighted = solve(ContactConsistency::kTasks, lo, hi);
  const double a_w = contactAcceleration(contacts_, weighted->acceleration()).norm();
  EXPECT_GT(a_w, a.norm());
  std::printf("soles' acceleration under the limits: prioritised %.4g, weighted %.4g\n", a.norm(),
              a_w);
}

// Only a contact that bears load is held (ContactSet::bearsLoad): a sole the plan clock ramped in
// (activation 1) while its F/T sensor reads less than qp.contact_hold_min_force (here 10 N),
// i.e. still in the air after the touchdown hold timed out, gets no rows, under bounded slack or
// the prioritised solve, so that it can still land; the loaded sole keeps its rows.
class SensedSolesTest : public ContactPriorityTest {
 protected:
  SensedSolesTest() : ContactPriorityTest(true) {}
};

TEST_F(SensedSolesTest, ARampedInContactWhoseSensorReadsNoLoadIsNotHeld) {
  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(nj_, 1e4);
  const Eigen::VectorXd free_a = contactAcceleration(
      contacts_, solve(ContactConsistency::kTasks, -wide, wide)->acceleration());
  ASSERT_GT(free_a.head<6>().cwiseAbs().maxCoeff(), 10 * kBound);  // the target moves the soles
  for (ContactConsistency mode :
       {ContactConsistency::kBoundedSlack, ContactConsistency::kHierarchical}) {
    const double min_force = kHoldMinForce;
    EXPECT_TRUE(contacts_.bearsLoad(0, min_force) && contacts_.bearsLoad(1, min_force));
    const Eigen::VectorXd loaded =
        contactAcceleration(contacts_, solve(mode, -wide, wide)->acceleration());
    EXPECT_LT(loaded.cwiseAbs().maxCoeff(), kBound + 1e-6) << toString(mode);
    contacts_.state(0).measured_normal_force = 0.5 * min_force;  // the left sole in the air
    EXPECT_FALSE(contacts_.bearsLoad(0, min_force));
    const Eigen::VectorXd airborne =
        contactAcceleration(contacts_, solve(mode, -wide, wide)->acceleration());
    EXPECT_GT(airborne.head<6>().cwiseAbs().maxCoeff(), 10 * kBound) << toString(mode);
    EXPECT_LT(airborne.tail<6>().cwiseAbs().maxCoeff(), kBound + 1e-6) << toString(mode);
    contacts_.state(0).measured_normal_force = 300.0;
  }
}

}  // namespace
}  // namespace mcid::test
