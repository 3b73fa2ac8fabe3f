#pragma once
// Shared helpers of the model tests: the robots under test, seeded random states (the finite
// differences are tests/support/finite_diff.hpp).

#include <functional>
#include <string>

#include "finite_diff.hpp"
#include "seeded_rng.hpp"
#include <Eigen/Core>

#include "mcid/model/configuration.hpp"
#include "mcid/model/model.hpp"

namespace mcid::test {

inline std::string talosUrdf() {
  return std::string(MCID_SOURCE_ROOT) + "/data/robots/talos/talos_wbc.urdf";
}
inline std::string jvrc1Urdf() {
  return std::string(MCID_SOURCE_ROOT) + "/data/robots/jvrc1/urdf/jvrc1_wbc.urdf";
}
inline std::string testUrdf(const std::string& name) {
  return std::string(MCID_TEST_DATA_DIR) + "/" + name;
}

/// The robots every oracle test runs on: TALOS, JVRC-1 and the synthetic URDFs of tests/data.
inline const char* const kRobotFiles[] = {"talos", "jvrc1", "mixed_chain.urdf",
                                          "branching_tree.urdf"};
inline std::string robotPath(const std::string& which) {
  if (which == "talos") return talosUrdf();
  if (which == "jvrc1") return jvrc1Urdf();
  return testUrdf(which);
}

struct State {
  Eigen::VectorXd q, v;
};

/// A random configuration within limits and a velocity with entries uniform in [−1, 1].
inline State randomState(const Model& model, SeededRng& rng) {
  State s;
  s.q = randomConfiguration(model, rng.engine());
  s.v = rng.uniformVector(model.nv());
  return s;
}

/// Largest error seen over a test's states, printed at the end so reports can quote it.
class MaxError {
 public:
  explicit MaxError(std::string label) : label_(std::move(label)) {}
  ~MaxError();
  template <class A, class B>
  double relative(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
    const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
    const double e = (a - b).cwiseAbs().maxCoeff() / scale;
    if (e > max_) max_ = e;
    return e;
  }
  double max() const { return max_; }

 private:
  std::string label_;
  double max_ = 0.0;
};

}  // namespace mcid::test
