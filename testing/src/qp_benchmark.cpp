#include "mcid/testing/qp_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Cholesky>

#include "mcid/optimization/active_set_solver.hpp"
#include "mcid/optimization/ipopt_solver.hpp"

namespace mcid {

namespace {
using Clock = std::chrono::steady_clock;
}

std::vector<double> timeSolves(
    QpSolver& solver, ControllerQpSequence& seq, WarmStart warm, int ticks, int* failures) {
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(ticks));
  int failed = 0;
  for (int k = 0; k < ticks; ++k) {
    seq.advance();
    const auto t0 = Clock::now();
    const QpResult& r = solver.solve(seq.qp(), warm);
    const auto t1 = Clock::now();
    if (!r.solved()) ++failed;
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  if (failures) *failures = failed;
  return us;
}

std::vector<double> timeDenseFloor(ControllerQpSequence& seq, int ticks) {
  Eigen::MatrixXd L = seq.qp().H;
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(ticks));
  for (int k = 0; k < ticks; ++k) {
    seq.advance();
    const auto t0 = Clock::now();
    L = seq.qp().H;
    Eigen::internal::llt_inplace<double, Eigen::Lower>::blocked(L);
    const auto t1 = Clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  return us;
}

double percentile(std::vector<double>& samples, double p) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  const double pos = p * static_cast<double>(samples.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, samples.size() - 1);
  return samples[lo] + (pos - static_cast<double>(lo)) * (samples[hi] - samples[lo]);
}

std::vector<QpBenchRow> runQpBenchmark(const QpBenchOptions& options) {
  std::vector<QpBenchRow> rows;
  for (ControllerQpTasks tasks : {ControllerQpTasks::kTable2, ControllerQpTasks::kRandomSparse})
    for (int contacts : {2, 4}) {
      auto add = [&](const char* solver, const char* mode, std::vector<double> us, int failures) {
        QpBenchRow row;
        row.n = ControllerQpSequence::kNv + ControllerQpSequence::kGeneratorsPerContact * contacts;
        row.tasks = tasks == ControllerQpTasks::kTable2 ? "table2" : "random-sparse";
        row.solver = solver;
        row.mode = mode;
        row.ticks = static_cast<int>(us.size());
        row.failures = failures;
        row.median_us = percentile(us, 0.5);
        row.p99_us = percentile(us, 0.99);
        rows.push_back(row);
      };
      ControllerQpOptions seq_options{contacts, false, 0.01, options.seed};
      seq_options.tasks = tasks;
      {
        ControllerQpSequence seq(seq_options);
        timeDenseFloor(seq, 20);
        add("dense-floor", "cold", timeDenseFloor(seq, options.ticks), 0);
      }
      for (WarmStart warm : {WarmStart::kNone, WarmStart::kFromPrevious}) {
        const char* mode = warm == WarmStart::kNone ? "cold" : "warm";
        {
          ControllerQpSequence seq(seq_options);
          ActiveSetSolver solver;
          solver.setup(seq.structure(), QpSettings{});
          timeSolves(solver, seq, warm, 20);
          int failures = 0;
          auto us = timeSolves(solver, seq, warm, options.ticks, &failures);
          add("active-set", mode, std::move(us), failures);
        }
        {
          ControllerQpSequence seq(seq_options);
          IpoptSolver solver;
          solver.setup(seq.structure(), QpSettings{});
          timeSolves(solver, seq, warm, 2);
          int failures = 0;
          auto us = timeSolves(solver, seq, warm, std::min(options.ipopt_ticks, options.ticks),
                               &failures);
          add("ipopt", mode, std::move(us), failures);
        }
      }
    }
  return rows;
}

}  // namespace mcid
