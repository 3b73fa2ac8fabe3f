#include "bullet_robot.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "bullet_world.hpp"
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <Eigen/Eigenvalues>
#include <LinearMath/btConvexHullComputer.h>

#include "mcid/core/errors.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/mesh.hpp"

namespace mcid::detail {

namespace {

btVector3 bt(const Eigen::Vector3d& v) { return toBt(v); }

/// Lets the robot's own colliders meet only for the listed body pairs (Bullet's multibody
/// self-collision switch is all-or-nothing; it also always skips parent-child pairs).
class SelfCollisionFilter : public btOverlapFilterCallback {
 public:
  SelfCollisionFilter(const btMultiBody* body, std::vector<std::pair<int, int>> allowed_links)
      : body_(body), allowed_(std::move(allowed_links)) {}

  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    const bool groups = (p0->m_collisionFilterGroup & p1->m_collisionFilterMask) != 0 &&
                        (p1->m_collisionFilterGroup & p0->m_collisionFilterMask) != 0;
    if (!groups) return false;
    const auto* a =
        btMultiBodyLinkCollider::upcast(static_cast<const btCollisionObject*>(p0->m_clientObject));
    const auto* b =
        btMultiBodyLinkCollider::upcast(static_cast<const btCollisionObject*>(p1->m_clientObject));
    if (a == nullptr || b == nullptr || a->m_multiBody != body_ || b->m_multiBody != body_)
      return true;
    for (const auto& [x, y] : allowed_)
      if ((a->m_link == x && b->m_link == y) || (a->m_link == y && b->m_link == x)) return true;
    return false;
  }

 private:
  const btMultiBody* body_;
  std::vector<std::pair<int, int>> allowed_;
};

// Bullet's 0.04 m default margin is thicker than a sole plate. Boxes keep their faces where the
// URDF puts them; a hull's faces are exact in its polyhedral contacts (the clipping that Bullet
// uses when both shapes have polyhedral features, as the world's boxes do) and 1 mm proud in
// GJK-only pairs.
constexpr double kMargin = 0.001;

/// The convex hull of `points` as a Bullet shape with polyhedral features (face contacts give
/// whole manifolds at once). Throws ModelError naming the link when the points span no volume.
std::unique_ptr<btConvexHullShape> convexHull(const std::vector<Eigen::Vector3d>& points,
                                              const CollisionShape& s) {
  btConvexHullComputer hull;
  if (points.size() >= 4)
    hull.compute(points.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)),
                 static_cast<int>(points.size()), 0.0, 0.0);
  MCID_THROW_UNLESS(hull.vertices.size() >= 4 && hull.faces.size() >= 4, ModelError,
                    "plant: link '", s.link, "': collision mesh '", s.mesh_file,
                    "': its points span no volume (", points.size(), " points)");
  auto shape = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < hull.vertices.size(); ++i) shape->addPoint(hull.vertices[i], false);
  shape->recalcLocalAabb();
  shape->setMargin(kMargin);
  shape->initializePolyhedralFeatures();
  return shape;
}

/// The body carrying a URDF link (a body name or a link merged into a body).
BodyIndex bodyOfLink(const Model& model, const std::string& link) {
  if (model.hasFrame(link)) return model.frame(model.frameIndex(link)).body;
  return model.bodyIndex(link);  // throws ModelError naming the link
}

}  // namespace

void principalAxes(const Eigen::Matrix3d& inertia, Eigen::Matrix3d& R, Eigen::Vector3d& moments) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  const Eigen::Matrix3d V = eig.eigenvectors();
  const Eigen::Vector3d d = eig.eigenvalues();
  static const std::array<std::array<int, 3>, 6> perms = {
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  double best = -1e300;
  for (const auto& p : perms) {
    Eigen::Matrix3d C;
    Eigen::Vector3d m;
    for (int i = 0; i < 3; ++i) {
      C.col(i) = V.col(p[i]);
      if (C(i, i) < 0) C.col(i) = -C.col(i);
      m[i] = d[p[i]];
    }
    if (C.determinant() < 0) {
      int weakest = 0;
      for (int i = 1; i < 3; ++i)
        if (std::abs(C(i, i)) < std::abs(C(weakest, weakest))) weakest = i;
      C.col(weakest) = -C.col(weakest);
    }
    if (C.trace() > best) {
      best = C.trace();
      R = C;
      moments = m;
    }
  }
}

