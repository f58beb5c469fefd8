// Issue 8, point 8: the user's agents and navigation model, end to end. A user's robot type
// (ground robots on a street grid, aerial ones flying straight) and an agent-aware roadmap
// drive the three strategies and the world; the plans' times are the model's (checked with
// the truth of navigation_fixtures.hpp), and executed in the world (sim's runner) they start
// when planned, within the clock's steps.
#include <gtest/gtest.h>

#include <hulk/sim.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "fixtures.hpp"
#include "navigation_fixtures.hpp"

namespace {
namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using nav_fixture::kind;
using nav_fixture::random_robots;
using nav_fixture::recording;
using nav_fixture::roadmap;
using nav_fixture::robot;
using nav_fixture::robot_instance;
using nav_fixture::truth;
using nav_fixture::truth_travel;
using nav_fixture::vec;
using robot_world = sim::world<hulk::saturating_duration, 2, roadmap, robot>;

TEST(Navigation, AgentStatesCarryTheUsersRobots) {
  robot r{.type = kind::aerial, .at = vec(1, 2), .speed = 2.0, .caps = {coord_fixture::delivery}};
  const auto s = co::agent_state_of(r, 4);
  EXPECT_EQ(s.data, &r);
  EXPECT_EQ(s.id, hulk::agent_id{4u});
  EXPECT_EQ(s.pos, vec(1, 2));
  EXPECT_EQ(s.speed, 2.0);
  EXPECT_TRUE(s.caps.contains(coord_fixture::delivery));
  EXPECT_EQ(&co::navigation_agent(s), &r) << "the model sees the user's robot";
  EXPECT_DOUBLE_EQ(co::travel_time_of(roadmap{}, s, vec(0, 0), vec(3, 4)), 2.5);
}

// The heuristic and the exact MILP plan with the robots' own travel times: the independent
// checker accepts the plans under the model's truth, every start is the last member's
// predicted arrival (tight), and the same plans are not tight under straight lines, so the
// times could not have come from straight-line travel.
TEST(Navigation, RoutingPlansWithTheRobotsOwnTravelTimes) {
  std::mt19937 rng(31);
  int exact = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const bool small = trial % 2 == 0;
    robot_instance in = small ? random_robots(rng, 3, 3, 2) : random_robots(rng, 14, 10, 3);
    const co::routing_options opt{.method = small ? co::routing_method::exact
                                                  : co::routing_method::heuristic};
    const auto r = co::solve_routing(in.view(), opt);
    const auto rep = coord_fixture::check_case1_with(in.view(), r.plans, truth_travel{});
    ASSERT_TRUE(rep.ok) << "trial " << trial << ": " << rep.problem;
    EXPECT_TRUE(rep.tight) << "trial " << trial;
    EXPECT_NEAR(rep.makespan, r.makespan, 1e-6);
    EXPECT_LE(r.bound, r.makespan + 1e-9);
    const auto straight =
        coord_fixture::check_case1_with(in.view(), r.plans, coord_fixture::straight_travel{});
    EXPECT_FALSE(straight.tight) << "trial " << trial << ": times of straight-line travel";
    if (small && r.status == hulk::status::optimal) {
      ++exact;
      EXPECT_NEAR(
          r.makespan,
          coord_fixture::brute_force_makespan_with(in.view(), opt.max_extra_agents, truth_travel{}),
          1e-6)
          << "trial " << trial;
    }
  }
  EXPECT_GE(exact, 6);
}

