#include "mcid/control/angular_momentum_task.hpp"

namespace mcid {

AngularMomentumTask::AngularMomentumTask(const Model& model,
                                         const AngularMomentumTaskParams& params)
    : Task("angular_momentum", TaskSpace::kAcceleration, 3, model.nv(), params.weight, params.mask),
      params_(params) {}

void AngularMomentumTask::update(const Data& data) {
  A_ = data.A_c.bottomRows<3>();  // A_c,ω (eq. 47)
  b_ = -params_.gain * data.centroidal_momentum.tail<3>() - data.Adot_c_v.tail<3>();  // eq. 49
}

}  // namespace mcid
