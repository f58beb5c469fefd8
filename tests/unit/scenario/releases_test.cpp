// scenario::release_times: given times kept, drawn ones from the seed (first at 0, gaps
// ~ N(mean, sd) clipped to min_gap, on the resolution grid), a given time leaving the other
// draws alone; and the seeded helpers of scenario/random.hpp.
#include <hulk/scenario.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <set>
#include <vector>

namespace releases_test {

using hulk::scenario::scenario;

/// A scenario with `n` missions (without release times) and the given distribution.
scenario with_missions(std::size_t n, hulk::scenario::release_distribution d, std::uint64_t seed) {
  scenario s;
  s.seed = seed;
  s.releases = d;
  s.missions.resize(n);
  return s;
}

std::vector<double> gaps(const std::vector<double>& t) {
  std::vector<double> out;
  for (std::size_t k = 1; k < t.size(); ++k) out.push_back(t[k] - t[k - 1]);
  return out;
}

bool on_grid(double t, double resolution) {
  return std::abs(t / resolution - std::round(t / resolution)) < 1e-6;
}

}  // namespace releases_test

using namespace releases_test;
using hulk::scenario::release_times;

TEST(ScenarioReleases, GivenTimesAreKept) {
  scenario s = with_missions(3, {}, 1);
  s.missions[0].release = 5.0;
  s.missions[1].release = 2.5;
  s.missions[2].release = 100.0;
  EXPECT_EQ(release_times(s), (std::vector<double>{5.0, 2.5, 100.0}));
}

TEST(ScenarioReleases, DrawnTimesStartAtZeroAndFollowTheDistribution) {
  const scenario s = with_missions(4000, {}, 3);
  const auto t = release_times(s);
  ASSERT_EQ(t.size(), 4000u);
  EXPECT_EQ(t.front(), 0.0);
  double sum = 0.0, sum2 = 0.0;
  for (double g : gaps(t)) {
    EXPECT_GE(g, 5.0 - 1e-9);
    sum += g;
    sum2 += g * g;
  }
  for (double x : t) EXPECT_TRUE(on_grid(x, 0.1)) << x;
  const double n = static_cast<double>(t.size() - 1);
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 30.0, 0.8);  // the sd of the mean is 0.16
  EXPECT_NEAR(sd, 10.0, 0.8);
  EXPECT_EQ(release_times(s), t) << "same seed, same times";
  EXPECT_NE(release_times(with_missions(4000, {}, 4)), t);
}

TEST(ScenarioReleases, GapsAreClippedToTheMinimum) {
  // Mean 0: about 69% of the normal draws fall below min_gap = 5.
  const auto t = release_times(with_missions(2000, {.mean = 0.0, .sd = 10.0, .min_gap = 5.0}, 7));
  std::size_t clipped = 0;
  for (double g : gaps(t)) {
    EXPECT_GE(g, 5.0 - 1e-9);
    clipped += std::abs(g - 5.0) < 1e-9;
  }
  EXPECT_NEAR(static_cast<double>(clipped) / 1999.0, 0.69, 0.05);
}

TEST(ScenarioReleases, AGivenTimeLeavesTheOtherDrawsAlone) {
  const scenario drawn = with_missions(5, {}, 11);
  const auto a = release_times(drawn);
  scenario given = drawn;
  given.missions[2].release = 200.0;
  const auto b = release_times(given);
  EXPECT_EQ(b[0], a[0]);
  EXPECT_EQ(b[1], a[1]);
  EXPECT_EQ(b[2], 200.0);
  EXPECT_NEAR(b[3] - b[2], a[3] - a[2], 1e-9) << "the same draw z_3";
  EXPECT_NEAR(b[4] - b[3], a[4] - a[3], 1e-9);
}

TEST(ScenarioReleases, WithoutResolutionTimesAreNotRounded) {
  const auto t = release_times(with_missions(50, {.resolution = 0.0}, 5));
  std::size_t off_grid = 0;
  for (double x : t) off_grid += !on_grid(x, 0.1);
  EXPECT_GT(off_grid, 40u);
}

TEST(ScenarioRandom, UniformIndexCoversItsRangeOnly) {
  hulk::scenario::random_engine rng(5);
  std::set<std::size_t> seen;
  for (int k = 0; k < 2000; ++k) {
    const std::size_t i = hulk::scenario::uniform_index(rng, 7);
    ASSERT_LT(i, 7u);
    seen.insert(i);
  }
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_EQ(hulk::scenario::uniform_index(rng, 1), 0u);
  for (int k = 0; k < 200; ++k) {
    const std::size_t i = hulk::scenario::uniform_between(rng, 10, 16);
    EXPECT_GE(i, 10u);
    EXPECT_LE(i, 16u);
  }
}

TEST(ScenarioRandom, PinnedDraws) {
  // The helpers use only the engine's raw output: these hold on every platform.
  hulk::scenario::random_engine standard;
  standard.discard(9999);
  EXPECT_EQ(standard(), 9981545732273789042ULL) << "the standard's check value of mt19937_64";
  hulk::scenario::random_engine rng(1);
  EXPECT_EQ(rng(), 2469588189546311528ULL);
  hulk::scenario::random_engine again(1);
  EXPECT_EQ(hulk::scenario::uniform01(again),
            static_cast<double>(2469588189546311528ULL >> 11) * 0x1.0p-53);
  EXPECT_NE(hulk::scenario::stream_seed(1, 0), hulk::scenario::stream_seed(1, 1));
  EXPECT_NE(hulk::scenario::stream_seed(1, 1), hulk::scenario::stream_seed(2, 1));
}

TEST(ScenarioRandom, RoundToGivesTheNearestDecimal) {
  EXPECT_EQ(hulk::scenario::round_to(26.3 + 31.74, 0.1), 58.0);
  EXPECT_EQ(hulk::scenario::round_to(12.345, 0.01), 12.35);
  EXPECT_EQ(hulk::scenario::round_to(7.3, 0.25), 7.25);
  EXPECT_EQ(hulk::scenario::round_to(7.3, 0.0), 7.3);
}
