#pragma once
/// @file
/// Seeded randomness for the simulator. `std::mt19937_64` is fully specified by the
/// standard; the draws below are computed from its raw output (not with the standard
/// distributions, whose algorithms differ between libraries), so a seed gives the same
/// numbers on every platform.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "hulk/core/ids.hpp"
#include "hulk/core/units.hpp"

namespace hulk::sim {

/// The simulator's generator.
using random_engine = std::mt19937_64;

/// Uniform in [0, 1), 53 random bits.
[[nodiscard]] inline double uniform01(random_engine& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Uniform in [lo, hi) (for lo < hi).
[[nodiscard]] inline double uniform(random_engine& rng, double lo, double hi) {
  const double x = lo + (hi - lo) * uniform01(rng);
  return x < hi ? x : std::nextafter(hi, lo);  // the product may round up to hi
}

/// Standard normal (Box-Muller; one of the pair is used).
[[nodiscard]] inline double standard_normal(random_engine& rng) {
  const double u1 = 1.0 - uniform01(rng);  // in (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// One failure of the schedule: agent (by index) and time.
struct failure {
  std::size_t agent = 0;
  time_point time = infinity;
};

/// Failures as in docs/scenario.md: each of `num_agents` agents fails with probability `alpha`,
/// at a time drawn uniformly in [0, horizon).
[[nodiscard]] inline std::vector<failure> draw_failures(std::size_t num_agents, double alpha,
                                                        duration horizon, std::uint64_t seed) {
  random_engine rng(seed);
  std::vector<failure> out;
  for (std::size_t i = 0; i < num_agents; ++i) {
    const double fails = uniform01(rng);
    const double when = uniform(rng, 0.0, horizon);
    if (fails < alpha) out.push_back({i, when});
  }
  return out;
}

}  // namespace hulk::sim
