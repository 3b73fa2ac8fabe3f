#pragma once
// Deterministic random numbers for tests: every test seeds its own generator; the numbers are the
// same with every standard library (mcid/core/random.hpp).

#include <random>

#include <Eigen/Core>

#include "mcid/core/random.hpp"

namespace mcid::test {

class SeededRng {
 public:
  explicit SeededRng(unsigned seed) : engine_(seed) {}
  double uniform(double lo = -1.0, double hi = 1.0) { return uniformReal(engine_, lo, hi); }
  double normal(double mean = 0.0, double stddev = 1.0) {
    return mcid::normal(engine_, mean, stddev);
  }
  Eigen::VectorXd uniformVector(Eigen::Index n, double lo = -1.0, double hi = 1.0) {
    Eigen::VectorXd v(n);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = uniform(lo, hi);
    return v;
  }
  Eigen::MatrixXd uniformMatrix(Eigen::Index r, Eigen::Index c, double lo = -1.0, double hi = 1.0) {
    Eigen::MatrixXd m(r, c);
    for (Eigen::Index j = 0; j < c; ++j)
      for (Eigen::Index i = 0; i < r; ++i) m(i, j) = uniform(lo, hi);
    return m;
  }
  std::mt19937& engine() { return engine_; }

 private:
  std::mt19937 engine_;
};

}  // namespace mcid::test
