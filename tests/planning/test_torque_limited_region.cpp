// Feasible regions with joint-torque limits at a fixed posture (jet-leg style), on TALOS in its
// default posture with both soles and both palms in contact.
#include "eigen_compare.hpp"
#include "independent_static_lp.hpp"
#include "seeded_rng.hpp"
#include <gtest/gtest.h>

#include "mcid/config/paths.hpp"
#include "mcid/config/robot_config_loader.hpp"
#include "mcid/model/configuration.hpp"
#include "mcid/model/jacobians.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/robot_model.hpp"
#include "mcid/model/spatial.hpp"
#include "mcid/model/urdf_parser.hpp"
#include "mcid/planning/joint_torque_limits.hpp"

namespace mcid::test {
namespace {

struct Talos {
  RobotConfig config = config::loadRobotConfig(config::defaultRobotConfigPath());
  Model model = buildRobotModel(config);
  Data data{model};
  Eigen::VectorXd q = defaultPosture();

  Eigen::VectorXd defaultPosture() const {
    Eigen::VectorXd q0 = neutralConfiguration(model);
    q0[2] = config.default_base_height;
    for (const auto& [joint, angle] : config.default_posture)
      q0[7 + model.jointIndex(joint)] = angle;
    return q0;
  }
  StaticStance stance(bool torque, double fraction = 1.0) {
    return stanceAtPosture(model, data, q, config.surfaces, {torque, fraction});
  }
};

bool isSubset(const Polygon2d& inner, const Polygon2d& outer, double tol = 1e-6) {
  for (const auto& v : inner)
    if (!contains(outer, v, tol)) return false;
  return true;
}

}  // namespace

// The rows are τ = g_θ − Σ J_lᵀ F_l: checked against the virtual work of each wrench on finite
// displacements of the contact frames (central differences, h = 1e-6, tolerance 1e-6 N·m). The
// wrenches are taken about points away from the frame origins, to exercise the shift.
TEST(TorqueLimitedRegion, RowsAreTheVirtualWorkOfTheWrenches) {
  Talos t;
  StaticStance s = t.stance(true);
  SeededRng rng(11);
  std::vector<FrameIndex> frames;
  for (std::size_t l = 0; l < s.contacts.size(); ++l) {
    frames.push_back(t.model.frameIndex(t.config.surfaces[l].frame));
    s.contacts[l].p_WS += rng.uniformVector(3, -0.05, 0.05);
  }
  const WrenchLimits w = jointTorqueLimits(t.model, t.data, frames, s.contacts);
  ASSERT_EQ(w.A.rows(), t.model.jointCount());  // every TALOS joint has an effort limit
  const Eigen::VectorXd F = rng.uniformVector(6 * static_cast<int>(s.contacts.size()), -50.0, 50.0);
  const Eigen::VectorXd g = t.data.g.tail(t.model.jointCount());
  const Eigen::VectorXd tau_rows = g + w.A * F;  // w.A F = −(Jᵀ F)_θ
  const double h = 1e-6;
  Data d(t.model);
  for (int j = 0; j < t.model.jointCount(); ++j) {
    double work = 0.0;  // Σ_l F_l · dX_l/dq_j, wrench about p_WS
    for (std::size_t l = 0; l < s.contacts.size(); ++l) {
      const FrameIndex f = t.model.frameIndex(t.config.surfaces[l].frame);
      Transform X[2];
      for (int side = 0; side < 2; ++side) {
        Eigen::VectorXd qs = t.q;
        qs[7 + j] += side == 0 ? -h : h;
        forwardKinematics(t.model, d, qs);
        X[side] = d.body_pose[t.model.frame(f).body] * t.model.frame(f).placement;
      }
      // The point of the frame that sits at p_WS at the posture, and the frame's rotation.
      const Transform X_nominal =
          t.data.body_pose[t.model.frame(f).body] * t.model.frame(f).placement;
      const Eigen::Vector3d p_local = X_nominal.inverse().apply(s.contacts[l].p_WS);
      const Eigen::Vector3d dp = (X[1].apply(p_local) - X[0].apply(p_local)) / (2 * h);
      const Eigen::AngleAxisd dR(X[1].rotation * X[0].rotation.transpose());
      const Eigen::Vector3d dtheta = dR.angle() * dR.axis() / (2 * h);
      work += F.segment<3>(6 * l).dot(dp) + F.segment<3>(6 * l + 3).dot(dtheta);
    }
    EXPECT_NEAR(tau_rows[j], g[j] - work, 1e-6) << t.model.jointNames()[j];
  }
}

TEST(TorqueLimitedRegion, LimitsShrinkTheRegionMonotonically) {
  Talos t;
  const FeasibleRegion friction_only = computeFeasibleRegion(t.stance(false));
  ASSERT_EQ(friction_only.status, RegionStatus::kOk);
  // Limits that can never bind leave the region as it is.
  const FeasibleRegion loose = computeFeasibleRegion(t.stance(true, 1e6));
  EXPECT_LT(hausdorffDistance(loose.vertices, friction_only.vertices), 1e-6);
  Polygon2d previous = friction_only.vertices;
  double previous_area = friction_only.area();
  for (double fraction : {1.0, 0.5, 0.25}) {
    const FeasibleRegion r = computeFeasibleRegion(t.stance(true, fraction));
    ASSERT_EQ(r.status, RegionStatus::kOk) << fraction;
    EXPECT_TRUE(isSubset(r.vertices, previous)) << fraction;
    EXPECT_LT(r.area(), previous_area - 1e-4) << fraction;
    previous = r.vertices;
    previous_area = r.area();
  }
}

// 1 cm inside the torque-limited region is feasible and 1 cm outside is not, by the oracle LP
// with vertex forces and torque rows from the vertices' point Jacobians.
TEST(TorqueLimitedRegion, MembershipAgreesWithIndependentLp) {
  Talos t;
  const StaticStance s = t.stance(true);
  const FeasibleRegion r = computeFeasibleRegion(s);
  ASSERT_EQ(r.status, RegionStatus::kOk);
  VertexTorqueRows rows;
  const int n_joints = t.model.jointCount();
  rows.gravity_torque = t.data.g.tail(n_joints);
  rows.limit = t.model.effortLimits();
  Eigen::MatrixXd J(6, t.model.nv());
  for (std::size_t l = 0; l < s.contacts.size(); ++l) {
    const FrameIndex f = t.model.frameIndex(t.config.surfaces[l].frame);
    frameJacobian(t.model, t.data, f, J);
    for (std::size_t k = 0; k < s.contacts[l].vertices.size(); ++k) {
      const Eigen::Vector3d r_k = s.contacts[l].vertexInWorld(k) - s.contacts[l].p_WS;
      // Velocity of the vertex point: v_o + ω × r.
      rows.vertex_jacobians.push_back(J.topRows<3>().rightCols(n_joints) -
                                      skew(r_k) * J.bottomRows<3>().rightCols(n_joints));
    }
  }
  const Polygon2d inside = offsetConvexPolygon(r.vertices, -0.01);
  const Polygon2d outside = offsetConvexPolygon(r.vertices, 0.01);
  for (std::size_t i = 0; i < r.vertices.size(); ++i) {
    EXPECT_TRUE(independentlyFeasible(s, inside[i], &rows)) << inside[i].transpose();
    EXPECT_FALSE(independentlyFeasible(s, outside[i], &rows)) << outside[i].transpose();
  }
  // Without the torque rows the oracle accepts points beyond the torque-limited region.
  bool wider = false;
  for (const auto& p : outside) wider = wider || independentlyFeasible(s, p);
  EXPECT_TRUE(wider);
}

// The torque-limited region (30 joint-torque rows) is the same polygon from mcid's dense simplex
// in angular sweep (the default) as from GLPK refining largest-uncertainty first (the engine and
// order before the dense simplex), to 1e-9 m, with the same vertices.
TEST(TorqueLimitedRegion, DenseSimplexMatchesGlpk) {
  Talos t;
  for (double fraction : {1.0, 0.6, 0.3}) {
    const StaticStance s = t.stance(true, fraction);
    FeasibleRegionSettings glpk;
    glpk.lp_backend = LpBackend::kGlpk;
    glpk.edge_order = EdgeOrder::kLargestUncertainty;
    const FeasibleRegion reference = computeFeasibleRegion(s, glpk);
    const FeasibleRegion r = computeFeasibleRegion(s);
    ASSERT_EQ(reference.status, RegionStatus::kOk) << fraction;
    ASSERT_EQ(r.status, RegionStatus::kOk) << fraction;
    EXPECT_LT(hausdorffDistance(r.vertices, reference.vertices), 1e-9) << fraction;
    EXPECT_EQ(r.vertices.size(), reference.vertices.size()) << fraction;
    EXPECT_GT(r.lp_count, 60) << fraction;
  }
}

}  // namespace mcid::test
