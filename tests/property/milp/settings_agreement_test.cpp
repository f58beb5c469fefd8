// Random mixed-integer knapsack-type programs too large to enumerate but large enough for
// real trees (pseudo-costs become reliable, strong branching fixes columns, cut rows meet
// branching): the optimum must not depend on the solver's settings, and must lie beyond the
// LP relaxation's bound. Each setting changes the search, so a pruning or bound defect in
// one of them shows as a disagreement.
#include <gtest/gtest.h>

#include <hulk/milp.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

using hulk::infinity;
using namespace hulk::milp;

model random_packing(std::mt19937& rng) {
  std::uniform_int_distribution<int> weight(10, 40), value(10, 40), cols(28, 40), rows(4, 8);
  std::uniform_int_distribution<int> upper(2, 6);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = cols(rng), m = rows(rng);
  model_builder b("packing", objective_sense::maximize);
  std::vector<std::size_t> x;
  for (int j = 0; j < n; ++j) {
    const bool integer = unit(rng) < 0.8;
    x.push_back(b.add_variable({.lower = 0,
                                .upper = double(upper(rng)),
                                .cost = value(rng) + (integer ? 0.0 : 0.5),
                                .integer = integer}));
  }
  for (int i = 0; i < m; ++i) {
    std::vector<term> t;
    double total = 0.0;
    for (int j = 0; j < n; ++j) {
      if (unit(rng) < 0.3) continue;
      const double w = weight(rng);
      t.push_back({x[static_cast<std::size_t>(j)], w});
      total += w;
    }
    b.add_row(-infinity, t, std::floor(0.3 * total) + 0.5);
  }
  return b.build();
}

struct setting {
  std::string name;
  milp_options options;
};

std::vector<setting> settings() {
  std::vector<setting> out;
  out.push_back({"default", {}});
  milp_options o;
  o.cut_rounds = 1;
  out.push_back({"cut_rounds=1", o});
  o = {};
  o.cut_rounds = 2;
  out.push_back({"cut_rounds=2", o});
  o = {};
  o.cuts = false;
  out.push_back({"no cuts", o});
  o = {};
  o.branching = branching_rule::most_fractional;
  out.push_back({"most_fractional", o});
  o = {};
  o.branching = branching_rule::pseudo_cost;
  out.push_back({"pseudo_cost", o});
  o = {};
  o.reliability_threshold = 1;  // pseudo-costs trusted early: mixes both kinds of choice
  o.strong_branching_candidates = 3;
  out.push_back({"reliability_threshold=1", o});
  o = {};
  o.lp.scale = false;
  o.cut_rounds = 1;
  out.push_back({"unscaled, cut_rounds=1", o});
  o = {};
  o.heuristics = false;
  o.propagation = false;
  out.push_back({"no heuristics, no propagation", o});
  o = {};
  o.rins_frequency = 0;
  out.push_back({"no RINS", o});
  o = {};
  o.rins_frequency = 5;
  o.rins_nodes = 40;
  o.rins_min_fixed = 0.1;
  out.push_back({"RINS every 5 nodes", o});
  return out;
}

// RINS (branch_and_bound.hpp, `rins`) must find incumbents on these instances when run
// often, else the "RINS every 5 nodes" setting above checks nothing of it.
TEST(MilpProperty, RinsFindsIncumbents) {
  struct sources {
    std::size_t rins = 0;
    void on_incumbent(const incumbent_event& e) { rins += std::string(e.source) == "rins"; }
  };
  std::mt19937 rng(20261214);
  milp_options o;
  o.rins_frequency = 5;
  o.rins_nodes = 40;
  o.rins_min_fixed = 0.1;
  sources seen;
  const int count = 40 / HULK_TEST_CASE_DIVISOR;
  for (int k = 0; k < count; ++k) {
    const model m = random_packing(rng);
    const auto r = solve(m, o, hulk::never_stop{}, seen);
    ASSERT_EQ(r.status, hulk::status::optimal) << "instance " << k;
  }
  EXPECT_GT(seen.rins, 0u);
}

TEST(MilpProperty, OptimumDoesNotDependOnSettings) {
  std::mt19937 rng(20261214);
  const auto all = settings();
  const int count = 40 / HULK_TEST_CASE_DIVISOR;
  long long nodes = 0;
  for (int k = 0; k < count; ++k) {
    const model m = random_packing(rng);
    model relaxed = m;
    relaxed.integer.assign(relaxed.integer.size(), false);
    const auto lp = solve(relaxed);
    ASSERT_EQ(lp.status, hulk::status::optimal) << "instance " << k;
    double reference = 0.0;
    for (std::size_t s = 0; s < all.size(); ++s) {
      const auto r = solve(m, all[s].options);
      ASSERT_EQ(r.status, hulk::status::optimal) << "instance " << k << ", " << all[s].name;
      EXPECT_LE(r.objective, lp.objective + 1e-6) << "instance " << k << ", " << all[s].name;
      nodes += static_cast<long long>(r.nodes);
      if (s == 0) reference = r.objective;
      EXPECT_NEAR(r.objective, reference, 1e-6 * (1.0 + std::abs(reference)))
          << "instance " << k << ", " << all[s].name << " vs default";
    }
  }
  // The instances must exercise the tree, not only the root.
  EXPECT_GT(nodes, 20LL * count * static_cast<long long>(all.size()));
}

// Regression: on MIPLIB blend2, hulk once reported `optimal` with 7.716613 (the optimum is
// lower) under cut_rounds = 1 or 2, from two defects: a column chosen on reliable
// pseudo-costs inherited the strong-branching bounds of another column, and the dual simplex
// declared a node cut off from a drifted objective. The settings that showed it, and two
// that did not, must agree and lie above the LP bound.
TEST(MilpProperty, Blend2OptimumIsTheSameUnderEverySetting) {
  const std::string file = std::string(HULK_TEST_DATA_DIR) + "/milp_instances/blend2.mps";
  if (!std::filesystem::exists(file)) GTEST_FAIL() << "missing test data " << file;
  if (HULK_TEST_CASE_DIVISOR > 1) GTEST_SKIP() << "seconds per solve in Release; minutes here";
  const model m = read_mps_file(file);
  model relaxed = m;
  relaxed.integer.assign(relaxed.integer.size(), false);
  const auto lp = solve(relaxed);
  ASSERT_EQ(lp.status, hulk::status::optimal);
  const std::vector<std::string> chosen = {"default", "cut_rounds=1", "cut_rounds=2",
                                           "unscaled, cut_rounds=1", "no cuts"};
  double reference = 0.0;
  bool first = true;
  for (const auto& [name, options] : settings()) {
    if (std::find(chosen.begin(), chosen.end(), name) == chosen.end()) continue;
    const auto r = solve(m, options, hulk::time_limit{120.0});
    ASSERT_EQ(r.status, hulk::status::optimal) << name;
    EXPECT_GE(r.objective, lp.objective - 1e-6) << name;
    if (first) reference = r.objective;
    first = false;
    EXPECT_NEAR(r.objective, reference, 1e-6 * (1.0 + std::abs(reference)))
        << name << " vs default";
  }
}

}  // namespace
