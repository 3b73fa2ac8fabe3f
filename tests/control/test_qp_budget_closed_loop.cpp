// The QP chain's time budget and fallback in closed loop (issue 10.3, controller side): TALOS
// stands in Bullet with the stand scenario's controller, and its QP chain gets a primary whose
// failure the test switches on for chosen ticks (QpFormulationParams::make_solver).
//   - Without a budget, every injected failure is answered by Ipopt: the tick sends the
//     controller's own torques, the status and the log name Ipopt, and the summary counts the
//     fallbacks.
//   - With a budget Ipopt cannot meet, the injected failure ends in the safe command: the chain
//     says time_limit, the tick reports kQpTimeLimit and a deadline miss, the robot keeps standing.
//     On a scripted clock (the primary's failure and the secondary cost known amounts) the chain's
//     time is exactly the budget: the fallback never holds the tick beyond it.
#include <cstdio>
#include <memory>
#include <string>

#include "cli_runner.hpp"
#include <gtest/gtest.h>

#include "mcid/bullet_sim/closed_loop.hpp"
#include "mcid/bullet_sim/initial_configuration.hpp"
#include "mcid/bullet_sim/plant.hpp"
#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/config/scenario_loader.hpp"
#include "mcid/control/whole_body_controller.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/optimization/active_set_solver.hpp"
#include "mcid/optimization/fallback_solver.hpp"
#include "mcid/optimization/ipopt_solver.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"
#include "mcid/planning/hold_plan.hpp"

namespace mcid::test {
namespace {

/// Forwards to a real solver, except while `fail` is set: then it answers numerical_error after
/// advancing `clock_us` (if given) by `cost_us`, as a primary that gave up would.
class InjectedFailure final : public QpSolver {
 public:
  InjectedFailure(std::unique_ptr<QpSolver> inner,
                  const bool& fail,
                  double* clock_us = nullptr,
                  double cost_us = 0.0)
      : inner_(std::move(inner)), fail_(fail), clock_us_(clock_us), cost_us_(cost_us) {}
  std::string_view name() const override { return "injected-active-set"; }
  QpBackend backend() const override { return inner_->backend(); }
  void setup(const QpStructure& s, const QpSettings& settings) override {
    inner_->setup(s, settings);
    result_.x.setZero(s.num_variables);
    result_.y_eq.setZero(s.num_equalities);
    result_.y_A.setZero(s.num_inequalities);
    result_.y_bounds.setZero(s.num_variables);
  }
  void setTimeLimit(double us) override { inner_->setTimeLimit(us); }
  const QpResult& solve(const DenseQp& qp, WarmStart warm) override {
    if (!fail_) return inner_->solve(qp, warm);
    ++failures;
    if (clock_us_ != nullptr) *clock_us_ += cost_us_;
    result_.status = QpStatus::kNumericalError;
    result_.backend = inner_->backend();
    std::snprintf(result_.message.data(), result_.message.size(), "injected failure");
    return result_;
  }
  int failures = 0;

 private:
  std::unique_ptr<QpSolver> inner_;
  const bool& fail_;
  double* clock_us_;
  double cost_us_;
  QpResult result_;
};

/// A secondary on a scripted clock that never finishes in time: it spends exactly the limit it
/// is given and reports time_limit, as a budget-honouring Ipopt does.
class NeverInTime final : public QpSolver {
 public:
  explicit NeverInTime(double& clock_us) : clock_us_(clock_us) {}
  std::string_view name() const override { return "never-in-time"; }
  QpBackend backend() const override { return QpBackend::kIpopt; }
  void setup(const QpStructure& s, const QpSettings& settings) override {
    limit_us_ = settings.time_limit_us;
    result_.x.setZero(s.num_variables);
    result_.y_eq.setZero(s.num_equalities);
    result_.y_A.setZero(s.num_inequalities);
    result_.y_bounds.setZero(s.num_variables);
  }
  void setTimeLimit(double us) override { limit_us_ = us; }
  const QpResult& solve(const DenseQp&, WarmStart) override {
    ++calls;
    clock_us_ += limit_us_;
    result_.status = QpStatus::kTimeLimit;
    result_.backend = QpBackend::kIpopt;
    return result_;
  }
  int calls = 0;

 private:
  double& clock_us_;
  double limit_us_ = 0.0;
  QpResult result_;
};

double metric(const RunSummary& s, const std::string& name) {
  for (const auto& [n, v] : s.metrics)
    if (n == name) return v;
  ADD_FAILURE() << "no metric " << name;
  return -1.0;
}

/// TALOS standing in Bullet under the stand scenario's controller, with the QP chain `make`.
struct BulletStand {
  Scenario scenario = config::loadScenario(sourceRoot() + "/config/scenarios/stand.yaml");
  Model model = buildRobotModel(scenario.robot);
  Model plant_model = plantModelFor(scenario, model);  // the robot with its model error
  std::unique_ptr<Plant> plant;
  std::unique_ptr<WholeBodyController> wbc;
  std::unique_ptr<ClosedLoop> loop;
  int backend_column = -1;

