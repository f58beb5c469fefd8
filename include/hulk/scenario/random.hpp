#pragma once
/// @file
/// Seeded draws for scenarios, the same on every platform: `std::mt19937_64` is fully
/// specified by the standard, and every draw below is computed from its raw output with
/// integer or IEEE arithmetic (not with the standard distributions, whose algorithms differ
/// between standard libraries). Only `standard_normal` calls libm (log, cos); its callers
/// round what they draw (releases.hpp) so that a last-bit difference between libms cannot
/// show. The same algorithms as hulk/sim/random.hpp, kept here so that the scenario module
/// depends on core, task and ltl only.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>

namespace hulk::scenario {

using random_engine = std::mt19937_64;

/// A seed for stream `stream` of `seed` (splitmix64 of their mix), so that draws of different
/// purposes from one scenario seed do not share a sequence.
[[nodiscard]] constexpr std::uint64_t stream_seed(std::uint64_t seed,
                                                  std::uint64_t stream) noexcept {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1), 53 random bits (exact).
[[nodiscard]] inline double uniform01(random_engine& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Uniform in [lo, hi).
[[nodiscard]] inline double uniform(random_engine& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

/// Uniform in {0, ..., n - 1} for n >= 1, unbiased (modulo with rejection).
[[nodiscard]] inline std::size_t uniform_index(random_engine& rng, std::size_t n) {
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  if (range <= 1) return 0;
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t limit = max - (max % range + 1) % range;  // draws above it are biased
  std::uint64_t x = rng();
  while (x > limit) x = rng();
  return static_cast<std::size_t>(x % range);
}

/// Uniform in {lo, ..., hi} for lo <= hi.
[[nodiscard]] inline std::size_t uniform_between(random_engine& rng, std::size_t lo,
                                                 std::size_t hi) {
  return lo + uniform_index(rng, hi - lo + 1);
}

/// True with probability p.
[[nodiscard]] inline bool bernoulli(random_engine& rng, double p) { return uniform01(rng) < p; }

/// Standard normal (Box-Muller; one of the pair is used).
[[nodiscard]] inline double standard_normal(random_engine& rng) {
  const double u1 = 1.0 - uniform01(rng);  // in (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// `x` rounded to the nearest multiple of `resolution` (> 0; otherwise `x`). When
/// 1 / resolution is an integer (0.1, 0.01) the result is the double nearest to the decimal,
/// so that it prints as such.
[[nodiscard]] inline double round_to(double x, double resolution) {
  if (!(resolution > 0.0)) return x;
  const double inverse = std::round(1.0 / resolution);
  if (inverse >= 1.0 && std::abs(inverse * resolution - 1.0) < 1e-12)
    return std::round(x * inverse) / inverse;
  return std::round(x / resolution) * resolution;
}

}  // namespace hulk::scenario
