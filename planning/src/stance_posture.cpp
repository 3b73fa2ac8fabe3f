#include "mcid/planning/stance_posture.hpp"

#include <limits>
#include <random>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "mcid/core/errors.hpp"
#include "mcid/core/random.hpp"
#include "mcid/model/com.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"

namespace mcid {

namespace {

StancePostureResult descend(const Model& model,
                            const Eigen::VectorXd& q_reference,
                            const Eigen::VectorXd& q_start,
                            const std::vector<PostureTarget>& targets,
                            const StancePostureSettings& settings,
                            const std::optional<Eigen::Vector2d>& com_xy) {
  const int nv = model.nv(), nj = model.jointCount();
  const int frame_rows = 6 * static_cast<int>(targets.size());
  const int rows = frame_rows + (com_xy ? 2 : 0);
  Data data(model);
  StancePostureResult result;
  result.q = q_start;
  // The joint range the IK may use: each limit pulled in by the margin (never past the middle).
  const Eigen::VectorXd mid = 0.5 * (model.lowerPositionLimits() + model.upperPositionLimits());
  const Eigen::VectorXd lower =
      (model.lowerPositionLimits().array() + settings.limit_margin).min(mid.array()).matrix();
  const Eigen::VectorXd upper =
      (model.upperPositionLimits().array() - settings.limit_margin).max(mid.array()).matrix();
  for (int j = 0; j < nj; ++j) result.q[7 + j] = std::clamp(result.q[7 + j], lower[j], upper[j]);
  Eigen::MatrixXd J(rows, nv), Jf(6, nv);
  Eigen::VectorXd e(rows);
  double last_step = std::numeric_limits<double>::infinity();
  for (result.iterations = 0; result.iterations < settings.max_iterations; ++result.iterations) {
    forwardKinematics(model, data, result.q);
    for (std::size_t k = 0; k < targets.size(); ++k) {
      const Transform X = framePose(model, data, targets[k].frame);
      const Eigen::AngleAxisd aa(targets[k].pose.rotation * X.rotation.transpose());
      e.segment<3>(6 * static_cast<int>(k)) = targets[k].pose.translation - X.translation;
      e.segment<3>(6 * static_cast<int>(k) + 3) = aa.angle() * aa.axis();
      frameJacobian(model, data, targets[k].frame, Jf);
      J.middleRows(6 * static_cast<int>(k), 6) = Jf;
    }
    if (com_xy) {
      computeCenterOfMass(model, data);
      computeComJacobian(model, data);
      e.tail<2>() = *com_xy - data.com_position.head<2>();
      J.bottomRows<2>() = data.J_com.topRows<2>();
    }
    result.max_error = rows > 0 ? e.cwiseAbs().maxCoeff() : 0.0;
    result.converged = result.max_error < settings.tolerance;
    // Done when the poses are reached and the pull towards the reference posture has settled
    // too (stopping at the first pose match would leave the base tilted wherever it was then).
    if (result.converged && last_step < settings.tolerance) break;
    // Damped least squares on the pose errors, with the pull towards the reference posture in
    // the task's null space (so it never trades pose accuracy), over the degrees of freedom not
    // pressed against a joint limit.
    Eigen::VectorXd free = Eigen::VectorXd::Ones(nv), delta(nv);
    for (int pass = 0; pass < 3; ++pass) {
      const Eigen::MatrixXd Jf = J * free.asDiagonal();
      Eigen::MatrixXd G = Jf * Jf.transpose();
      G.diagonal().array() += settings.damping;
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(G);
      Eigen::VectorXd pull = Eigen::VectorXd::Zero(nv);
      pull.tail(nj) = settings.posture_weight * (q_reference.tail(nj) - result.q.tail(nj));
      // ... and the base upright as in the reference (its position stays free).
      const Eigen::Quaterniond base_ref(q_reference.segment<4>(3)), base(result.q.segment<4>(3));
      const Eigen::AngleAxisd tilt(base_ref * base.inverse());
      pull.segment<3>(3) = tilt.angle() * tilt.axis();  // fully: the base is kept upright first
      pull = free.asDiagonal() * pull;
      delta = Jf.transpose() * ldlt.solve(e) + pull - Jf.transpose() * ldlt.solve(Jf * pull);
      bool blocked = false;
      for (int j = 0; j < nj; ++j) {
        const double qj = result.q[7 + j], d = delta[6 + j];
        if (free[6 + j] > 0.0 &&
            ((qj <= lower[j] + 1e-9 && d < 0.0) || (qj >= upper[j] - 1e-9 && d > 0.0))) {
          free[6 + j] = 0.0;
          blocked = true;
        }
      }
      if (!blocked) break;
    }
    // Trust region: no component of the step beyond 0.2 (m or rad).
    const double scale = std::min(1.0, 0.2 / std::max(1e-12, delta.cwiseAbs().maxCoeff()));
    last_step = scale * delta.cwiseAbs().maxCoeff();
    integrate(model, result.q, scale * delta, 1.0, result.q);
    for (int j = 0; j < nj; ++j) result.q[7 + j] = std::clamp(result.q[7 + j], lower[j], upper[j]);
  }
  return result;
}

}  // namespace

StancePostureResult solveStancePosture(const Model& model,
                                       const Eigen::VectorXd& q_reference,
                                       const std::vector<PostureTarget>& targets,
                                       const StancePostureSettings& settings,
                                       const std::optional<Eigen::Vector2d>& com_xy) {
  checkConfiguration(model, q_reference, "stance posture: q_reference");
  MCID_THROW_UNLESS(model.hasFloatingBase(), InputError, "stance posture: needs a floating base");
  // Joint limits make local minima: restart from seeded perturbations of the reference posture
  // and keep the best.
  std::mt19937 rng(settings.seed);
  StancePostureResult best = descend(model, q_reference, q_reference, targets, settings, com_xy);
  for (int r = 0; r < settings.restarts && !best.converged; ++r) {
    Eigen::VectorXd start = q_reference;
    for (int j = 0; j < model.jointCount(); ++j)
      start[7 + j] = std::clamp(
          start[7 + j] + uniformReal(rng, -settings.restart_spread, settings.restart_spread),
          model.lowerPositionLimits()[j], model.upperPositionLimits()[j]);
    StancePostureResult trial = descend(model, q_reference, start, targets, settings, com_xy);
    if (trial.max_error < best.max_error) best = std::move(trial);
  }
  return best;
}

}  // namespace mcid
