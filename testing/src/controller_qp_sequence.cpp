#include "mcid/testing/controller_qp_sequence.hpp"

#include <algorithm>
#include <random>

#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"
#include "mcid/core/random.hpp"

namespace mcid {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& p) {
  Eigen::Matrix3d s;
  s << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return s;
}

// Joint columns of α̇: legs, torso, arms, head (TALOS order, 30 joints).
constexpr Index kLegL = 6, kLegR = 12, kTorso = 18, kArmL = 20, kArmR = 27;

}  // namespace

struct ControllerQpSequence::Impl {
  ControllerQpOptions opt;
  Index L = 2, n = 68;
  std::mt19937 rng;
  long tick = 0;

  // Nominal data and their drift factors (value = nominal ∘ factor).
  MatrixXd M0, D0, fM, fD;  // mass matrix (nv × nv), contact map D = Jcᵀβ (nv × 16L)
  VectorXd xs0, fxs;        // reference solution x* = [α̇*; ρ*] that keeps the QP feasible
  VectorXd margin_lo, margin_hi, joint_margin;
  std::vector<MatrixXd> taskA0, taskF;
  std::vector<VectorXd> taskOff0;  // target offsets: b = A x* + offset (tasks conflict)
  std::vector<std::vector<Index>> task_cols;
  std::unique_ptr<QpProblem> problem;
  DenseQp qp;
  VectorXd xs;

  double noise() { return uniformReal(rng, -1.0, 1.0); }
  double gauss() { return standardNormal(rng); }

  std::vector<Index> limbColumns(int contact) const {
    std::vector<Index> c = QpPattern::range(0, 6);
    auto append = [&](Index first, Index count) {
      for (Index k = 0; k < count; ++k) c.push_back(first + k);
    };
    if (contact == 0) append(kLegL, 6);
    if (contact == 1) append(kLegR, 6);
    if (contact >= 2) append(kTorso, 2);
    if (contact == 2) append(kArmL, 7);
    if (contact == 3) append(kArmR, 7);
    return c;
  }

  struct TaskSpec {
    const char* name;
    Index rows;
    std::vector<Index> cols;
    std::vector<double> weights;
    bool on_rho;
  };

  /// The controller's tasks with Table 2's weights (bipedal or multi-contact column).
  void table2Specs(std::vector<TaskSpec>& specs) {
    const bool multi = L == 4;
    const Index nr = kGeneratorsPerContact * L;
    const auto all_alpha = QpPattern::range(0, kNv);
    const auto all_rho = QpPattern::range(kNv, nr);
    specs.push_back({"posture", 30, QpPattern::range(6, 30), {10.0}, false});
    const double wb = multi ? 10000 : 4000;
    specs.push_back({"poseB", 6, QpPattern::range(0, 6), {0, 0, wb, wb, wb, wb}, false});
    {
      auto c = QpPattern::range(0, 6);
      c.push_back(kTorso);
      c.push_back(kTorso + 1);
      specs.push_back({"rotCh", 3, c, {1000.0}, false});
    }
    for (int l = 0; l < 4; ++l) {
      const bool hand = l >= 2;
      const double w = multi ? 10000 : (hand ? 1000 : 3000);
      specs.push_back({hand ? "poseH" : "poseF", 6, limbColumns(l), {w}, false});
    }
    specs.push_back({"com", 3, all_alpha, {1e10, 1e10, 0.0}, false});
    for (int l = 0; l < L; ++l) {
      const bool hand = l >= 2;
      const double w = multi ? 10000 : (hand ? 2000 : 3000);
      specs.push_back({"admittance", 6, limbColumns(l), {w}, false});
    }
    specs.push_back({"angMom", 3, all_alpha, {50.0}, false});
    specs.push_back({"zmp", 3, all_rho, {50.0, 50.0, multi ? 25.0 : 5.0}, true});
    specs.push_back({"fdist", 3 * L, all_rho, {multi ? 10.0 : 1.0}, true});
    for (int l = 0; l < L; ++l)
      specs.push_back({"lcop",
                       3,
                       QpPattern::range(kNv + kGeneratorsPerContact * l, kGeneratorsPerContact),
                       {10.0},
                       true});
  }

  Index uniformIndex(Index count) {
    return std::min<Index>(count - 1, static_cast<Index>(0.5 * (noise() + 1.0) * count));
  }

