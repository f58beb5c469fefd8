// Issue 8, point 9: not-before starts. A local problem's `not_before` holds every strategy's
// plans and the world's execution back to one common start, so that a group of tasks that
// Alg. 1 must start together, split over several subteams, starts at one time.
#include <gtest/gtest.h>

#include <hulk/sim.hpp>

#include <algorithm>
#include <map>
#include <random>
#include <vector>

#include "fixtures.hpp"
#include "navigation_fixtures.hpp"

namespace {
namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using nav_fixture::recording;
using plain_state = co::agent_state<2>;

// Nothing can start before not_before and every subtask lasts at least its shortest duration:
// an independent lower bound on the makespan.
double not_before_bound(const coord_fixture::instance& in) {
  double shortest = hulk::infinity;
  for (const auto& s : in.subtasks)
    for (std::size_t k = s.required; k <= s.required + 2; ++k)
      shortest = std::min(shortest, in.eta(s.required, s.action.index(), k));
  return in.not_before - in.now + shortest;
}

TEST(NotBefore, RoutingStartsNothingBeforeItAndCountsTheWait) {
  std::mt19937 rng(13);
  int exact = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const bool small = trial % 2 == 0;
    coord_fixture::instance in = small ? coord_fixture::random_delivery(rng, 3, 3, 2, 1.0)
                                       : coord_fixture::random_delivery(rng, 15, 11, 3, 1.0);
    for (auto& a : in.agents) a.caps = {coord_fixture::delivery, coord_fixture::grasping};
    const auto free = co::solve_routing(in.view());
    in.not_before = in.now + 2.0 + 0.5 * (trial % 8);
    const co::routing_options opt{.method = small ? co::routing_method::exact
                                                  : co::routing_method::heuristic};
    const auto r = co::solve_routing(in.view(), opt);
    const auto rep = coord_fixture::check_case1(in.view(), r.plans);
    ASSERT_TRUE(rep.ok) << "trial " << trial << ": " << rep.problem;
    EXPECT_TRUE(rep.tight) << "trial " << trial;
    EXPECT_NEAR(rep.makespan, r.makespan, 1e-6);
    for (const auto& as : r.schedule) EXPECT_GE(as.start, in.not_before) << "trial " << trial;
    EXPECT_GE(r.makespan, not_before_bound(in) - 1e-9) << "trial " << trial;
    EXPECT_GE(r.bound, not_before_bound(in) - 1e-9) << "trial " << trial << ": bound";
    EXPECT_LE(r.bound, r.makespan + 1e-9);
    EXPECT_GE(r.makespan, free.makespan - 1e-6) << "waiting never shortens the task";
    if (small && r.status == hulk::status::optimal) {
      ++exact;
      EXPECT_NEAR(r.makespan, coord_fixture::brute_force_makespan(in.view(), opt.max_extra_agents),
                  1e-6)
          << "trial " << trial;
    }
  }
  EXPECT_GE(exact, 8);
}

// Every entry of every answer is timed no earlier than not_before.
template <class Calls>
std::size_t entries_before(const Calls& calls, double not_before) {
  std::size_t n = 0;
  for (const auto& c : calls)
    for (const auto& pl : c.answer.plans)
      for (const auto& e : pl.entries) n += e.time < not_before - 1e-9 ? 1 : 0;
  return n;
}

// Events in the trace that start or complete something before not_before.
std::size_t actions_before(const std::vector<co::event>& trace, double not_before) {
  std::size_t n = 0;
  for (const auto& e : trace)
    if (e.kind == co::event_kind::subtask_started || e.kind == co::event_kind::goal_reached ||
        e.kind == co::event_kind::subtask_done)
      n += e.time < not_before - 1e-9 ? 1 : 0;
  return n;
}

template <class Strategy>
void run_with_not_before(sim::scenario_task kind, std::size_t agents, std::size_t subtasks,
                         double not_before) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    sim::world<> w({.seed = seed});
    const auto sc = sim::make_local_scenario(
        {.kind = kind, .agents = agents, .subtasks = subtasks, .seed = seed});
    const auto placed = sim::place(w, sc);
    recording<Strategy, plain_state> strategy;
    const auto run =
        sim::run_local(w, placed.task, placed.subteam, strategy, {.not_before = not_before});
    ASSERT_EQ(run.outcome, sim::run_outcome::complete) << "seed " << seed;
    EXPECT_TRUE(w.task_done(placed.task));
    ASSERT_FALSE(strategy.calls.empty());
    for (const auto& c : strategy.calls) EXPECT_EQ(c.not_before, not_before) << "passed through";
    EXPECT_EQ(entries_before(strategy.calls, not_before), 0u) << "seed " << seed;
    EXPECT_EQ(actions_before(run.trace, not_before), 0u) << "seed " << seed;
    bool started = false;
    for (const auto& e : run.trace)
      started = started || (e.kind == co::event_kind::subtask_started &&
                            e.time <= not_before + w.options().dt + 1e-9);
    EXPECT_TRUE(started) << "seed " << seed << ": the subteam was ready, so it starts at once";
  }
}

TEST(NotBefore, RoutingInTheWorld) {
  run_with_not_before<co::collaborative_routing<2>>(sim::scenario_task::delivery, 12, 8, 6.0);
}
TEST(NotBefore, ExplorationInTheWorld) {
  run_with_not_before<co::sec_exploration>(sim::scenario_task::surveillance, 12, 8, 5.0);
}
TEST(NotBefore, CoalitionFormationInTheWorld) {
  run_with_not_before<co::dynamic_coalition_formation<2>>(sim::scenario_task::capture, 16, 6, 6.0);
}

