// The world as the executor of a whole fleet (issue 9): caller-given sparse task ids, agents
// working for one task (sensing only for it), random failures, activity accounting and its
// timeline, and what a coordinator reads (events, agent states).
#include <gtest/gtest.h>

#include <hulk/coordinate.hpp>
#include <hulk/sim.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "fleet_fixtures.hpp"

namespace fleet_world_test {
namespace {
namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using hulk::agent_id;
using hulk::subtask_id;
using hulk::task_id;
using vec = Eigen::Vector2d;
using world = sim::world<hulk::saturating_duration, 2>;
using entry = co::plan_entry<2>;
using act = co::agent_activity;
using fleet_fixture::count;

constexpr int case_divisor = HULK_TEST_CASE_DIVISOR;
const hulk::saturating_duration eta{{2.0, 3.0, 4.0}};

hulk::task_spec<2> task_at(const char* name, vec center, hulk::task_kind kind,
                           std::vector<hulk::subtask_spec<2>> subs) {
  hulk::task_spec<2> t{.name = name};  // constructed: g++ 12 warns falsely on assigning
  t.area.center = center;
  t.area.radius = 3.0;
  t.kind = kind;
  t.subtasks = std::move(subs);
  return t;
}
hulk::subtask_spec<2> sub(std::size_t n, hulk::action_id a, vec at) {
  return {.required = n, .action = a, .location = at};
}

TEST(FleetWorld, TasksKeepTheCallersSparseIdsInAnyOrder) {
  world w;
  const auto a = task_at("a", vec(5, 5), hulk::task_kind::static_known,
                         {sub(1, sim::delivery_action, vec(5, 5))});
  const auto b = task_at("b", vec(20, 10), hulk::task_kind::dynamic_known,
                         {sub(2, sim::grasping_action, vec(20, 10))});
  const auto c = task_at("c", vec(10, 20), hulk::task_kind::static_unknown,
                         {sub(1, sim::perception_action, vec(10, 20))});
  EXPECT_EQ(w.add_task(task_id{17u}, a, eta), task_id{17u});
  EXPECT_EQ(w.add_task(task_id{3u}, b, eta), task_id{3u});
  EXPECT_EQ(w.add_task(task_id{1000000u}, c, eta), task_id{1000000u});

  ASSERT_EQ(w.tasks().size(), 3u);  // in insertion order
  EXPECT_EQ(w.tasks()[0].id, task_id{17u});
  EXPECT_EQ(w.tasks()[1].id, task_id{3u});
  EXPECT_EQ(w.tasks()[2].id, task_id{1000000u});
  EXPECT_EQ(w.task(task_id{3u}).name, "b");
  EXPECT_EQ(w.task(task_id{1000000u}).name, "c");
  EXPECT_EQ(w.subtask(subtask_id{1u}).task, task_id{3u});
  EXPECT_TRUE(w.has_task(task_id{17u}));
  EXPECT_FALSE(w.has_task(task_id{4u}));
  EXPECT_THROW((void)w.task(task_id{4u}), hulk::invalid_argument);
  EXPECT_THROW((void)w.task_done(task_id{0u}), hulk::invalid_argument);

  // One authority: a repeated or invalid id is refused, and a refused task adds nothing.
  EXPECT_THROW((void)w.add_task(task_id{3u}, a, eta), hulk::invalid_argument);
  EXPECT_THROW((void)w.add_task(task_id{}, a, eta), hulk::invalid_argument);
  const auto bad =
      task_at("bad", vec(5, 5), hulk::task_kind::static_known,
              {sub(1, sim::delivery_action, vec(5, 5)), sub(1, sim::delivery_action, vec(15, 15))});
  EXPECT_THROW((void)w.add_task(task_id{5u}, bad, eta), hulk::invalid_argument);
  EXPECT_FALSE(w.has_task(task_id{5u}));
  EXPECT_EQ(w.subtasks().size(), 3u);
  EXPECT_EQ(w.tasks().size(), 3u);
  // Without an id: one past the largest so far.
  EXPECT_EQ(w.add_task(a, eta), task_id{1000001u});

  // Lookups, views and events all go by the caller's ids.
  const agent_id x = w.add_agent(vec(5, 5), 1.5, {sim::delivery_action});
  w.set_plan(x, {entry{.time = 0.0,
                       .goal = vec(5, 5),
                       .action = sim::delivery_action,
                       .subtask = subtask_id{0u}}});
  sim::problem_buffers<2> buf;
  const std::vector<agent_id> team{x};
  EXPECT_EQ(w.view(task_id{17u}, team, buf).subtasks.size(), 1u);
  EXPECT_TRUE(w.view(task_id{1000000u}, team, buf).subtasks.empty());  // hidden
  EXPECT_THROW((void)w.view(task_id{18u}, team, buf), hulk::invalid_argument);
  const auto evs = w.step();
  ASSERT_EQ(count(evs, co::event_kind::subtask_started), 1u);
  for (const auto& e : evs) {
    if (e.event.kind == co::event_kind::subtask_started) {
      EXPECT_EQ(e.task, task_id{17u});
    }
    if (e.event.kind == co::event_kind::targets_moved) {
      EXPECT_EQ(e.task, task_id{3u});
    }
  }
  EXPECT_EQ(count(evs, co::event_kind::targets_moved), 1u);
}

TEST(FleetWorld, IdsOfAnyTaskTypeAndAFreshWorldsAllocation) {
  world w;
  const auto a = task_at("a", vec(5, 5), hulk::task_kind::static_known,
                         {sub(1, sim::delivery_action, vec(5, 5))});
  EXPECT_EQ(w.add_task(a, eta), task_id{0u});
  EXPECT_EQ(w.add_task(a, eta), task_id{1u});
  EXPECT_EQ(w.add_task(task_id{10u}, a, eta), task_id{10u});
  EXPECT_EQ(w.add_task(a, eta), task_id{11u});
  EXPECT_EQ(w.add_task(task_id{4u}, a, eta), task_id{4u});  // below the largest: fine
  EXPECT_EQ(w.add_task(a, eta), task_id{12u});
  // A user task type, under an id.
  struct my_task {
    vec center() const { return vec(20, 20); }
    double radius() const { return 2.0; }
    hulk::task_kind kind = hulk::task_kind::static_known;
    std::vector<hulk::subtask_spec<2>> subtasks{sub(1, sim::delivery_action, vec(20, 21))};
  };
  static_assert(hulk::Task<my_task>);
  EXPECT_EQ(w.add_task(task_id{99u}, my_task{}, eta), task_id{99u});
  EXPECT_EQ(w.task(task_id{99u}).area.radius, 2.0);
  EXPECT_EQ(w.add_task(my_task{}, eta), task_id{100u});
  EXPECT_THROW((void)w.add_task(task_id{99u}, my_task{}, eta), hulk::invalid_argument);
}

// Paper, Sec. III-B case 2: hidden subtasks are revealed by the sensing of the subteam's own
// agents. Agents standing on a hidden subtask detect nothing unless they work for its task.
TEST(FleetWorld, OnlyAgentsAssignedToTheTaskDetectItsHiddenSubtasks) {
  world w;
  const task_id t = w.add_task(task_id{40u},
                               task_at("t", vec(12, 10), hulk::task_kind::static_unknown,
                                       {sub(1, sim::perception_action, vec(12, 10))}),
                               eta);
  const task_id other = w.add_task(task_id{41u},
                                   task_at("o", vec(13, 11), hulk::task_kind::static_unknown,
                                           {sub(1, sim::perception_action, vec(15, 12))}),
                                   eta);
  const agent_id idle = w.add_agent(vec(12, 10), 1.5, {sim::perception_action});
  const agent_id foreign = w.add_agent(vec(12, 10), 1.5, {sim::perception_action});
  const agent_id mine = w.add_agent(vec(12, 10), 1.5, {sim::perception_action});
  const agent_id dead = w.add_agent(vec(15, 12), 1.5, {sim::perception_action});
  w.assign(foreign, other);  // within 2 m of t's subtask, working for another task
  w.assign(dead, other);     // on other's subtask, failing before it can sense
  w.schedule_failure(dead, 0.0);
  EXPECT_EQ(w.assignment(idle), task_id{});
  EXPECT_EQ(w.assignment(foreign), other);
  for (int k = 0; k < 20; ++k)
    EXPECT_EQ(count(w.step(), co::event_kind::subtask_detected), 0u) << k;
  EXPECT_TRUE(w.subtask(subtask_id{0u}).hidden);
  EXPECT_TRUE(w.subtask(subtask_id{1u}).hidden);
  EXPECT_TRUE(w.task(t).known.empty());

  w.assign(mine, t);
  const auto evs = w.step();
  ASSERT_EQ(count(evs, co::event_kind::subtask_detected), 1u);
  for (const auto& e : evs)
    if (e.event.kind == co::event_kind::subtask_detected) {
      EXPECT_EQ(e.event.agent, mine);
      EXPECT_EQ(e.event.subtask, subtask_id{0u});
      EXPECT_EQ(e.task, t);
    }
  EXPECT_FALSE(w.subtask(subtask_id{0u}).hidden);
  EXPECT_TRUE(w.subtask(subtask_id{1u}).hidden) << "its only agent failed";

  // Reassignment moves the sensing: `idle` now works for `other` and walks to its subtask.
  w.assign(mine, task_id{});
  EXPECT_EQ(w.assignment(mine), task_id{});
  w.assign(idle, other);
  w.set_plan(idle, {entry{.time = 0.0, .goal = vec(15, 12)}});
  int detected = -1;
  for (int k = 1; k <= 30 && detected < 0; ++k)
    if (count(w.step(), co::event_kind::subtask_detected) == 1) detected = k;
  // 2 m of sensing: from 3.61 m away it must close 1.61 m at 0.15 m per step.
  EXPECT_EQ(detected, 11);
  EXPECT_THROW(w.assign(idle, task_id{7u}), hulk::invalid_argument);
  EXPECT_THROW(w.assign(agent_id{9u}, t), hulk::invalid_argument);
  EXPECT_EQ(w.assignment(idle), other) << "a refused assignment changes nothing";
}

TEST(FleetWorld, RunLocalAssignsItsSubteamToItsTask) {
  world w;
  const auto sc = sim::make_local_scenario(
      {.kind = sim::scenario_task::surveillance, .agents = 4, .subtasks = 3, .seed = 2});
  const auto placed = sim::place(w, sc);
  co::sec_exploration strategy;
  const auto run = sim::run_local(w, placed.task, placed.subteam, strategy, {.time_limit = 2.0});
  (void)run;
  for (agent_id a : placed.subteam) EXPECT_EQ(w.assignment(a), placed.task);
}

// docs/scenario.md: each agent fails with probability alpha at a time uniform in the first 300 s.
// The truth is recomputed here from the raw generator: per agent in id order, 53 bits for the
// coin, then 53 bits for the time.
TEST(FleetWorld, RandomFailuresFollowAlphaAndTheWindowReproducibly) {
  const std::size_t n = 4000;
  const double alpha = 0.1, window = 300.0;
  auto make = [&](std::uint64_t seed) {
    world w;
    for (std::size_t i = 0; i < n; ++i) (void)w.add_agent(vec(1, 1), 1.5, {sim::delivery_action});
    w.schedule_random_failures(alpha, window, seed);
    std::vector<double> times;
    for (const auto& a : w.agents()) times.push_back(a.fails_at);
    return times;
  };
  const auto times = make(77);
  std::mt19937_64 raw(77);
  std::size_t failing = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = static_cast<double>(raw() >> 11) * 0x1.0p-53;
    const double t = window * (static_cast<double>(raw() >> 11) * 0x1.0p-53);
    EXPECT_EQ(times[i], u < alpha ? t : hulk::infinity) << i;
    if (times[i] < hulk::infinity) {
      ++failing;
      sum += times[i];
      EXPECT_GE(times[i], 0.0);
      EXPECT_LT(times[i], window);
    }
  }
  // alpha N = 400, sigma = sqrt(N alpha (1 - alpha)) = 19: within 4 sigma.
  EXPECT_NEAR(static_cast<double>(failing), alpha * n, 76.0);
  // Uniform times: mean 150 s, sigma of the mean 300 / sqrt(12 * 400) = 4.3 s.
  EXPECT_NEAR(sum / static_cast<double>(failing), window / 2, 18.0);
  EXPECT_EQ(make(77), times);
  EXPECT_NE(make(78), times);

