// The shipped JVRC-1 model (data/robots/jvrc1/urdf/jvrc1_wbc.urdf): the fixed fingers merge into
// the hands with the exact combined inertia, and the model is the upstream 44-joint URDF with its
// 12 finger joints locked at 0 (M, h and g equal on the remaining coordinates). The hand's
// inertia is summed here by the parallel-axis theorem from the URDF's numbers, independently of
// the parser.
#include <map>

#include "eigen_compare.hpp"
#include "model_test_utils.hpp"
#include <gtest/gtest.h>

#include "mcid/core/errors.hpp"
#include "mcid/model/dynamics.hpp"
#include "mcid/model/frames.hpp"
#include "mcid/model/kinematics.hpp"
#include "mcid/model/urdf_parser.hpp"

namespace mcid::test {
namespace {

std::string upstreamUrdf() {
  return std::string(MCID_SOURCE_ROOT) + "/data/robots/jvrc1/urdf/jvrc1.urdf";
}

const char* const kFingers[] = {"UTHUMB", "LTHUMB", "UINDEX", "LINDEX", "ULITTLE", "LLITTLE"};

TEST(Jvrc1Model, FingersAreFixedAndMergedIntoTheHands) {
  const Model model = buildModelFromUrdf(jvrc1Urdf());
  EXPECT_EQ(model.jointCount(), 32);
  EXPECT_NEAR(model.totalMass(), 62.4, 1e-12);
  for (const char* side : {"L_", "R_"}) {
    for (const char* finger : kFingers) {
      const std::string joint = std::string(side) + finger;
      EXPECT_THROW(model.jointIndex(joint), ModelError) << joint;
      EXPECT_EQ(model.frame(model.frameIndex(joint + "_S")).body,
                model.bodyIndex(std::string(side) + "WRIST_Y_S"));
    }
  }
}

TEST(Jvrc1Model, HandInertiaIsTheExactSumOfWristAndFingers) {
  const Model model = buildModelFromUrdf(jvrc1Urdf());
  for (const double side : {1.0, -1.0}) {  // left, right (mirrored in y)
    // From jvrc1.urdf: the wrist-yaw link (0.5 kg) and six 0.2 kg phalanxes whose frames are
    // unrotated; each phalanx's centre of mass is 0.015 m below its joint, the lower ones' joints
    // 0.045 m below the upper ones'.
    struct Part {
      double mass;
      Eigen::Vector3d com;
      Eigen::Vector3d inertia_diagonal;
    };
    const Eigen::Vector3d finger_inertia(6.16666666667e-05, 6.16666666667e-05, 2.66666666667e-05);
    std::vector<Part> parts{{0.5, {0.0, -0.01 * side, -0.06}, {0.0004625, 0.0007625, 0.0004625}}};
    for (const Eigen::Vector3d& base :
         {Eigen::Vector3d(0.0, -0.033 * side, -0.084), Eigen::Vector3d(0.025, 0.016 * side, -0.084),
          Eigen::Vector3d(-0.025, 0.016 * side, -0.084)}) {
      parts.push_back({0.2, base + Eigen::Vector3d(0, 0, -0.015), finger_inertia});
      parts.push_back({0.2, base + Eigen::Vector3d(0, 0, -0.045 - 0.015), finger_inertia});
    }
    double mass = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (const Part& p : parts) mass += p.mass, moment += p.mass * p.com;
    const Eigen::Vector3d com = moment / mass;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (const Part& p : parts) {
      const Eigen::Vector3d d = p.com - com;
      inertia += Eigen::Matrix3d(p.inertia_diagonal.asDiagonal()) +
                 p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    const SpatialInertia& hand =
        model.body(model.bodyIndex(side > 0 ? "L_WRIST_Y_S" : "R_WRIST_Y_S")).inertia;
    EXPECT_NEAR(hand.mass, 1.7, 1e-14);
    // The URDF's joint origins carry 1e-16..2e-15 m round-off that the sum above leaves out.
    EXPECT_TRUE(nearAbs(hand.com, com, 1e-14)) << hand.com.transpose() << " vs " << com.transpose();
    EXPECT_TRUE(nearAbs(hand.inertia, inertia, 1e-16)) << hand.inertia << "\nvs\n" << inertia;
  }
}

TEST(Jvrc1Model, EqualsTheUpstreamUrdfWithFingersLockedAtZero) {
  const Model shipped = buildModelFromUrdf(jvrc1Urdf());
  const Model upstream = buildModelFromUrdf(upstreamUrdf());
  ASSERT_EQ(upstream.jointCount(), 44);
  // The shipped coordinates inside the upstream ones: base, then joints by name.
  std::vector<int> v_index, q_index;
  for (int k = 0; k < 6; ++k) v_index.push_back(k);
  for (int k = 0; k < 7; ++k) q_index.push_back(k);
  for (JointIndex j = 0; j < shipped.jointCount(); ++j) {
    const JointIndex u = upstream.jointIndex(shipped.joint(j).name);
    v_index.push_back(6 + u);
    q_index.push_back(7 + u);
  }
  Data ds(shipped), du(upstream);
  SeededRng rng(21);
  MaxError eM("JVRC-1 locked fingers M"), eh("h"), eg("g"), ef("frames");
  for (int k = 0; k < 10; ++k) {
    const State s = randomState(shipped, rng);
    Eigen::VectorXd qu = neutralConfiguration(upstream), vu = Eigen::VectorXd::Zero(upstream.nv());
    for (std::size_t i = 0; i < q_index.size(); ++i) qu[q_index[i]] = s.q[static_cast<int>(i)];
    for (std::size_t i = 0; i < v_index.size(); ++i) vu[v_index[i]] = s.v[static_cast<int>(i)];
    forwardKinematics(shipped, ds, s.q, s.v);
    forwardKinematics(upstream, du, qu, vu);
    computeMassMatrix(shipped, ds);
    computeMassMatrix(upstream, du);
    computeBias(shipped, ds);
    computeBias(upstream, du);
    computeGravity(shipped, ds);
    computeGravity(upstream, du);
    const int n = shipped.nv();
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd h(n), g(n);
    for (int r = 0; r < n; ++r) {
      h[r] = du.h[v_index[r]];
      g[r] = du.g[v_index[r]];
      for (int c = 0; c < n; ++c) M(r, c) = du.M(v_index[r], v_index[c]);
    }
    EXPECT_LE(eM.relative(ds.M, M), 1e-13) << "state " << k;
    EXPECT_LE(eh.relative(ds.h, h), 1e-13) << "state " << k;
    EXPECT_LE(eg.relative(ds.g, g), 1e-13) << "state " << k;
    for (const char* frame : {"l_sole", "r_sole", "l_palm", "r_palm", "lhsensor", "gsensor"}) {
      if (!upstream.hasFrame(frame)) continue;  // the added frames exist in the shipped model only
      EXPECT_LE(ef.relative(framePose(shipped, ds, shipped.frameIndex(frame)).translation,
                            framePose(upstream, du, upstream.frameIndex(frame)).translation),
                1e-14);
    }
  }
}

TEST(Jvrc1Model, SurfaceFramesAreWhereTheRsdfAndTheFingertipsPutThem) {
  const Model model = buildModelFromUrdf(jvrc1Urdf());
  const Frame& sole = model.frame(model.frameIndex("l_sole"));
  EXPECT_EQ(sole.body, model.bodyIndex("L_ANKLE_P_S"));
  EXPECT_TRUE(nearAbs(
      sole.placement.translation,
      Eigen::Vector3d(0.030310330912470818, -0.001216750591993332, -0.10773589462041855), 1e-15));
  const Frame& palm = model.frame(model.frameIndex("r_palm"));
  EXPECT_EQ(palm.body, model.bodyIndex("R_WRIST_Y_S"));
  // 0.084 + 0.045 below the wrist to the lower phalanx's joint, + 0.036 to its tip (its hull).
  EXPECT_TRUE(nearAbs(palm.placement.translation, Eigen::Vector3d(0, 0.0085, -0.165), 1e-15));
  EXPECT_TRUE(palm.placement.rotation.isIdentity(0.0));
}

}  // namespace
}  // namespace mcid::test
