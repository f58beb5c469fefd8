// Seeded cross-checks of the coordinate module against independent truths: the MILP optimum
// (case 1, also under an agent-aware navigation model with a not-before start), the
// independent plan checker, exhaustive chain enumeration (case 3) and coverage computed from
// the agents' positions (case 2).
#include <gtest/gtest.h>

#include <hulk/sim.hpp>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "../../unit/coordinate/fixtures.hpp"
#include "../../unit/coordinate/navigation_fixtures.hpp"

namespace {
using namespace coord_fixture;
namespace co = hulk::coordinate;
namespace sim = hulk::sim;

// The heuristic's makespan and its reported bound bracket the MILP optimum (so the optimum
// lies within the reported gap), and on these sizes the heuristic is close to it.
TEST(RoutingProperty, HeuristicIsWithinItsReportedGapOfTheMilpOptimum) {
  std::mt19937 rng(11);
  int compared = 0, matched = 0;
  double excess = 0.0;
  for (int trial = 0; trial < 40 / HULK_TEST_CASE_DIVISOR; ++trial) {
    const int n = 3 + trial % 2, m = 3 + (trial / 2) % 3;
    instance in = random_delivery(rng, n, m, 2);
    for (auto& a : in.agents) a.caps.insert(trial % 2 == 0 ? delivery : grasping);
    const auto h = co::solve_routing(
        in.view(), {.method = co::routing_method::heuristic, .max_extra_agents = 1});
    const auto x =
        co::solve_routing(in.view(), {.method = co::routing_method::exact, .max_extra_agents = 1});
    if (x.status != hulk::status::optimal) continue;
    ++compared;
    const double opt = x.makespan;
    EXPECT_GE(h.makespan, opt - 1e-6) << "trial " << trial;
    EXPECT_LE(h.bound, opt + 1e-6) << "trial " << trial;
    EXPECT_LE(h.makespan - opt, h.gap * h.makespan + 1e-6) << "trial " << trial;
    EXPECT_TRUE(check_case1(in.view(), h.plans).ok);
    EXPECT_TRUE(check_case1(in.view(), x.plans).ok);
    matched += h.makespan <= opt + 1e-6 ? 1 : 0;
    excess += (h.makespan - opt) / opt;
  }
  ASSERT_GE(compared, 25 / HULK_TEST_CASE_DIVISOR);
  EXPECT_GE(matched, compared * 3 / 4) << "the heuristic should find most small optima";
  EXPECT_LT(excess / compared, 0.03) << "mean excess over the optimum";
}

// Plans of every size pass the checker, and executed in the world they finish no earlier
// than predicted and at most a few clock ticks per subtask later.
TEST(RoutingProperty, PlansAreFeasibleAndExecuteAsPredicted) {
  for (std::uint64_t seed = 1; seed <= 20 / HULK_TEST_CASE_DIVISOR; ++seed) {
    const std::size_t agents = 5 + 3 * (seed % 8), subtasks = 6 + seed % 11;
    sim::world<> w;
    const auto sc = sim::make_local_scenario({.kind = sim::scenario_task::delivery,
                                              .agents = agents,
                                              .subtasks = subtasks,
                                              .seed = seed});
    const auto placed = sim::place(w, sc);
    sim::problem_buffers<2> buf;
    const auto p = w.view(placed.task, placed.subteam, buf);
    instance copy;  // the checker reads an instance
    copy.agents.assign(p.agents.begin(), p.agents.end());
    copy.subtasks.assign(p.subtasks.begin(), p.subtasks.end());
    copy.now = p.now;
    co::collaborative_routing<2> strategy;
    const auto run = sim::run_local(w, placed.task, placed.subteam, strategy);
    const auto& sol = strategy.last_solution();
    const auto rep = check_case1(copy.view(), sol.plans);
    ASSERT_TRUE(rep.ok) << "seed " << seed << ": " << rep.problem;
    EXPECT_NEAR(rep.makespan, sol.makespan, 1e-6);
    if (sol.status == hulk::status::infeasible) {
      EXPECT_EQ(run.outcome, sim::run_outcome::infeasible);
      continue;
    }
    ASSERT_EQ(run.outcome, sim::run_outcome::complete) << "seed " << seed;
    EXPECT_GE(run.makespan, sol.makespan - 1e-9);
    EXPECT_LE(run.makespan, sol.makespan + 0.2 * static_cast<double>(subtasks) + 0.1);
  }
}

double value(const co::coalition_options& o, std::size_t n, std::size_t m) {
  if (m == 0) return 0.0;
  const double r = static_cast<double>(m) / static_cast<double>(n);
  if (m <= n) return o.reward * std::pow(r, o.completion_exponent);
  return o.reward *
         (1.0 + o.surplus_gain * (1.0 - std::pow(o.surplus_decay, static_cast<double>(m - n))));
}
double utility(const co::coalition_instance& in, const std::vector<std::size_t>& a,
               const co::coalition_options& o) {
  double u = 0.0;
  std::vector<std::size_t> m(in.num_targets, 0);
  for (std::size_t i = 0; i < in.num_agents; ++i)
    if (a[i] != co::void_coalition) {
      ++m[a[i]];
      u -= o.travel_cost * in.travel[i * in.num_targets + a[i]];
    }
  for (std::size_t j = 0; j < in.num_targets; ++j) u += value(o, in.required[j], m[j]);
  return u;
}

// With frozen agents and frozen targets too: no serial chain of length <= K improves the
// result, and a valid starting scheme never gets worse.
TEST(CoalitionProperty, KSerialStabilityWithFrozenAgentsAndTargets) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 150 / HULK_TEST_CASE_DIVISOR; ++trial) {
    const std::size_t N = 2 + trial % 6, T = 1 + trial % 4, K = 1 + trial % 3;
    const co::coalition_options o{.chain_length = K,
                                  .travel_cost = trial % 3 == 0 ? 2.0 : 0.1,
                                  .max_extra_agents = static_cast<std::size_t>(trial % 2)};
    co::coalition_instance in;
    in.num_agents = N;
    in.num_targets = T;
    for (std::size_t j = 0; j < T; ++j) {
      in.required.push_back(1 + static_cast<std::size_t>(unit(rng) * 3.0));
      in.capacity.push_back(in.required.back() + o.max_extra_agents);
      in.frozen_target.push_back(unit(rng) < 0.15 ? 1 : 0);
    }
    for (std::size_t i = 0; i < N; ++i) {
      in.frozen_agent.push_back(unit(rng) < 0.15 ? 1 : 0);
      for (std::size_t j = 0; j < T; ++j)
        in.travel.push_back(unit(rng) < 0.3 ? hulk::infinity : 6.0 * unit(rng));
    }
    // A valid start: capable, within capacity.
    std::vector<std::size_t> start(N, co::void_coalition), count(T, 0);
    for (std::size_t i = 0; i < N; ++i) {
      const auto j = static_cast<std::size_t>(unit(rng) * static_cast<double>(T + 1));
      if (j < T && in.travel[i * T + j] < hulk::infinity && count[j] < in.capacity[j]) {
        start[i] = j;
        ++count[j];
      }
    }
    const auto out = co::form_coalitions(in, start, o);
    ASSERT_EQ(out.status, hulk::status::feasible);
    EXPECT_GE(out.utility, utility(in, start, o) - 1e-9) << "trial " << trial;
    for (std::size_t i = 0; i < N; ++i) {
      const bool fixed =
          in.frozen_agent[i] || (start[i] != co::void_coalition && in.frozen_target[start[i]]);
      if (fixed) {
        EXPECT_EQ(out.assignment[i], start[i]) << "trial " << trial;
      }
      if (out.assignment[i] != co::void_coalition && out.assignment[i] != start[i]) {
        EXPECT_FALSE(in.frozen_target[out.assignment[i]]) << "nobody joins a frozen target";
      }
    }
    // Exhaustive serial chains (coalition.hpp's definition) with full recomputation.
    const double base = utility(in, out.assignment, o);
    std::vector<std::size_t> a = out.assignment;
    std::vector<char> moved(N, 0);
    double best = -hulk::infinity;
    std::function<void(std::size_t, std::size_t)> grow = [&](std::size_t depth, std::size_t last) {
      for (std::size_t i = 0; i < N; ++i) {
        if (moved[i] || in.frozen_agent[i]) continue;
        if (a[i] != co::void_coalition && in.frozen_target[a[i]]) continue;
        if (depth > 0 && a[i] != last) continue;
        const std::size_t from = a[i];
        for (std::size_t c = 0; c <= T; ++c) {
          const std::size_t to = c == T ? co::void_coalition : c;
          if (to == from) continue;
          if (to != co::void_coalition &&
              (in.travel[i * T + to] == hulk::infinity || in.frozen_target[to]))
            continue;
          a[i] = to;
          moved[i] = 1;
          std::vector<std::size_t> m(T, 0);
          bool ok = true;
          for (std::size_t x = 0; x < N; ++x)
            if (a[x] != co::void_coalition) ++m[a[x]];
          for (std::size_t j = 0; j < T; ++j)
            ok = ok && (in.frozen_target[j] || m[j] <= in.capacity[j]);
          if (ok) best = std::max(best, utility(in, a, o) - base);
          if (depth + 1 < K) grow(depth + 1, to);
          moved[i] = 0;
          a[i] = from;
        }
      }
    };
    grow(0, co::void_coalition);
    EXPECT_LE(best, o.tolerance) << "trial " << trial << " K " << K;
  }
}

