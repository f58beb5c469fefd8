// Hand-made mixed-integer programs with known optima; statuses, limits, cutoff, observers.
#include <gtest/gtest.h>

#include <hulk/milp.hpp>

#include <string>
#include <vector>

namespace {

using hulk::infinity;
using hulk::status;
using namespace hulk::milp;

constexpr double milp_tol = 1e-6;

TEST(Milp, TextbookIntegerProgram) {
  // max 5x + 4y s.t. 6x + 4y <= 24, x + 2y <= 6, x, y integer >= 0. LP optimum (3, 1.5) = 21;
  // integer optimum 20 at (4, 0) (and (2, 2.5) is not integral).
  model_builder b("textbook", objective_sense::maximize);
  const auto x = b.add_variable({.cost = 5, .integer = true});
  const auto y = b.add_variable({.cost = 4, .integer = true});
  b.add_row(-infinity, {{x, 6}, {y, 4}}, 24);
  b.add_row(-infinity, {{x, 1}, {y, 2}}, 6);
  for (auto rule : {branching_rule::most_fractional, branching_rule::pseudo_cost,
                    branching_rule::reliability}) {
    for (bool cuts : {false, true}) {
      const auto r = solve(b.build(), {.branching = rule, .cuts = cuts});
      ASSERT_EQ(r.status, status::optimal);
      EXPECT_NEAR(r.objective, 20.0, milp_tol);
      EXPECT_NEAR(r.x[0], 4.0, milp_tol);
      EXPECT_NEAR(r.x[1], 0.0, milp_tol);
      EXPECT_NEAR(r.bound, 20.0, milp_tol);
      EXPECT_NEAR(r.gap, 0.0, 1e-9);
    }
  }
}

TEST(Milp, MixedIntegerWithContinuousPart) {
  // min -x - 2z, x integer in [0, 10], z continuous >= 0, 2x + 3z <= 12.5, x - z >= 1.5.
  // For integer x: z <= (12.5 - 2x)/3 and z <= x - 1.5; maximise x + 2z.
  // x = 3: z <= min(2.1667, 1.5) = 1.5 -> 6; x = 4: z <= min(1.5, 2.5) = 1.5 -> 7;
  // x = 5: z <= min(0.8333, 3.5) -> 6.6667; x = 6: z <= 0.1667 -> 6.333. Optimum -7.
  model_builder b;
  const auto x = b.add_variable({.upper = 10, .cost = -1, .integer = true});
  const auto z = b.add_variable({.cost = -2});
  b.add_row(-infinity, {{x, 2}, {z, 3}}, 12.5);
  b.add_row(1.5, {{x, 1}, {z, -1}}, infinity);
  const auto r = solve(b.build());
  ASSERT_EQ(r.status, status::optimal);
  EXPECT_NEAR(r.objective, -7.0, milp_tol);
  EXPECT_NEAR(r.x[0], 4.0, milp_tol);
  EXPECT_NEAR(r.x[1], 1.5, milp_tol);
}

TEST(Milp, IntegerInfeasibleButLpFeasible) {
  // 2x + 2y = 3 has no integer solution; the LP relaxation is feasible.
  model_builder b;
  const auto x = b.add_variable({.upper = 5, .integer = true});
  const auto y = b.add_variable({.upper = 5, .integer = true});
  b.add_row(3, {{x, 2}, {y, 2}}, 3);
  const auto r = solve(b.build());
  EXPECT_EQ(r.status, status::infeasible);
  EXPECT_FALSE(r.has_incumbent);
}

TEST(Milp, IntegerBoundsThatCrossAfterRounding) {
  model_builder b;
  b.add_variable({.lower = 0.2, .upper = 0.8, .integer = true});
  EXPECT_EQ(solve(b.build()).status, status::infeasible);
}

TEST(Milp, UnboundedRelaxation) {
  model_builder b;
  const auto x = b.add_variable({.cost = -1, .integer = true});
  const auto y = b.add_variable({});
  b.add_row(-infinity, {{x, 1}, {y, -1}}, 0.5);
  EXPECT_EQ(solve(b.build()).status, status::unbounded);
}

TEST(Milp, GeneralIntegersWithNegativeBounds) {
  // min 3x - 2y, x, y integer in [-5, 5], x + y >= 1.5, x - y <= 2.5.
  // Enumerated by hand: y as large as possible, x as small: y = 5 needs x >= -3 (x + y >= 2
  // for integers), x - y <= 2 fine -> x = -3: -9 - 10 = -19.
  model_builder b;
  const auto x = b.add_variable({.lower = -5, .upper = 5, .cost = 3, .integer = true});
  const auto y = b.add_variable({.lower = -5, .upper = 5, .cost = -2, .integer = true});
  b.add_row(1.5, {{x, 1}, {y, 1}}, infinity);
  b.add_row(-infinity, {{x, 1}, {y, -1}}, 2.5);
  const auto r = solve(b.build());
  ASSERT_EQ(r.status, status::optimal);
  EXPECT_NEAR(r.objective, -19.0, milp_tol);
}

model knapsack_model(int n) {
  model_builder b("knapsack", objective_sense::maximize);
  std::vector<term> w;
  for (int i = 0; i < n; ++i) {
    const auto v = b.add_variable({.upper = 1, .cost = 10.0 + (i * 37) % 23, .integer = true});
    w.push_back({v, 5.0 + (i * 53) % 17});
  }
  b.add_row(-infinity, w, 4.0 * n);
  return b.build();
}

TEST(Milp, NodeLimitReturnsIncumbentWithBoundAndGap) {
  const model m = knapsack_model(40);
  const auto full = solve(m);
  ASSERT_EQ(full.status, status::optimal);
  milp_options o;
  o.cuts = false;
  o.branching = branching_rule::most_fractional;
  o.heuristics = false;  // the root's dives and RINS close this knapsack within 3 nodes
  const auto r = solve(m, o, hulk::node_limit{3});
  ASSERT_EQ(r.status, status::node_limit);
  EXPECT_LE(r.nodes, 4u);
  if (r.has_incumbent) {
    EXPECT_LE(r.objective, full.objective + milp_tol);  // a maximisation: incumbent <= optimum
  }
  EXPECT_GE(r.bound, full.objective - milp_tol);  // the bound is an upper bound
}

TEST(Milp, CutoffExcludesEverything) {
  const model m = knapsack_model(12);
  const auto full = solve(m);
  ASSERT_EQ(full.status, status::optimal);
  milp_options o;
  o.cutoff = full.objective + 1.0;  // maximisation: nothing is better than optimum + 1
  EXPECT_EQ(solve(m, o).status, status::infeasible);
  o.cutoff = full.objective - 1.0;
  const auto r = solve(m, o);
  ASSERT_EQ(r.status, status::optimal);
  EXPECT_NEAR(r.objective, full.objective, milp_tol);
}

struct recording_observer {
  std::vector<double> incumbents;
  std::size_t node_events = 0;
  void on_incumbent(const incumbent_event& e) { incumbents.push_back(e.objective); }
  void on_node(const node_event&) { ++node_events; }
};

TEST(Milp, ObserverSeesImprovingIncumbents) {
  recording_observer obs;
  milp_options o;
  o.heuristics = false;
  const auto r = solve(knapsack_model(25), o, hulk::never_stop{}, obs);
  ASSERT_EQ(r.status, status::optimal);
  ASSERT_FALSE(obs.incumbents.empty());
  EXPECT_NEAR(obs.incumbents.back(), r.objective, milp_tol);
  for (std::size_t k = 1; k < obs.incumbents.size(); ++k)
    EXPECT_GT(obs.incumbents[k], obs.incumbents[k - 1]);  // maximisation: strictly better
  EXPECT_GE(obs.node_events, 1u);
  static_assert(NodeObserver<recording_observer> && IncumbentObserver<recording_observer>);
  static_assert(!NodeObserver<hulk::null_observer>);
}

TEST(Milp, InvalidModel) {
  model m = knapsack_model(3);
  m.integer.resize(2);
  const auto r = solve(m);
  EXPECT_EQ(r.status, status::invalid_input);
  EXPECT_NE(r.message.find("integrality"), std::string::npos) << r.message;
}

TEST(Milp, PureLpThroughSolveHonoursCutoff) {
  model_builder b;
  const auto x = b.add_variable({.lower = 1, .upper = 2, .cost = 1});
  (void)x;
  EXPECT_EQ(solve(b.build()).status, status::optimal);
  EXPECT_EQ(solve(b.build(), {.cutoff = 0.5}).status, status::infeasible);
}

}  // namespace