std::vector<std::pair<int, int>> BulletRobot::validate(
    const Model& model,
    const RobotConfig& robot,
    const PlantConfig& config,
    const std::vector<std::pair<std::string, std::string>>& self_collision_pairs) {
  MCID_THROW_UNLESS(model.hasFloatingBase() || config.fixed_base, ModelError, "plant: model '",
                    model.name(), "' has a fixed base; set plant.fixed_base: true");
  for (const Body& body : model.bodies()) {
    if (&body != &model.body(0))
      MCID_THROW_UNLESS(
          body.joint.type == JointType::kRevolute || body.joint.type == JointType::kPrismatic,
          ModelError, "plant: joint '", body.joint.name,
          "': only revolute and prismatic joints are supported");
  }
  for (const auto& [name, params] : config.friction_overrides)
    model.jointIndex(name, "plant.joint_friction.overrides");
  if (config.friction_enabled)
    for (JointIndex j = 0; j < model.jointCount(); ++j)
      validateFriction(config.frictionFor(model.joint(j).name),
                       ("plant: joint '" + model.joint(j).name + "'").c_str());
  for (const auto& [surface, compliance] : config.surface_compliance) {
    const int s = robot.surfaceIndex(surface);
    MCID_THROW_UNLESS(s >= 0, ConfigError, "plant.contact: unknown surface '", surface, "'");
    model.frameIndex(robot.surfaces[static_cast<std::size_t>(s)].frame);  // throws naming it
  }
  std::vector<std::pair<int, int>> links;
  for (const auto& [a, b] : self_collision_pairs) {
    try {
      links.emplace_back(bodyOfLink(model, a) - 1, bodyOfLink(model, b) - 1);
    } catch (const ModelError& e) {
      throw ModelError(std::string("self_collision_pairs: ") + e.what());
    }
  }
  return links;
}

