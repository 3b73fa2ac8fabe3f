#include "mcid/control/posture_task.hpp"

#include "mcid/core/errors.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

namespace {
Eigen::VectorXd postureMask(const Model& model, const PostureTaskParams& params) {
  Eigen::VectorXd mask = Eigen::VectorXd::Ones(model.jointCount());
  for (const auto& [pattern, value] : params.joint_masks) {
    MCID_THROW_UNLESS(value >= 0.0, InputError, "posture task: mask of '", pattern,
                      "' must be >= 0, got ", value);
    if (!pattern.empty() && pattern.back() == '*') {
      const std::string prefix = pattern.substr(0, pattern.size() - 1);
      bool matched = false;
      for (int j = 0; j < model.jointCount(); ++j) {
        if (model.jointNames()[j].rfind(prefix, 0) != 0) continue;
        mask[j] = value;
        matched = true;
      }
      MCID_THROW_UNLESS(matched, ModelError, "posture task: no joint matches '", pattern, "'");
    } else {
      mask[model.jointIndex(pattern)] = value;
    }
  }
  return mask;
}
}  // namespace

PostureTask::PostureTask(const Model& model, const PostureTaskParams& params)
    : Task("posture",
           TaskSpace::kAcceleration,
           model.jointCount(),
           model.nv(),
           params.weight,
           postureMask(model, params)),
      params_(params),
      offset_(model.nv() - model.jointCount()) {
  A().block(0, offset_, rows(), rows()).setIdentity();
}

double PostureTask::compute(const TaskContext& c) {
  const int nj = rows();
  const TaskReferences& r = c.references;
  b() = params_.gains.kp * (r.joint_position - c.q.tail(nj)) +
        params_.gains.kd * (r.joint_velocity - c.v.tail(nj)) + r.joint_acceleration;  // eq. 16
  return 1.0;
}

}  // namespace mcid
