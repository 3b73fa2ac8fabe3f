#pragma once
// TALOS on both soles at a seeded configuration and velocity, both contacts fully active, with a
// task pulling α̇ to a seeded target: the setting of the QP-formulation tests
// (test_qp_formulation.cpp, test_contact_priority.cpp).
#include <memory>
#include <string>
#include <vector>

#include "seeded_rng.hpp"
#include <gtest/gtest.h>

#include "mcid/control/contact_set.hpp"
#include "mcid/control/task.hpp"
#include "mcid/model/all_terms.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {

/// α̇ ≈ target on every coordinate, at `weight` (a stand-in for the controller's tasks).
class AccelerationTarget final : public Task {
 public:
  AccelerationTarget(int nv, Eigen::VectorXd target, double weight)
      : Task("acceleration_target",
             TaskSpace::kAcceleration,
             nv,
             nv,
             weight,
             Eigen::VectorXd::Ones(nv)),
        target_(std::move(target)) {}

 protected:
  double compute(const TaskContext&) override {
    A().setIdentity();
    b() = target_;
    return 1.0;
  }

 private:
  Eigen::VectorXd target_;
};

inline std::vector<Eigen::Vector2d> solePolygon() {
  return {{0.10, 0.05}, {-0.10, 0.05}, {-0.10, -0.05}, {0.10, -0.05}};
}

class TwoSolesFixture : public ::testing::Test {
 protected:
  /// The configuration, velocity and target drawn from `seed`; the target task at `weight`.
  /// `sensed`: each sole measured by an F/T sensor in its own frame (wrenches 0 and 1), which
  /// then reports it loaded (300 N along its normal) until a test says otherwise.
  TwoSolesFixture(unsigned seed, double target_weight, bool sensed = false)
      : model_(buildModelFromUrdf(std::string(MCID_SOURCE_ROOT) +
                                  "/data/robots/talos/talos_wbc.urdf")),
        contacts_(model_,
                  {{"left_sole", model_.frameIndex("left_sole_link"), solePolygon(), 0.7,
                    sensed ? 0 : -1, model_.frameIndex("left_sole_link")},
                   {"right_sole", model_.frameIndex("right_sole_link"), solePolygon(), 0.7,
                    sensed ? 1 : -1, model_.frameIndex("right_sole_link")}}),
        nj_(model_.jointCount()) {
    contacts_.setFrameSlots(0);
    data_ = std::make_unique<Data>(model_, contacts_.trackedFrames());
    references_ = TaskReferences(nj_, static_cast<int>(contacts_.trackedFrames().size()));
    SeededRng rng(seed);
    q_ = randomConfiguration(model_, rng.engine(), 0.2);
    v_ = rng.uniformVector(model_.nv(), -0.5, 0.5);
    computeAllTerms(model_, *data_, q_, v_);
    for (int c = 0; c < contacts_.size(); ++c) {
      contacts_.state(c).enabled = true;
      contacts_.state(c).activation = 1.0;
      contacts_.state(c).force_sensor_in_contact = sensed;
      contacts_.state(c).measured_normal_force = sensed ? 300.0 : 0.0;
    }
    contacts_.updateKinematics(model_, *data_);
    task_ = std::make_unique<AccelerationTarget>(
        model_.nv(), rng.uniformVector(model_.nv(), -2.0, 2.0), target_weight);
    task_->update(context());
  }

  TaskContext context() const { return {model_, *data_, q_, v_, contacts_, references_, 1e-3}; }

  Model model_;
  ContactSet contacts_;
  int nj_;
  std::unique_ptr<Data> data_;
  TaskReferences references_;
  Eigen::VectorXd q_, v_;
  std::unique_ptr<AccelerationTarget> task_;
};

}  // namespace mcid::test
