// Every task's (A, b) against an independent oracle on TALOS over seeded random states, through
// one factory (as crocoddyl's unittest/factory): each task type is built by the factory and the
// same checks run on all of them through the one Task interface, update(TaskContext):
// - every task: its block has the task's rows and the columns of its space, its row weights are
//   activity × weight × mask, update() is repeatable and allocates nothing;
// - acceleration tasks: A α equals the finite-difference rate of the task quantity along the
//   flow q ⊕ α t (or the quantity itself for momentum), and the drift ẍ_ob − b equals the rate
//   of A(q(t)) α, A taken from the task's own update at q(t) (Richardson central differences,
//   relative tolerance 1e-7);
// - wrench tasks: A ρ equals the quantity computed directly from the vertex forces f = β ρ.
// Then per task what the factory cannot know: the PD parts of b against gains times errors
// computed independently, the null-space projection, the masks.
#include <functional>
#include <set>
#include <typeindex>

#include "alloc_counter.hpp"
#include "eigen_compare.hpp"
#include "finite_diff.hpp"
#include "seeded_rng.hpp"
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "mcid/control/admittance_task.hpp"
#include "mcid/control/angular_momentum_task.hpp"
#include "mcid/control/contact_set.hpp"
#include "mcid/control/controller_tasks.hpp"
#include "mcid/control/frame_task.hpp"
#include "mcid/control/posture_task.hpp"
#include "mcid/control/self_collision.hpp"
#include "mcid/control/wrench_tasks.hpp"
#include "mcid/control/zmp_com_task.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/model/all_terms.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/contact_surface.hpp"

