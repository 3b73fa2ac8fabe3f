#pragma once
// Per-solve timings along a drifting controller-shaped QP sequence (ControllerQpSequence):
// the measurement behind `mcid qp bench` and benchmarks/bench_qp.cpp.

#include <string>
#include <vector>

#include "mcid/optimization/qp_solver.hpp"
#include "mcid/testing/controller_qp_sequence.hpp"

namespace mcid {

struct QpBenchRow {
  Eigen::Index n = 0;
  std::string tasks;   ///< "table2" or "random-sparse" (ControllerQpTasks)
  std::string solver;  ///< "active-set", "ipopt" or "dense-floor"
  std::string mode;    ///< "cold" or "warm"
  double median_us = 0.0;
  double p99_us = 0.0;
  int ticks = 0;
  int failures = 0;  ///< solves whose status was not `solved`
};

struct QpBenchOptions {
  int ticks = 400;       ///< timed ticks per in-house row (after 20 warm-up ticks)
  int ipopt_ticks = 25;  ///< timed ticks per Ipopt row (at most `ticks`)
  unsigned seed = 1;
};

/// Times `solver` (already set up for `seq`) on `ticks` consecutive ticks; returns µs per solve.
std::vector<double> timeSolves(QpSolver& solver,
                               ControllerQpSequence& seq,
                               WarmStart warm,
                               int ticks,
                               int* failures = nullptr);
/// Times one dense LLT of H per tick (the floor of any method that factorises H).
std::vector<double> timeDenseFloor(ControllerQpSequence& seq, int ticks);

/// Median and 99th percentile of `samples` (sorted in place).
double percentile(std::vector<double>& samples, double p);

/// Both task sets (table2, random-sparse), n = 68 and n = 100; active-set and Ipopt cold and
/// warm; the dense floor.
std::vector<QpBenchRow> runQpBenchmark(const QpBenchOptions& options = {});

}  // namespace mcid