BulletRobot::BulletRobot(
    BulletWorld& world,
    const Model& model,
    const RobotConfig& robot,
    const PlantConfig& config,
    const std::vector<std::pair<std::string, std::string>>& self_collision_pairs)
    : model_(model), bullet_(world), world_(world.world()) {
  // Everything that can be wrong is checked before the world is touched: a half-built robot
  // would leave dangling objects in it.
  const std::vector<std::pair<int, int>> self_collision_links =
      validate(model, robot, config, self_collision_pairs);
  std::vector<std::vector<std::unique_ptr<btCollisionShape>>> hulls(model.bodies().size());
  for (BodyIndex b = 0; b < model.bodyCount(); ++b)
    for (const CollisionShape& s : model.body(b).collisions)
      hulls[b].push_back(s.kind == CollisionShape::Kind::kMesh
                             ? convexHull(meshCollisionPoints(s, robot.urdf_path, robot.meshes), s)
                             : nullptr);
  const int n = model.bodyCount();
  R_BL_.resize(n);
  c_B_.resize(n);
  std::vector<Eigen::Vector3d> moments(n);
  for (BodyIndex b = 0; b < n; ++b) {
    const SpatialInertia& I = model.body(b).inertia;
    principalAxes(I.inertia, R_BL_[b], moments[b]);
    c_B_[b] = I.com;
  }
  body_ = std::make_unique<btMultiBody>(n - 1, model.body(0).inertia.mass, bt(moments[0]),
                                        config.fixed_base, false);
  for (BodyIndex b = 1; b < n; ++b) {
    const Body& body = model.body(b);
    const BodyIndex p = body.parent;
    const Transform& X_PB = body.joint.placement;  // at q = 0
    // Orientation of this link frame L in the parent link frame Lp at q = 0, and Bullet's
    // "rotate vectors from parent to this frame" quaternion (its transpose).
    const Eigen::Matrix3d R_LpL = R_BL_[p].transpose() * X_PB.rotation * R_BL_[b];
    const Eigen::Quaterniond rot_parent_to_this(Eigen::Matrix3d(R_LpL.transpose()));
    const Eigen::Vector3d parent_com_to_pivot = R_BL_[p].transpose() * (X_PB.translation - c_B_[p]);
    const Eigen::Vector3d pivot_to_com = R_BL_[b].transpose() * c_B_[b];
    const Eigen::Vector3d axis = R_BL_[b].transpose() * body.joint.axis;
    const int link = b - 1;
    if (body.joint.type == JointType::kRevolute) {
      body_->setupRevolute(link, body.inertia.mass, bt(moments[b]), p - 1, toBt(rot_parent_to_this),
                           bt(axis), bt(parent_com_to_pivot), bt(pivot_to_com), true);
    } else {  // prismatic (validate() rejected the rest)
      body_->setupPrismatic(link, body.inertia.mass, bt(moments[b]), p - 1,
                            toBt(rot_parent_to_this), bt(axis), bt(parent_com_to_pivot),
                            bt(pivot_to_com), true);
    }
  }
  body_->finalizeMultiDof();
  // Pure torque actuation: Bullet's defaults damp every link and clamp every coordinate speed.
  body_->setLinearDamping(0);
  body_->setAngularDamping(0);
  body_->setMaxCoordinateVelocity(1000);
  body_->setCanSleep(false);
  body_->setUseGyroTerm(true);
  body_->setHasSelfCollision(!self_collision_pairs.empty());
  world_.addMultiBody(body_.get());

  // The filter must be in place before the colliders enter the broadphase, or the pairs that
  // already overlap (e.g. thigh boxes at rest) are cached unfiltered.
  if (!self_collision_links.empty()) {
    self_collision_filter_ =
        std::make_unique<SelfCollisionFilter>(body_.get(), self_collision_links);
    world_.getPairCache()->setOverlapFilterCallback(self_collision_filter_.get());
  }
  for (BodyIndex b = 0; b < n; ++b) addCollider(b, config, robot, hulls[b]);

  for (JointIndex j = 0; j < model.jointCount(); ++j) {
    const Joint& joint = model.joint(j);
    const JointFrictionParams* friction = nullptr;
    if (config.friction_enabled) friction = &config.frictionFor(joint.name);
    joints_.push_back(std::make_unique<JointConstraint>(
        body_.get(), j, friction, joint.lower, joint.upper, bullet_.solver(), joint.armature));
    world_.addMultiBodyConstraint(joints_.back().get());
  }

  // On a welded base the joints see the joint block of M: drop the base dofs from the tree.
  const int dropped = config.fixed_base ? model.nv() - model.jointCount() : 0;
  std::vector<int> parent;
  for (int k = dropped; k < model.nv(); ++k)
    parent.push_back(model.dofParent(k) >= dropped ? model.dofParent(k) - dropped : -1);
  mass_inverse_of_ = std::make_unique<TreeMassInverse>(parent, config.fixed_base ? 0 : 6);
  response_.setZero(6 + model.jointCount(), model.jointCount());
  if (model.hasArmature()) link_M_.setZero(model.nv(), model.nv());
  setState(neutralConfiguration(model), Eigen::VectorXd::Zero(model.nv()));
}