// Ground robots cannot cross the river: across it, only aerial robots are capable.
TEST(Navigation, RoutingLeavesOutRobotsTheModelCannotBringThere) {
  robot_instance in;
  in.nav.river_x = 10.0;
  for (int i = 0; i < 4; ++i)
    in.robots.push_back({.type = i == 3 ? kind::aerial : kind::ground,
                         .at = vec(8.0, 2.0 * i),
                         .caps = {coord_fixture::delivery}});
  in.subtasks.push_back({.id = hulk::subtask_id{0u},
                         .required = 1,
                         .action = coord_fixture::delivery,
                         .location = vec(12.0, 0.0)});  // across the river
  in.subtasks.push_back({.id = hulk::subtask_id{1u},
                         .required = 2,
                         .action = coord_fixture::delivery,
                         .location = vec(12.5, 3.0)});
  in.finish();
  const auto r = co::solve_routing(in.view());
  EXPECT_EQ(r.status, hulk::status::infeasible);
  ASSERT_EQ(r.unservable, std::vector<hulk::subtask_id>{hulk::subtask_id{1u}})
      << "one aerial robot for a subtask that needs two";
  ASSERT_EQ(r.schedule.size(), 1u);
  EXPECT_EQ(r.schedule[0].team, std::vector<hulk::agent_id>{hulk::agent_id{3u}});
  EXPECT_NEAR(r.schedule[0].start, truth(in.robots[3], in.robots[3].at, vec(12.0, 0.0)), 1e-9);
}

// Start of each subtask in the trace (the first start; none when it never started).
std::map<std::uint32_t, double> start_times(const std::vector<co::event>& trace) {
  std::map<std::uint32_t, double> out;
  for (const auto& e : trace)
    if (e.kind == co::event_kind::subtask_started) out.emplace(e.subtask.value(), e.time);
  return out;
}

// When each agent is first on the location of the subtask its current entry serves.
struct arrival_watch {
  std::vector<hulk::agent_id> team;
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> first{};  // (agent, subtask) -> t
  void on_step(const sim::step_event<robot_world>& ev) {
    for (auto a : team) {
      const auto& ag = ev.world.agent(a);
      const auto* e = ag.current();
      if (e == nullptr || e->is_visit()) continue;
      if ((ag.pos - ev.world.subtask(e->subtask).location).norm() <= 1e-6)
        first.emplace(std::pair{a.value(), e->subtask.value()}, ev.world.now());
    }
  }
};

// The world moves the robots by the same model: executing a routing plan, every robot gets
// to each of its subtasks when the model predicts (the truth), and every subtask starts when
// planned; later only by the clock's rounding, at most a step per leg and per duration of
// the chain of subtasks before it.
TEST(Navigation, RoutingExecutesInTheWorldAtThePlannedTimes) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    robot_instance in = random_robots(rng, 12, 9, 3);
    robot_world w({.seed = seed});
    hulk::task_spec<2> t;
    t.area.center = vec(12.0, 9.0);
    for (const auto& s : in.subtasks)
      t.subtasks.push_back({.required = s.required, .action = s.action, .location = s.location});
    const auto task = w.add_task(t, in.eta);
    std::vector<hulk::agent_id> team;
    for (const robot& r : in.robots) team.push_back(w.add_agent(r));
    recording<co::collaborative_routing<2>> strategy;
    for (auto id : team) strategy.expected_data.push_back(&w.user_agent(id));
    arrival_watch watch{team};
    const auto run = sim::run_local(w, task, team, strategy, {}, watch);
    ASSERT_EQ(run.outcome, sim::run_outcome::complete) << "seed " << seed;
    ASSERT_EQ(strategy.calls.size(), 1u);
    EXPECT_TRUE(strategy.calls[0].data_is_the_worlds) << "the strategy saw the world's robots";
    const auto& sol = strategy.inner.last_solution();
    // Chain depth: 1 for a subtask whose members come straight to it, one more per subtask
    // any member serves before it.
    std::map<std::uint32_t, int> depth, member_depth;
    std::map<std::uint32_t, double> length;
    for (const auto& as : sol.schedule) {
      int d = 1;
      for (auto a : as.team) d = std::max(d, member_depth[a.value()] + 1);
      depth[as.subtask.value()] = d;
      length[as.subtask.value()] = as.length;
      for (auto a : as.team) member_depth[a.value()] = d;
    }
    const double dt = w.options().dt;
    auto slack = [&](std::uint32_t subtask) { return (2 * depth[subtask] - 1) * dt + 1e-9; };
    const auto started = start_times(run.trace);
    for (const auto& as : sol.schedule) {
      ASSERT_TRUE(started.count(as.subtask.value())) << "seed " << seed;
      const double at = started.at(as.subtask.value());
      EXPECT_GE(at, as.start - 1e-9) << "seed " << seed << " subtask " << as.subtask.value();
      EXPECT_LE(at, as.start + slack(as.subtask.value()))
          << "seed " << seed << " subtask " << as.subtask.value();
    }
    std::size_t arrivals = 0;
    for (const auto& pl : sol.plans) {
      const robot& r = w.user_agent(pl.agent);
      double free = 0.0;
      vec from = r.at;
      for (const auto& e : pl.entries) {
        const double predicted = free + truth(r, from, e.goal);
        const auto it = watch.first.find({pl.agent.value(), e.subtask.value()});
        ASSERT_NE(it, watch.first.end()) << "seed " << seed;
        EXPECT_GE(it->second, predicted - 1e-9) << "seed " << seed << ": there too early";
        EXPECT_LE(it->second, predicted + slack(e.subtask.value())) << "seed " << seed;
        ++arrivals;
        free = e.time + length[e.subtask.value()];
        from = e.goal;
      }
    }
    EXPECT_GT(arrivals, 9u);
  }
}

