// QP solvers on the controller's shape (n = 68: two feet; n = 100: feet and hands), Table 2's
// weight spread, γ = 1e-6, data drifting ≈ 1 % per tick. One benchmark iteration = one tick:
// the drift is untimed, the solve is timed (manual time); median and p99 per solve are reported
// as counters next to Google Benchmark's mean.
#include <chrono>
#include <ctime>
#include <vector>

#include <Eigen/Cholesky>
#include <benchmark/benchmark.h>
#include <cs.h>

#include "mcid/optimization/active_set_solver.hpp"
#include "mcid/optimization/ipopt_solver.hpp"
#include "mcid/testing/controller_qp_sequence.hpp"
#include "mcid/testing/qp_benchmark.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// This thread's CPU time: unlike wall time it excludes being descheduled, which dominates the
// tail on a shared machine. Both are reported.
double threadCpuUs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

void report(benchmark::State& state, std::vector<double>& us, std::vector<double>& cpu_us) {
  state.counters["median_us"] = mcid::percentile(us, 0.5);
  state.counters["p99_us"] = mcid::percentile(us, 0.99);
  if (!cpu_us.empty()) {
    state.counters["cpu_median_us"] = mcid::percentile(cpu_us, 0.5);
    state.counters["cpu_p99_us"] = mcid::percentile(cpu_us, 0.99);
  }
}

template <class Solver>
void solveSequence(benchmark::State& state, mcid::WarmStart warm) {
  mcid::ControllerQpSequence seq({static_cast<int>(state.range(0)), false, 0.01, 1});
  Solver solver;
  solver.setup(seq.structure(), mcid::QpSettings{});
  for (int k = 0; k < 5; ++k) {
    seq.advance();
    solver.solve(seq.qp(), warm);
  }
  std::vector<double> us, cpu_us;
  int failures = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    seq.advance();
    const double c0 = threadCpuUs();
    const auto t0 = Clock::now();
    const mcid::QpResult& r = solver.solve(seq.qp(), warm);
    const auto t1 = Clock::now();
    cpu_us.push_back(threadCpuUs() - c0);
    benchmark::DoNotOptimize(r.x.data());
    if (!r.solved()) ++failures;
    iterations += r.iterations;
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    us.push_back(dt * 1e6);
  }
  report(state, us, cpu_us);
  state.counters["failures"] = failures;
  state.counters["iters"] = iterations / static_cast<double>(state.iterations());
  state.counters["n"] = static_cast<double>(seq.qp().numVariables());
}

void BM_ActiveSetWarm(benchmark::State& s) {
  solveSequence<mcid::ActiveSetSolver>(s, mcid::WarmStart::kFromPrevious);
}
void BM_ActiveSetCold(benchmark::State& s) {
  solveSequence<mcid::ActiveSetSolver>(s, mcid::WarmStart::kNone);
}
void BM_IpoptWarm(benchmark::State& s) {
  solveSequence<mcid::IpoptSolver>(s, mcid::WarmStart::kFromPrevious);
}
void BM_IpoptCold(benchmark::State& s) {
  solveSequence<mcid::IpoptSolver>(s, mcid::WarmStart::kNone);
}

/// The dense floor: one LLT of H.
void BM_DenseFloorLlt(benchmark::State& state) {
  mcid::ControllerQpSequence seq({static_cast<int>(state.range(0)), false, 0.01, 1});
  Eigen::MatrixXd L = seq.qp().H;
  std::vector<double> us, cpu_us;
  for (auto _ : state) {
    seq.advance();
    const double c0 = threadCpuUs();
    const auto t0 = Clock::now();
    L = seq.qp().H;
    Eigen::internal::llt_inplace<double, Eigen::Lower>::blocked(L);
    benchmark::DoNotOptimize(L.data());
    const auto t1 = Clock::now();
    cpu_us.push_back(threadCpuUs() - c0);
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    us.push_back(dt * 1e6);
  }
  report(state, us, cpu_us);
}

/// The active-set floor: re-solving at the known optimal active set (a second warm solve of the
/// same tick: one factorisation, one equality-constrained solve, one optimality check).
void BM_ActiveSetKnownActiveSet(benchmark::State& state) {
  mcid::ControllerQpSequence seq({static_cast<int>(state.range(0)), false, 0.01, 1});
  mcid::ActiveSetSolver solver;
  solver.setup(seq.structure(), mcid::QpSettings{});
  std::vector<double> us, cpu_us;
  for (auto _ : state) {
    seq.advance();
    solver.solve(seq.qp(), mcid::WarmStart::kFromPrevious);
    const double c0 = threadCpuUs();
    const auto t0 = Clock::now();
    const mcid::QpResult& r = solver.solve(seq.qp(), mcid::WarmStart::kFromPrevious);
    const auto t1 = Clock::now();
    cpu_us.push_back(threadCpuUs() - c0);
    benchmark::DoNotOptimize(r.x.data());
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    us.push_back(dt * 1e6);
  }
  report(state, us, cpu_us);
}

