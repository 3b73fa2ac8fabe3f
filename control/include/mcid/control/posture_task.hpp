#pragma once
// Joint posture task (eq. 16 with eq. 19): q̈_θ,ob = Kp (q_d − q) + Kd (q̇_d − q̇) + q̈_d over the
// joint columns of α̇; the target is the context's references.joint_* . Kp and Kd are diagonal:
// Table 2's gains, or per joint where `joint_gains` names it.

#include <Eigen/Core>

#include "mcid/control/task.hpp"

namespace mcid {

class PostureTask final : public Task {
 public:
  PostureTask(const Model& model, const PostureTaskParams& params);

 protected:
  /// b from the estimated joint positions and velocities (A = [0 I] is constant).
  double compute(const TaskContext& context) override;

 private:
  int offset_;               ///< first joint column of α̇ (6 with a floating base)
  Eigen::VectorXd kp_, kd_;  ///< diagonals of Kp and Kd, per joint
};

}  // namespace mcid
