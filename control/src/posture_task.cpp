#include "mcid/control/posture_task.hpp"

#include "mcid/core/errors.hpp"
#include "mcid/model/model.hpp"

namespace mcid {

namespace {
/// Calls set(j) for every joint that `pattern` names: a joint name, or a prefix ending in '*'.
template <typename Set>
void forEachNamedJoint(const Model& model, const std::string& pattern, Set set) {
  if (!pattern.empty() && pattern.back() == '*') {
    const std::string prefix = pattern.substr(0, pattern.size() - 1);
    bool matched = false;
    for (int j = 0; j < model.jointCount(); ++j) {
      if (model.jointNames()[j].rfind(prefix, 0) != 0) continue;
      set(j);
      matched = true;
    }
    MCID_THROW_UNLESS(matched, ModelError, "posture task: no joint matches '", pattern, "'");
  } else {
    set(model.jointIndex(pattern));
  }
}

Eigen::VectorXd postureMask(const Model& model, const PostureTaskParams& params) {
  Eigen::VectorXd mask = Eigen::VectorXd::Ones(model.jointCount());
  for (const auto& [pattern, value] : params.joint_masks) {
    MCID_THROW_UNLESS(value >= 0.0, InputError, "posture task: mask of '", pattern,
                      "' must be >= 0, got ", value);
    forEachNamedJoint(model, pattern, [&](int j) { mask[j] = value; });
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
      offset_(model.nv() - model.jointCount()),
      kp_(Eigen::VectorXd::Constant(model.jointCount(), params.gains.kp)),
      kd_(Eigen::VectorXd::Constant(model.jointCount(), params.gains.kd)) {
  A().block(0, offset_, rows(), rows()).setIdentity();
  for (const auto& [pattern, gains] : params.joint_gains) {
    MCID_THROW_UNLESS(gains.kp >= 0.0 && gains.kd >= 0.0, InputError, "posture task: gains of '",
                      pattern, "' must be >= 0, got kp ", gains.kp, ", kd ", gains.kd);
    forEachNamedJoint(model, pattern, [&](int j) {
      kp_[j] = gains.kp;
      kd_[j] = gains.kd;
    });
  }
}

double PostureTask::compute(const TaskContext& c) {
  const int nj = rows();
  const TaskReferences& r = c.references;
  b() = kp_.cwiseProduct(r.joint_position - c.q.tail(nj)) +
        kd_.cwiseProduct(r.joint_velocity - c.v.tail(nj)) + r.joint_acceleration;  // eq. 16
  return 1.0;
}

}  // namespace mcid
