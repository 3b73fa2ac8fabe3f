// URDF → Model. The only file that includes urdfdom.
#include "mcid/model/urdf_parser.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {

/// Collects urdfdom's error messages while parsing instead of printing them, so that they end up
/// in one ModelError line; restores the previous console_bridge handler afterwards.
class UrdfdomErrorCapture : public console_bridge::OutputHandler {
 public:
  UrdfdomErrorCapture() : previous_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(this);
  }
  ~UrdfdomErrorCapture() override { console_bridge::useOutputHandler(previous_); }
  UrdfdomErrorCapture(const UrdfdomErrorCapture&) = delete;
  UrdfdomErrorCapture& operator=(const UrdfdomErrorCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors_.empty()) errors_ += "; ";
    errors_ += text;
  }
  const std::string& errors() const { return errors_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::string errors_;
};

Transform toTransform(const urdf::Pose& pose) {
  Transform X;
  X.translation = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  const double norm = quat.norm();
  X.rotation = norm > 0.0 ? Eigen::Matrix3d(quat.normalized().toRotationMatrix())
                          : Eigen::Matrix3d::Constant(std::nan(""));
  return X;
}

bool finite(const Transform& X) { return X.rotation.allFinite() && X.translation.allFinite(); }

const char* urdfJointTypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

class ModelBuilder {
 public:
  ModelBuilder(const urdf::ModelInterface& urdf,
               const std::string& source,
               const UrdfOptions& options)
      : urdf_(urdf), source_(source), options_(options) {}

  Model build() {
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    MCID_THROW_UNLESS(root != nullptr, ModelError, source_, ": no root link");
    Body base;
    base.name = root->name;
    base.joint.name = "root_joint";
    base.joint.type = options_.floating_base ? JointType::kFree : JointType::kFixed;
    bodies_.push_back(std::move(base));
    visitLink(*root, 0, Transform::identity());
    checkBodyMass(0, "the root link");
    try {
      return Model(urdf_.getName(), std::move(bodies_), std::move(frames_), options_.gravity);
    } catch (const ModelError& e) {
      throw ModelError(source_ + ": " + e.what());
    }
  }

 private:
  [[noreturn]] void fail(const std::string& element, const std::string& what) const {
    throw ModelError(source_ + ": " + element + ": " + what);
  }