namespace {

// A stop at any point (root LP, cut rounds, diving, strong branching, nodes) must report a
// limit with a valid bound, never a false outcome.
void check_stops_everywhere(const model& m, const milp_options& o) {
  const auto full = solve(m, o);
  ASSERT_EQ(full.status, status::optimal);
  const bool max = m.sense == objective_sense::maximize;
  auto check = [&](const solve_result& r, const std::string& where) {
    ASSERT_TRUE(r.status == status::optimal || is_limit(r.status)) << where << ": " << r.status;
    if (r.has_incumbent) {
      EXPECT_TRUE(max ? r.objective <= full.objective + milp_tol : r.objective >= full.objective - milp_tol) << where;
    }
    if (std::isfinite(r.bound)) {
      EXPECT_TRUE(max ? r.bound >= full.objective - milp_tol : r.bound <= full.objective + milp_tol) << where;
    }
    if (r.status == status::optimal) {
      EXPECT_NEAR(r.objective, full.objective, milp_tol) << where;
    }
  };
  for (std::size_t k = 0; k <= full.iterations + 5; k += 1 + k / 10)
    check(solve(m, o, hulk::stop_when([k](const hulk::search_progress& p) { return p.iterations >= k; })),
          "stop at iteration " + std::to_string(k));
  for (std::size_t k = 0; k <= full.nodes + 1; k += 1 + k / 10)
    check(solve(m, o, hulk::node_limit{k}), "stop at node " + std::to_string(k));
}

TEST(Milp, StoppingAnywhereNeverClaimsAFalseOutcome) {
  model_builder b("multi_knapsack", objective_sense::maximize);
  std::vector<std::size_t> x;
  for (int i = 0; i < 18; ++i)
    x.push_back(b.add_variable({.upper = 1, .cost = 10.0 + (i * 37) % 23, .integer = true}));
  for (int r = 0; r < 3; ++r) {
    std::vector<term> t;
    for (int i = 0; i < 18; ++i) t.push_back({x[static_cast<std::size_t>(i)], 3.0 + (i * (r + 5) * 13) % 17});
    b.add_row(-infinity, t, 60.0 + 7 * r);
  }
  milp_options o;
  o.cut_rounds = 30;
  check_stops_everywhere(b.build(), o);
  // A mixed model (continuous columns, general integers, a minimisation).
  model_builder c("mixed");
  std::vector<std::size_t> y;
  for (int i = 0; i < 8; ++i) y.push_back(c.add_variable({.upper = 6, .cost = 3.0 + i % 4, .integer = true}));
  for (int i = 0; i < 4; ++i) y.push_back(c.add_variable({.upper = 10, .cost = 1.5 + i}));
  for (int r = 0; r < 5; ++r) {
    std::vector<term> t;
    for (int i = 0; i < 12; ++i) t.push_back({y[static_cast<std::size_t>(i)], 1.0 + (i * 7 + r * 3) % 5});
    c.add_row(17.5 + 3 * r, t, infinity);
  }
  check_stops_everywhere(c.build(), milp_options{});
}

}  // namespace
