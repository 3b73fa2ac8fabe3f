#pragma once
// The plan-clock tests' shared set-up: TALOS, the 11-step walk plan and its CoM trajectory, built
// once per test suite (the optimiser takes a while), and the two soles as a contact set.
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/plan_loader.hpp"
#include "mcid/control/contact_set.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/com_trajectory_optimizer.hpp"

namespace mcid::test {

class WalkPlanTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new Model(buildModelFromUrdf(config::defaultUrdfPath()));
    plan_ = new ContactPlan(
        config::loadContactPlan(config::dataRoot() + "/config/plans/bipedal_walk.yaml"));
    centroidal_ = new CentroidalReference(optimizeComTrajectory(*plan_));
  }
  static void TearDownTestSuite() {
    delete centroidal_;
    delete plan_;
    delete model_;
    centroidal_ = nullptr;
    plan_ = nullptr;
    model_ = nullptr;
  }
  ContactSet contacts() const {
    const std::vector<Eigen::Vector2d> sole{{0.1, 0.05}, {-0.1, 0.05}, {-0.1, -0.05}, {0.1, -0.05}};
    return ContactSet(*model_,
                      {{"left_sole", model_->frameIndex("left_sole_link"), sole, 0.7, 0, 0},
                       {"right_sole", model_->frameIndex("right_sole_link"), sole, 0.7, 1, 0}});
  }
  static inline Model* model_ = nullptr;
  static inline ContactPlan* plan_ = nullptr;
  static inline CentroidalReference* centroidal_ = nullptr;
};

}  // namespace mcid::test