  // A failure due in (t, t + dt] happens in the step from t, and its event carries t (rule 1
  // comes before the clock advances).
  world w;
  for (std::size_t i = 0; i < 300; ++i) (void)w.add_agent(vec(1, 1), 1.5, {sim::delivery_action});
  w.schedule_random_failures(0.5, 20.0, 5);
  std::vector<double> due;
  for (const auto& a : w.agents()) due.push_back(a.fails_at);
  std::size_t events = 0;
  for (int k = 0; k < 201; ++k)
    for (const auto& e : w.step())
      if (e.event.kind == co::event_kind::agent_failed) {
        ++events;
        const double t = due[e.event.agent.index()];
        EXPECT_GT(t, e.event.time - 1e-9);
        EXPECT_LE(t, e.event.time + w.options().dt + 1e-9);
      }
  EXPECT_EQ(events, static_cast<std::size_t>(std::count_if(
                        due.begin(), due.end(), [](double t) { return t < hulk::infinity; })));
  EXPECT_EQ(w.activity_sample().overall[act::failed], events);
}

TEST(FleetWorld, RandomFailuresEdgeCasesAndBadArguments) {
  world w;
  for (int i = 0; i < 50; ++i) (void)w.add_agent(vec(1, 1), 1.5, {sim::delivery_action});
  w.schedule_failure(agent_id{0u}, 5.0);
  w.schedule_random_failures(0.0, 300.0, 1);
  EXPECT_EQ(w.agent(agent_id{0u}).fails_at, 5.0) << "agents not drawn keep their failure";
  for (std::size_t i = 1; i < 50; ++i) EXPECT_EQ(w.agents()[i].fails_at, hulk::infinity);
  w.schedule_random_failures(1.0, 300.0, 1);
  for (const auto& a : w.agents()) EXPECT_LT(a.fails_at, 300.0);
  for (double bad : {-0.1, 1.5, std::nan("")})
    EXPECT_THROW(w.schedule_random_failures(bad, 300.0, 1), hulk::invalid_argument);
  for (double bad : {0.0, -1.0, hulk::infinity, std::nan("")})
    EXPECT_THROW(w.schedule_random_failures(0.1, bad, 1), hulk::invalid_argument);
}

// Counts of the agents' activities, kept here from the agents themselves, overall and per
// capability set.
struct tally {
  std::array<double, sim::activity_kinds> overall{};
  std::map<std::uint64_t, std::array<double, sim::activity_kinds>> by_type{};
  sim::activity_counts counts{};
  std::map<std::uint64_t, sim::activity_counts> type_counts{};