  /// `pick` distinct columns of [first, first + count), sorted.
  std::vector<Index> randomColumns(Index first, Index count, Index pick) {
    std::vector<char> chosen(static_cast<std::size_t>(count), 0);
    for (Index got = 0; got < pick;) {
      const Index c = uniformIndex(count);
      if (!chosen[c]) {
        chosen[c] = 1;
        ++got;
      }
    }
    std::vector<Index> cols;
    for (Index c = 0; c < count; ++c)
      if (chosen[c]) cols.push_back(first + c);
    return cols;
  }

  /// Issue 10.1's class: see ControllerQpTasks::kRandomSparse.
  void randomSparseSpecs(std::vector<TaskSpec>& specs) {
    const Index nr = kGeneratorsPerContact * L;
    const Index nj = kNv - 6;
    // The CoM task: 2 or 3 rows at 1e10 over every α̇ column.
    specs.push_back({"com", noise() > 0.0 ? 3 : 2, QpPattern::range(0, kNv), {1e10}, false});
    // Posture on all but 4–8 joints; other α̇ tasks touch the base and the postured joints only,
    // so the unpostured joints' directions beyond the heavy rows are held by γ alone.
    const Index unpostured = 4 + uniformIndex(5);
    const std::vector<Index> postured = randomColumns(6, nj, nj - unpostured);
    specs.push_back({"posture", static_cast<Index>(postured.size()), postured, {10.0}, false});
    std::vector<Index> touchable = QpPattern::range(0, 6);
    touchable.insert(touchable.end(), postured.begin(), postured.end());
    const double table2[] = {50.0, 1000.0, 3000.0, 4000.0, 1e4};
    const Index blocks = 6 + L;
    for (Index t = 0; t < blocks; ++t) {
      const bool heavy = noise() > 0.7;  // now and then another 1e10 row
      const Index k = 2 + uniformIndex(11);
      std::vector<Index> cols;
      for (Index c : randomColumns(0, static_cast<Index>(touchable.size()), k))
        cols.push_back(touchable[c]);
      specs.push_back({heavy ? "heavy" : "sparse",
                       heavy ? 1 : 1 + uniformIndex(6),
                       cols,
                       {heavy ? 1e10 : table2[uniformIndex(5)]},
                       false});
    }
    // Wrench tasks: a ZMP-like block over every generator and a few rows per contact; far fewer
    // rows than generators, so most ρ directions are held by γ and ρ ≥ 0 only.
    specs.push_back({"zmp", 3, QpPattern::range(kNv, nr), {50.0, 50.0, 5.0}, true});
    for (int l = 0; l < L; ++l) {
      const Index k = 4 + uniformIndex(9);
      specs.push_back({"lcop",
                       1 + uniformIndex(3),
                       randomColumns(kNv + kGeneratorsPerContact * l, kGeneratorsPerContact, k),
                       {noise() > 0.0 ? 10.0 : 1.0},
                       true});
    }
  }

