#include "mcid/control/task.hpp"

#include <algorithm>

#include "mcid/core/errors.hpp"

namespace mcid {

Task::Task(std::string name,
           TaskSpace space,
           int rows,
           int cols,
           double weight,
           const Eigen::VectorXd& mask)
    : name_(std::move(name)), space_(space), weight_(weight), mask_(mask) {
  MCID_CHECK_SIZE("task '" + name_ + "': mask", mask.size(), rows);
  MCID_THROW_UNLESS(weight >= 0.0, InputError, "task '", name_, "': weight must be >= 0, got ",
                    weight);
  MCID_THROW_UNLESS((mask.array() >= 0.0).all(), InputError, "task '", name_,
                    "': mask entries must be >= 0");
  block_.A = Eigen::MatrixXd::Zero(rows, cols);
  block_.b = Eigen::VectorXd::Zero(rows);
  block_.weights = Eigen::VectorXd::Zero(rows);
}

const TaskBlock& Task::update(const TaskContext& context) {
  activity_ = std::clamp(compute(context), 0.0, 1.0);
  block_.weights = (activity_ * weight_) * mask_;
  return block_;
}

}  // namespace mcid
