#pragma once
// The contacts the controller may use (paper section 2.2): per contact a surface frame of the
// model (z = normal into the robot), a polygon, a friction coefficient, optionally the F/T
// sensor that measures it. Each tick it holds, per contact, the wrench matrix W_l (eq. 4) about
// the anchor p_l (the desired local CoP), the anchor's Jacobian, and the measured and reference
// wrenches, so that tasks and constraints read them without recomputing. Allocation-free per tick.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/control/robot_measurements.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/model.hpp"
#include "mcid/planning/contact_surface.hpp"

namespace mcid {

struct ContactDescription {
  std::string name;
  FrameIndex frame = 0;                   ///< surface frame of the model
  std::vector<Eigen::Vector2d> vertices;  ///< polygon in the surface frame, CCW
  double friction = 0.7;                  ///< μ of the friction pyramid (eq. 3)
  int force_sensor = -1;                  ///< index into RobotMeasurements::wrenches, -1: none
  FrameIndex sensor_frame = 0;            ///< frame the sensor's wrench is expressed in
  /// N of measured normal force above which the F/T registers the contact: section 5.1's contact
  /// detection, which ends a swing early or a late-touchdown hold.
  double touchdown_force_threshold = 50.0;
};

/// What a contact is this tick. World frame, wrenches [force; moment about the anchor] acting on
/// the robot.
struct ContactState {
  bool enabled = false;     ///< registered to the QP (its generators are free variables)
  double activation = 0.0;  ///< 0..1: ramps the contact in and out without force steps
  Eigen::Vector3d ratio = Eigen::Vector3d::Zero();      ///< σ_l = diag(σx, σy, σz) (eq. 10)
  Eigen::Vector2d local_cop = Eigen::Vector2d::Zero();  ///< desired CoP in the surface frame
  Transform surface_pose;                               ///< X_WS, current
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();     ///< p_l: the local CoP in the world
  Eigen::MatrixXd W;  ///< 6 × 4K wrench matrix about the anchor (eq. 4)
  Matrix6Xd J;        ///< 6 × nv Jacobian of the anchor point (world-aligned)
  Vector6d Jdot_v = Vector6d::Zero();
  Vector6d velocity = Vector6d::Zero();          ///< of the anchor point, [ṗ; ω]
  Vector6d wrench_measured = Vector6d::Zero();   ///< from the F/T sensor, at the anchor
  Vector6d wrench_reference = Vector6d::Zero();  ///< W_l ρ_l of the last QP solution
  bool force_sensor_in_contact = false;          ///< measured normal force above threshold
  double measured_normal_force =
      0.0;  ///< N along the surface normal, from the F/T sensor (0: none)
};

class ContactSet {
 public:
  ContactSet(const Model& model, std::vector<ContactDescription> contacts);

  int size() const { return static_cast<int>(descriptions_.size()); }
  const ContactDescription& description(int c) const { return descriptions_[c]; }
  /// Index of the contact called `name`; throws InputError naming it if unknown.
  int index(const std::string& name) const;

  /// Generators of contact c occupy columns [offset(c), offset(c) + generatorCount(c)) of ρ.
  int generatorOffset(int c) const { return offsets_[c]; }
  int generatorCount(int c) const { return 4 * static_cast<int>(descriptions_[c].vertices.size()); }
  int totalGenerators() const { return total_generators_; }

  ContactState& state(int c) { return states_[c]; }
  const ContactState& state(int c) const { return states_[c]; }
  /// Whether contact c is a held support this tick (issue 11.3's bounded slack and prioritised
  /// solve): enabled, fully ramped in, and, when an F/T sensor measures it and
  /// `min_normal_force` > 0, pressed with more than `min_normal_force` (N). With a positive
  /// threshold a contact the plan clock ramped in after its touchdown hold timed out, with the
  /// link still in the air, is not held: its rows would keep it from ever landing.
  bool bearsLoad(int c, double min_normal_force) const {
    const ContactState& s = states_[c];
    return s.enabled && s.activation >= 1.0 &&
           (min_normal_force <= 0.0 || descriptions_[c].force_sensor < 0 ||
            s.measured_normal_force > min_normal_force);
  }

  /// Frames whose pose, J and J̇α Data must track for updateKinematics (the surface frames).
  std::vector<FrameIndex> trackedFrames() const;
  /// Tells the set where each surface frame sits in data.frames (same order as trackedFrames()
  /// gave them, starting at slot `first_slot`).
  void setFrameSlots(int first_slot);

  /// Surface pose, anchor, W_l, anchor Jacobian and J̇α from data (computeAllTerms done).
  void updateKinematics(const Model& model, const Data& data);
  /// F/T readings → world wrenches at the anchors (needs updateKinematics and frame poses).
  /// A contact is "in contact" when its normal force exceeds its touchdown_force_threshold.
  void updateMeasuredWrenches(const Model& model, const Data& data, const RobotMeasurements& m);
  /// wrench_reference = W_l ρ_l for every contact from the QP's ρ (all generators).
  void updateReferenceWrenches(const Eigen::Ref<const Eigen::VectorXd>& rho);

  /// Net measured wrench of every sensed contact (registered or not), about the world origin:
  /// [Σ f; Σ (p × f + n)].
  Vector6d totalMeasuredWrench() const;
  /// Net QP reference wrench of the registered contacts, about the world origin.
  Vector6d totalReferenceWrench() const;

 private:
  std::vector<ContactDescription> descriptions_;
  std::vector<ContactState> states_;
  std::vector<ContactSurface> surfaces_;  ///< polygon and μ; pose refreshed each tick
  std::vector<int> offsets_;
  std::vector<int> frame_slots_;
  int total_generators_ = 0;
};

/// ZMP of a net wrench [f; n about the world origin] on the horizontal plane z = height:
/// the point about which the horizontal moment vanishes. Returns false (p unchanged) if the
/// vertical force is below `min_normal_force`.
bool zmpOfWrench(const Vector6d& wrench,
                 double height,
                 double min_normal_force,
                 Eigen::Vector2d& p);

}  // namespace mcid
