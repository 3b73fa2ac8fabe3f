// Spatial algebra (model/spatial.hpp): the motion and force cross products against their explicit
// 6 × 6 matrices, their duality (power is invariant: (V ×* F)ᵀ M = −Fᵀ (V × M)), and the
// distinct Motion / Force types (a force cannot be passed where a motion belongs).
#include <type_traits>

#include "eigen_compare.hpp"
#include "seeded_rng.hpp"
#include <gtest/gtest.h>

#include "mcid/model/spatial.hpp"

namespace mcid::test {
namespace {

static_assert(!std::is_convertible_v<Vector6d, Motion> && !std::is_convertible_v<Vector6d, Force>,
              "a 6-vector becomes a Motion or a Force only explicitly");
static_assert(!std::is_constructible_v<Force, Motion> && !std::is_constructible_v<Motion, Force>,
              "a Motion is never a Force");
static_assert(!std::is_invocable_v<decltype(&crossForce), Force, Force> &&
                  !std::is_invocable_v<decltype(&crossForce), Force, Motion>,
              "crossForce takes a motion and a force, in that order");
static_assert(!std::is_invocable_v<decltype(&crossMotion), Motion, Force>,
              "crossMotion takes two motions");

/// [[ω×, v×], [0, ω×]] for V = [v; ω] (linear first): the matrix of M ↦ V × M.
Matrix6d crossMotionMatrix(const Vector6d& V) {
  Matrix6d X = Matrix6d::Zero();
  X.topLeftCorner<3, 3>() = skew(V.tail<3>());
  X.topRightCorner<3, 3>() = skew(V.head<3>());
  X.bottomRightCorner<3, 3>() = skew(V.tail<3>());
  return X;
}

TEST(Spatial, CrossProductsMatchTheirMatrices) {
  SeededRng rng(3);
  for (int k = 0; k < 100; ++k) {
    const Vector6d V = rng.uniformVector(6), M = rng.uniformVector(6), F = rng.uniformVector(6);
    EXPECT_TRUE(nearAbs(crossMotion(Motion(V), Motion(M)).vector, crossMotionMatrix(V) * M, 1e-14));
    // V ×* = −(V ×)ᵀ.
    EXPECT_TRUE(nearAbs(crossForce(Motion(V), Force(F)).vector,
                        -crossMotionMatrix(V).transpose() * F, 1e-14));
  }
}

TEST(Spatial, PowerIsInvariantUnderTheCrossProducts) {
  SeededRng rng(5);
  for (int k = 0; k < 100; ++k) {
    const Motion V(rng.uniformVector(6)), M(rng.uniformVector(6));
    const Force F(rng.uniformVector(6));
    // d/dt (Fᵀ M) = 0 for F, M moving with the same body: (V ×* F)ᵀ M + Fᵀ (V × M) = 0.
    EXPECT_NEAR(power(crossForce(V, F), M) + power(F, crossMotion(V, M)), 0.0, 1e-14);
    EXPECT_TRUE(nearAbs(crossMotion(V, V).vector, Vector6d::Zero(), 1e-15));
  }
}

}  // namespace
}  // namespace mcid::test
