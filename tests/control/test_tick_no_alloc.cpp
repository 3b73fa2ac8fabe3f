// The tick allocates nothing over its whole operating range (issue 10.6): the full 11-step walk
// in Bullet (contact switches, swings, ramps, plan-clock holds and catch-ups) with the closed
// loop's log buffer, four contacts (section 5.2's stance), and the safe-command paths (every
// measurement fault, a QP that fails, a QP budget that runs out). Allocations are counted by
// interposing malloc and operator new (alloc_counter.hpp), on the controller's update alone and on
// the whole closed-loop tick (measurement, controller, plant steps, log row).
#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>

#include "alloc_counter.hpp"
#include "cli_runner.hpp"
#include "wbc_fixture.hpp"
#include <gtest/gtest.h>

#include "mcid/bullet_sim/closed_loop.hpp"
#include "mcid/bullet_sim/initial_configuration.hpp"
#include "mcid/bullet_sim/plant.hpp"
#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/config/controller_params_loader.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/config/scenario_loader.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/testing/tick_benchmark.hpp"

namespace mcid::test {
namespace {

/// Forwards to a controller and counts the allocations made inside its update() once armed.
class CountingController final : public Controller {
 public:
  explicit CountingController(Controller& inner) : inner_(inner) {}
  std::string_view name() const override { return inner_.name(); }
  void start(const RobotMeasurements& m) override { inner_.start(m); }
  void registerLogSignals(LogRegistry& r) override { inner_.registerLogSignals(r); }
  TickStatus update(const RobotMeasurements& m, ControllerOutput& out) noexcept override {
    if (!armed) return inner_.update(m, out);
    AllocationCounter count;
    const TickStatus st = inner_.update(m, out);
    allocations += count.allocations();
    return st;
  }
  bool armed = false;
  std::size_t allocations = 0;