  void build() {
    L = opt.contacts;
    n = kNv + kGeneratorsPerContact * L;
    const Index nr = kGeneratorsPerContact * L;
    rng.seed(opt.seed);

    // Mass matrix: SPD, base block dominated by the total mass (90 kg).
    MatrixXd B(kNv, kNv);
    for (Index j = 0; j < kNv; ++j)
      for (Index i = 0; i < kNv; ++i) B(i, j) = 0.3 * gauss();
    M0 = B.transpose() * B / 6.0;
    for (Index i = 0; i < 3; ++i) M0(i, i) += 90.0;
    for (Index i = 3; i < 6; ++i) M0(i, i) += 12.0;
    for (Index i = 6; i < kNv; ++i) M0(i, i) += 0.2 + 2.0 * (noise() + 1.0);

    // Contacts: 4 vertices, friction pyramid of 4 generators (μ = 0.7) each.
    D0 = MatrixXd::Zero(kNv, nr);
    const double mu = 0.7;
    for (int l = 0; l < L; ++l) {
      Eigen::Vector3d center;
      Eigen::Matrix3d R_WC = Eigen::Matrix3d::Identity();
      if (l == 0) center = {0.0, 0.1, -1.0};
      if (l == 1) center = {0.0, -0.1, -1.0};
      if (l == 2) center = {0.45, 0.4, 0.2};
      if (l == 3) center = {0.45, -0.4, 0.2};
      if (l >= 2) R_WC = Eigen::AngleAxisd(-EIGEN_PI / 2, Eigen::Vector3d::UnitY()).matrix();
      const auto cols = limbColumns(l);
      for (int v = 0; v < 4; ++v) {
        const Eigen::Vector3d offset((v & 1) ? 0.1 : -0.1, (v & 2) ? 0.05 : -0.05, 0.0);
        const Eigen::Vector3d p = center + R_WC * offset;
        MatrixXd Jc = MatrixXd::Zero(3, kNv);
        Jc.leftCols(3).setIdentity();
        Jc.middleCols(3, 3) = -skew(p);
        for (std::size_t k = 6; k < cols.size(); ++k)
          for (Index r = 0; r < 3; ++r) Jc(r, cols[k]) = 0.4 * gauss();
        for (int j = 0; j < 4; ++j) {
          Eigen::Vector3d beta(j == 0 ? mu : (j == 1 ? -mu : 0.0),
                               j == 2 ? mu : (j == 3 ? -mu : 0.0), 1.0);
          beta = R_WC * beta.normalized();
          D0.col(kGeneratorsPerContact * l + 4 * v + j) = Jc.transpose() * beta;
        }
      }
    }

    // Reference solution: moderate accelerations, the weight spread over the contacts.
    xs0 = VectorXd::Zero(n);
    for (Index i = 0; i < kNv; ++i) xs0[i] = (i < 6 ? 0.3 : 1.5) * gauss();
    for (int l = 0; l < L; ++l) {
      const bool hand = l >= 2;
      const double share = (hand ? 0.15 : 0.35) * 900.0 / (0.5 * kGeneratorsPerContact);
      for (Index k = 0; k < kGeneratorsPerContact; ++k) {
        // A third of the generators near zero so that some ρ ≥ 0 bounds are active.
        const double u = 0.5 * (noise() + 1.0);
        xs0[kNv + kGeneratorsPerContact * l + k] = u < 0.3 ? 0.0 : share * u;
      }
    }
    margin_lo = VectorXd::Zero(kNv - 6);
    margin_hi = VectorXd::Zero(kNv - 6);
    for (Index i = 0; i < kNv - 6; ++i) {
      margin_lo[i] = 5.0 + 60.0 * (noise() + 1.0);
      margin_hi[i] = 5.0 + 60.0 * (noise() + 1.0);
    }
    joint_margin = VectorXd::Zero(kNv - 6);
    for (Index i = 0; i < kNv - 6; ++i) joint_margin[i] = 2.0 + 8.0 * (noise() + 1.0);

    // Pattern: tasks (Table 2, bipedal or multi-contact column), constraints.
    QpPattern pattern(n);
    std::vector<TaskSpec> specs;
    if (opt.tasks == ControllerQpTasks::kRandomSparse)
      randomSparseSpecs(specs);
    else
      table2Specs(specs);
    for (const auto& s : specs) {
      task_cols.push_back(s.cols);
      const double w = *std::max_element(s.weights.begin(), s.weights.end());
      pattern.addTask(s.name, s.rows, s.cols,
                      w >= opt.factored_weight ? TaskForm::kFactored : TaskForm::kSummed);
    }
    pattern.addEqualities("underactuation", 6, QpPattern::range(0, n));
    pattern.addInequalities("torque", kNv - 6, QpPattern::range(0, n));
    problem = std::make_unique<QpProblem>(std::move(pattern));
    problem->setRegularization(1e-6);

    for (std::size_t t = 0; t < specs.size(); ++t) {
      const auto& s = specs[t];
      const Index k = static_cast<Index>(s.cols.size());
      MatrixXd A(s.rows, k);
      if (std::string(s.name) == "posture" || std::string(s.name) == "poseB") {
        A.setIdentity();
      } else {
        for (Index j = 0; j < k; ++j)
          for (Index i = 0; i < s.rows; ++i)
            A(i, j) = (s.on_rho ? 0.3 : (j < 6 ? 1.0 : 0.3)) * gauss();
        if (!s.on_rho && k >= 6 && s.cols[5] == 5) A.leftCols(6).diagonal().array() += 1.0;
      }
      taskA0.push_back(A);
      taskF.push_back(MatrixXd::Ones(s.rows, k));
      VectorXd off(s.rows);
      for (Index i = 0; i < s.rows; ++i) off[i] = (s.on_rho ? 20.0 : 2.0) * gauss();
      taskOff0.push_back(off);
      auto w = problem->taskWeights(static_cast<Index>(t));
      for (Index i = 0; i < s.rows; ++i)
        w[i] = s.weights.size() == 1 ? s.weights[0] : s.weights[static_cast<std::size_t>(i)];
    }
    fM = MatrixXd::Ones(kNv, kNv);
    fD = MatrixXd::Ones(kNv, nr);
    fxs = VectorXd::Ones(n);
    xs = xs0;
    qp = problem->makeDenseQp();
    write();
  }

