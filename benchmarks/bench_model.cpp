// Timings of the model algorithms on TALOS (nv = 36) and of the whole per-tick model update
// (FK, J and J̇α of the 4 contact frames, M, h, C, g, CoM with J_G, A_c). Run:
//   build/benchmarks/bench_model --benchmark_repetitions=20 --benchmark_report_aggregates_only=true
// BM_ModelUpdateLatency also reports the per-call median and p99 (counters median_us, p99_us).
#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "mcid/core/random.hpp"
#include "mcid/model/all_terms.hpp"
#include "mcid/model/centroidal.hpp"
#include "mcid/model/com.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace {

using namespace mcid;

const char* const kContactFrames[] = {"left_sole_link", "right_sole_link", "left_palm_link",
                                      "right_palm_link"};

/// TALOS, its contact frames, and a set of random states cycled through by the benchmarks.
struct Fixture {
  Model model =
      buildModelFromUrdf(std::string(MCID_SOURCE_ROOT) + "/data/robots/talos/talos_wbc.urdf");
  std::vector<FrameIndex> frames;
  std::vector<Eigen::VectorXd> qs, vs;
  Fixture() {
    for (const char* f : kContactFrames) frames.push_back(model.frameIndex(f));
    std::mt19937 rng(7);
    for (int k = 0; k < 64; ++k) {
      qs.push_back(randomConfiguration(model, rng));
      Eigen::VectorXd v(model.nv());
      for (int i = 0; i < v.size(); ++i) v[i] = mcid::uniformReal(rng, -1.0, 1.0);
      vs.push_back(v);
    }
  }
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

template <class Body>
void run(benchmark::State& state, Body&& body) {
  const Fixture& fx = fixture();
  Data data(fx.model, fx.frames);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % fx.qs.size();
    body(fx, data, fx.qs[i], fx.vs[i]);
    benchmark::ClobberMemory();
  }
}

void BM_ForwardKinematicsPositions(benchmark::State& state) {
  run(state, [](const Fixture& fx, Data& d, const auto& q, const auto&) {
    forwardKinematics(fx.model, d, q);
  });
}
void BM_ForwardKinematicsVelocities(benchmark::State& state) {
  run(state, [](const Fixture& fx, Data& d, const auto& q, const auto& v) {
    forwardKinematics(fx.model, d, q, v);
  });
}
void BM_FrameJacobians4(benchmark::State& state) {
  const Fixture& fx = fixture();
  Data data(fx.model);
  forwardKinematics(fx.model, data, fx.qs[0], fx.vs[0]);
  Eigen::MatrixXd J(6, fx.model.nv());
  for (auto _ : state) {
    for (FrameIndex f : fx.frames) {
      frameJacobian(fx.model, data, f, J);
      benchmark::DoNotOptimize(J.data());
    }
  }
}
void BM_FrameJdotTimesV4(benchmark::State& state) {
  const Fixture& fx = fixture();
  Data data(fx.model);
  forwardKinematics(fx.model, data, fx.qs[0], fx.vs[0]);
  for (auto _ : state)
    for (FrameIndex f : fx.frames) benchmark::DoNotOptimize(frameJdotTimesV(fx.model, data, f));
}
// The dynamics benchmarks time the algorithm alone, after forward kinematics.
template <void (*Algorithm)(const Model&, Data&)>
void afterKinematics(benchmark::State& state) {
  const Fixture& fx = fixture();
  Data data(fx.model);
  forwardKinematics(fx.model, data, fx.qs[0], fx.vs[0]);
  for (auto _ : state) {
    Algorithm(fx.model, data);
    benchmark::ClobberMemory();
  }
}
void comWithJacobian(const Model& m, Data& d) {
  computeCenterOfMass(m, d);
  computeComJacobian(m, d);
  computeComJdotTimesV(m, d);
}

void BM_ModelUpdate(benchmark::State& state) {
  run(state, [](const Fixture& fx, Data& d, const auto& q, const auto& v) {
    computeAllTerms(fx.model, d, q, v);
  });
}

/// The whole update timed call by call, for the median and the 99th percentile.
void BM_ModelUpdateLatency(benchmark::State& state) {
  const Fixture& fx = fixture();
  Data data(fx.model, fx.frames);
  std::vector<double> us;
  us.reserve(1 << 20);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % fx.qs.size();
    const auto t0 = std::chrono::steady_clock::now();
    computeAllTerms(fx.model, data, fx.qs[i], fx.vs[i]);
    benchmark::ClobberMemory();
    const auto t1 = std::chrono::steady_clock::now();
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["median_us"] = us[us.size() / 2];
    state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  }
}

BENCHMARK(BM_ForwardKinematicsPositions);
BENCHMARK(BM_ForwardKinematicsVelocities);
BENCHMARK(BM_FrameJacobians4);
BENCHMARK(BM_FrameJdotTimesV4);
BENCHMARK(afterKinematics<computeMassMatrix>)->Name("BM_MassMatrix");
BENCHMARK(afterKinematics<computeBias>)->Name("BM_Bias");
BENCHMARK(afterKinematics<computeGravity>)->Name("BM_Gravity");
BENCHMARK(afterKinematics<computeCoriolisMatrix>)->Name("BM_CoriolisMatrix");
BENCHMARK(afterKinematics<comWithJacobian>)->Name("BM_ComWithJacobianAndJdotV");
BENCHMARK(afterKinematics<computeCentroidalMomentum>)->Name("BM_CentroidalMomentum");
BENCHMARK(BM_ModelUpdate);
BENCHMARK(BM_ModelUpdateLatency);

}  // namespace

BENCHMARK_MAIN();