void BulletRobot::addCollider(BodyIndex b,
                              const PlantConfig& config,
                              const RobotConfig& robot,
                              std::vector<std::unique_ptr<btCollisionShape>>& hulls) {
  const Body& body = model_.body(b);
  if (body.collisions.empty()) return;
  auto compound = std::make_unique<btCompoundShape>();
  // Child poses relative to the Bullet link frame L = (c, R_BL) of the body.
  const Transform X_BL{R_BL_[b], c_B_[b]};
  const Transform X_LB = X_BL.inverse();
  for (std::size_t k = 0; k < body.collisions.size(); ++k) {
    const CollisionShape& s = body.collisions[k];
    std::unique_ptr<btCollisionShape> shape;
    switch (s.kind) {
      case CollisionShape::Kind::kBox:
        shape = std::make_unique<btBoxShape>(bt(0.5 * s.box_size));
        break;
      case CollisionShape::Kind::kCylinder:
        shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, 0.5 * s.length));
        break;
      case CollisionShape::Kind::kSphere:
        shape = std::make_unique<btSphereShape>(s.radius);
        break;
      case CollisionShape::Kind::kMesh:
        shape = std::move(hulls[k]);
        break;
    }
    shape->setMargin(kMargin);
    const Transform X_LS = X_LB * s.placement;
    btTransform child(toBt(X_LS.rotation), bt(X_LS.translation));
    compound->addChildShape(child, shape.get());
    shapes_.push_back(std::move(shape));
  }
  compound->setMargin(kMargin);
  auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), b - 1);
  collider->setCollisionShape(compound.get());
  collider->setFriction(config.link_friction);
  // Compliance of the surfaces this body carries ("rubber bush", per contact point).
  for (const auto& [surface, compliance] : config.surface_compliance) {
    const int s = robot.surfaceIndex(surface);
    const std::string& frame = robot.surfaces[static_cast<std::size_t>(s)].frame;
    if (model_.frame(model_.frameIndex(frame)).body == b && !compliance.rigid())
      collider->setContactStiffnessAndDamping(compliance.stiffness, compliance.damping);
  }
  world_.addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                            btBroadphaseProxy::AllFilter);
  if (b == 0)
    body_->setBaseCollider(collider.get());
  else
    body_->getLink(b - 1).m_collider = collider.get();
  shapes_.push_back(std::move(compound));
  colliders_.push_back(std::move(collider));
}

BulletRobot::~BulletRobot() {
  if (self_collision_filter_) world_.getPairCache()->setOverlapFilterCallback(nullptr);
  for (auto& j : joints_) world_.removeMultiBodyConstraint(j.get());
  for (auto& c : colliders_) world_.removeCollisionObject(c.get());
  world_.removeMultiBody(body_.get());
}

void BulletRobot::setState(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v) {
  MCID_CHECK_SIZE("plant: q", q.size(), model_.nq());
  MCID_CHECK_SIZE("plant: v", v.size(), model_.nv());
  const int base_q = model_.hasFloatingBase() ? 7 : 0;
  const int base_v = model_.hasFloatingBase() ? 6 : 0;
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero(), w_B = Eigen::Vector3d::Zero();
  if (model_.hasFloatingBase()) {
    p_WB = q.head<3>();
    R_WB = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
    v_B = v.head<3>();
    w_B = v.segment<3>(3);
  }
  // Bullet's base frame is the base body's COM frame: p_com = p_B + R c, v_com = v_B + ω × R c.
  const Eigen::Vector3d r = R_WB * c_B_[0];
  const Eigen::Matrix3d R_WL = R_WB * R_BL_[0];
  body_->setBaseWorldTransform(btTransform(toBt(Eigen::Quaterniond(R_WL)), bt(p_WB + r)));
  body_->setBaseVel(bt(v_B + w_B.cross(r)));
  body_->setBaseOmega(bt(w_B));
  for (JointIndex j = 0; j < model_.jointCount(); ++j) {
    body_->setJointPos(j, q[base_q + j]);
    body_->setJointVel(j, v[base_v + j]);
  }
  body_->updateCollisionObjectWorldTransforms(scratch_q_, scratch_v_);
}