namespace mcid::test {
namespace {

constexpr int kStates = 20;
constexpr double kFdTol = 1e-7;  // relative, Richardson-extrapolated central differences

std::string talosUrdf() {
  return std::string(MCID_SOURCE_ROOT) + "/data/robots/talos/talos_wbc.urdf";
}

std::vector<Eigen::Vector2d> solePolygon() {
  return {{0.10, 0.05}, {-0.10, 0.05}, {-0.10, -0.05}, {0.10, -0.05}};
}

double relErr(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

/// TALOS with three contacts (two soles, one palm), the frames the tasks track, and a state
/// (q, v, contact registration and local CoPs, references) to build TaskContexts from.
class TaskFixture {
 public:
  TaskFixture()
      : model(buildModelFromUrdf(talosUrdf())),
        contacts(model,
                 {{"left_sole", model.frameIndex("left_sole_link"), solePolygon(), 0.7, -1, 0},
                  {"right_sole", model.frameIndex("right_sole_link"), solePolygon(), 0.5, -1, 0},
                  {"left_palm",
                   model.frameIndex("left_palm_link"),
                   {{0.05, 0.08}, {-0.05, 0.08}, {-0.05, -0.08}, {0.05, -0.08}},
                   0.6,
                   -1,
                   0}}),
        probe_contacts(contacts) {
    frames = {model.frameIndex("left_sole_link"), model.frameIndex("torso_2_link")};
    contacts.setFrameSlots(static_cast<int>(frames.size()));
    probe_contacts.setFrameSlots(static_cast<int>(frames.size()));
    for (FrameIndex f : contacts.trackedFrames()) frames.push_back(f);
    data = std::make_unique<Data>(model, frames);
    probe = std::make_unique<Data>(model, frames);
    references = TaskReferences(model.jointCount(), static_cast<int>(frames.size()));
    q = Eigen::VectorXd::Zero(model.nq());
    v = Eigen::VectorXd::Zero(model.nv());
  }

  /// A random configuration and velocity; contacts 0 and 1 registered, 2 (the palm) at random.
  void randomState(SeededRng& rng) {
    q = randomConfiguration(model, rng.engine());
    v = rng.uniformVector(model.nv());
    for (int c = 0; c < contacts.size(); ++c) {
      ContactState& s = contacts.state(c);
      s.enabled = c < 2 || rng.uniform() > 0.0;
      s.activation = s.enabled ? 1.0 : 0.0;
      s.local_cop = rng.uniformVector(2, -0.03, 0.03);
      s.ratio = rng.uniformVector(3, 0, 1);
      probe_contacts.state(c) = s;
    }
    computeAllTerms(model, *data, q, v);
    contacts.updateKinematics(model, *data);
  }
  TaskContext context() const { return {model, *data, q, v, contacts, references, 1e-3}; }
  /// The context at configuration qq with velocity v (probe data and contacts).
  TaskContext probeAt(const Eigen::VectorXd& qq) {
    probe_q = qq;
    computeAllTerms(model, *probe, probe_q, v);
    probe_contacts.updateKinematics(model, *probe);
    return {model, *probe, probe_q, v, probe_contacts, references, 1e-3};
  }

  /// Richardson central difference of f along q ⊕ α t.
  Eigen::VectorXd flow(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f) {
    return flowDerivativeRichardson(model, q, v, f);
  }

  /// Vertex forces f = β ρ of contact c, in the world, with the vertex positions.
  void vertexForces(int c,
                    const Eigen::VectorXd& rho,
                    std::vector<Eigen::Vector3d>& points,
                    std::vector<Eigen::Vector3d>& forces) const {
    const ContactState& s = contacts.state(c);
    const auto& verts = contacts.description(c).vertices;
    const Eigen::Matrix<double, 3, 4> beta =
        frictionPyramidGenerators(s.surface_pose.rotation, contacts.description(c).friction);
    for (std::size_t k = 0; k < verts.size(); ++k) {
      points.push_back(s.surface_pose.translation +
                       s.surface_pose.rotation.leftCols<2>() * verts[k]);
      forces.push_back(beta *
                       rho.segment(contacts.generatorOffset(c) + 4 * static_cast<int>(k), 4));
    }
  }

  Model model;
  ContactSet contacts, probe_contacts;
  std::vector<FrameIndex> frames;
  std::unique_ptr<Data> data, probe;
  TaskReferences references;
  Eigen::VectorXd q, v, probe_q;
};

/// One entry of the factory: how to build the task (gains zeroed where the oracle needs the bare
/// kinematics), and its independent oracle.
struct TaskCase {
  std::string name;
  TaskSpace space;
  std::function<std::unique_ptr<Task>(const TaskFixture&)> make;
  /// Acceleration tasks: the task quantity x(q) (probe data) whose rate A α is, or — with
  /// `quantity_is_rate` — the quantity A α itself (momentum).
  std::function<Eigen::VectorXd(TaskFixture&, const Data&)> quantity;
  bool quantity_is_rate = false;
  /// Acceleration tasks: the acceleration objective ẍ_ob of the last update (0 by default).
  std::function<Eigen::VectorXd(const Task&)> objective;
  /// Wrench tasks: A ρ computed from the vertex forces.
  std::function<Eigen::VectorXd(const TaskFixture&, const Eigen::VectorXd&)> wrench_quantity;
};

Eigen::Vector3d momentAbout(const TaskFixture& f,
                            const Eigen::VectorXd& rho,
                            const Eigen::Vector3d& point,
                            int only_contact = -1) {
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int c = 0; c < f.contacts.size(); ++c) {
    if (!f.contacts.state(c).enabled || (only_contact >= 0 && c != only_contact)) continue;
    std::vector<Eigen::Vector3d> p, force;
    f.vertexForces(c, rho, p, force);
    for (std::size_t i = 0; i < p.size(); ++i) moment += (p[i] - point).cross(force[i]);
  }
  return moment;
}

/// gtest prints a parameter by its name.
void PrintTo(const TaskCase& c, std::ostream* os) { *os << c.name; }

std::vector<TaskCase> taskFactory() {
  const FrameTaskParams bare{{0.0, 0.0}, 1.0, Vector6d::Ones()};
  std::vector<TaskCase> cases;
  cases.push_back({"posture",
                   TaskSpace::kAcceleration,
                   [](const TaskFixture& f) {
                     PostureTaskParams p;
                     p.gains = {0.0, 0.0};
                     return std::make_unique<PostureTask>(f.model, p);
                   },
                   [](TaskFixture& f, const Data&) -> Eigen::VectorXd {
                     return f.probe_q.tail(f.model.jointCount());
                   },
                   false,
                   {},
                   {}});
  for (int slot : {0, 1})
    cases.push_back({"frame_slot" + std::to_string(slot),
                     TaskSpace::kAcceleration,
                     [slot, bare](const TaskFixture& f) {
                       return std::make_unique<FrameTask>("frame", f.model, slot, bare);
                     },
                     // [p; rotation vector from the current orientation]: its rate is [ṗ; ω].
                     [slot](TaskFixture& f, const Data& d) -> Eigen::VectorXd {
                       const Transform& X0 = f.data->frames[slot].pose;
                       const Transform& X = d.frames[slot].pose;
                       const Eigen::AngleAxisd aa(X.rotation * X0.rotation.transpose());
                       Vector6d out;
                       out << X.translation, aa.angle() * aa.axis();
                       return out;
                     },
                     false,
                     {},
                     {}});
  cases.push_back({"com",
                   TaskSpace::kAcceleration,
                   [](const TaskFixture& f) {
                     return std::make_unique<ZmpComTask>(
                         f.model, ZmpComTaskParams{1e10, Eigen::Vector3d(1, 1, 1), {0.0, 0.0}});
                   },
                   [](TaskFixture&, const Data& d) -> Eigen::VectorXd { return d.com_position; },
                   false,
                   [](const Task& t) -> Eigen::VectorXd {
                     return dynamic_cast<const ZmpComTask&>(t).accelerationObjective();
                   },
                   {}});
  cases.push_back({"angular_momentum",
                   TaskSpace::kAcceleration,
                   [](const TaskFixture& f) {
                     return std::make_unique<AngularMomentumTask>(
                         f.model, AngularMomentumTaskParams{0.0, 50.0, Eigen::Vector3d(1, 1, 5)});
                   },
                   [](TaskFixture&, const Data& d) -> Eigen::VectorXd {
                     return d.centroidal_momentum.tail<3>();
                   },
                   true,
                   {},
                   {}});
  for (int c : {0, 2})
    cases.push_back({"admittance_" + std::to_string(c),
                     TaskSpace::kAcceleration,
                     [c](const TaskFixture& f) {
                       AdmittanceTaskParams p;
                       p.force = {0.0, 0.0};
                       p.moment = {0.0, 0.0};
                       return std::make_unique<AdmittanceTask>(f.contacts, c, f.model.nv(), p);
                     },
                     // The anchor (the desired local CoP on the surface) and the surface frame's
                     // orientation.
                     [c](TaskFixture& f, const Data&) -> Eigen::VectorXd {
                       const ContactState& s0 = f.contacts.state(c);
                       const ContactState& s = f.probe_contacts.state(c);
                       const Eigen::AngleAxisd aa(s.surface_pose.rotation *
                                                  s0.surface_pose.rotation.transpose());
                       Vector6d out;
                       out << s.anchor, aa.angle() * aa.axis();
                       return out;
                     },
                     false,
                     {},
                     {}});
  cases.push_back(
      {"zmp",
       TaskSpace::kWrench,
       [](const TaskFixture& f) { return std::make_unique<ZmpTask>(f.contacts, ZmpTaskParams{}); },
       {},
       false,
       {},
       [](const TaskFixture& f, const Eigen::VectorXd& rho) -> Eigen::VectorXd {
         const CentroidalTaskReference& r = f.references.centroidal;
         return momentAbout(f, rho, Eigen::Vector3d(r.zmp.x(), r.zmp.y(), r.zmp_height));
       }});
  cases.push_back(
      {"force_distribution",
       TaskSpace::kWrench,
       [](const TaskFixture& f) {
         return std::make_unique<ForceDistributionTask>(f.contacts, ForceDistributionTaskParams{});
       },
       {},
       false,
       {},
       [](const TaskFixture& f, const Eigen::VectorXd& rho) -> Eigen::VectorXd {
         const int n = f.contacts.size();
         std::vector<Eigen::Vector3d> totals(n, Eigen::Vector3d::Zero());
         Eigen::Vector3d sum = Eigen::Vector3d::Zero();
         for (int c = 0; c < n; ++c) {
           if (!f.contacts.state(c).enabled) continue;
           std::vector<Eigen::Vector3d> p, force;
           f.vertexForces(c, rho, p, force);
           for (const auto& fi : force) totals[c] += fi;
           sum += totals[c];
         }
         Eigen::VectorXd out(3 * n);
         for (int c = 0; c < n; ++c)  // eq. 39
           out.segment<3>(3 * c) = totals[c] - f.contacts.state(c).ratio.cwiseProduct(sum);
         return out;
       }});
  for (int c : {1, 2})
    cases.push_back({"local_cop_" + std::to_string(c),
                     TaskSpace::kWrench,
                     [c](const TaskFixture& f) {
                       return std::make_unique<LocalCopTask>(f.contacts, c, LocalCopTaskParams{});
                     },
                     {},
                     false,
                     {},
                     [c](const TaskFixture& f, const Eigen::VectorXd& rho) -> Eigen::VectorXd {
                       return momentAbout(f, rho, f.contacts.state(c).anchor, c);
                     }});
  return cases;
}

std::vector<TaskCase> tasksOfSpace(TaskSpace space) {
  std::vector<TaskCase> out;
  for (TaskCase& c : taskFactory())
    if (c.space == space) out.push_back(std::move(c));
  return out;
}

class EveryTask : public ::testing::TestWithParam<TaskCase> {
 protected:
  TaskFixture f_;
};
class EveryAccelerationTask : public EveryTask {};
class EveryWrenchTask : public EveryTask {};

TEST_P(EveryTask, BlockShapeWeightsRepeatabilityAndNoAllocation) {
  const TaskCase& tc = GetParam();
  auto task = tc.make(f_);
  SeededRng rng(7);
  for (int k = 0; k < 5; ++k) {
    f_.randomState(rng);
    const TaskBlock& block = task->update(f_.context());
    ASSERT_EQ(task->space(), tc.space);
    const int cols =
        task->space() == TaskSpace::kAcceleration ? f_.model.nv() : f_.contacts.totalGenerators();
    ASSERT_EQ(block.A.cols(), cols);
    ASSERT_EQ(block.A.rows(), task->rows());
    ASSERT_EQ(block.b.size(), task->rows());
    ASSERT_TRUE(block.A.allFinite() && block.b.allFinite());
    EXPECT_TRUE(nearAbs(block.weights,
                        Eigen::VectorXd(task->activity() * task->weight() * task->mask()), 0.0));
    const Eigen::MatrixXd A = block.A;
    const Eigen::VectorXd b = block.b;
    {
      AllocationCounter count;
      task->update(f_.context());
      EXPECT_EQ(count.allocations(), 0u) << tc.name;
    }
    EXPECT_TRUE(nearAbs(task->block().A, A, 0.0)) << tc.name;
    EXPECT_TRUE(nearAbs(task->block().b, b, 1e-12 * std::max(1.0, b.cwiseAbs().maxCoeff())))
        << tc.name;
  }
}

TEST_P(EveryAccelerationTask, JacobianAndDriftAgainstFiniteDifferences) {
  const TaskCase& tc = GetParam();
  auto task = tc.make(f_);
  auto probe_task = tc.make(f_);
  SeededRng rng(11);
  double worst_rate = 0.0, worst_drift = 0.0;
  for (int k = 0; k < kStates; ++k) {
    f_.randomState(rng);
    const TaskBlock& block = task->update(f_.context());
    if (!task->active()) continue;  // a contact's task while the contact is not registered
    const Eigen::VectorXd Av = block.A * f_.v;
    if (tc.quantity_is_rate) {
      f_.probeAt(f_.q);
      worst_rate = std::max(worst_rate, relErr(Av, tc.quantity(f_, *f_.probe)));
    } else {
      const Eigen::VectorXd rate = f_.flow([&](const Eigen::VectorXd& qq) {
        f_.probeAt(qq);
        return tc.quantity(f_, *f_.probe);
      });
      worst_rate = std::max(worst_rate, relErr(Av, rate));
    }
    // ẍ_ob − b = J̇α: the rate of A(q(t)) α, A from the task's own update at q(t).
    const Eigen::VectorXd drift = f_.flow([&](const Eigen::VectorXd& qq) -> Eigen::VectorXd {
      return probe_task->update(f_.probeAt(qq)).A * f_.v;
    });
    const Eigen::VectorXd objective =
        tc.objective ? tc.objective(*task) : Eigen::VectorXd::Zero(task->rows());
    worst_drift = std::max(worst_drift, relErr(objective - block.b, drift));
  }
  EXPECT_LE(worst_rate, kFdTol) << tc.name;
  EXPECT_LE(worst_drift, kFdTol) << tc.name;
}

TEST_P(EveryWrenchTask, WrenchBlockAgainstTheVertexForces) {
  const TaskCase& tc = GetParam();
  auto task = tc.make(f_);
  SeededRng rng(18);
  for (int k = 0; k < kStates; ++k) {
    f_.randomState(rng);
    f_.references.centroidal.zmp = rng.uniformVector(2, -0.2, 0.2);
    f_.references.centroidal.zmp_height = rng.uniform(-0.2, 0.2);
    const TaskBlock& block = task->update(f_.context());
    const Eigen::VectorXd rho = rng.uniformVector(f_.contacts.totalGenerators(), 0, 100);
    EXPECT_TRUE(nearRel(Eigen::VectorXd(block.A * rho), tc.wrench_quantity(f_, rho), 1e-12))
        << tc.name;
    EXPECT_EQ(block.b, Eigen::VectorXd::Zero(task->rows())) << tc.name;
  }
}

std::string caseName(const ::testing::TestParamInfo<TaskCase>& info) { return info.param.name; }
INSTANTIATE_TEST_SUITE_P(Factory, EveryTask, ::testing::ValuesIn(taskFactory()), caseName);
INSTANTIATE_TEST_SUITE_P(Factory,
                         EveryAccelerationTask,
                         ::testing::ValuesIn(tasksOfSpace(TaskSpace::kAcceleration)),
                         caseName);
INSTANTIATE_TEST_SUITE_P(Factory,
                         EveryWrenchTask,
                         ::testing::ValuesIn(tasksOfSpace(TaskSpace::kWrench)),
                         caseName);

// The factory covers every task type the whole-body controller configures.
TEST(TaskFactory, CoversEveryTaskTheControllerConfigures) {
  TaskFixture f;
  std::set<std::type_index> covered;
  for (const TaskCase& c : taskFactory()) {
    const std::unique_ptr<Task> task = c.make(f);
    covered.insert(typeid(*task));
  }
  const std::vector<bool> hands{false, false, true};
  const std::vector<EffectorSlot> effectors{{"left_sole", 0, false}, {"torso", 1, true}};
  const auto tasks = makeControllerTasks(f.model, f.contacts, hands, effectors, ControllerParams{});
  EXPECT_EQ(tasks.size(), 5u + 2u + 3u + 2u + 3u);
  for (const auto& t : tasks)
    EXPECT_TRUE(covered.count(typeid(*t)) == 1) << t->name() << " has no factory entry";
}

// What the factory cannot know: the PD parts, projections and masks of particular tasks.
class TaskOracle : public ::testing::Test {
 protected:
  /// A random state, and random joint position, velocity and acceleration targets (the posture
  /// task's references).
  const TaskReferences& randomJointTargets(SeededRng& rng) {
    f_.randomState(rng);
    const int nj = f_.model.jointCount();
    TaskReferences& r = f_.references;
    r.joint_position = rng.uniformVector(nj);
    r.joint_velocity = rng.uniformVector(nj);
    r.joint_acceleration = rng.uniformVector(nj);
    return r;
  }

