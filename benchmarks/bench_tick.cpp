// The whole control tick on TALOS standing with 2 contacts (soles, bipedal preset) and 4
// (soles and palms, multi-contact preset), in closed loop with the rigid-contact plant. One
// benchmark iteration = one tick (plant step untimed); median and p99 as counters. Also the
// centroidal re-plan of issue 10.5 alone (one call per tick when enabled), for its ratio to the
// tick in the same run; and the 4-contact tick under each contact-consistency option (issue 11.3):
//   taskset -c 1 build/benchmarks/bench_tick
#include <chrono>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "mcid/config/controller_params_loader.hpp"
#include "mcid/config/paths.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/centroidal_replanner.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"
#include "mcid/testing/qp_benchmark.hpp"
#include "mcid/testing/tick_benchmark.hpp"

namespace {

/// Times `state`'s iterations of the tick of `params` with `contacts` contacts on TALOS.
void timeTicks(benchmark::State& state, const mcid::ControllerParams& params, int contacts) {
  const mcid::RobotConfig robot =
      mcid::config::loadRobotConfig(mcid::config::defaultRobotConfigPath());
  const mcid::Model model = mcid::buildRobotModel(robot);
  mcid::TickBenchSetup s =
      mcid::makeTickBenchSetup(model, robot, params, contacts, 6.0);  // ≥ the 3200 ticks run
  for (int i = 0; i < 200; ++i) s.tick();
  std::vector<double> us;
  for (auto _ : state) {
    const double t = s.tick();
    state.SetIterationTime(t * 1e-6);
    us.push_back(t);
  }
  state.counters["median_us"] = mcid::percentile(us, 0.5);
  state.counters["p99_us"] = mcid::percentile(us, 0.99);
}

void BM_ControlTick(benchmark::State& state) {
  const int contacts = static_cast<int>(state.range(0));
  timeTicks(state,
            mcid::config::loadControllerParams(
                mcid::config::controllerPresetPath(contacts == 2 ? "bipedal" : "multi_contact")),
            contacts);
}

BENCHMARK(BM_ControlTick)
    ->Arg(2)
    ->Arg(4)
    ->UseManualTime()
    ->Iterations(3000)
    ->Unit(benchmark::kMicrosecond);

// The 4-contact tick with each contact-consistency option of issue 11.3 (0: Table 2's tasks,
// the preset; 1: bounded slack at 0.05; 2: the prioritised solve, two QPs per tick), for their
// ratios to the preset's tick in the same run.
void BM_ContactConsistencyTick(benchmark::State& state) {
  mcid::ControllerParams params =
      mcid::config::loadControllerParams(mcid::config::controllerPresetPath("multi_contact"));
  const auto mode = static_cast<mcid::ContactConsistency>(state.range(0));
  params.qp.contact_consistency = mode;
  if (mode == mcid::ContactConsistency::kBoundedSlack) params.qp.contact_acceleration_bound = 0.05;
  timeTicks(state, params, 4);
  state.SetLabel(std::string(mcid::toString(mode)));
}

BENCHMARK(BM_ContactConsistencyTick)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->UseManualTime()
    ->Iterations(3000)
    ->Unit(benchmark::kMicrosecond);

// One re-plan step per iteration over the walk's reference, the clock holding every 20th tick
// (its cost does not depend on the rate: the same exact pendulum step each tick).
void BM_CentroidalReplan(benchmark::State& state) {
  const mcid::ContactPlan plan =
      mcid::config::loadContactPlan(mcid::config::dataRoot() + "/config/plans/bipedal_walk.yaml");
  const mcid::CentroidalReference reference = mcid::optimizeComTrajectory(plan);
  mcid::CentroidalReplanSettings settings;
  settings.enabled = true;
  mcid::CentroidalReplanner replanner(settings);
  mcid::CentroidalState sample, out;
  reference.sample(0.0, sample);
  replanner.reset(sample);
  const auto& samples = reference.samples();
  std::vector<double> us;
  std::size_t k = 0;
  for (auto _ : state) {
    const mcid::CentroidalState& plan_now = samples[k++ % samples.size()];
    const double rate = k % 20 == 0 ? 0.0 : 1.0;
    const auto t0 = std::chrono::steady_clock::now();
    replanner.update(1e-3, plan_now, rate, out);
    benchmark::DoNotOptimize(out.com.data());
    const double t =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(t * 1e-6);
    us.push_back(t);
  }
  state.counters["median_us"] = mcid::percentile(us, 0.5);
  state.counters["p99_us"] = mcid::percentile(us, 0.99);
}

BENCHMARK(BM_CentroidalReplan)->UseManualTime()->Iterations(100000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