  void drift(MatrixXd& f) {
    // Mean-reverting random walk: steps of ≈ drift, stationary spread ≈ 5 × drift.
    const double step = opt.drift;
    for (Index j = 0; j < f.cols(); ++j)
      for (Index i = 0; i < f.rows(); ++i) f(i, j) += step * noise() - 0.02 * (f(i, j) - 1.0);
  }

  void write() {
    const Index nr = n - kNv;
    MatrixXd M = M0.cwiseProduct(fM);
    M = 0.5 * (M + M.transpose()).eval();
    const MatrixXd D = D0.cwiseProduct(fD);
    xs = xs0.cwiseProduct(fxs);
    if (opt.hands_fixed && L == 4) xs.tail(2 * kGeneratorsPerContact).setZero();
    // Tasks: b = A x*|cols + offset.
    for (std::size_t t = 0; t < taskA0.size(); ++t) {
      const Index ti = static_cast<Index>(t);
      const MatrixXd A = taskA0[t].cwiseProduct(taskF[t]);
      VectorXd xc(static_cast<Index>(task_cols[t].size()));
      for (std::size_t c = 0; c < task_cols[t].size(); ++c) xc[c] = xs[task_cols[t][c]];
      problem->taskMatrix(ti) = A;
      problem->taskTarget(ti) = A * xc + taskOff0[t] * (1.0 + 0.5 * std::sin(0.01 * tick + ti));
    }
    // eq. 26: [M_B −D_B] x = −h_B, with h_B chosen so that x* satisfies it.
    MatrixXd Aeq(6, n);
    Aeq << M.topRows(6), -D.topRows(6);
    problem->equalityMatrix(0) = Aeq;
    problem->equalityTarget(0) = Aeq * xs;
    // eq. 21: τ_min − h_j ≤ [M_j −D_j] x ≤ τ_max − h_j around x*'s torques.
    MatrixXd Ain(kNv - 6, n);
    Ain << M.bottomRows(kNv - 6), -D.bottomRows(kNv - 6);
    const VectorXd tau = Ain * xs;
    problem->inequalityMatrix(0) = Ain;
    problem->inequalityLower(0) = tau - margin_lo;
    problem->inequalityUpper(0) = tau + margin_hi;
    auto lb = problem->lowerBounds();
    auto ub = problem->upperBounds();
    for (Index i = 0; i < 6; ++i) {
      lb[i] = -kQpInfinity;
      ub[i] = kQpInfinity;
    }
    for (Index i = 6; i < kNv; ++i) {
      lb[i] = xs[i] - joint_margin[i - 6];
      ub[i] = xs[i] + joint_margin[i - 6];
    }
    for (Index i = kNv; i < n; ++i) {
      lb[i] = 0.0;
      ub[i] = kQpInfinity;
    }
    if (opt.hands_fixed && L == 4) {
      lb.tail(2 * kGeneratorsPerContact).setZero();
      ub.tail(2 * kGeneratorsPerContact).setZero();
    }
    (void)nr;
    problem->form(qp);
  }

  void advance() {
    ++tick;
    drift(fM);
    drift(fD);
    for (auto& f : taskF) drift(f);
    for (Index i = 0; i < fxs.size(); ++i) fxs[i] += opt.drift * noise() - 0.02 * (fxs[i] - 1.0);
    write();
  }
};

ControllerQpSequence::ControllerQpSequence(const ControllerQpOptions& options)
    : impl_(std::make_unique<Impl>()) {
  MCID_THROW_UNLESS(options.contacts == 2 || options.contacts == 4, InputError,
                    "ControllerQpSequence: contacts must be 2 or 4, got ", options.contacts);
  MCID_THROW_UNLESS(!options.hands_fixed || options.contacts == 4, InputError,
                    "ControllerQpSequence: hands_fixed needs contacts = 4");
  MCID_THROW_UNLESS(options.drift >= 0.0 && options.drift < 0.5, InputError,
                    "ControllerQpSequence: drift must be in [0, 0.5), got ", options.drift);
  impl_->opt = options;
  impl_->build();
}
ControllerQpSequence::~ControllerQpSequence() = default;
ControllerQpSequence::ControllerQpSequence(ControllerQpSequence&&) noexcept = default;
ControllerQpSequence& ControllerQpSequence::operator=(ControllerQpSequence&&) noexcept = default;

const DenseQp& ControllerQpSequence::qp() const { return impl_->qp; }
const QpProblem& ControllerQpSequence::problem() const { return *impl_->problem; }
QpStructure ControllerQpSequence::structure() const {
  return impl_->problem->pattern().structure();
}
void ControllerQpSequence::advance() { impl_->advance(); }
long ControllerQpSequence::tick() const { return impl_->tick; }

}  // namespace mcid
