#pragma once
// An analytic plant beside the Bullet one: the model's own rigid-body dynamics with chosen
// surfaces welded to the world (bilateral contacts, no friction model, no compliance),
// integrated semi-implicitly. It turns torques into the readings a controller sees (encoders,
// F/T wrenches of the contact forces, an IMU). It isolates the controller from the simulator:
// the controller's tests and its tick benchmark run on it.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/robot_measurements.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"
#include "mcid/model/robot_config.hpp"

namespace mcid {

class RigidContactPlant {
 public:
  /// `welded`: robot-config surfaces fixed to the world where they are at q0.
  RigidContactPlant(const Model& model,
                    const RobotConfig& robot,
                    const Eigen::VectorXd& q0,
                    const std::vector<std::string>& welded);
  ~RigidContactPlant();

  /// Applies joint torques (and a world-frame force on the base origin) for dt.
  void step(const Eigen::Ref<const Eigen::VectorXd>& joint_torques,
            double dt,
            const Eigen::Vector3d& base_force = Eigen::Vector3d::Zero());
  /// The sensor readings at the current state; `m` sized for the robot's joints and sensors.
  void measure(RobotMeasurements& m);

  const Eigen::VectorXd& configuration() const { return q_; }
  const Eigen::VectorXd& velocity() const { return v_; }
  Eigen::Vector3d centerOfMass() const;
  double time() const { return time_; }

 private:
  const Model& model_;
  const RobotConfig& robot_;
  Eigen::VectorXd q_, v_, acceleration_, forces_, rhs_;
  Eigen::MatrixXd kkt_;
  std::unique_ptr<Data> data_;
  std::vector<int> welded_surfaces_;
  std::vector<FrameIndex> sensor_frames_;
  double time_ = 0.0;
};

}  // namespace mcid
