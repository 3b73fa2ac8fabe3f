#pragma once
// Parameters of the controller's QP tasks (Table 2's bipedal column as defaults), kept apart from
// the tasks themselves so that a parameter file needs no model or solver header.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mcid/model/spatial.hpp"

namespace mcid {

struct PdGains {
  double kp = 0.0;
  double kd = 0.0;
};

/// Joint posture task (eq. 16).
struct PostureTaskParams {
  PdGains gains{800.0, 200.0};  ///< Table 2
  double weight = 10.0;
  /// Per-joint mask entries (default 1): a joint name, or a prefix ending in '*' ("leg_*").
  std::vector<std::pair<std::string, double>> joint_masks;
  /// Per-joint gains in place of `gains` (same names or prefixes as joint_masks): e.g. arms that
  /// must yield to an unexpected contact while the legs keep Table 2's gains. Applied in order.
  std::vector<std::pair<std::string, PdGains>> joint_gains;
};

/// Cartesian pose task of a frame (eqs. 17–19).
struct FrameTaskParams {
  PdGains gains{500.0, 50.0};
  double weight = 3000.0;
  Vector6d mask = Vector6d::Ones();  ///< x y z roll pitch yaw
};

/// ZMP-based CoM task (eq. 38).
struct ZmpComTaskParams {
  double weight = 1e10;                 ///< Table 2
  Eigen::Vector3d mask{1.0, 1.0, 0.0};  ///< Table 2: 110
  PdGains height_gains{100.0, 20.0};    ///< PD on the CoM height
};

/// ZMP task (eqs. 35–36).
struct ZmpTaskParams {
  double weight = 50.0;                 ///< Table 2
  Eigen::Vector3d mask{1.0, 1.0, 0.1};  ///< Table 2: 1 1 0.1
};

/// Force distribution task (eqs. 39–40).
struct ForceDistributionTaskParams {
  double weight = 1.0;  ///< Table 2 (bipedal)
};

/// Local CoP task (eq. 41).
struct LocalCopTaskParams {
  double weight = 10.0;  ///< Table 2
};

/// Admittance task of a contact link (eqs. 42–46).
struct AdmittanceTaskParams {
  bool null_space = true;      ///< eq. 45 (true) or eq. 42 (false)
  PdGains force{1e-3, 2e-4};   ///< f-PD of Table 2 (bipedal feet)
  PdGains moment{5e-2, 2e-4};  ///< n-PD of Table 2 (bipedal feet)
  double weight = 3000.0;      ///< Table 2 (bipedal feet); scaled by the contact's activation
  Vector6d mask = Vector6d::Ones();
  double derivative_cutoff_hz = 20.0;  ///< first-order filter on the wrench-error derivative
  /// Eq. 42's diagonal force gain taken in the contact surface's frame: K = R diag(s, s, 1) Rᵀ
  /// times force.kp (and .kd), s on the two tangential axes, 1 on the normal. 1 (default): the
  /// isotropic gain of Table 2's single f-PD; on a slanted contact s < 1 keeps a vertical force
  /// error from moving the link along the surface (docs/control.md, the 45° plates' creep).
  double tangential_force_scale = 1.0;
};

/// Centroidal angular momentum task (eqs. 47–49).
struct AngularMomentumTaskParams {
  double gain = 1.0;                    ///< K of eq. 48 (Table 2)
  double weight = 50.0;                 ///< Table 2
  Eigen::Vector3d mask{1.0, 1.0, 5.0};  ///< Table 2 (bipedal): 1 1 5
};

}  // namespace mcid