  TaskFixture f_;
};

TEST_F(TaskOracle, FrameTaskPdTermUsesTheRotationVectorError) {
  FrameTask task("foot", f_.model, 0, FrameTaskParams{{7.0, 3.0}, 1.0, Vector6d::Ones()});
  SeededRng rng(12);
  f_.randomState(rng);
  const FrameKinematics& fk = f_.data->frames[0];
  FrameTarget& target = f_.references.frames[0];
  const Eigen::Matrix3d dR =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, -1).normalized()).toRotationMatrix();
  target.pose.rotation = dR * fk.pose.rotation;
  target.pose.translation = fk.pose.translation + Eigen::Vector3d(0.1, -0.2, 0.05);
  target.velocity << 0.1, 0, 0, 0, 0.2, 0;
  target.acceleration << 0, 0, 1, 0, 0, 0;
  task.update(f_.context());
  Vector6d err;
  err << 0.1, -0.2, 0.05, 0.3 * Eigen::Vector3d(1, 2, -1).normalized();
  const Vector6d expected =
      7.0 * err + 3.0 * (target.velocity - fk.velocity) + target.acceleration - fk.Jdot_v;
  EXPECT_TRUE(nearAbs(task.block().b, expected, 1e-10));
  EXPECT_TRUE(nearAbs(task.error(), err, 1e-12));
}

