#pragma once
// ZMP-based CoM task (section 4.1.2, eq. 38). The text of eq. 37 is lost in our copy of the
// paper; we use the LIP relation of eq. 12 with the reference ZMP of eq. 34,
//   p̈_G,xy,ob = ω² (p_G,xy − p_zmp,xy^ref),
// and a PD on the desired CoM height, p̈_G,z,ob = Kp (z_d − z) + Kd (ż_d − ż) + z̈_d.
// A = J_G, b = p̈_G,ob − J̇_G α. Table 2's mask 110 leaves the height to the base pose task.

#include <Eigen/Core>

#include "mcid/control/task.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

struct ZmpComTaskParams {
  double weight = 1e10;                 ///< Table 2
  Eigen::Vector3d mask{1.0, 1.0, 0.0};  ///< Table 2: 110
  PdGains height_gains{100.0, 20.0};    ///< PD on the CoM height
};

class ZmpComTask : public Task {
 public:
  ZmpComTask(const Model& model, const ZmpComTaskParams& params);

  /// ω of eq. 31 per axis, the reference ZMP (eq. 34, horizontal) and the desired CoM height
  /// motion.
  void setReference(const Eigen::Vector2d& omega,
                    const Eigen::Vector2d& zmp_reference,
                    double height,
                    double height_velocity,
                    double height_acceleration);
  /// A = J_G, b from the estimated CoM in data.
  void update(const Data& data);

  const Eigen::Vector3d& accelerationObjective() const { return acc_; }

 private:
  ZmpComTaskParams params_;
  Eigen::Vector2d omega_ = Eigen::Vector2d::Constant(3.0);
  Eigen::Vector2d zmp_ref_ = Eigen::Vector2d::Zero();
  double z_d_ = 0.0, zd_d_ = 0.0, zdd_d_ = 0.0;
  Eigen::Vector3d acc_ = Eigen::Vector3d::Zero();
};

}  // namespace mcid
