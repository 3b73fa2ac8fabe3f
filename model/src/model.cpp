#include "mcid/model/model.hpp"

#include <algorithm>
#include <cmath>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {

int lookup(const std::unordered_map<std::string, int>& map,
           const std::string& name,
           const char* what,
           const std::string& model_name,
           const std::string& context = "") {
  if (auto it = map.find(name); it != map.end()) return it->second;
  std::vector<std::string> known;
  known.reserve(map.size());
  for (const auto& [k, v] : map) known.push_back(k);
  std::sort(known.begin(), known.end());
  const std::string hint = closestName(name, known);
  throw ModelError(detail::concat(context.empty() ? "" : context + ": ", "unknown ", what, " '",
                                  name, "' in model '", model_name, "'",
                                  hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
}

void insertUnique(std::unordered_map<std::string, int>& map,
                  const std::string& name,
                  int index,
                  const char* what,
                  const std::string& model_name) {
  MCID_THROW_UNLESS(!name.empty(), ModelError, "model '", model_name, "': ", what, " ", index,
                    " has an empty name");
  MCID_THROW_UNLESS(map.emplace(name, index).second, ModelError, "model '", model_name, "': ", what,
                    " name '", name, "' is used twice");
}

bool finite(const SpatialInertia& I) {
  return std::isfinite(I.mass) && I.com.allFinite() && I.inertia.allFinite();
}

}  // namespace

Model::Model(std::string name,
             std::vector<Body> bodies,
             std::vector<Frame> frames,
             const Eigen::Vector3d& gravity)
    : name_(std::move(name)),
      bodies_(std::move(bodies)),
      frames_(std::move(frames)),
      gravity_(gravity) {
  MCID_THROW_UNLESS(!bodies_.empty(), ModelError, "model '", name_, "': no bodies");
  MCID_THROW_UNLESS(gravity_.allFinite(), ModelError, "model '", name_,
                    "': gravity must be finite");
  const int n = bodyCount();
  children_.assign(n, {});
  for (BodyIndex i = 0; i < n; ++i) {
    Body& b = bodies_[i];
    Joint& j = b.joint;
    if (i == 0) {
      MCID_THROW_UNLESS(b.parent == -1, ModelError, "model '", name_, "': root body '", b.name,
                        "' must have parent -1");
      MCID_THROW_UNLESS(j.type == JointType::kFree || j.type == JointType::kFixed, ModelError,
                        "model '", name_, "': root body '", b.name,
                        "' needs a free or fixed joint, got ", toString(j.type));
    } else {
      MCID_THROW_UNLESS(b.parent >= 0 && b.parent < i, ModelError, "model '", name_, "': body '",
                        b.name, "' (", i, ") has parent ", b.parent,
                        ", expected a body listed before it");
      MCID_THROW_UNLESS(j.type == JointType::kRevolute || j.type == JointType::kPrismatic,
                        ModelError, "model '", name_, "': joint '", j.name,
                        "' must be revolute or prismatic, got ", toString(j.type));
      const double axis_norm = j.axis.norm();
      MCID_THROW_UNLESS(std::isfinite(axis_norm) && axis_norm > 1e-9, ModelError, "model '", name_,
                        "': joint '", j.name, "' has a zero or non-finite axis");
      j.axis /= axis_norm;
      MCID_THROW_UNLESS(!(j.lower > j.upper), ModelError, "model '", name_, "': joint '", j.name,
                        "': lower limit ", j.lower, " > upper limit ", j.upper);
      MCID_THROW_UNLESS(std::isfinite(j.armature) && j.armature >= 0.0, ModelError, "model '",
                        name_, "': joint '", j.name, "': armature must be finite and >= 0, got ",
                        j.armature);
      children_[b.parent].push_back(i);
    }
    MCID_THROW_UNLESS(j.placement.rotation.allFinite() && j.placement.translation.allFinite(),
                      ModelError, "model '", name_, "': joint '", j.name,
                      "' has a non-finite placement");
    MCID_THROW_UNLESS(finite(b.inertia) && b.inertia.mass > 0.0, ModelError, "model '", name_,
                      "': body '", b.name, "' must have a finite positive mass, got ",
                      b.inertia.mass);
    j.q_index = nq_;
    j.v_index = nv_;
    nq_ += j.nq();
    nv_ += j.nv();
    total_mass_ += b.inertia.mass;
    insertUnique(body_index_, b.name, i, "body", name_);
    if (i > 0) {
      insertUnique(joint_index_, j.name, i - 1, "joint", name_);
      joint_names_.push_back(j.name);
    }
  }

  // Degrees of freedom: owner body and the previous degree of freedom towards the root.
  dof_body_.resize(nv_);
  dof_parent_.resize(nv_);
  for (BodyIndex i = 0; i < n; ++i) {
    const Joint& j = bodies_[i].joint;
    int previous = -1;
    if (i > 0) {
      const Joint& pj = bodies_[bodies_[i].parent].joint;
      // Only the root can lack degrees of freedom, and it has no ancestor that has any.
      previous = pj.nv() > 0 ? pj.v_index + pj.nv() - 1 : -1;
    }
    for (int k = 0; k < j.nv(); ++k) {
      dof_body_[j.v_index + k] = i;
      dof_parent_[j.v_index + k] = previous;
      previous = j.v_index + k;
    }
  }

  const int joints = jointCount();
  lower_.resize(joints);
  upper_.resize(joints);
  velocity_limit_.resize(joints);
  effort_limit_.resize(joints);
  armature_.resize(joints);
  for (JointIndex k = 0; k < joints; ++k) {
    const Joint& j = joint(k);
    lower_[k] = j.lower;
    upper_[k] = j.upper;
    velocity_limit_[k] = j.velocity_limit;
    effort_limit_[k] = j.effort_limit;
    armature_[k] = j.armature;
  }
  has_armature_ = (armature_.array() != 0.0).any();

  for (FrameIndex f = 0; f < frameCount(); ++f) {
    const Frame& fr = frames_[f];
    MCID_THROW_UNLESS(fr.body >= 0 && fr.body < n, ModelError, "model '", name_, "': frame '",
                      fr.name, "' is attached to body ", fr.body, ", expected 0..", n - 1);
    insertUnique(frame_index_, fr.name, f, "frame", name_);
  }
  for (BodyIndex i = 0; i < n; ++i) {
    if (auto it = frame_index_.find(bodies_[i].name); it != frame_index_.end()) {
      MCID_THROW_UNLESS(frames_[it->second].body == i, ModelError, "model '", name_, "': frame '",
                        bodies_[i].name, "' names body ", i, " but is attached to body ",
                        frames_[it->second].body);
      continue;
    }
    frames_.push_back({bodies_[i].name, i, Transform::identity()});
    frame_index_.emplace(bodies_[i].name, frameCount() - 1);
  }
}

const Joint& Model::joint(JointIndex index) const {
  MCID_THROW_UNLESS(index >= 0 && index < jointCount(), ModelError, "model '", name_,
                    "': joint index ", index, " out of range 0..", jointCount() - 1);
  return bodies_[index + 1].joint;
}

const Frame& Model::frame(FrameIndex index) const {
  MCID_THROW_UNLESS(index >= 0 && index < frameCount(), ModelError, "model '", name_,
                    "': frame index ", index, " out of range 0..", frameCount() - 1);
  return frames_[index];
}

BodyIndex Model::bodyIndex(const std::string& name) const {
  return lookup(body_index_, name, "body", name_);
}
JointIndex Model::jointIndex(const std::string& name, const std::string& context) const {
  return lookup(joint_index_, name, "joint", name_, context);
}
FrameIndex Model::frameIndex(const std::string& name, const std::string& context) const {
  return lookup(frame_index_, name, "frame", name_, context);
}

Model Model::withGravity(const Eigen::Vector3d& gravity) const {
  Model copy = *this;
  MCID_THROW_UNLESS(gravity.allFinite(), ModelError, "model '", name_,
                    "': gravity must be finite, got ", gravity.transpose());
  copy.gravity_ = gravity;
  return copy;
}

Model Model::withArmature(const Eigen::VectorXd& armature) const {
  MCID_THROW_UNLESS(armature.size() == jointCount(), ModelError, "model '", name_,
                    "': ", armature.size(), " armatures for ", jointCount(), " joints");
  Model copy = *this;
  for (JointIndex k = 0; k < jointCount(); ++k) {
    MCID_THROW_UNLESS(std::isfinite(armature[k]) && armature[k] >= 0.0, ModelError, "model '",
                      name_, "': joint '", joint_names_[k],
                      "': armature must be finite and >= 0, got ", armature[k]);
    copy.bodies_[k + 1].joint.armature = armature[k];
  }
  copy.armature_ = armature;
  copy.has_armature_ = (armature.array() != 0.0).any();
  return copy;
}

}  // namespace mcid
