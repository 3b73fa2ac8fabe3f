#pragma once
// Joint posture task (eq. 16 with eq. 19): q̈_θ,ob = Kp (q_d − q) + Kd (q̇_d − q̇) + q̈_d over the
// joint columns of α̇.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/task.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

struct PostureTaskParams {
  PdGains gains{800.0, 200.0};  ///< Table 2
  double weight = 10.0;
  /// Per-joint mask entries (default 1): a joint name, or a prefix ending in '*' ("leg_*").
  std::vector<std::pair<std::string, double>> joint_masks;
};

class PostureTask : public Task {
 public:
  PostureTask(const Model& model, const PostureTaskParams& params);

  /// Desired joint positions, velocities and accelerations (model joint order).
  void setTarget(const Eigen::Ref<const Eigen::VectorXd>& q_d,
                 const Eigen::Ref<const Eigen::VectorXd>& qd_d,
                 const Eigen::Ref<const Eigen::VectorXd>& qdd_d);
  /// Writes b from the current joint positions and velocities (A is constant).
  void update(const Eigen::Ref<const Eigen::VectorXd>& q_joints,
              const Eigen::Ref<const Eigen::VectorXd>& qd_joints);

  const Eigen::VectorXd& target() const { return q_d_; }

 private:
  PostureTaskParams params_;
  int offset_;  ///< first joint column of α̇ (6 with a floating base)
  Eigen::VectorXd q_d_, qd_d_, qdd_d_;
};

}  // namespace mcid
