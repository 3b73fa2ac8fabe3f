#pragma once
// Random numbers that are the same with every standard library. The C++ standard fixes the output
// sequence of the engines (std::mt19937, std::mt19937_64: their 10000th output is specified) but
// not the algorithms of std::uniform_real_distribution, std::normal_distribution and the like:
// libstdc++, libc++ and MSVC give different numbers for the same seed. mcid therefore draws from
// a standard engine's raw output through the functions below, so that a seeded test, a seeded
// sensor-noise stream or a seeded terrain is the same everywhere.
//
// The only floating-point functions used are exact ones (+, −, ×, ÷, sqrt) and std::log (normal
// only), which glibc and the other mainstream libms round correctly for these arguments.

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace mcid {

/// A standard engine producing all 32 or all 64 bits (mt19937, mt19937_64).
template <class Engine>
concept FullRangeEngine = Engine::min()
== 0 && (Engine::max() == std::numeric_limits<std::uint32_t>::max() ||
         Engine::max() == std::numeric_limits<std::uint64_t>::max());

/// 64 raw bits: one output of a 64-bit engine, or two of a 32-bit one (first in the high half).
template <FullRangeEngine Engine>
std::uint64_t randomBits64(Engine& engine) {
  if constexpr (Engine::max() == std::numeric_limits<std::uint64_t>::max()) {
    return static_cast<std::uint64_t>(engine());
  } else {
    const std::uint64_t high = static_cast<std::uint64_t>(engine());
    return (high << 32) | static_cast<std::uint64_t>(engine());
  }
}

/// Uniform in [0, 1): the top 53 bits of randomBits64, times 2⁻⁵³ (exact).
template <FullRangeEngine Engine>
double uniform01(Engine& engine) {
  return static_cast<double>(randomBits64(engine) >> 11) * 0x1.0p-53;
}

/// Uniform in [lo, hi).
template <FullRangeEngine Engine>
double uniformReal(Engine& engine, double lo, double hi) {
  return lo + (hi - lo) * uniform01(engine);
}

/// Uniform integer in [lo, hi] (lo ≤ hi), without modulo bias: rejection of the incomplete last
/// bucket of the 64-bit range.
template <FullRangeEngine Engine>
std::int64_t uniformInt(Engine& engine, std::int64_t lo, std::int64_t hi) {
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
  if (span == std::numeric_limits<std::uint64_t>::max())
    return static_cast<std::int64_t>(randomBits64(engine));
  const std::uint64_t buckets = span + 1;
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                              std::numeric_limits<std::uint64_t>::max() % buckets;
  std::uint64_t r = randomBits64(engine);
  while (r >= limit) r = randomBits64(engine);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + r % buckets);
}

/// Standard normal by the Marsaglia polar method: (u, v) uniform in the unit disc (rejection),
/// u · sqrt(−2 ln s / s). Stateless: of the pair the method yields, the second is discarded.
template <FullRangeEngine Engine>
double standardNormal(Engine& engine) {
  for (;;) {
    const double u = uniformReal(engine, -1.0, 1.0);
    const double v = uniformReal(engine, -1.0, 1.0);
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

/// Normal with the given mean and standard deviation.
template <FullRangeEngine Engine>
double normal(Engine& engine, double mean, double stddev) {
  return mean + stddev * standardNormal(engine);
}

}  // namespace mcid