void BulletRobot::getState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const {
  const int base_q = model_.hasFloatingBase() ? 7 : 0;
  const int base_v = model_.hasFloatingBase() ? 6 : 0;
  if (model_.hasFloatingBase()) {
    const btTransform X_WL = body_->getBaseWorldTransform();
    const Eigen::Matrix3d R_WB = toEigen(X_WL.getBasis()) * R_BL_[0].transpose();
    const Eigen::Vector3d r = R_WB * c_B_[0];
    const Eigen::Vector3d w = toEigen(body_->getBaseOmega());
    q.head<3>() = toEigen(X_WL.getOrigin()) - r;
    const Eigen::Quaterniond quat(R_WB);
    q.segment<4>(3) << quat.x(), quat.y(), quat.z(), quat.w();
    v.head<3>() = toEigen(body_->getBaseVel()) - w.cross(r);
    v.segment<3>(3) = w;
  }
  for (JointIndex j = 0; j < model_.jointCount(); ++j) {
    q[base_q + j] = body_->getJointPos(j);
    v[base_v + j] = body_->getJointVel(j);
  }
}

void BulletRobot::beginStep(const Eigen::Ref<const Eigen::VectorXd>& joint_torques,
                            const Eigen::MatrixXd& M_model) {
  const int nj = model_.jointCount();
  // Bullet's tree has no rotors: its responses come from the links' M; the joint rows add the
  // armature (joint_row_solver.hpp).
  const Eigen::MatrixXd* link_M = &M_model;
  if (model_.hasArmature()) {
    link_M_ = M_model;
    link_M_.diagonal().tail(nj) -= model_.armature();
    link_M = &link_M_;
  }
  const Eigen::MatrixXd& M = *link_M;
  if (body_->hasFixedBase()) {
    // Welded base: the joints see the joint block of M only.
    mass_inverse_of_->compute(M.bottomRightCorner(nj, nj));
    response_.topRows<6>().setZero();
    response_.bottomRows(nj) = mass_inverse_of_->columns();
  } else {
    mass_inverse_of_->compute(M);  // the joint columns of M⁻¹
    // Bullet's velocities: ω, then the base COM velocity v_com = v_B + ω × r, then q̇.
    const btTransform X_WL = body_->getBaseWorldTransform();
    const Eigen::Vector3d r = toEigen(X_WL.getBasis()) * R_BL_[0].transpose() * c_B_[0];
    for (int k = 0; k < nj; ++k) {
      const auto dv = mass_inverse_of_->columns().col(k);
      const Eigen::Vector3d dw = dv.segment<3>(3);
      response_.col(k).head<3>() = dw;
      response_.col(k).segment<3>(3) = dv.head<3>() + dw.cross(r);
      response_.col(k).tail(nj) = dv.tail(nj);
    }
  }
  for (JointIndex j = 0; j < nj; ++j) {
    joints_[static_cast<std::size_t>(j)]->beginStep(response_.col(j).data());
    body_->addJointTorque(j, joint_torques[j]);
  }
}

void BulletRobot::frictionTorques(double dt, Eigen::Ref<Eigen::VectorXd> out) const {
  for (JointIndex j = 0; j < model_.jointCount(); ++j)
    out[j] = joints_[static_cast<std::size_t>(j)]->frictionTorque(dt);
}

void BulletRobot::addForce(BodyIndex b,
                           const Eigen::Vector3d& force,
                           const Eigen::Vector3d& point) {
  // Bullet applies link forces at the link's COM: add the moment of the offset.
  const btVector3 com =
      b == 0 ? body_->getBasePos() : body_->localPosToWorld(b - 1, btVector3(0, 0, 0));
  const Eigen::Vector3d torque = (point - toEigen(com)).cross(force);
  if (b == 0) {
    body_->addBaseForce(bt(force));
    body_->addBaseTorque(bt(torque));
  } else {
    body_->addLinkForce(b - 1, bt(force));
    body_->addLinkTorque(b - 1, bt(torque));
  }
}

BodyIndex BulletRobot::bodyOf(const btCollisionObject* object) const {
  const auto* c = btMultiBodyLinkCollider::upcast(object);
  if (c == nullptr || c->m_multiBody != body_.get()) return -1;
  return c->m_link + 1;
}

}  // namespace mcid::detail