TEST_F(TaskOracle, PostureTaskIsPdOnTheJoints) {
  PostureTask task(f_.model, PostureTaskParams{});  // Table 2: PD 800, 200
  SeededRng rng(13);
  const TaskReferences& r = randomJointTargets(rng);
  const int nj = f_.model.jointCount();
  task.update(f_.context());
  const Eigen::VectorXd expected = 800.0 * (r.joint_position - f_.q.tail(nj)) +
                                   200.0 * (r.joint_velocity - f_.v.tail(nj)) +
                                   r.joint_acceleration;
  EXPECT_TRUE(nearAbs(task.block().b, expected, 1e-12));
  const Eigen::VectorXd alpha = rng.uniformVector(f_.model.nv());
  EXPECT_TRUE(nearAbs(task.block().A * alpha, alpha.tail(nj), 0.0));
}

TEST_F(TaskOracle, PostureTaskMasksJointsByNameAndPrefix) {
  PostureTaskParams params;
  params.joint_masks = {{"leg_*", 0.0}, {"torso_1_joint", 0.5}};
  const PostureTask task(f_.model, params);
  for (int j = 0; j < f_.model.jointCount(); ++j) {
    const std::string& name = f_.model.jointNames()[j];
    const double expected = name.rfind("leg_", 0) == 0 ? 0.0 : name == "torso_1_joint" ? 0.5 : 1.0;
    EXPECT_EQ(task.mask()[j], expected) << name;
  }
  params.joint_masks = {{"wheel_*", 0.0}};
  EXPECT_THROW(PostureTask(f_.model, params), ModelError);
  params.joint_masks = {{"torso_3_joint", 0.0}};
  EXPECT_THROW(PostureTask(f_.model, params), ModelError);
}