/// Forming H = Σ AᵀW²A + γI, g and the rows from the task blocks (QpProblem::form).
void BM_FormQp(benchmark::State& state) {
  mcid::ControllerQpSequence seq({static_cast<int>(state.range(0)), false, 0.01, 1});
  mcid::QpProblem problem = seq.problem();
  mcid::DenseQp qp = problem.makeDenseQp();
  for (auto _ : state) {
    problem.form(qp);
    benchmark::DoNotOptimize(qp.H.data());
  }
}

/// The same H and g through CSparse (the design not taken, measured for the README): the stacked
/// W A in compressed-column form with its pattern fixed, values rewritten in place, then
/// (WA)ᵀ and (WA)ᵀ(WA) by cs_transpose / cs_multiply (which allocate their results each call)
/// and g by cs_gaxpy, scattered into the dense H the active-set solver factorises.
void BM_FormQpCSparse(benchmark::State& state) {
  mcid::ControllerQpSequence seq({static_cast<int>(state.range(0)), false, 0.01, 1});
  mcid::QpProblem problem = seq.problem();
  mcid::DenseQp qp = problem.makeDenseQp();
  const mcid::QpPattern& pattern = problem.pattern();
  const int m = static_cast<int>(pattern.numTaskRows());
  const int n = static_cast<int>(pattern.numVariables());
  cs_di* T = cs_di_spalloc(m, n, 1, 1, 1);
  for (const auto& b : pattern.tasks())
    for (Eigen::Index r = 0; r < b.rows; ++r)
      for (Eigen::Index c : b.columns)
        cs_di_entry(T, static_cast<int>(b.first_row + r), static_cast<int>(c), 0.0);
  cs_di* WA = cs_di_compress(T);
  cs_di_spfree(T);
  // Slot of (row, column) in WA->x: columns are compressed in order, rows ascending within.
  std::vector<int> next(WA->p, WA->p + n);
  std::vector<std::vector<int>> slots(pattern.tasks().size());
  for (std::size_t t = 0; t < pattern.tasks().size(); ++t) {
    const auto& b = pattern.tasks()[t];
    slots[t].resize(static_cast<std::size_t>(b.rows * static_cast<Eigen::Index>(b.columns.size())));
  }
  for (Eigen::Index row = 0; row < m; ++row)
    for (std::size_t t = 0; t < pattern.tasks().size(); ++t) {
      const auto& b = pattern.tasks()[t];
      if (row < b.first_row || row >= b.first_row + b.rows) continue;
      for (std::size_t c = 0; c < b.columns.size(); ++c)
        slots[t][static_cast<std::size_t>(row - b.first_row) * b.columns.size() + c] =
            next[static_cast<std::size_t>(b.columns[c])]++;
    }
  Eigen::VectorXd Wb(m);
  for (auto _ : state) {
    for (std::size_t t = 0; t < pattern.tasks().size(); ++t) {
      const auto& b = pattern.tasks()[t];
      const auto A = problem.taskMatrix(static_cast<Eigen::Index>(t));
      const auto w = problem.taskWeights(static_cast<Eigen::Index>(t));
      const auto y = problem.taskTarget(static_cast<Eigen::Index>(t));
      for (Eigen::Index r = 0; r < b.rows; ++r) {
        const double sw = std::sqrt(w[r]);
        Wb[b.first_row + r] = sw * y[r];
        for (std::size_t c = 0; c < b.columns.size(); ++c)
          WA->x[slots[t][static_cast<std::size_t>(r) * b.columns.size() + c]] =
              sw * A(r, static_cast<Eigen::Index>(c));
      }
    }
    cs_di* WAt = cs_di_transpose(WA, 1);
    cs_di* H = cs_di_multiply(WAt, WA);
    qp.H.setZero();
    for (int j = 0; j < H->n; ++j)
      for (int k = H->p[j]; k < H->p[j + 1]; ++k) qp.H(H->i[k], j) = H->x[k];
    qp.H.diagonal().array() += problem.regularization();
    qp.g.setZero();
    cs_di_gaxpy(WAt, Wb.data(), qp.g.data());
    qp.g = -qp.g;
    cs_di_spfree(H);
    cs_di_spfree(WAt);
    benchmark::DoNotOptimize(qp.H.data());
  }
  cs_di_spfree(WA);
}

}  // namespace

// Arguments: contacts (2 → n = 68, 4 → n = 100).
BENCHMARK(BM_DenseFloorLlt)
    ->Arg(2)
    ->Arg(4)
    ->Iterations(2000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActiveSetKnownActiveSet)
    ->Arg(2)
    ->Arg(4)
    ->Iterations(2000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActiveSetWarm)
    ->Arg(2)
    ->Arg(4)
    ->Iterations(2000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ActiveSetCold)
    ->Arg(2)
    ->Arg(4)
    ->Iterations(2000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IpoptWarm)
    ->Arg(2)
    ->Arg(4)
    ->Iterations(40)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IpoptCold)
    ->Arg(2)
    ->Arg(4)
    ->Iterations(40)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FormQp)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FormQpCSparse)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
