#pragma once
// The discretised problem behind optimizeComTrajectory, exposed so that its analytic gradients
// can be checked and other solvers tried. Variables: the free control points of uniform cubic
// B-splines c_x(t), c_y(t) and (with optimise_height) c_z(t), knots every `knot_spacing`; the
// first and last three control points of each axis are fixed, so the trajectory starts and ends
// at rest (x, y above the desired ZMP, z at the plan's height).
//
// Cost, over samples t_i every `sample_period` (dt):
//   Σ_i dt/2 |p(c(t_i)) − p_d(t_i)|²                 the ZMP of eq. 12 against the desired one,
//     p_a = c_a − (c_z − z_v,a) / (g + c̈_z) · c̈_a   per axis a ∈ {x, y}
//   + w_j Σ_axes ∫ |c⃛|² / 2 dt                       smoothing (the jerk is constant per knot)
//   + w_z Σ_i dt/2 (c_z(t_i) − z_plan(t_i))²         the plan's CoM height profile
// Inequality constraints g(x) ≤ 0, at samples every `constraint_period`:
//   - the ZMP p inside the multi-contact support region of the phase (the convex hull of the
//     active contacts' polygons seen from above), by `zmp_margin`;
//   - with a CoM region margin m ≥ 0: c_xy inside the phase's CoM feasible region shrunk by m
//     (the friction-only region of the plan's contacts, or regions supplied by the caller);
//   - with optimise_height: the pendulum height c_z − z_v,a ≥ `min_pendulum_height` (eq. 12
//     needs h_G > 0).
// With optimise_height off, c_z(t) is the plan's height profile and the problem is today's
// per-axis least squares.

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "mcid/core/constants.hpp"
#include "mcid/core/enum_names.hpp"
#include "mcid/planning/centroidal_reference.hpp"
#include "mcid/planning/contact_plan.hpp"
#include "mcid/planning/polygon.hpp"

namespace mcid {

struct ComTrajectorySettings {
  double sample_period = 0.005;       ///< s: ZMP residual samples and output samples
  double knot_spacing = 0.03;         ///< s: B-spline knots (rounded so they divide the duration)
  double smoothing_weight = 1e-10;    ///< w_j above, s⁴ (keeps high frequencies tame)
  double relative_tolerance = 1e-12;  ///< optimiser stop: relative change of the cost
  int max_evaluations = 20000;        ///< per optimiser run
  int lbfgs_memory = 30;
  bool optimise_height = true;       ///< c_z is a variable (else: the plan's height profile)
  double height_weight = 1.0;        ///< w_z above (1/s of ZMP error² per height error²)
  double constraint_period = 0.02;   ///< s between constraint samples
  double zmp_margin = 0.0;           ///< m the ZMP keeps inside the support region
  double min_pendulum_height = 0.1;  ///< m (validatePlan's bound on the plan's heights)
  /// m: ≥ 0 constrains the CoM to each phase's CoM feasible region shrunk by this margin;
  /// negative (default) leaves the CoM free (a walk's CoM leaves the single-support foot).
  double com_region_margin = -1.0;
  /// Per phase, the region the CoM must stay in (e.g. torque-limited regions at the robot's
  /// posture, analysePlanFeasibility); empty: the friction-only region of the plan's contacts.
  std::vector<Polygon2d> com_regions;
  /// NLopt's algorithm for the constrained rounds (all take the analytic gradients): the
  /// augmented Lagrangian with L-BFGS inside (AUGLAG, default: meets the constraints exactly, at
  /// the lowest cost, fastest), or the conservative convex-separable approximations MMA / CCSAQ
  /// (fine on CoM-region rows, minutes on binding ZMP rows, whose c̈ terms they approximate
  /// poorly).
  enum class ConstrainedAlgorithm { kAugmentedLagrangian, kMma, kCcsaq };
  ConstrainedAlgorithm constrained_algorithm = ConstrainedAlgorithm::kAugmentedLagrangian;
  double constraint_tolerance = 1e-6;  ///< m: a constraint counts as violated beyond this
  int max_constraint_rounds = 6;       ///< working-set rounds of the constrained solve
};
MCID_ENUM_NAMES(ComTrajectorySettings::ConstrainedAlgorithm,
                {ComTrajectorySettings::ConstrainedAlgorithm::kAugmentedLagrangian,
                 "augmented_lagrangian"},
                {ComTrajectorySettings::ConstrainedAlgorithm::kMma, "mma"},
                {ComTrajectorySettings::ConstrainedAlgorithm::kCcsaq, "ccsaq"});

class ComTrajectoryProblem {
 public:
  /// Validates the plan (validatePlan) and the settings (InputError naming the setting).
  ComTrajectoryProblem(const ContactPlan& plan, const ComTrajectorySettings& settings);

