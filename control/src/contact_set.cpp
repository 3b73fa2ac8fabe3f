#include "mcid/control/contact_set.hpp"

#include "mcid/core/errors.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/planning/contact_surface.hpp"

namespace mcid {

namespace {
// Wrench [f; n about b] of the same loading, moved to be about point a.
Vector6d shiftWrench(const Vector6d& w, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  Vector6d out = w;
  out.tail<3>() += (from - to).cross(w.head<3>());
  return out;
}
}  // namespace

ContactSet::ContactSet(const Model& model, std::vector<ContactDescription> contacts)
    : descriptions_(std::move(contacts)) {
  MCID_THROW_UNLESS(!descriptions_.empty(), InputError, "contact set: no contacts configured");
  for (const auto& d : descriptions_) {
    MCID_THROW_UNLESS(d.vertices.size() >= 3, InputError, "contact '", d.name,
                      "': a polygon needs at least 3 vertices, got ", d.vertices.size());
    MCID_THROW_UNLESS(d.frame >= 0 && d.frame < model.frameCount(), InputError, "contact '", d.name,
                      "': frame index out of range");
    offsets_.push_back(total_generators_);
    total_generators_ += 4 * static_cast<int>(d.vertices.size());
    ContactSurface surface;
    surface.name = d.name;
    surface.vertices = d.vertices;
    surface.friction = d.friction;
    surfaces_.push_back(std::move(surface));
    ContactState s;
    s.W = Eigen::MatrixXd::Zero(6, 4 * static_cast<Eigen::Index>(d.vertices.size()));
    s.J = Matrix6Xd::Zero(6, model.nv());
    states_.push_back(std::move(s));
  }
  frame_slots_.assign(descriptions_.size(), -1);
}

int ContactSet::index(const std::string& name) const {
  for (int c = 0; c < size(); ++c)
    if (descriptions_[c].name == name) return c;
  throw InputError("contact set: unknown contact '" + name + "'");
}

std::vector<FrameIndex> ContactSet::trackedFrames() const {
  std::vector<FrameIndex> frames;
  for (const auto& d : descriptions_) frames.push_back(d.frame);
  return frames;
}

void ContactSet::setFrameSlots(int first_slot) {
  for (int c = 0; c < size(); ++c) frame_slots_[c] = first_slot + c;
}

void ContactSet::updateKinematics(const Model& /*model*/, const Data& data) {
  for (int c = 0; c < size(); ++c) {
    ContactState& s = states_[c];
    const FrameKinematics& fk = data.frames[frame_slots_[c]];
    s.surface_pose = fk.pose;
    const Eigen::Vector3d r =
        fk.pose.rotation * Eigen::Vector3d(s.local_cop.x(), s.local_cop.y(), 0.0);
    s.anchor = fk.pose.translation + r;
    // Anchor point rigidly attached to the frame: v_a = v_F + ω × r, J_a = J_v − [r]× J_ω.
    s.J = fk.J;
    for (Eigen::Index k = 0; k < s.J.cols(); ++k)
      s.J.col(k).head<3>() += fk.J.col(k).tail<3>().cross(r);
    const Eigen::Vector3d w = fk.velocity.tail<3>();
    s.velocity << fk.velocity.head<3>() + w.cross(r), w;
    // ṗ_a = v + ω × r ⇒ p̈_a = a + ω̇ × r + ω × (ω × r).
    s.Jdot_v = fk.Jdot_v;
    s.Jdot_v.head<3>() += fk.Jdot_v.tail<3>().cross(r) + w.cross(w.cross(r));
    ContactSurface& surface = surfaces_[c];  // built once: no per-tick copy of the polygon
    surface.p_WS = fk.pose.translation;
    surface.R_WS = fk.pose.rotation;
    contactWrenchMatrix(surface, s.anchor, s.W);
  }
}

void ContactSet::updateMeasuredWrenches(const Model& model,
                                        const Data& data,
                                        const RobotMeasurements& m) {
  for (int c = 0; c < size(); ++c) {
    const ContactDescription& d = descriptions_[c];
    ContactState& s = states_[c];
    if (d.force_sensor < 0) {
      s.wrench_measured.setZero();
      s.force_sensor_in_contact = false;
      s.measured_normal_force = 0.0;
      continue;
    }
    const WrenchMeasurement& w = m.wrenches[static_cast<std::size_t>(d.force_sensor)];
    const Transform X = framePose(model, data, d.sensor_frame);
    Vector6d at_sensor;
    at_sensor << X.rotation * w.force, X.rotation * w.torque;
    s.wrench_measured = shiftWrench(at_sensor, X.translation, s.anchor);
    const double normal = s.surface_pose.rotation.col(2).dot(s.wrench_measured.head<3>());
    s.measured_normal_force = normal;
    s.force_sensor_in_contact = normal > d.touchdown_force_threshold;
  }
}

void ContactSet::updateReferenceWrenches(const Eigen::Ref<const Eigen::VectorXd>& rho) {
  MCID_CHECK_SIZE("contact set: rho", rho.size(), total_generators_);
  for (int c = 0; c < size(); ++c)
    states_[c].wrench_reference.noalias() =
        states_[c].W * rho.segment(offsets_[c], generatorCount(c));
}

Vector6d ContactSet::totalMeasuredWrench() const {
  // Every sensed contact, registered or not: a foot that touches down before it is registered
  // must not make the measured ZMP jump when it is.
  Vector6d total = Vector6d::Zero();
  for (const auto& s : states_)
    total += shiftWrench(s.wrench_measured, s.anchor, Eigen::Vector3d::Zero());
  return total;
}

Vector6d ContactSet::totalReferenceWrench() const {
  Vector6d total = Vector6d::Zero();
  for (const auto& s : states_)
    if (s.enabled) total += shiftWrench(s.wrench_reference, s.anchor, Eigen::Vector3d::Zero());
  return total;
}

bool zmpOfWrench(const Vector6d& w, double height, double min_normal_force, Eigen::Vector2d& p) {
  const double fz = w[2];
  if (!(fz > min_normal_force)) return false;
  // Moment about (px, py, h) has zero x, y components:
  //   n_x − (p_y f_z − h f_y) = 0,  n_y − (h f_x − p_x f_z) = 0.
  p.x() = (height * w[0] - w[4]) / fz;
  p.y() = (height * w[1] + w[3]) / fz;
  return true;
}

}  // namespace mcid