  void count_now(const world& w) {
    counts = {};
    type_counts.clear();
    for (const auto& a : w.agents()) {
      const auto k = static_cast<std::size_t>(a.activity);
      ++counts.agents[k];
      ++type_counts[a.caps.mask()].agents[k];
    }
  }
  void add(double dt) {
    for (std::size_t k = 0; k < sim::activity_kinds; ++k) {
      overall[k] += dt * static_cast<double>(counts.agents[k]);
      for (const auto& [mask, c] : type_counts)
        by_type[mask][k] += dt * static_cast<double>(c.agents[k]);
    }
  }
};

// Paper, Table I (time-averaged T/W/X agents) and Fig. 4 (modes over time).
TEST(FleetWorld, ActivityTimeIsTheSumOverStepsOfDtTimesTheCounts) {
  const auto script = fleet_fixture::make_script(3, {.steps = 900});
  world w(script.opt.world);
  fleet_fixture::driver<world> d(w, script);
  d.begin();
  EXPECT_EQ(w.activity_time().elapsed, 0.0);
  for (double s : w.activity_time().overall.agent_seconds) EXPECT_EQ(s, 0.0);
  tally truth;
  for (std::size_t k = 0; k < script.opt.steps; ++k) {
    d.before_step(k);
    truth.count_now(w);
    const auto before = w.activity_sample();
    ASSERT_EQ(before.overall, truth.counts) << "sample after the caller's plans, step " << k;
    (void)w.step();
    truth.count_now(w);
    truth.add(script.opt.world.dt);
    const auto now = w.activity_sample();
    ASSERT_EQ(now.overall, truth.counts) << k;
    ASSERT_EQ(now.time, w.now());
    for (const auto& t : now.by_type) ASSERT_EQ(t.counts, truth.type_counts.at(t.caps.mask()));
  }
  const auto& total = w.activity_time();
  EXPECT_NEAR(total.elapsed, w.now(), 1e-12);
  const double tol = 1e-9 * static_cast<double>(script.opt.steps);
  for (auto a : {act::idle, act::travelling, act::waiting, act::executing, act::failed}) {
    const auto k = static_cast<std::size_t>(a);
    EXPECT_NEAR(total.overall[a], truth.overall[k], tol) << co::to_string(a);
    EXPECT_GT(total.overall[a], 0.0) << co::to_string(a) << " never happened";
    EXPECT_NEAR(total.average(a), truth.overall[k] / w.now(), 1e-9);
  }
  ASSERT_EQ(total.by_type.size(), 3u);  // the fleet types A, B, C, in order of appearance
  EXPECT_EQ(total.by_type[0].caps, sim::fleet_type_capabilities(0));
  EXPECT_EQ(total.by_type[1].caps, sim::fleet_type_capabilities(1));
  EXPECT_EQ(total.by_type[2].caps, sim::fleet_type_capabilities(2));
  for (const auto& t : total.by_type)
    for (std::size_t k = 0; k < sim::activity_kinds; ++k)
      EXPECT_NEAR(t.seconds.agent_seconds[k], truth.by_type.at(t.caps.mask())[k], tol);
  // Every agent is somewhere at every instant.
  double all = 0.0;
  for (double s : total.overall.agent_seconds) all += s;
  EXPECT_NEAR(all, w.now() * static_cast<double>(w.agents().size()), tol);
}

// Records at time 0 and at the first step at or after each multiple of record_every.
TEST(FleetWorld, TimelineRecordsTheCountsEveryRecordEverySeconds) {
  for (double every : {1.0, 0.25, 0.05}) {
    auto script = fleet_fixture::make_script(4, {.steps = 300 / case_divisor});
    script.opt.world.record_every = every;
    world w(script.opt.world);
    fleet_fixture::driver<world> d(w, script);
    d.begin();
    tally truth;
    std::vector<sim::activity_record> expected;
    for (std::size_t k = 0; k < script.opt.steps; ++k) {
      d.before_step(k);
      if (k == 0) {
        truth.count_now(w);
        expected.push_back({.time = 0.0, .counts = truth.counts});
      }
      const double before = w.now();
      (void)w.step();
      truth.count_now(w);
      // A multiple of `every` in (before, now] (with the world's time tolerance).
      const double m = std::floor((w.now() + 1e-9) / every) * every;
      if (m > before + 1e-9) expected.push_back({.time = w.now(), .counts = truth.counts});
    }
    const auto got = w.timeline();
    ASSERT_EQ(got.size(), expected.size()) << every;
    for (std::size_t r = 0; r < got.size(); ++r) {
      EXPECT_EQ(got[r], expected[r]) << every << ", record " << r;
    }
  }
  {  // 1 s by default; 0: none
    world w;
    (void)w.add_agent(vec(0, 0), 1.5, {sim::delivery_action});
    for (int k = 0; k < 100; ++k) (void)w.step();
    ASSERT_EQ(w.timeline().size(), 11u);
    EXPECT_NEAR(w.timeline()[10].time, 10.0, 1e-9);
    EXPECT_EQ(w.timeline()[10].counts[act::idle], 1u);
    world none({.record_every = 0.0});
    (void)none.add_agent(vec(0, 0), 1.5, {sim::delivery_action});
    for (int k = 0; k < 100; ++k) (void)none.step();
    EXPECT_TRUE(none.timeline().empty());
  }
  EXPECT_THROW((world({.record_every = -1.0})), hulk::invalid_argument);
}

// What an online coordinator reads between steps.
TEST(FleetWorld, EventsAndAgentStatesForACoordinator) {
  world w;
  const task_id t = w.add_task(task_id{8u},
                               task_at("t", vec(10, 10), hulk::task_kind::static_known,
                                       {sub(2, sim::delivery_action, vec(10, 10))}),
                               eta);
  const agent_id a = w.add_agent(vec(10, 10), 1.5, {sim::delivery_action});
  const agent_id b = w.add_agent(vec(10, 10), 1.5, {sim::delivery_action});
  const agent_id c = w.add_agent(vec(0, 0), 1.5, {sim::grasping_action});
  const agent_id d = w.add_agent(vec(0, 0), 1.5, {sim::grasping_action});
  for (agent_id x : {a, b}) {
    w.assign(x, t);
    w.set_plan(x, {entry{.time = 0.0,
                         .goal = vec(10, 10),
                         .action = sim::delivery_action,
                         .subtask = subtask_id{0u}}});
  }
  w.set_plan(c, {entry{.time = 0.0, .goal = vec(6, 8)}});
  w.schedule_failure(d, 0.05);
  EXPECT_TRUE(w.events().empty());
  const auto evs = w.step();
  EXPECT_EQ(w.events().data(), evs.data());
  EXPECT_EQ(w.events().size(), evs.size());
  EXPECT_EQ(count(w.events(), co::event_kind::subtask_started), 1u);
  EXPECT_EQ(count(w.events(), co::event_kind::agent_failed), 1u);

  // eta(n = 2, delivery, k = 2) = 3 s from t = 0.1.
  const auto sa = w.state(a);
  EXPECT_TRUE(sa.alive);
  EXPECT_EQ(sa.activity, act::executing);
  EXPECT_EQ(sa.engaged, subtask_id{0u});
  EXPECT_NEAR(sa.free_at, 3.1, 1e-9);
  EXPECT_EQ(sa.free_pos, vec(10, 10));
  const auto sc = w.state(c);
  EXPECT_EQ(sc.activity, act::travelling);
  EXPECT_FALSE(sc.engaged.valid());
  EXPECT_EQ(sc.free_at, w.now());
  EXPECT_EQ(sc.free_pos, sc.pos);
  EXPECT_NEAR(sc.pos.norm(), 0.15, 1e-12);
  const auto sd = w.state(d);
  EXPECT_FALSE(sd.alive);
  EXPECT_EQ(sd.activity, act::failed);
  EXPECT_EQ(sd.pos, vec(0, 0));

  // A replan of an executing agent waits for the end of its subtask.
  w.set_plan(a, {entry{.time = 0.0, .goal = vec(12, 10)}});
  for (int k = 0; k < 29; ++k) (void)w.step();
  EXPECT_EQ(w.state(a).activity, act::executing);
  (void)w.step();
  EXPECT_EQ(count(w.events(), co::event_kind::subtask_done), 1u);
  EXPECT_TRUE(w.task_done(t));
  EXPECT_FALSE(w.state(a).engaged.valid());
  EXPECT_EQ(w.state(a).activity, act::travelling);
  EXPECT_EQ(w.state(b).activity, act::idle);
}

}  // namespace
}  // namespace fleet_world_test