// Two subteams share one world and step together; each has its own task and strategy, and
// both are given the same not-before start (or none). Returns each task's first start.
template <class StrategyA, class StrategyB>
std::pair<double, double> run_pair(sim::world<>& w, hulk::task_id ta,
                                   const std::vector<hulk::agent_id>& a, hulk::task_id tb,
                                   const std::vector<hulk::agent_id>& b, double not_before,
                                   StrategyA& sa, StrategyB& sb) {
  sim::problem_buffers<2> buf_a, buf_b;
  w.apply(sa.plan(w.view(ta, a, buf_a, not_before)));
  w.apply(sb.plan(w.view(tb, b, buf_b, not_before)));
  std::map<std::uint32_t, int> team;  // agent -> 0 (a) or 1 (b)
  for (auto x : a) team[x.value()] = 0;
  for (auto x : b) team[x.value()] = 1;
  double first_a = hulk::infinity, first_b = hulk::infinity;
  std::vector<co::event> ev_a, ev_b;
  while (!(w.task_done(ta) && w.task_done(tb)) && w.now() < 120.0) {
    ev_a.clear();
    ev_b.clear();
    for (const auto& e : w.step()) {
      const bool mine_a =
          e.task.valid() ? e.task == ta : e.event.agent.valid() && team[e.event.agent.value()] == 0;
      (mine_a ? ev_a : ev_b).push_back(e.event);
      if (e.event.kind == co::event_kind::subtask_started) {
        double& first = e.task == ta ? first_a : first_b;
        first = std::min(first, e.event.time);
      }
    }
    w.apply(sa.update(w.view(ta, a, buf_a, not_before), ev_a));
    w.apply(sb.update(w.view(tb, b, buf_b, not_before), ev_b));
  }
  EXPECT_TRUE(w.task_done(ta));
  EXPECT_TRUE(w.task_done(tb));
  return {first_a, first_b};
}

// Subteam A waits next to its task; subteam B still has ~10 m to go to its own. The common
// start T is computed here, independently: the latest straight-line arrival of any member at
// any subtask of its task (both subteams are ready by then).
struct together_pair {
  sim::world<> w{sim::world_options{.target_speed = 0.0}};
  hulk::task_id ta{}, tb{};
  std::vector<hulk::agent_id> a{}, b{};
  double common_start = 0.0;

  explicit together_pair(hulk::task_kind kind_b) {
    hulk::task_spec<2> sa, sb;
    sa.area.center = Eigen::Vector2d(5, 5);
    sb.area.center = Eigen::Vector2d(25, 5);
    sb.kind = kind_b;
    sa.subtasks = {{.required = 2, .action = sim::delivery_action, .location = {5, 6}},
                   {.required = 1, .action = sim::delivery_action, .location = {6, 4}}};
    sb.subtasks = {{.required = 2, .action = sim::delivery_action, .location = {25, 6}},
                   {.required = 2, .action = sim::delivery_action, .location = {24, 4}}};
    ta = w.add_task(sa, sim::scenario_duration());
    tb = w.add_task(sb, sim::scenario_duration());
    for (int i = 0; i < 3; ++i)
      a.push_back(w.add_agent(Eigen::Vector2d(4.0 + i, 3.0), 1.5, {sim::delivery_action}));
    for (int i = 0; i < 4; ++i)
      b.push_back(w.add_agent(Eigen::Vector2d(14.0, 3.0 + i), 1.5, {sim::delivery_action}));
    auto latest = [&](const hulk::task_spec<2>& t, const std::vector<hulk::agent_id>& team) {
      double out = 0.0;
      for (auto x : team)
        for (const auto& s : t.subtasks)
          out = std::max(out, (s.location - w.agent(x).pos).norm() / 1.5);
      return out;
    };
    common_start = std::max(latest(sa, a), latest(sb, b));
  }
};

TEST(NotBefore, ATogetherPairSplitOverTwoSubteamsStartsAtOneTime) {
  {  // without a common start, A starts seconds before B
    together_pair pair(hulk::task_kind::static_known);
    co::collaborative_routing<2> sa, sb;
    const auto [fa, fb] =
        run_pair(pair.w, pair.ta, pair.a, pair.tb, pair.b, -hulk::infinity, sa, sb);
    EXPECT_GT(fb - fa, 3.0);
  }
  {
    together_pair pair(hulk::task_kind::static_known);
    co::collaborative_routing<2> sa, sb;
    const double T = pair.common_start;
    const auto [fa, fb] = run_pair(pair.w, pair.ta, pair.a, pair.tb, pair.b, T, sa, sb);
    EXPECT_DOUBLE_EQ(sa.last_solution().schedule.front().start, T) << "planned at T";
    EXPECT_DOUBLE_EQ(sb.last_solution().schedule.front().start, T) << "planned at T";
    EXPECT_EQ(fa, fb) << "one common step";
    EXPECT_GE(fa, T - 1e-9);
    EXPECT_LE(fa, T + pair.w.options().dt + 1e-9);
  }
}

// The same across two local cases: subteam B captures (static) targets with DCF.
TEST(NotBefore, ATogetherPairOfDifferentCasesStartsAtOneTime) {
  together_pair pair(hulk::task_kind::dynamic_known);
  co::collaborative_routing<2> sa;
  co::dynamic_coalition_formation<2> sb;
  const double T = pair.common_start + 1.0;  // the capture radius lets B be early, not late
  const auto [fa, fb] = run_pair(pair.w, pair.ta, pair.a, pair.tb, pair.b, T, sa, sb);
  EXPECT_EQ(fa, fb) << "one common step";
  EXPECT_GE(fa, T - 1e-9);
  EXPECT_LE(fa, T + pair.w.options().dt + 1e-9);
}

}  // namespace