TEST_F(TaskOracle, PostureTaskTakesPerJointGainsByNameAndPrefix) {
  PostureTaskParams params;  // Table 2's 800, 200, with the arms at 100, 20 and one torso joint
  params.joint_gains = {{"arm_*", {100.0, 20.0}}, {"torso_1_joint", {50.0, 5.0}}};
  PostureTask task(f_.model, params);
  SeededRng rng(15);
  const TaskReferences& r = randomJointTargets(rng);
  const int nj = f_.model.jointCount();
  task.update(f_.context());
  for (int j = 0; j < nj; ++j) {
    const std::string& name = f_.model.jointNames()[j];
    const double kp = name.rfind("arm_", 0) == 0 ? 100.0 : name == "torso_1_joint" ? 50.0 : 800.0;
    const double kd = name.rfind("arm_", 0) == 0 ? 20.0 : name == "torso_1_joint" ? 5.0 : 200.0;
    const int q = f_.model.nq() - nj + j, v = f_.model.nv() - nj + j;
    const double expected = kp * (r.joint_position[j] - f_.q[q]) +
                            kd * (r.joint_velocity[j] - f_.v[v]) + r.joint_acceleration[j];
    EXPECT_NEAR(task.block().b[j], expected, 1e-12) << name;
  }
  params.joint_gains = {{"wheel_*", {1.0, 1.0}}};
  EXPECT_THROW(PostureTask(f_.model, params), ModelError);
  params.joint_gains = {{"arm_*", {-1.0, 1.0}}};
  EXPECT_THROW(PostureTask(f_.model, params), InputError);
}