  explicit BulletStand(ControllerParams params, double duration = 2.0) {
    const PlantOptions options = plantOptionsFor(scenario);  // as mcid run builds it
    plant = std::make_unique<Plant>(plant_model, scenario.robot, scenario.plant,
                                    buildWorld(scenario.world, scenario.seed), options);
    plant->reset(initialConfiguration(model, scenario.robot, scenario.initial_state));
    const ControllerConfig& c = scenario.controller;  // plan: hold (the soles where they start)
    ContactPlan plan = holdPlan(model, scenario.robot,
                                initialConfiguration(model, scenario.robot, scenario.initial_state),
                                c.support_surfaces, duration + 1.0, c.ratios);
    CentroidalReference centroidal = optimizeComTrajectory(plan);
    params.control_period = 1.0 / scenario.control_hz;
    wbc = std::make_unique<WholeBodyController>(model, scenario.robot, std::move(plan),
                                                std::move(centroidal), params);
    ClosedLoopOptions o;
    o.duration = duration;
    o.control_hz = scenario.control_hz;
    o.fall = scenario.fall;
    o.log_chunk_rows = static_cast<int>(duration * scenario.control_hz) + 2;
    loop = std::make_unique<ClosedLoop>(*plant, *wbc, o);
    loop->start();
    const auto& names = loop->registry().names();
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == "qp_backend") backend_column = static_cast<int>(i);
  }
  double loggedBackend() const { return loop->log().row(loop->log().rows() - 1)[backend_column]; }
};

/// Injected ticks: 500 … 599 (a run of failures) and every 50th tick after that.
bool injectedAt(int tick) { return (tick >= 500 && tick < 600) || (tick > 600 && tick % 50 == 0); }

TEST(QpBudgetClosedLoop, AnInjectedPrimaryFailureIsAnsweredByIpopt) {
  bool fail = false;
  InjectedFailure* primary = nullptr;
  ControllerParams params =
      config::loadScenario(sourceRoot() + "/config/scenarios/stand.yaml").controller.wbc;
  params.qp.settings.time_limit_us = 0.0;  // no budget: the fallback may take what it needs
  params.qp_time_limit_fraction = 0.0;
  // As a fallback Ipopt answers at the presets' ipopt_tolerance (1e-6); at the reference's 1e-10
  // it ran into its 200 iterations on all 127 of these stand QPs (measured, docs/control.md).
  ASSERT_EQ(params.qp.settings.ipopt_tolerance, 1e-6);
  params.qp.make_solver = [&] {
    auto p = std::make_unique<InjectedFailure>(std::make_unique<ActiveSetSolver>(), fail);
    primary = p.get();
    return std::make_unique<FallbackSolver>(std::move(p), std::make_unique<IpoptSolver>());
  };
  BulletStand stand(params);
  ASSERT_NE(primary, nullptr);
  ASSERT_GE(stand.backend_column, 0);
  int injected = 0;
  for (int tick = 0; stand.loop->tick(); ++tick) {
    fail = injectedAt(tick);
    const TickStatus& st = stand.loop->lastStatus();
    // The status is that of the tick just run, whose failure flag was set one iteration earlier.
    const bool was_injected = tick > 0 && injectedAt(tick - 1);
    if (tick == 0) continue;
    ASSERT_TRUE(st.ok()) << "tick " << tick << ": " << toString(st.safety) << ", "
                         << stand.wbc->lastQpResult().messageView();
    if (was_injected) {
      ++injected;
      EXPECT_TRUE(st.qp_fallback) << tick;
      EXPECT_EQ(st.qp_backend, QpBackend::kIpopt) << tick;
      EXPECT_EQ(stand.loggedBackend(), static_cast<double>(QpBackend::kIpopt)) << tick;
      EXPECT_EQ(stand.wbc->lastQpResult().primary_status, QpStatus::kNumericalError) << tick;
    } else {
      EXPECT_FALSE(st.qp_fallback) << tick;
      EXPECT_EQ(st.qp_backend, QpBackend::kActiveSet) << tick;
      EXPECT_EQ(stand.loggedBackend(), static_cast<double>(QpBackend::kActiveSet)) << tick;
    }
  }
  const RunSummary s = stand.loop->summary();
  EXPECT_FALSE(s.fell);
  EXPECT_EQ(injected, 100 + 27);
  // The warm failure and its cold retry, on every injected tick.
  EXPECT_EQ(primary->failures, 2 * injected);
  EXPECT_EQ(metric(s, "qp_fallbacks"), injected);
  EXPECT_EQ(metric(s, "qp_fallback_answers"), injected);
  EXPECT_EQ(metric(s, "safe_command_ticks"), 0.0);
  EXPECT_EQ(metric(s, "qp_failures"), 0.0);
}

TEST(QpBudgetClosedLoop, AnOverBudgetFallbackEndsInTheSafeCommand) {
  // A real Ipopt behind the failing primary, with a budget of 200 µs and no minimum for starting
  // it: Ipopt is asked and stopped by the budget (it needs milliseconds on this QP).
  bool fail = false;
  ControllerParams params =
      config::loadScenario(sourceRoot() + "/config/scenarios/stand.yaml").controller.wbc;
  params.qp.settings.time_limit_us = 200.0;
  params.qp.settings.secondary_min_us = 0.0;
  params.qp.make_solver = [&] {
    return std::make_unique<FallbackSolver>(
        std::make_unique<InjectedFailure>(std::make_unique<ActiveSetSolver>(), fail),
        std::make_unique<IpoptSolver>());
  };
  BulletStand stand(params);
  int injected = 0;
  for (int tick = 0; stand.loop->tick(); ++tick) {
    fail = tick >= 500 && tick < 520;
    if (!(tick > 500 && tick <= 520)) continue;  // the ticks run with the failure switched on
    ++injected;
    const TickStatus& st = stand.loop->lastStatus();
    EXPECT_EQ(st.safety, SafetyReason::kQpTimeLimit) << tick;
    EXPECT_EQ(st.qp_status, QpStatus::kTimeLimit) << stand.wbc->lastQpResult().messageView();
    EXPECT_EQ(st.qp_backend, QpBackend::kNone) << tick;
    EXPECT_TRUE(st.deadline_miss) << tick;
  }
  const RunSummary s = stand.loop->summary();
  EXPECT_EQ(injected, 20);
  EXPECT_FALSE(s.fell) << "20 ticks of the safe command";
  EXPECT_GE(metric(s, "qp_time_limits"), 20.0);
  EXPECT_GE(metric(s, "deadline_misses"), 20.0);
  EXPECT_GE(metric(s, "safe_command_ticks"), 20.0);
  EXPECT_EQ(metric(s, "qp_failures"), 0.0);
}

TEST(QpBudgetClosedLoop, TheFallbackNeverHoldsTheTickBeyondTheBudget) {
  // The same chain on a scripted clock: the primary's warm failure and its cold retry cost
  // 150 µs each, the secondary spends whatever it is given. With a 400 µs budget the chain
  // stops at exactly 400 µs of its clock, and the tick gets the safe command.
  bool fail = false;
  double clock_us = 0.0;
  NeverInTime* secondary = nullptr;
  ControllerParams params =
      config::loadScenario(sourceRoot() + "/config/scenarios/stand.yaml").controller.wbc;
  params.qp.settings.time_limit_us = 400.0;
  params.qp.settings.secondary_min_us = 0.0;
  params.qp.make_solver = [&] {
    auto s = std::make_unique<NeverInTime>(clock_us);
    secondary = s.get();
    return std::make_unique<FallbackSolver>(
        std::make_unique<InjectedFailure>(std::make_unique<ActiveSetSolver>(), fail, &clock_us,
                                          150.0),
        std::move(s), [&] { return clock_us; });
  };
  BulletStand stand(params, 1.0);
  int injected = 0;
  for (int tick = 0; stand.loop->tick(); ++tick) {
    fail = tick >= 300 && tick < 310;
    if (!(tick > 300 && tick <= 310)) continue;
    ++injected;
    const TickStatus& st = stand.loop->lastStatus();
    const QpResult& r = stand.wbc->lastQpResult();
    EXPECT_EQ(st.safety, SafetyReason::kQpTimeLimit) << tick;
    EXPECT_EQ(r.status, QpStatus::kTimeLimit) << r.messageView();
    EXPECT_EQ(r.primary_status, QpStatus::kNumericalError);
    EXPECT_TRUE(r.used_fallback);
    EXPECT_EQ(st.qp_solve_us, 400.0) << "the chain's time on its clock: the budget, no more";
    EXPECT_TRUE(st.deadline_miss);
  }
  EXPECT_EQ(injected, 10);
  ASSERT_NE(secondary, nullptr);
  EXPECT_EQ(secondary->calls, 10);
  EXPECT_FALSE(stand.loop->summary().fell);
}

}  // namespace
}  // namespace mcid::test
