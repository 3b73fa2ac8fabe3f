// The whole control tick on TALOS standing with 2 contacts (soles, bipedal preset) and 4
// (soles and palms, multi-contact preset), in closed loop with the rigid-contact plant. One
// benchmark iteration = one tick (plant step untimed); median and p99 as counters.
#include <vector>

#include <benchmark/benchmark.h>

#include "mcid/config/controller_params_loader.hpp"
#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/testing/qp_benchmark.hpp"
#include "mcid/testing/tick_benchmark.hpp"

namespace {

void BM_ControlTick(benchmark::State& state) {
  const int contacts = static_cast<int>(state.range(0));
  const mcid::RobotConfig robot =
      mcid::config::loadRobotConfig(mcid::config::defaultRobotConfigPath());
  const mcid::Model model = mcid::buildModelFromUrdf(robot.urdf_path);
  const mcid::ControllerParams params = mcid::config::loadControllerParams(
      mcid::config::controllerPresetPath(contacts == 2 ? "bipedal" : "multi_contact"));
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

BENCHMARK(BM_ControlTick)
    ->Arg(2)
    ->Arg(4)
    ->UseManualTime()
    ->Iterations(3000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