TEST_F(TaskOracle, ZmpComTaskFollowsTheLipAndTheHeightPd) {
  ZmpComTask task(f_.model, ZmpComTaskParams{1e10, Eigen::Vector3d(1, 1, 1), {4.0, 2.0}});
  SeededRng rng(14);
  f_.randomState(rng);
  CentroidalTaskReference& r = f_.references.centroidal;
  r.omega = Eigen::Vector2d(3.1, 3.3);
  r.zmp = Eigen::Vector2d(0.05, -0.02);
  r.com = Eigen::Vector3d(0.0, 0.0, 0.8);
  r.com_velocity.z() = 0.1;
  r.com_acceleration.z() = -0.3;
  task.update(f_.context());
  // eq. 12 with eq. 34: p̈_xy = ω² (p_G − p_ref); z: PD on the height.
  const Eigen::Vector3d& c = f_.data->com_position;
  const Eigen::Vector3d& acc = task.accelerationObjective();
  EXPECT_NEAR(acc.x(), 3.1 * 3.1 * (c.x() - 0.05), 1e-12);
  EXPECT_NEAR(acc.y(), 3.3 * 3.3 * (c.y() + 0.02), 1e-12);
  EXPECT_NEAR(acc.z(), 4.0 * (0.8 - c.z()) + 2.0 * (0.1 - f_.data->com_velocity.z()) - 0.3, 1e-12);
}