  /// Adds `link` (at X_BL in body `body`) to the body, then its children depth-first.
  void visitLink(const urdf::Link& link, BodyIndex body, const Transform& X_BL) {
    frames_.push_back({link.name, body, X_BL});
    if (bodies_[body].name != link.name) bodies_[body].merged_links.push_back(link.name);
    addInertial(link, body, X_BL);
    addCollisions(link, body, X_BL);

    std::vector<urdf::JointSharedPtr> joints(link.child_joints.begin(), link.child_joints.end());
    std::sort(joints.begin(), joints.end(),
              [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& joint : joints) {
      const std::string element = "joint '" + joint->name + "'";
      const urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
      if (child == nullptr) fail(element, "child link '" + joint->child_link_name + "' not found");
      const Transform X_BJ = X_BL * toTransform(joint->parent_to_joint_origin_transform);
      if (!finite(X_BJ)) fail(element, "<origin> is not finite");
      if (joint->type == urdf::Joint::FIXED) {
        visitLink(*child, body, X_BJ);
        continue;
      }
      const BodyIndex child_body = static_cast<BodyIndex>(bodies_.size());
      Body b;
      b.name = child->name;
      b.parent = body;
      b.joint = makeJoint(*joint, X_BJ);
      bodies_.push_back(std::move(b));
      visitLink(*child, child_body, Transform::identity());
      checkBodyMass(child_body, "moved by joint '" + joint->name + "'");
    }
  }

  Joint makeJoint(const urdf::Joint& uj, const Transform& placement) const {
    const std::string element = "joint '" + uj.name + "'";
    Joint j;
    j.name = uj.name;
    j.placement = placement;
    switch (uj.type) {
      case urdf::Joint::REVOLUTE:
        j.type = JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = JointType::kRevolute;
        j.continuous = true;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = JointType::kPrismatic;
        break;
      default:
        fail(element, std::string("joint type '") + urdfJointTypeName(uj.type) +
                          "' is not supported (expected revolute, continuous, prismatic or fixed)");
    }
    const Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9)
      fail(element,
           detail::concat("<axis> must be a non-zero finite vector, got (", axis.transpose(), ")"));
    j.axis = axis.normalized();
    if (uj.limits) {
      const auto& lim = *uj.limits;
      if (!j.continuous) {
        if (!std::isfinite(lim.lower) || !std::isfinite(lim.upper))
          fail(element, "<limit> lower/upper must be finite");
        if (lim.lower > lim.upper)
          fail(element, detail::concat("<limit> lower ", lim.lower, " > upper ", lim.upper));
        j.lower = lim.lower;
        j.upper = lim.upper;
      }
      if (!std::isfinite(lim.effort) || lim.effort < 0.0)
        fail(element, detail::concat("<limit> effort must be finite and >= 0, got ", lim.effort));
      if (!std::isfinite(lim.velocity) || lim.velocity < 0.0)
        fail(element,
             detail::concat("<limit> velocity must be finite and >= 0, got ", lim.velocity));
      j.effort_limit = lim.effort;
      j.velocity_limit = lim.velocity;
    } else if (!j.continuous) {
      fail(element, "<limit> is required for a revolute or prismatic joint");
    }
    if (uj.dynamics) {
      j.damping = uj.dynamics->damping;
      j.friction = uj.dynamics->friction;
      if (!std::isfinite(j.damping) || !std::isfinite(j.friction))
        fail(element, "<dynamics> is not finite");
    }
    return j;
  }

  void addInertial(const urdf::Link& link, BodyIndex body, const Transform& X_BL) {
    if (!link.inertial) return;
    const std::string element = "link '" + link.name + "'";
    const urdf::Inertial& in = *link.inertial;
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Transform X_LI = toTransform(in.origin);
    if (!std::isfinite(in.mass) || !I.allFinite() || !finite(X_LI))
      fail(element, "<inertial> has a non-finite value");
    if (in.mass < 0.0) fail(element, detail::concat("negative mass ", in.mass, ", expected > 0"));
    if (in.mass == 0.0) {
      // An all-zero <inertial> marks a pure frame; a zero mass with a rotational inertia is a
      // mistake.
      if (I.isZero(0.0)) return;
      fail(element, "zero mass with a non-zero inertia, expected mass > 0");
    }
    checkRotationalInertia(element, I);
    SpatialInertia inertia{in.mass, X_LI.translation,
                           X_LI.rotation * I * X_LI.rotation.transpose()};
    bodies_[body].inertia = bodies_[body].inertia + inertia.expressedIn(X_BL);
  }