 private:
  Controller& inner_;
};

TEST(TickNoAlloc, TheWholeWalkInBulletWithTheLogBuffer) {
  const Scenario s = config::loadScenario(sourceRoot() + "/config/scenarios/flat_walk.yaml");
  const Model model = buildRobotModel(s.robot);
  const PlantOptions options = plantOptionsFor(s);    // as mcid run builds it
  const Model plant_model = plantModelFor(s, model);  // the robot with its model error
  Plant plant(plant_model, s.robot, s.plant, buildWorld(s.world, s.seed), options);
  plant.reset(initialConfiguration(model, s.robot, s.initial_state));
  ContactPlan plan = config::loadContactPlan(s.controller.plan_file);
  CentroidalReference centroidal = optimizeComTrajectory(plan);
  // As mcid run builds a simulated run (wall_clock_qp_budget: false): every QP runs to its end,
  // so the walk is the same on a loaded machine and under the sanitizers' slow build. The budget's
  // own path allocates nothing either: TheSafeCommandPaths runs it.
  ControllerParams params = s.controller.wbc;
  params.qp.settings.time_limit_us = 0.0;
  params.qp_time_limit_fraction = 0.0;
  WholeBodyController wbc(model, s.robot, std::move(plan), std::move(centroidal), params);
  CountingController counting(wbc);
  ClosedLoopOptions o;
  o.duration = s.duration;
  o.control_hz = s.control_hz;
  o.fall = s.fall;
  o.log_chunk_rows = static_cast<int>(s.duration * s.control_hz) + 2;  // no flush in the loop
  ClosedLoop loop(plant, counting, o);
  loop.start();
  for (int i = 0; i < 200 && loop.tick(); ++i) {  // warm-up: Bullet's pools, the warm start
  }
  counting.armed = true;
  std::size_t loop_allocations = 0;
  long ticks = 0, held = 0, caught_up = 0, swinging = 0, switches = 0, not_ok = 0;
  const auto& names = loop.registry().names();
  auto column = [&](const std::string& n) {
    return static_cast<int>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const int rate = column("plan_clock_rate"), left = column("left_sole_enabled"),
            right = column("right_sole_enabled");
  double last_left = 1.0, last_right = 1.0;
  bool running = true;
  while (running) {
    {
      AllocationCounter count;
      running = loop.tick();
      loop_allocations += count.allocations();
    }
    ++ticks;
    const double* row = loop.log().row(loop.log().rows() - 1);
    held += row[rate] == 0.0;
    caught_up += row[rate] > 1.0;
    swinging += row[left] == 0.0 || row[right] == 0.0;
    switches += (row[left] != last_left) + (row[right] != last_right);
    last_left = row[left];
    last_right = row[right];
    not_ok += !loop.lastStatus().ok();
  }
  EXPECT_EQ(counting.allocations, 0u) << "in the controller's update";
  EXPECT_EQ(loop_allocations, 0u) << "in the closed-loop tick (plant, log)";
  // The run covered the operating range it claims to.
  EXPECT_FALSE(loop.summary().fell);
  EXPECT_GT(ticks, 17000);
  EXPECT_EQ(switches, 22);  // 11 steps: a release and a registration each
  EXPECT_GT(swinging, 11 * 600);
  // Holds of the plan clock (late landings): 33 ticks since flat_walk.yaml's swing-foot fix
  // (issue 12.7) lands the feet on time (hundreds before).
  EXPECT_GT(held, 20);
  EXPECT_GT(caught_up, 50);
  EXPECT_EQ(not_ok, 0);
}

TEST(TickNoAlloc, FourContacts) {
  const StandingSetup setup;  // model and robot
  TickBenchSetup s = makeTickBenchSetup(
      setup.model, setup.robot,
      config::loadControllerParams(config::controllerPresetPath("multi_contact")), 4, 3.0);
  for (int i = 0; i < 200; ++i) s.tick();
  std::size_t allocations = 0;
  for (int i = 0; i < 1000; ++i) {
    s.plant->measure(s.measurements);
    AllocationCounter count;
    const TickStatus st = s.controller->update(s.measurements, s.output);
    allocations += count.allocations();
    ASSERT_TRUE(st.ok()) << i << ": " << toString(st.safety) << ", " << toString(st.fault) << " "
                         << st.fault_index;
    s.plant->step(s.output.joint_torques, 1e-3);
  }
  EXPECT_EQ(s.controller->qpVariables(), 100);
  EXPECT_EQ(allocations, 0u);
}

/// 1000 ticks of the tick bench's four-contact stance (after 200 untimed) under the
/// multi-contact preset with `consistency` (and `bound`): what the allocation proofs of issue
/// 11.3's options count.
struct FourContactRun {
  std::size_t allocations = 0;
  int held = 0, released = 0, fallbacks = 0;  ///< ticks with the contact rows held / dropped
};

FourContactRun runFourContacts(ContactConsistency consistency, double bound) {
  const StandingSetup setup;
  ControllerParams params =
      config::loadControllerParams(config::controllerPresetPath("multi_contact"));
  params.qp.contact_consistency = consistency;
  params.qp.contact_acceleration_bound = bound;
  TickBenchSetup s = makeTickBenchSetup(setup.model, setup.robot, params, 4, 3.0);
  for (int i = 0; i < 200; ++i) s.tick();
  FourContactRun run;
  for (int i = 0; i < 1000; ++i) {
    s.plant->measure(s.measurements);
    AllocationCounter count;
    const TickStatus st = s.controller->update(s.measurements, s.output);
    run.allocations += count.allocations();
    EXPECT_TRUE(st.ok()) << i << ": " << toString(st.safety);
    if (!st.ok()) break;
    (s.controller->qpContactRowsReleased() ? run.released : run.held) += 1;
    run.fallbacks += s.controller->lastQpResult().used_fallback;
    s.plant->step(s.output.joint_torques, 1e-3);
  }
  return run;
}

// Issue 11.3's contact-consistency rows (qp.contact_consistency: bounded_slack): written per tick
// into the rows reserved at construction. With the rows the QP goes to the chain's active-set
// solver only; when they leave it unsolvable it is solved again without them by the whole chain
// (the bound at 0.05 holds on most ticks of the tick bench's four-contact stance and is dropped on
// some: both paths run here). Before, the first attempt went through the whole chain, and at
// tick 263 Ipopt answered the QP with the rows (allocating, seconds per tick).
TEST(TickNoAlloc, FourContactsWithTheContactConsistencyRows) {
  const FourContactRun run = runFourContacts(ContactConsistency::kBoundedSlack, 0.05);
  EXPECT_EQ(run.allocations, 0u);
  EXPECT_EQ(run.fallbacks, 0);
  EXPECT_GT(run.held, 500);    // the rows are the solve most of the time,
  EXPECT_GT(run.released, 0);  // and the proof covers the re-solve without them
  std::printf("contact rows held on %d ticks, dropped on %d\n", run.held, run.released);
}

// Issue 11.3's prioritised solve (qp.contact_consistency: hierarchical): two active-set solves
// per tick, the first level on its own workspace, both inside the proof; the second level never
// needs the re-solve without the rows, since the first level's solution is feasible for it.
TEST(TickNoAlloc, FourContactsWithThePrioritisedSolve) {
  const FourContactRun run = runFourContacts(ContactConsistency::kHierarchical, 0.0);
  EXPECT_EQ(run.allocations, 0u);
  EXPECT_EQ(run.fallbacks, 0);
  EXPECT_EQ(run.held, 1000);
  EXPECT_EQ(run.released, 0);
}

TEST(TickNoAlloc, TheSafeCommandPaths) {
  const StandingSetup setup(5.0);
  // Measurement faults of every kind, and a QP the active-set solver cannot solve (an absurd
  // self-collision damper makes it infeasible; Ipopt, which allocates, is not in the chain).
  ControllerParams params = StandingSetup::defaultParams();
  params.qp.solver = "active-set";
  auto c = setup.controller(params);
  RigidContactPlant plant(setup.model, setup.robot, setup.q0, {"left_sole", "right_sole"});
  RobotMeasurements m(setup.model.jointCount(), static_cast<int>(setup.robot.force_sensors.size()));
  ControllerOutput out(setup.model.jointCount());
  plant.measure(m);
  c->start(m);
  for (int i = 0; i < 100; ++i) {
    plant.measure(m);
    c->update(m, out);
    plant.step(out.joint_torques, 1e-3);
  }
  const int nj = setup.model.jointCount();
  RobotMeasurements short_velocity = m, long_position = m, missing_wrench = m;
  short_velocity.joint_velocity.resize(nj - 1);
  long_position.joint_position.resize(nj + 2);
  long_position.joint_position.setZero();
  missing_wrench.wrenches.pop_back();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t allocations = 0;
  long safe = 0;
  for (int i = 0; i < 300; ++i) {
    plant.measure(m);
    RobotMeasurements* fed = &m;
    switch (i % 6) {
      case 0:
        m.joint_position[3] = nan;
        break;
      case 1:
        m.wrenches[0].force.z() = 1e6;
        break;
      case 2:
        m.imu.orientation.coeffs() << 0, 0, 0, 3;
        break;
      case 3:
        fed = &short_velocity;
        break;
      case 4:
        fed = &long_position;
        break;
      default:
        fed = &missing_wrench;
    }
    AllocationCounter count;
    safe += !c->update(*fed, out).ok();
    allocations += count.allocations();
    plant.step(out.joint_torques, 1e-3);
  }
  EXPECT_EQ(safe, 300);
  // A failing QP: the safe command with the solver's own failure path.
  ControllerParams infeasible = params;
  infeasible.self_collision.pairs = {{"arm_left_7_link", "leg_left_3_link"}};
  infeasible.self_collision.influence_distance = 20.0;
  infeasible.self_collision.safety_distance = 10.0;
  infeasible.self_collision.damping = 1e6;
  // 20 warm-up ticks, then 200 counted, each of which must end in `expected`.
  auto countFailingTicks = [&](const ControllerParams& p, SafetyReason expected) {
    auto c2 = setup.controller(p);
    RigidContactPlant plant2(setup.model, setup.robot, setup.q0, {"left_sole", "right_sole"});
    plant2.measure(m);
    c2->start(m);
    for (int i = 0; i < 220; ++i) {
      plant2.measure(m);
      AllocationCounter count;
      const TickStatus st = c2->update(m, out);
      if (i >= 20) {
        allocations += count.allocations();
        EXPECT_EQ(st.safety, expected) << toString(expected) << ", tick " << i;
      }
      plant2.step(out.joint_torques, 1e-3);
    }
  };
  countFailingTicks(infeasible, SafetyReason::kQpFailed);
  // A budget that runs out (1 ns, checked before each active-set change past the first: the
  // infeasible QP above needs several): the time-limit path, whatever the machine's speed.
  ControllerParams budgeted = infeasible;
  budgeted.qp.settings.time_limit_us = 1e-3;
  countFailingTicks(budgeted, SafetyReason::kQpTimeLimit);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace mcid::test