TEST_F(TaskOracle, AngularMomentumGainDampsTheMomentum) {
  AngularMomentumTask bare(f_.model, {0.0, 50.0, Eigen::Vector3d(1, 1, 5)});
  AngularMomentumTask with_gain(f_.model, {2.0, 50.0, Eigen::Vector3d(1, 1, 5)});
  SeededRng rng(15);
  f_.randomState(rng);
  bare.update(f_.context());
  with_gain.update(f_.context());
  // eq. 49: b = −K k_G − Ȧ_c,ω α.
  EXPECT_TRUE(nearAbs(Eigen::Vector3d(with_gain.block().b - bare.block().b),
                      Eigen::Vector3d(-2.0 * f_.data->centroidal_momentum.tail<3>()), 1e-10));
}

TEST_F(TaskOracle, NullSpaceAdmittanceProjectsTheForceError) {
  SeededRng rng(17);
  AdmittanceTaskParams params;
  params.force = {2.0, 0.0};
  params.moment = {3.0, 0.0};
  AdmittanceTask null_space(f_.contacts, 0, f_.model.nv(), params);
  params.null_space = false;
  AdmittanceTask plain(f_.contacts, 0, f_.model.nv(), params);
  f_.randomState(rng);
  const Eigen::Vector3d sigma[3] = {{0.6, 0.5, 0.7}, {0.4, 0.5, 0.3}, {0.0, 0.0, 0.0}};
  for (int c = 0; c < 3; ++c) {
    ContactState& s = f_.contacts.state(c);
    s.enabled = c < 2;
    s.activation = c == 0 ? 1.0 : 0.5;  // contact 1 still ramping in
    s.ratio = sigma[c];
    s.wrench_reference = rng.uniformVector(6, -100, 100);
    s.wrench_measured = rng.uniformVector(6, -100, 100);
  }
  null_space.update(f_.context());
  plain.update(f_.context());
  const ContactState &s0 = f_.contacts.state(0), &s1 = f_.contacts.state(1);
  const Eigen::Vector3d e0 = s0.wrench_reference.head<3>() - s0.wrench_measured.head<3>();
  const Eigen::Vector3d e1 = s1.wrench_reference.head<3>() - s1.wrench_measured.head<3>();
  // eq. 43–44: f_proj = Φ_0 (f_c,r − f_c) = e0 − σ_0 (e0 + e1), a contact ramping in counted
  // with its activation.
  const Eigen::Vector3d proj = e0 - sigma[0].cwiseProduct(e0 + 0.5 * e1);
  EXPECT_TRUE(nearAbs(null_space.wrenchError().head<3>(), proj, 1e-12));
  EXPECT_TRUE(nearAbs(plain.wrenchError().head<3>(), e0, 1e-12));
  // eq. 42 / 45: V̇_ob = −Kp [f err; n err] (the derivative term starts at zero).
  EXPECT_TRUE(
      nearAbs(null_space.accelerationObjective().head<3>(), Eigen::Vector3d(-2.0 * proj), 1e-12));
  EXPECT_TRUE(nearAbs(
      null_space.accelerationObjective().tail<3>(),
      Eigen::Vector3d(-3.0 * (s0.wrench_reference.tail<3>() - s0.wrench_measured.tail<3>())),
      1e-12));
}

