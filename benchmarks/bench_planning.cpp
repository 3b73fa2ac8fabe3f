// Timings of the planner: the CoM feasible region of each shipped stance (problem build included;
// goal ≤ 0.5 ms for four_contacts, the palms on the 45° plates), the torque-limited region of
// TALOS at its default posture (goal ≤ 2 ms; each region also with GLPK, for the ratio), the CoM
// trajectory of each shipped plan (goal ≤ 1 s for the
// 11-step walk) and the per-tick queries the controller makes. Each benchmark also reports the
// per-call median and p99 (counters median_us, p99_us). Run:
//   build/benchmarks/bench_planning --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <algorithm>
#include <chrono>
#include <vector>

#include <benchmark/benchmark.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/config/stance_loader.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"
#include "mcid/planning/feasible_region.hpp"
#include "mcid/planning/joint_torque_limits.hpp"
#include "mcid/planning/plan_clock.hpp"
#include "mcid/planning/swing_trajectory.hpp"

namespace {

using namespace mcid;
using Clock = std::chrono::steady_clock;

std::string configFile(const std::string& rel) {
  return std::string(MCID_SOURCE_ROOT) + "/config/" + rel;
}

// Times every call of `body` and reports the median and the 99th percentile in µs.
template <class Body>
void timed(benchmark::State& state, Body&& body) {
  std::vector<double> us;
  us.reserve(1 << 16);
  for (auto _ : state) {
    const auto t0 = Clock::now();
    body();
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  std::sort(us.begin(), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
}

FeasibleRegionSettings regionSettings(LpBackend backend, EdgeOrder order = EdgeOrder::kAutomatic) {
  FeasibleRegionSettings settings;
  settings.lp_backend = backend;
  settings.edge_order = order;
  return settings;
}

void BM_FeasibleRegion(benchmark::State& state, const std::string& stance_file, LpBackend backend) {
  const StaticStance stance = config::loadStance(configFile("stances/" + stance_file + ".yaml"));
  const FeasibleRegionSettings settings = regionSettings(backend);
  int lps = 0, vertices = 0;
  timed(state, [&] {
    const FeasibleRegion r = computeFeasibleRegion(stance, settings);
    lps = r.lp_count;
    vertices = static_cast<int>(r.vertices.size());
    benchmark::DoNotOptimize(r.vertices.data());
  });
  state.counters["lps"] = lps;
  state.counters["vertices"] = vertices;
}
// Each region with mcid's dense simplex (the default) and with GLPK, in the same run: report the
// ratio of the two.
BENCHMARK_CAPTURE(BM_FeasibleRegion, two_feet, "two_feet", LpBackend::kDenseSimplex)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FeasibleRegion, two_feet_glpk, "two_feet", LpBackend::kGlpk)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FeasibleRegion, staggered_feet, "staggered_feet", LpBackend::kDenseSimplex)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FeasibleRegion, staggered_feet_glpk, "staggered_feet", LpBackend::kGlpk)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FeasibleRegion, four_contacts, "four_contacts", LpBackend::kDenseSimplex)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FeasibleRegion, four_contacts_glpk, "four_contacts", LpBackend::kGlpk)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FeasibleRegion,
                  four_contacts_capped,
                  "four_contacts_capped",
                  LpBackend::kDenseSimplex)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FeasibleRegion,
                  four_contacts_capped_glpk,
                  "four_contacts_capped",
                  LpBackend::kGlpk)
    ->Unit(benchmark::kMicrosecond);

void BM_FeasibleRegionTorqueLimited(benchmark::State& state, LpBackend backend, EdgeOrder order) {
  const RobotConfig cfg = config::loadRobotConfig(config::defaultRobotConfigPath());
  const Model model = buildRobotModel(cfg);
  Data data(model);
  Eigen::VectorXd q = neutralConfiguration(model);
  q[2] = cfg.default_base_height;
  for (const auto& [joint, angle] : cfg.default_posture) q[7 + model.jointIndex(joint)] = angle;
  const StaticStance stance = stanceAtPosture(model, data, q, cfg.surfaces);
  const FeasibleRegionSettings settings = regionSettings(backend, order);
  int lps = 0;
  timed(state, [&] {
    const FeasibleRegion r = computeFeasibleRegion(stance, settings);
    lps = r.lp_count;
    benchmark::DoNotOptimize(r.vertices.data());
  });
  state.counters["lps"] = lps;
}
// The default (dense simplex, angular sweep) against GLPK with the same sweep, and against the
// configuration before the dense simplex (GLPK, largest uncertainty first): the README's ratio.
BENCHMARK_CAPTURE(BM_FeasibleRegionTorqueLimited,
                  dense_simplex,
                  LpBackend::kDenseSimplex,
                  EdgeOrder::kAutomatic)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FeasibleRegionTorqueLimited,
                  glpk_sweep,
                  LpBackend::kGlpk,
                  EdgeOrder::kAngularSweep)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FeasibleRegionTorqueLimited,
                  glpk_largest_uncertainty,
                  LpBackend::kGlpk,
                  EdgeOrder::kLargestUncertainty)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_FeasibleRegionTorqueLimited,
                  dense_simplex_largest_uncertainty,
                  LpBackend::kDenseSimplex,
                  EdgeOrder::kLargestUncertainty)
    ->Unit(benchmark::kMicrosecond);

void BM_ComTrajectory(benchmark::State& state, const std::string& plan_file) {
  const ContactPlan plan = config::loadContactPlan(configFile("plans/" + plan_file + ".yaml"));
  ComTrajectoryReport report;
  timed(state, [&] {
    const CentroidalReference ref = optimizeComTrajectory(plan, {}, &report);
    benchmark::DoNotOptimize(ref.samples().data());
  });
  state.counters["evaluations"] = report.evaluations;
  state.counters["max_zmp_error_mm"] = report.max_zmp_error * 1e3;
}
BENCHMARK_CAPTURE(BM_ComTrajectory, bipedal_walk, "bipedal_walk")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ComTrajectory, multi_contact, "multi_contact")->Unit(benchmark::kMillisecond);

// Per-tick reads of the controller: reference sample, ratios, swing pose, clock update.
void BM_PerTickQueries(benchmark::State& state) {
  const ContactPlan plan = config::loadContactPlan(configFile("plans/bipedal_walk.yaml"));
  const CentroidalReference ref = optimizeComTrajectory(plan);
  const std::vector<SwingTrajectory> swings = planSwings(plan);
  PlanClock clock(plan);
  Eigen::Array<bool, Eigen::Dynamic, 1> contact =
      Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(2, true);
  Eigen::Matrix3Xd sigma(3, plan.contacts.size());
  CentroidalState c;
  SwingState sw;
  double t = 0.0;
  timed(state, [&] {
    t = clock.update(0.001, contact);
    if (t >= plan.duration() - 1e-9) clock.reset();
    ref.sample(t, c);
    ratiosAt(plan, t, sigma);
    swings[static_cast<std::size_t>(t) % swings.size()].evaluate(t, sw);
    benchmark::DoNotOptimize(c.com.data());
    benchmark::DoNotOptimize(sigma.data());
    benchmark::DoNotOptimize(sw.position.data());
  });
}
BENCHMARK(BM_PerTickQueries)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
