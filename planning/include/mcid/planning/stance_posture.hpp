#pragma once
// A whole-body posture that puts chosen surface frames at given poses (e.g. soles on the floor and
// palms on slanted plates), close to a reference posture and within the joint limits: damped
// least squares on the frame pose errors with the base free, the posture pull in their null space.
// Offline (scenario set-up, benchmarks).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mcid/model/model.hpp"
#include "mcid/model/spatial.hpp"

namespace mcid {

struct PostureTarget {
  FrameIndex frame = 0;
  Transform pose;  ///< desired X_WF
};

struct StancePostureSettings {
  int max_iterations = 1000;    // the posture pull settles in a few hundred
  double tolerance = 1e-6;      ///< m and rad on the worst pose error
  double damping = 1e-6;        ///< λ² of the damped least-squares step
  double posture_weight = 0.1;  ///< fraction of the way back to the reference posture per
                                ///< step, in the null space of the pose errors
  int restarts = 20;            ///< seeded restarts when a local minimum stops the descent
  double restart_spread = 0.8;  ///< rad: joint perturbation of a restart
  /// rad: the joints are kept this far inside their range (a posture pressed against a limit
  /// leaves the controller's joint-limit rows no room, e.g. a torso leaning back on its stop).
  double limit_margin = 0.0;
  unsigned seed = 1;
};

struct StancePostureResult {
  Eigen::VectorXd q;
  double max_error = 0.0;  ///< worst position (m) or orientation (rad) error left
  int iterations = 0;
  bool converged = false;
};

/// Starts from `q_reference` (also the posture the joints are pulled to). With `com_xy`, the CoM's
/// horizontal position is one more target (e.g. over the ZMP the contact ratios ask for, so that
/// the robot starts in the balance its plan expects). Throws InputError on a bad q_reference; a
/// target it cannot reach is reported through `converged`/`max_error`.
StancePostureResult solveStancePosture(const Model& model,
                                       const Eigen::VectorXd& q_reference,
                                       const std::vector<PostureTarget>& targets,
                                       const StancePostureSettings& settings = {},
                                       const std::optional<Eigen::Vector2d>& com_xy = {});

}  // namespace mcid
