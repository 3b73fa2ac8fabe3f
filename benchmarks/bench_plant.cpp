// Simulated seconds per wall second of TALOS standing in Bullet at 1 kHz (friction on, hold
// controller, sensors, logging), with rigid and with compliant ("rubber bush") soles.
//   ./build/benchmarks/bench_plant --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
// One iteration = one control tick = 1 ms simulated; counters: real_time_factor (from the mean),
// tick_median_us and tick_p99_us (over the iterations of the run).
#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "mcid/bullet_sim/closed_loop.hpp"
#include "mcid/bullet_sim/initial_configuration.hpp"
#include "mcid/bullet_sim/plant.hpp"
#include "mcid/bullet_sim/world_builders.hpp"
#include "mcid/config/scenario_loader.hpp"
#include "mcid/control/joint_hold_controller.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace {

struct StandingRig {
  mcid::Scenario scenario;
  mcid::Model model;
  std::unique_ptr<mcid::Plant> plant;
  std::unique_ptr<mcid::JointHoldController> controller;
  std::unique_ptr<mcid::ClosedLoop> loop;

  explicit StandingRig(bool compliant)
      : scenario(mcid::config::loadScenario(std::string(MCID_SOURCE_ROOT) +
                                            "/config/scenarios/stand_hold.yaml")),
        model(mcid::buildRobotModel(scenario.robot)) {
    if (!compliant) scenario.plant.surface_compliance.clear();
    mcid::PlantOptions options;
    options.time_step = 1.0 / scenario.plant_hz;
    plant = std::make_unique<mcid::Plant>(model, scenario.robot, scenario.plant,
                                          mcid::buildWorld(scenario.world, scenario.seed), options);
    plant->reset(mcid::initialConfiguration(model, scenario.robot, scenario.initial_state));
    controller = std::make_unique<mcid::JointHoldController>(model, scenario.robot,
                                                             scenario.controller.hold);
    mcid::ClosedLoopOptions loop_options;
    loop_options.duration = 1e6;  // never ends within a benchmark
    loop_options.control_hz = scenario.control_hz;
    loop = std::make_unique<mcid::ClosedLoop>(*plant, *controller, loop_options);
    loop->start();
    for (int i = 0; i < 500; ++i) tick();  // settle on the floor
  }
  void tick() {
    if (loop->log().full()) loop->clearLog();
    loop->tick();
  }
};

void standing(benchmark::State& state, bool compliant) {
  StandingRig rig(compliant);
  std::vector<double> times;
  times.reserve(1 << 20);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    rig.tick();
    times.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  if (rig.loop->summary().fell) state.SkipWithError("the robot fell");
  std::sort(times.begin(), times.end());
  const double dt_control = 1.0 / rig.scenario.control_hz;
  state.counters["real_time_factor"] = benchmark::Counter(
      dt_control * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["tick_median_us"] = times[times.size() / 2];
  state.counters["tick_p99_us"] = times[std::min(times.size() - 1, times.size() * 99 / 100)];
}

void BM_StandHoldCompliantSoles(benchmark::State& state) { standing(state, true); }
void BM_StandHoldRigidSoles(benchmark::State& state) { standing(state, false); }
BENCHMARK(BM_StandHoldCompliantSoles)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_StandHoldRigidSoles)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
