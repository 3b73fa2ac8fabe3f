#include "mcid/planning/plan_feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "mcid/core/errors.hpp"
#include "mcid/model/com.hpp"
#include "mcid/model/data.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/optimization/glpk_lp_solver.hpp"
#include "mcid/planning/hold_plan.hpp"
#include "mcid/planning/joint_torque_limits.hpp"

namespace mcid {

namespace {

// The robot's surface config of plan contact `c`.
const ContactSurfaceConfig& surfaceOf(const RobotConfig& robot, const ContactPlan& plan, int c) {
  const int s = robot.surfaceIndex(plan.contacts[c].name);
  MCID_THROW_UNLESS(s >= 0, InputError, "plan feasibility: plan '", plan.name, "' uses contact '",
                    plan.contacts[c].name, "', which is not a surface of robot '", robot.name, "'");
  return robot.surfaces[static_cast<std::size_t>(s)];
}

// τ = g − map F and the worst |τ_j| / τ̄_j.
JointLoad loadOf(const Model& model,
                 const Eigen::VectorXd& g,
                 const Eigen::MatrixXd& map,
                 const std::vector<Vector6d>& wrenches,
                 double vertical_total) {
  JointLoad out;
  out.valid = true;
  out.wrenches = wrenches;
  Eigen::VectorXd F(6 * static_cast<Eigen::Index>(wrenches.size()));
  out.vertical_share.resize(static_cast<Eigen::Index>(wrenches.size()));
  for (std::size_t l = 0; l < wrenches.size(); ++l) {
    F.segment<6>(6 * static_cast<Eigen::Index>(l)) = wrenches[l];
    out.vertical_share[static_cast<Eigen::Index>(l)] = wrenches[l].z() / vertical_total;
  }
  out.torque = g - map * F;
  for (int j = 0; j < model.jointCount(); ++j) {
    const double limit = model.effortLimits()[j];
    if (!std::isfinite(limit) || limit <= 0.0) continue;
    const double r = std::abs(out.torque[j]) / limit;
    if (r > out.worst_ratio) {
      out.worst_ratio = r;
      out.worst_joint = j;
    }
  }
  return out;
}

// |e_aᵀ J_G N| per world axis a, N the null-space projector of the contacts' Jacobians at q.
Eigen::Vector3d comMobility(const Model& model,
                            Data& data,
                            const Eigen::VectorXd& q,
                            const std::vector<FrameIndex>& frames) {
  forwardKinematics(model, data, q);
  computeComJacobian(model, data);
  const int nv = model.nv();
  Eigen::MatrixXd Jc(6 * static_cast<Eigen::Index>(frames.size()), nv);
  for (std::size_t l = 0; l < frames.size(); ++l)
    frameJacobian(model, data, frames[l], Jc.middleRows(6 * static_cast<Eigen::Index>(l), 6));
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jc, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  int rank = 0;
  while (rank < sv.size() && sv[rank] > 1e-9 * std::max(1.0, sv[0])) ++rank;
  // N = V_0 V_0ᵀ with V_0 the right singular vectors of the zero singular values: |J N| = |J V_0|.
  const Eigen::MatrixXd null_basis = svd.matrixV().rightCols(nv - rank);
  return (data.J_com * null_basis).rowwise().norm();
}

// True if f lies in the pyramid |f·t_x| + |f·t_y| ≤ μ f·n (the span of the eq. 3 generators).
bool inPyramid(const ContactSurface& s, const Eigen::Vector3d& f) {
  const double fn = s.R_WS.col(2).dot(f);
  return std::abs(s.R_WS.col(0).dot(f)) + std::abs(s.R_WS.col(1).dot(f)) <=
         s.friction * fn + 1e-9 * (1.0 + f.norm());
}

// min t s.t. Σ W_l(c) λ_l = [m (c̈ + g ẑ); 0], f_z,l = σ_z,l m (g + z̈), λ ≥ 0,
//            |g_j − (map W λ)_j| ≤ t τ̄_j.
JointLoad bestLoad(const Model& model,
                   const Eigen::VectorXd& g,
                   const Eigen::MatrixXd& map,
                   const std::vector<ContactSurface>& surfaces,
                   const std::vector<double>& sigma_z,
                   const Eigen::Vector3d& com,
                   const Eigen::Vector3d& total_force,
                   double effort_fraction) {
  const int L = static_cast<int>(surfaces.size());
  std::vector<Eigen::MatrixXd> W_com, W_own;
  int n_lambda = 0;
  for (const ContactSurface& s : surfaces) {
    W_com.push_back(contactWrenchMatrix(s, com));
    W_own.push_back(contactWrenchMatrix(s, s.p_WS));
    n_lambda += s.generatorCount();
  }
  // Stacked wrenches about each p_WS as a function of λ, and the torques they cause.
  Eigen::MatrixXd F_of_lambda = Eigen::MatrixXd::Zero(6 * L, n_lambda);
  for (int l = 0, col = 0; l < L; col += surfaces[l].generatorCount(), ++l)
    F_of_lambda.block(6 * l, col, 6, surfaces[l].generatorCount()) = W_own[l];
  const Eigen::MatrixXd tau_of_lambda = -map * F_of_lambda;  // τ = g + tau_of_lambda λ

  std::vector<int> limited;
  for (int j = 0; j < model.jointCount(); ++j)
    if (std::isfinite(model.effortLimits()[j]) && model.effortLimits()[j] > 0.0)
      limited.push_back(j);
  const int n = n_lambda + 1;  // λ, t
  const int rows = 6 + L + 2 * static_cast<int>(limited.size());
  LpProblem lp;
  lp.A = Eigen::MatrixXd::Zero(rows, n);
  lp.row_lower.resize(rows);
  lp.row_upper.resize(rows);
  for (int l = 0, col = 0; l < L; col += surfaces[l].generatorCount(), ++l) {
    lp.A.block(0, col, 6, surfaces[l].generatorCount()) = W_com[l];
    lp.A.block(6 + l, col, 1, surfaces[l].generatorCount()) = W_own[l].row(2);
    lp.row_lower[6 + l] = lp.row_upper[6 + l] = sigma_z[l] * total_force.z();
  }
  lp.row_lower.head<3>() = lp.row_upper.head<3>() = total_force;
  lp.row_lower.segment<3>(3).setZero();
  lp.row_upper.segment<3>(3).setZero();
  for (std::size_t k = 0; k < limited.size(); ++k) {
    const int j = limited[k];
    const double limit = effort_fraction * model.effortLimits()[j];
    const int r = 6 + L + 2 * static_cast<int>(k);
    // g_j + a λ − t τ̄ ≤ 0  and  g_j + a λ + t τ̄ ≥ 0.
    lp.A.row(r).head(n_lambda) = tau_of_lambda.row(j);
    lp.A(r, n_lambda) = -limit;
    lp.row_lower[r] = -kLpInfinity;
    lp.row_upper[r] = -g[j];
    lp.A.row(r + 1).head(n_lambda) = tau_of_lambda.row(j);
    lp.A(r + 1, n_lambda) = limit;
    lp.row_lower[r + 1] = -g[j];
    lp.row_upper[r + 1] = kLpInfinity;
  }
  lp.col_lower = Eigen::VectorXd::Zero(n);
  lp.col_upper = Eigen::VectorXd::Constant(n, kLpInfinity);
  lp.objective = Eigen::VectorXd::Zero(n);
  lp.objective[n_lambda] = 1.0;
  GlpkLpSolver solver;
  solver.setup(lp);
  const LpResult& r = solver.solve();
  if (r.status != LpStatus::kOptimal) return {};
  const Eigen::VectorXd F = F_of_lambda * r.x.head(n_lambda);
  std::vector<Vector6d> wrenches(static_cast<std::size_t>(L));
  for (int l = 0; l < L; ++l) wrenches[static_cast<std::size_t>(l)] = F.segment<6>(6 * l);
  return loadOf(model, g, map, wrenches, total_force.z());  // ratios to the full rating
}

}  // namespace

std::vector<PhaseFeasibility> analysePlanFeasibility(const Model& model,
                                                     const RobotConfig& robot,
                                                     const ContactPlan& plan,
                                                     const CentroidalReference& reference,
                                                     const PlanFeasibilitySettings& settings) {
  validatePlan(plan);
  MCID_THROW_UNLESS(model.hasFloatingBase(), InputError,
                    "plan feasibility: the model needs a floating base");
  MCID_THROW_UNLESS(settings.effort_fraction > 0.0 && settings.effort_fraction <= 1.0, InputError,
                    "plan feasibility: effort_fraction must be in (0, 1], got ",
                    settings.effort_fraction);
  MCID_THROW_UNLESS(settings.margin_sample_period > 0.0, InputError,
                    "plan feasibility: margin_sample_period must be > 0");
  for (int c = 0; c < static_cast<int>(plan.contacts.size()); ++c) surfaceOf(robot, plan, c);
  const double mass = model.totalMass();
  const int nj = model.jointCount();
  Data data(model);
  Eigen::VectorXd q = defaultStandingConfiguration(model, robot);
  std::vector<PhaseFeasibility> out;
  for (int k = 0; k < static_cast<int>(plan.phases.size()); ++k) {
    const ContactPhase& phase = plan.phases[k];
    PhaseFeasibility pf;
    pf.phase = k;
    pf.start = plan.phaseStart(k);
    pf.duration = phase.duration;
    const double t_end = pf.start + phase.duration;
    CentroidalState cs;
    reference.sample(t_end, cs);
    pf.com = cs.com;
    pf.com_acceleration = cs.com_acceleration;

    // Posture: active contacts at their placements, CoM over the plan's, from the last posture.
    std::vector<PostureTarget> targets;
    std::vector<ContactSurfaceConfig> surfaces;
    for (const PhaseContact& pc : phase.contacts) {
      pf.contacts.push_back(pc.contact);
      ContactSurfaceConfig s = surfaceOf(robot, plan, pc.contact);
      s.vertices = plan.contacts[pc.contact].vertices;
      s.friction = plan.contacts[pc.contact].friction;
      targets.push_back({model.frameIndex(s.frame), Transform{pc.R_WS, pc.p_WS}});
      surfaces.push_back(std::move(s));
    }
    const StancePostureResult ik =
        solveStancePosture(model, q, targets, settings.ik, Eigen::Vector2d(cs.com.head<2>()));
    pf.q = ik.q;
    pf.reached = ik.converged;
    pf.ik_error = ik.max_error;
    pf.joint_range_margin = std::numeric_limits<double>::infinity();
    for (int j = 0; j < nj; ++j) {
      const double m = std::min(ik.q[7 + j] - model.lowerPositionLimits()[j],
                                model.upperPositionLimits()[j] - ik.q[7 + j]);
      if (m < pf.joint_range_margin) {
        pf.joint_range_margin = m;
        pf.joint_range_joint = j;
      }
    }
    q = ik.q;
    std::vector<FrameIndex> frames;
    for (const auto& s : surfaces) frames.push_back(model.frameIndex(s.frame));
    pf.com_mobility = comMobility(model, data, q, frames);

    // Regions at that posture, with and without the torque rows.
    PostureStanceOptions options;
    options.effort_fraction = settings.effort_fraction;
    const StaticStance stance = stanceAtPosture(model, data, q, surfaces, options);
    pf.region = computeFeasibleRegion(stance);
    StaticStance friction_only = stance;
    friction_only.wrench_limits = {};
    pf.friction_region_area = computeFeasibleRegion(friction_only).area();
    pf.com_margin = std::numeric_limits<double>::infinity();
    const bool has_region = pf.region.status == RegionStatus::kOk && pf.region.vertices.size() >= 3;
    for (double t = pf.start; t <= t_end + 1e-9; t += settings.margin_sample_period) {
      CentroidalState s;
      reference.sample(t, s);
      const double d = has_region ? -signedDistance(pf.region.vertices, s.com.head<2>())
                                  : -std::numeric_limits<double>::infinity();
      pf.com_margin = std::min(pf.com_margin, d);
    }

    // Loads: the plan's wrenches σ ⊙ f_0 at the desired CoPs, and the best with its σ_z.
    const Eigen::MatrixXd map = contactTorqueMap(model, data, frames, stance.contacts);
    const Eigen::VectorXd g = data.g.tail(nj);
    const Eigen::Vector3d f0 =
        mass * (cs.com_acceleration + Eigen::Vector3d(0.0, 0.0, plan.gravity));
    std::vector<Vector6d> planned;
    std::vector<double> sigma_z;
    pf.planned_in_pyramids = true;
    for (std::size_t l = 0; l < phase.contacts.size(); ++l) {
      const PhaseContact& pc = phase.contacts[l];
      const Eigen::Vector3d f = pc.ratio.cwiseProduct(f0);
      const Eigen::Vector3d cop = pc.copInWorld();
      Vector6d F;
      F << f, (cop - pc.p_WS).cross(f);
      planned.push_back(F);
      sigma_z.push_back(pc.ratio.z());
      pf.planned_in_pyramids = pf.planned_in_pyramids && inPyramid(stance.contacts[l], f);
    }
    pf.planned = loadOf(model, g, map, planned, f0.z());
    pf.best =
        bestLoad(model, g, map, stance.contacts, sigma_z, cs.com, f0, settings.effort_fraction);
    out.push_back(std::move(pf));
  }
  return out;
}

}  // namespace mcid