TEST_F(TaskOracle, AdmittanceForceGainIsDiagonalInTheSurfaceFrame) {
  // tangential_force_scale s: K = kp R diag(s, s, 1) Rᵀ with R the surface's orientation, so that
  // on a slanted contact the normal and the tangential force errors move the link apart.
  SeededRng rng(23);
  f_.randomState(rng);
  AdmittanceTaskParams params;
  params.force = {2.0, 0.0};
  params.null_space = false;
  params.tangential_force_scale = 0.1;
  AdmittanceTask scaled(f_.contacts, 0, f_.model.nv(), params);
  ContactState& s = f_.contacts.state(0);
  s.enabled = true;
  s.activation = 1.0;
  s.surface_pose.rotation =
      Eigen::AngleAxisd(-M_PI / 4.0, Eigen::Vector3d::UnitY()).toRotationMatrix();  // a 45° plate
  s.wrench_reference = rng.uniformVector(6, -100, 100);
  s.wrench_measured = rng.uniformVector(6, -100, 100);
  scaled.update(f_.context());
  const Eigen::Vector3d e = s.wrench_reference.head<3>() - s.wrench_measured.head<3>();
  const Eigen::Matrix3d& R = s.surface_pose.rotation;
  const Eigen::Vector3d expected =
      -2.0 * R * Eigen::Vector3d(0.1, 0.1, 1.0).asDiagonal() * R.transpose() * e;
  EXPECT_TRUE(nearAbs(scaled.accelerationObjective().head<3>(), expected, 1e-12));
  // Along the normal the gain is the isotropic one.
  const Eigen::Vector3d n = R.col(2);
  EXPECT_NEAR(n.dot(scaled.accelerationObjective().head<3>()), -2.0 * n.dot(e), 1e-12);
  params.tangential_force_scale = -1.0;
  EXPECT_THROW(AdmittanceTask(f_.contacts, 0, f_.model.nv(), params), InputError);
}

TEST_F(TaskOracle, ContactTasksFollowTheContactsActivation) {
  SeededRng rng(19);
  f_.randomState(rng);
  AdmittanceTask admittance(f_.contacts, 1, f_.model.nv(), AdmittanceTaskParams{});
  LocalCopTask cop(f_.contacts, 1, LocalCopTaskParams{});
  ContactState& s = f_.contacts.state(1);
  s.enabled = true;
  s.activation = 0.25;  // ramping in: the admittance's weight ramps, the local CoP is on
  admittance.update(f_.context());
  cop.update(f_.context());
  EXPECT_DOUBLE_EQ(admittance.activity(), 0.25);
  EXPECT_TRUE(nearAbs(admittance.block().weights,
                      Eigen::VectorXd(0.25 * admittance.weight() * admittance.mask()), 0.0));
  EXPECT_DOUBLE_EQ(cop.activity(), 1.0);
  s.enabled = false;
  admittance.update(f_.context());
  cop.update(f_.context());
  EXPECT_FALSE(admittance.active());
  EXPECT_FALSE(cop.active());
  EXPECT_EQ(admittance.block().weights, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(cop.block().weights, Eigen::VectorXd::Zero(3));
}

TEST_F(TaskOracle, SelfCollisionRowIsTheDistanceRate) {
  SelfCollisionParams params;
  params.pairs = {{"arm_left_7_link", "leg_left_3_link"}, {"arm_right_5_link", "torso_2_link"}};
  params.influence_distance = 10.0;  // always active, to check every row
  SelfCollision collision(f_.model, params);
  std::vector<FrameIndex> frames = collision.trackedFrames(f_.model);
  collision.setFrameSlots(0);
  Data d(f_.model, frames), probe(f_.model, frames);
  SeededRng rng(21);
  double worst = 0.0;
  Eigen::MatrixXd A(2, f_.model.nv());
  Eigen::VectorXd lower(2);
  for (int k = 0; k < kStates; ++k) {
    f_.q = randomConfiguration(f_.model, rng.engine());
    f_.v = rng.uniformVector(f_.model.nv());
    computeAllTerms(f_.model, d, f_.q, f_.v);
    collision.compute(d, A, lower);
    const Eigen::VectorXd rate = f_.flow([&](const Eigen::VectorXd& qq) -> Eigen::VectorXd {
      computeAllTerms(f_.model, probe, qq, f_.v);
      Eigen::MatrixXd Ap(2, f_.model.nv());
      Eigen::VectorXd lp(2);
      collision.compute(probe, Ap, lp);
      return collision.distances();
    });
    worst = std::max(worst, relErr(A * f_.v, rate));
  }
  EXPECT_LE(worst, 1e-6);  // closest points move along the segments: d is C¹ almost everywhere
}

}  // namespace
}  // namespace mcid::test
