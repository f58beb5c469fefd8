#pragma once
/// @file
/// Release times of a scenario's missions (docs/scenario.md, "Missions"; paper, Sec. V:
/// missions released at random instants, mean interval 30 s, standard deviation 10 s).
///
/// Mission k is released at its own `release` when it has one; otherwise at
///   k = 0:  0,
///   k >= 1: r_{k-1} + max(min_gap, mean + sd * z_k), rounded to `resolution`,
/// where r_{k-1} is the previous mission's release (given or drawn) and z_1, z_2, ... are
/// standard normal draws from the stream `stream_seed(seed, release_stream)`. One z_k is
/// drawn for every k >= 1, given or not, so that giving one mission's time leaves the draws
/// of the others as they were. Rounding keeps gaps of at least `min_gap` when the previous
/// release lies on the grid (always, unless a given time is off it: then the gap may be
/// shorter by up to resolution / 2).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hulk/scenario/random.hpp"
#include "hulk/scenario/scenario.hpp"

namespace hulk::scenario {

/// The stream of `stream_seed` that release times are drawn from.
inline constexpr std::uint64_t release_stream = 1;

/// One release time per mission, in order (see the file comment).
[[nodiscard]] inline std::vector<double> release_times(const scenario& s) {
  random_engine rng(stream_seed(s.seed, release_stream));
  const release_distribution& d = s.releases;
  std::vector<double> out;
  out.reserve(s.missions.size());
  for (std::size_t k = 0; k < s.missions.size(); ++k) {
    if (k == 0) {
      out.push_back(s.missions[k].release.value_or(0.0));
      continue;
    }
    const double z = standard_normal(rng);
    if (s.missions[k].release) {
      out.push_back(*s.missions[k].release);
      continue;
    }
    const double previous = out.back();
    const double gap = std::max(d.min_gap, d.mean + d.sd * z);
    out.push_back(round_to(previous + gap, d.resolution));
  }
  return out;
}

}  // namespace hulk::scenario