// The times of an answer of SEC, checked against the truth: a visit is timed at its agent's
// predicted arrival (or not_before); a collaborative entry leaves every member time to get
// there, and the members of a team share its start.
void check_sec_answer(const nav_fixture::recorded_call<co::agent_state<2, robot>>& c,
                      const std::string& where) {
  std::map<std::uint32_t, const co::agent_state<2, robot>*> by_id;
  for (const auto& a : c.agents) by_id[a.id.value()] = &a;
  std::map<std::uint32_t, double> start;
  for (const auto& pl : c.answer.plans) {
    const auto& a = *by_id.at(pl.agent.value());
    double t = std::max(c.now, a.free_at);
    vec at = a.free_pos;
    for (const auto& e : pl.entries) {
      const double arrive = t + truth(*a.data, at, e.goal);
      if (e.is_visit()) {
        EXPECT_NEAR(e.time, std::max(arrive, c.not_before), 1e-9) << where;
      } else {
        EXPECT_GE(e.time, std::max(arrive, c.not_before) - 1e-9) << where;
        const auto [it, fresh] = start.emplace(e.subtask.value(), e.time);
        EXPECT_NEAR(it->second, e.time, 1e-9) << where << ": one start per team";
      }
      t = e.time;
      at = e.goal;
    }
  }
}

sim::local_scenario robot_scenario(sim::scenario_task task, std::size_t agents,
                                   std::size_t subtasks, std::uint64_t seed) {
  return sim::make_local_scenario(
      {.kind = task, .agents = agents, .subtasks = subtasks, .seed = seed});
}

std::vector<hulk::agent_id> add_robots(robot_world& w, const sim::local_scenario& sc) {
  std::vector<hulk::agent_id> team;
  for (std::size_t i = 0; i < sc.agents.size(); ++i)
    team.push_back(w.add_agent(robot{.type = i % 2 == 0 ? kind::ground : kind::aerial,
                                     .at = sc.agents[i].pos,
                                     .speed = sc.agents[i].speed,
                                     .caps = sc.agents[i].caps}));
  return team;
}

// Remembers each agent's current entry after every step, and checks the next step's visit
// completions and subtask starts against it: no earlier than planned, and at most a step per
// entry of the plan later (the first leg starts when the plan arrives).
struct execution_watch {
  std::vector<hulk::agent_id> team;
  std::map<std::uint32_t, std::pair<co::plan_entry<2>, std::size_t>> current{};
  std::size_t visits = 0, starts = 0, late = 0, early = 0;
  void check(double at, double planned, std::size_t cursor, double dt) {
    early += at < planned - 1e-9 ? 1 : 0;
    late += at > planned + static_cast<double>(cursor + 1) * dt + 1e-9 ? 1 : 0;
  }
  void on_step(const sim::step_event<robot_world>& ev) {
    const double dt = ev.world.options().dt;
    for (const auto& e : ev.events) {
      if (e.kind == co::event_kind::goal_reached) {
        auto it = current.find(e.agent.value());
        if (it == current.end() || !it->second.first.is_visit()) continue;
        ++visits;
        check(e.time, it->second.first.time, it->second.second, dt);
      } else if (e.kind == co::event_kind::subtask_started) {
        for (const auto& [agent, entry] : current)
          if (entry.first.subtask == e.subtask) {
            ++starts;
            check(e.time, entry.first.time, entry.second, dt);
          }
      }
    }
    current.clear();
    for (auto a : team)
      if (const auto* entry = ev.world.agent(a).current())
        current[a.value()] = {*entry, ev.world.agent(a).cursor};
  }
};