// Exploration on many seeds and subteam sizes, some with failures: every hidden subtask is
// found and done and the disc is covered (from the agents' positions) whenever the run
// completes; a run may only end infeasible when too few perception agents survive.
TEST(ExplorationProperty, CoversAndCompletesAcrossSeedsAndSizes) {
  for (std::uint64_t seed = 1; seed <= 24 / HULK_TEST_CASE_DIVISOR; ++seed) {
    const std::size_t agents = 2 + 2 * (seed % 12), subtasks = 12 + seed % 7;
    sim::world<> w({.seed = seed});
    const auto sc = sim::make_local_scenario({.kind = sim::scenario_task::surveillance,
                                              .agents = agents,
                                              .subtasks = subtasks,
                                              .seed = seed});
    const auto placed = sim::place(w, sc);
    if (seed % 3 == 0)
      for (const auto& f : sim::draw_failures(agents, 0.2, 10.0, seed))
        w.schedule_failure(placed.subteam[f.agent], f.time);
    std::vector<Eigen::Vector2d> seen;
    struct recorder {
      std::vector<Eigen::Vector2d>* seen;
      std::vector<hulk::agent_id> team;
      void on_step(const sim::step_event<sim::world<>>& ev) {
        for (auto a : team)
          if (ev.world.agent(a).alive) seen->push_back(ev.world.agent(a).pos);
      }
    } rec{&seen, placed.subteam};
    for (auto a : placed.subteam) seen.push_back(w.agent(a).pos);
    co::sec_exploration strategy;
    const auto run = sim::run_local(w, placed.task, placed.subteam, strategy, {}, rec);
    ASSERT_NE(run.outcome, sim::run_outcome::time_limit) << "seed " << seed;
    if (run.outcome == sim::run_outcome::infeasible) {
      std::size_t perceivers = 0;
      for (auto a : placed.subteam)
        perceivers += w.agent(a).alive && w.agent(a).caps.contains(sim::perception_action);
      EXPECT_LT(perceivers, 2u) << "seed " << seed;
      continue;
    }
    EXPECT_TRUE(w.task_done(placed.task)) << "seed " << seed;
    std::size_t uncovered = 0;
    for (double x = -3.0; x <= 3.0; x += 0.1)
      for (double y = -3.0; y <= 3.0; y += 0.1) {
        if (std::hypot(x, y) > 3.0) continue;
        const Eigen::Vector2d q = sc.task.area.center + Eigen::Vector2d(x, y);
        bool hit = false;
        for (const auto& p : seen)
          if ((p - q).norm() <= 2.0) {
            hit = true;
            break;
          }
        uncovered += hit ? 0 : 1;
      }
    EXPECT_EQ(uncovered, 0u) << "seed " << seed;
  }
}

}  // namespace