  void checkRotationalInertia(const std::string& element, const Eigen::Matrix3d& I) const {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d p = eig.eigenvalues();  // ascending
    if (!(p[0] > 0.0))
      fail(element, detail::concat("inertia is not positive definite (principal moments ", p[0],
                                   ", ", p[1], ", ", p[2], ")"));
    if (p[0] + p[1] >= p[2] * (1.0 - 1e-6)) return;
    const bool diagonal = I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 2) == 0.0;
    if (diagonal) {
      // Name the axes: the largest diagonal entry is the one that is too big.
      const char* names[] = {"Ixx", "Iyy", "Izz"};
      int big = 0;
      for (int k = 1; k < 3; ++k)
        if (I(k, k) > I(big, big)) big = k;
      const int a = (big + 1) % 3, b = (big + 2) % 3;
      const int lo = std::min(a, b), hi = std::max(a, b);
      fail(element, detail::concat("inertia violates the triangle inequality (", names[lo], "+",
                                   names[hi], " < ", names[big], ": ", I(lo, lo), " + ", I(hi, hi),
                                   " < ", I(big, big), ")"));
    }
    fail(element, detail::concat("inertia violates the triangle inequality (principal moments ",
                                 p[0], " + ", p[1], " < ", p[2], ")"));
  }

  void addCollisions(const urdf::Link& link, BodyIndex body, const Transform& X_BL) {
    const std::string element = "link '" + link.name + "'";
    for (const auto& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      CollisionShape shape;
      shape.link = link.name;
      shape.placement = X_BL * toTransform(collision->origin);
      if (!finite(shape.placement)) fail(element, "<collision> <origin> is not finite");
      const urdf::Geometry& g = *collision->geometry;
      bool valid = true;
      switch (g.type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(g);
          shape.kind = CollisionShape::Kind::kBox;
          shape.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
          valid = shape.box_size.allFinite() && shape.box_size.minCoeff() >= 0.0;
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cyl = static_cast<const urdf::Cylinder&>(g);
          shape.kind = CollisionShape::Kind::kCylinder;
          shape.radius = cyl.radius;
          shape.length = cyl.length;
          valid = std::isfinite(cyl.radius) && std::isfinite(cyl.length) && cyl.radius >= 0.0 &&
                  cyl.length >= 0.0;
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sphere = static_cast<const urdf::Sphere&>(g);
          shape.kind = CollisionShape::Kind::kSphere;
          shape.radius = sphere.radius;
          valid = std::isfinite(sphere.radius) && sphere.radius >= 0.0;
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& mesh = static_cast<const urdf::Mesh&>(g);
          shape.kind = CollisionShape::Kind::kMesh;
          shape.mesh_file = mesh.filename;
          shape.mesh_scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
          valid = shape.mesh_scale.allFinite();
          break;
        }
        default:
          continue;
      }
      if (!valid) fail(element, "<collision> geometry has a negative or non-finite size");
      bodies_[body].collisions.push_back(std::move(shape));
    }
  }

  void checkBodyMass(BodyIndex body, const std::string& how) const {
    if (bodies_[body].inertia.mass > 0.0) return;
    fail("link '" + bodies_[body].name + "'",
         "no mass (" + how +
             "): a moving link needs an <inertial> with mass > 0, on it or on a link fixed to it");
  }

  const urdf::ModelInterface& urdf_;
  const std::string& source_;
  const UrdfOptions& options_;
  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
};

}  // namespace

Model buildModelFromUrdfString(const std::string& xml,
                               const std::string& source_name,
                               const UrdfOptions& options) {
  MCID_THROW_UNLESS(options.gravity.allFinite(), ModelError, source_name,
                    ": gravity must be finite");
  urdf::ModelInterfaceSharedPtr urdf;
  std::string errors;
  {
    UrdfdomErrorCapture capture;
    try {
      urdf = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      throw ModelError(source_name + ": " + e.what());
    }
    errors = capture.errors();
  }
  if (!errors.empty()) throw ModelError(source_name + ": " + errors);
  MCID_THROW_UNLESS(urdf != nullptr, ModelError, source_name, ": not a valid URDF");
  return ModelBuilder(*urdf, source_name, options).build();
}

Model buildModelFromUrdf(const std::string& path, const UrdfOptions& options) {
  std::error_code ec;
  MCID_THROW_UNLESS(!std::filesystem::is_directory(path, ec), ModelError, path,
                    ": is a directory, expected a URDF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path + ": cannot read the file (" + std::strerror(errno) + ")");
  std::stringstream text;
  text << in.rdbuf();
  MCID_THROW_UNLESS(!in.bad(), ModelError, path, ": cannot read the file");
  return buildModelFromUrdfString(text.str(), path, options);
}

}  // namespace mcid