TEST(Navigation, ExplorationPlansAndExecutesWithTheRobotsOwnTravelTimes) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto sc = robot_scenario(sim::scenario_task::surveillance, 10, 8, seed);
    robot_world w({.seed = seed});
    const auto task = w.add_task(sc.task, sc.eta);
    const auto team = add_robots(w, sc);
    recording<co::sec_exploration> strategy;
    for (auto id : team) strategy.expected_data.push_back(&w.user_agent(id));
    execution_watch watch{team};
    const auto run = sim::run_local(w, task, team, strategy, {}, watch);
    ASSERT_EQ(run.outcome, sim::run_outcome::complete) << "seed " << seed;
    EXPECT_TRUE(w.task_done(task));
    ASSERT_GT(strategy.calls.size(), 1u);
    for (std::size_t k = 0; k < strategy.calls.size(); ++k) {
      EXPECT_TRUE(strategy.calls[k].data_is_the_worlds);
      check_sec_answer(strategy.calls[k],
                       "seed " + std::to_string(seed) + " call " + std::to_string(k));
    }
    EXPECT_GE(watch.visits, 2u) << "seed " << seed;
    EXPECT_GE(watch.starts, 2u) << "seed " << seed;
    EXPECT_EQ(watch.early, 0u) << "seed " << seed;
    EXPECT_EQ(watch.late, 0u) << "seed " << seed;
  }
}

// DCF's travel times are the model's (infinity, so not capable, across the river), and it
// captures every target in the world that moves the robots by the same model.
TEST(Navigation, CoalitionFormationUsesTheRobotsOwnTravelTimes) {
  robot_instance in;
  in.nav.river_x = 12.0;
  std::mt19937 rng(5);
  robot_instance base = random_robots(rng, 12, 6, 3);
  in.robots = base.robots;
  in.subtasks = base.subtasks;
  in.finish();
  co::dynamic_coalition_formation<2> strategy;
  const auto r = strategy.plan(in.view());
  ASSERT_TRUE(r.replanned);
  const auto& inst = strategy.last_instance();
  std::size_t unreachable = 0;
  for (std::size_t i = 0; i < inst.num_agents; ++i)
    for (std::size_t j = 0; j < inst.num_targets; ++j) {
      const auto& a = in.agents[strategy.last_agents()[i]];
      const auto& s = in.subtasks[strategy.last_targets()[j].index()];
      const double expected =
          a.caps.contains(s.action) ? truth(*a.data, a.pos, s.location, 12.0) : hulk::infinity;
      EXPECT_DOUBLE_EQ(inst.tau(i, j), expected) << i << " " << j;
      unreachable += a.caps.contains(s.action) && expected == hulk::infinity ? 1 : 0;
    }
  EXPECT_GT(unreachable, 0u) << "the river matters in this instance";

  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto sc = robot_scenario(sim::scenario_task::capture, 16, 6, seed);
    robot_world w({.seed = seed});
    const auto task = w.add_task(sc.task, sc.eta);
    const auto team = add_robots(w, sc);
    recording<co::dynamic_coalition_formation<2>> dcf;
    for (auto id : team) dcf.expected_data.push_back(&w.user_agent(id));
    const auto run = sim::run_local(w, task, team, dcf);
    EXPECT_EQ(run.outcome, sim::run_outcome::complete) << "seed " << seed;
    EXPECT_TRUE(w.task_done(task)) << "seed " << seed;
    for (const auto& c : dcf.calls) EXPECT_TRUE(c.data_is_the_worlds);
  }
}

}  // namespace