namespace {
// Under an agent-aware model (ground robots on a street grid, aerial ones straight) and a
// random not-before start, the exact MILP reaches the brute-force optimum computed with the
// model's truth, and the heuristic's plans pass the checker with tight times and a makespan
// within its reported gap of that optimum.
TEST(RoutingProperty, AgentAwareModelAndNotBeforeAgainstBruteForce) {
  std::mt19937 rng(37);
  int compared = 0;
  for (int trial = 0; trial < 30 / HULK_TEST_CASE_DIVISOR; ++trial) {
    nav_fixture::robot_instance in =
        nav_fixture::random_robots(rng, 3 + trial % 2, 2 + trial % 3, 2);
    for (auto& r : in.robots) r.caps = {delivery, grasping};
    in.finish();
    in.now = 0.5 * (trial % 3);
    if (trial % 2 == 1) in.not_before = in.now + 1.0 + 0.7 * (trial % 5);
    const double bf = brute_force_makespan_with(in.view(), 1, nav_fixture::truth_travel{});
    const auto x =
        co::solve_routing(in.view(), {.method = co::routing_method::exact, .max_extra_agents = 1});
    const auto h = co::solve_routing(
        in.view(), {.method = co::routing_method::heuristic, .max_extra_agents = 1});
    for (const auto* r : {&x, &h}) {
      const auto rep = check_case1_with(in.view(), r->plans, nav_fixture::truth_travel{});
      ASSERT_TRUE(rep.ok) << "trial " << trial << ": " << rep.problem;
      EXPECT_TRUE(rep.tight) << "trial " << trial;
      EXPECT_NEAR(rep.makespan, r->makespan, 1e-6);
      EXPECT_LE(r->bound, bf + 1e-6) << "trial " << trial << ": the bound is a bound";
    }
    EXPECT_GE(h.makespan, bf - 1e-6) << "trial " << trial;
    EXPECT_LE(h.makespan - bf, h.gap * h.makespan + 1e-6) << "trial " << trial;
    if (x.status != hulk::status::optimal) continue;
    ++compared;
    EXPECT_NEAR(x.makespan, bf, 1e-6) << "trial " << trial;
  }
  EXPECT_GE(compared, 20 / HULK_TEST_CASE_DIVISOR);
}
}  // namespace