  int variableCount() const { return axes_ * free_; }
  int constraintCount() const { return static_cast<int>(constraints_.size()); }
  /// The desired ZMP at the control points' Greville abscissae, z at the plan's height.
  Eigen::VectorXd initialGuess() const;

  /// The cost; with `gradient` (size variableCount()) its gradient.
  double cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient = nullptr) const;
  /// g_k(x) for k in `which` (all constraints if empty) into `values`, and optionally the rows
  /// ∂g_k/∂x into `jacobian` (which.size() × variableCount(), row-major as NLopt wants it).
  void constraints(const Eigen::VectorXd& x,
                   const std::vector<int>& which,
                   Eigen::VectorXd& values,
                   double* jacobian = nullptr) const;

  /// A Gauss-Newton approximation of the cost's Hessian at x, block-diagonal per axis (the x–z
  /// and y–z couplings left out), banded and positive definite: the optimiser's preconditioner.
  /// Exact when the height is not a variable (the problem is then linear least squares).
  Eigen::SparseMatrix<double> gaussNewtonHessian(const Eigen::VectorXd& x) const;

  /// The sampled reference of a solution, and the largest / RMS |p(c) − p_d| over the samples.
  CentroidalReference reference(const Eigen::VectorXd& x,
                                double* max_zmp_error = nullptr,
                                double* rms_zmp_error = nullptr) const;

 private:
  struct Sample {
    int segment = 0;
    Eigen::Vector4d b, d2;  // basis values and second derivatives (per s², knot included)
    Eigen::Vector2d zmp_desired, virtual_height;
    double z_plan = 0.0, z_plan_acc = 0.0;  // the plan's height profile (and z̈)
  };
  enum class Kind { kZmp, kCom, kPendulum };
  struct Constraint {
    Kind kind = Kind::kZmp;
    int sample = 0;
    Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // kZmp / kCom: normal·p − offset ≤ 0
    double offset = 0.0;
    int axis = 0;  // kPendulum: which virtual height
  };
  struct Point {  // one sample evaluated at x
    Eigen::Vector3d c, acc;
    Eigen::Vector2d k, zmp;  // pendulum coefficients (z − z_v)/(g + z̈), implied ZMP
  };

  Point evaluate(const Eigen::VectorXd& control, const Sample& s) const;
  void fullControl(const Eigen::VectorXd& x, Eigen::VectorXd& control) const;
  /// Adds ∂(w · p_zmp(sample))/∂control with weights w on p_x, p_y to `grad` (full control).
  void addZmpGradient(const Sample& s,
                      const Point& pt,
                      const Eigen::Vector2d& w,
                      Eigen::Ref<Eigen::VectorXd> grad) const;

  ContactPlan plan_;
  ComTrajectorySettings settings_;
  int segments_ = 0, count_ = 0, free_ = 0, axes_ = 2;
  double knot_ = 0.0, dt_ = 0.0, gravity_ = kDefaultGravity;
  std::vector<Sample> samples_;
  std::vector<Constraint> constraints_;
  Eigen::VectorXd fixed_;  // full control vector with the fixed ends (free entries unused)
};

}  // namespace mcid
