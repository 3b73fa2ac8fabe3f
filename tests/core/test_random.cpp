// mcid/core/random.hpp: the numbers depend on the standard engines' raw output only (fixed by the
// C++ standard), so they are the same with every standard library; pinned here by golden values,
// checked against the formulas written out independently, and against the distributions' moments.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mcid/core/random.hpp"

namespace mcid {
namespace {

TEST(Random, EnginesFollowTheStandard) {
  // [rand.predef]: the 10000th output of a default-constructed engine.
  std::mt19937 a;
  std::mt19937_64 b;
  a.discard(9999);
  b.discard(9999);
  EXPECT_EQ(a(), 4123659995u);
  EXPECT_EQ(b(), 9981545732273789042ull);
}

TEST(Random, UniformIsTheTop53BitsOfTheRawOutput) {
  std::mt19937_64 engine(7), raw(7);
  std::mt19937 engine32(7), raw32(7);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(uniform01(engine), static_cast<double>(raw() >> 11) / 9007199254740992.0);
    const std::uint64_t hi = raw32(), lo = raw32();
    EXPECT_EQ(uniform01(engine32),
              static_cast<double>(((hi << 32) | lo) >> 11) / 9007199254740992.0);
  }
}

TEST(Random, GoldenValues) {
  // Any change here changes every seeded test, noise stream and terrain: deliberate only.
  std::mt19937_64 u(7);
  EXPECT_EQ(uniform01(u), 0.75438530415285798);
  EXPECT_EQ(uniform01(u), 0.94930120289264419);
  EXPECT_EQ(uniform01(u), 0.11741428103451801);
  std::mt19937 n(42);
  EXPECT_NEAR(standardNormal(n), -0.13826429042077965, 1e-15);
  EXPECT_NEAR(standardNormal(n), 1.5230298574382224, 1e-15);
  EXPECT_NEAR(standardNormal(n), -0.234136968983544, 1e-15);
  std::mt19937 i(7);
  EXPECT_EQ(uniformInt(i, -3, 9), -2);
  EXPECT_EQ(uniformInt(i, -3, 9), -2);
  EXPECT_EQ(uniformInt(i, -3, 9), 3);
}

TEST(Random, UniformRealStaysInItsInterval) {
  std::mt19937 engine(3);
  for (int i = 0; i < 100000; ++i) {
    const double x = uniformReal(engine, -2.0, 0.5);
    ASSERT_GE(x, -2.0);
    ASSERT_LT(x, 0.5);
  }
}

TEST(Random, NormalHasUnitMomentsAndTheGaussianMass) {
  // 200 000 draws: the sample mean, variance and the mass within one σ, each within about 4
  // standard errors of the normal law's values (0, 1, 0.6827).
  constexpr int kDraws = 200000;
  std::mt19937_64 engine(11);
  double sum = 0.0, sum_sq = 0.0;
  int within_one = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double x = normal(engine, 0.0, 1.0);
    sum += x;
    sum_sq += x * x;
    within_one += std::abs(x) < 1.0;
  }
  const double mean = sum / kDraws, variance = sum_sq / kDraws - mean * mean;
  EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(kDraws));
  EXPECT_NEAR(variance, 1.0, 4.0 * std::sqrt(2.0 / kDraws));
  EXPECT_NEAR(static_cast<double>(within_one) / kDraws, std::erf(1.0 / std::sqrt(2.0)),
              4.0 * std::sqrt(0.6827 * 0.3173 / kDraws));
  std::mt19937 shifted(11);
  double shifted_sum = 0.0;
  for (int i = 0; i < 1000; ++i) shifted_sum += normal(shifted, 5.0, 0.01);
  EXPECT_NEAR(shifted_sum / 1000, 5.0, 4.0 * 0.01 / std::sqrt(1000.0));
}

TEST(Random, UniformIntCoversItsRangeEvenly) {
  constexpr int kDraws = 120000;
  std::mt19937 engine(5);
  std::vector<int> count(6, 0);
  for (int i = 0; i < kDraws; ++i) {
    const std::int64_t k = uniformInt(engine, 10, 15);
    ASSERT_GE(k, 10);
    ASSERT_LE(k, 15);
    ++count[static_cast<std::size_t>(k - 10)];
  }
  const double expected = kDraws / 6.0, sigma = std::sqrt(kDraws * (1.0 / 6) * (5.0 / 6));
  for (int c : count) EXPECT_NEAR(c, expected, 4.0 * sigma);
  EXPECT_EQ(uniformInt(engine, 4, 4), 4);
}

}  // namespace
}  // namespace mcid
