// Whole coordinator runs over the headless world under fault patterns: random failures,
// bursts (a whole subteam at once), agents failing mid-subtask, the last capable agents of an
// action, and releases at the same update as another trigger. Every run is checked from the
// trace and the world's events alone (never the coordinator's own bookkeeping):
//  - nothing completed is lost or redone: a subtask is done once in the world, a task
//    finishes once and never fails or starts after it finished, a mission is done once and
//    never has a failed task;
//  - every released mission ends done or failed, a failed one with a reason;
//  - no failed agent acts after its failure: it gets no command once the coordinator was told,
//    the world reports nothing of it and it does not move (plus the run checker's rules);
//  - the run terminates: every mission is over before the time limit.
// Each pattern's success rate (missions done / released over its seeds) is recorded as the
// test property `<pattern>_success_rate` and printed as one line `fault-rate ...`.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "fixtures.hpp"

namespace fleet_fault_test {

using namespace fleet_fixture;
using kind = hulk::fleet::trace_record::kind;
using hulk::coordinate::event_kind;

std::string lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

/// The properties of the file comment, from the trace and the world's events.
std::vector<std::string> check_faults(const run& r) {
  std::vector<std::string> bad = fleet_harness::check_run(r.trace.records, r.facts);
  for (const auto& c : r.commands_to_failed) bad.push_back(c);
  // The world: each subtask done once; a failed agent is named by no later event.
  std::set<std::pair<hulk::task_id, hulk::subtask_id>> done;
  std::set<hulk::agent_id> dead;
  for (const auto& e : r.world_events) {
    if (e.event.kind == event_kind::subtask_done && !done.insert({e.task, e.event.subtask}).second)
      bad.push_back("subtask " + std::to_string(e.event.subtask.value()) + " of task " + fleet_harness::id(e.task) +
                    " was done twice");
    if (e.event.agent.valid() && dead.count(e.event.agent) != 0)
      bad.push_back("failed agent " + fleet_harness::id(e.event.agent) + " reported " +
                    std::string(hulk::coordinate::to_string(e.event.kind)));
    if (e.event.kind == event_kind::agent_failed) dead.insert(e.event.agent);
  }
  // The trace: tasks and missions.
  std::map<hulk::task_id, int> finished;
  std::map<hulk::task_id, std::string> failed;
  std::map<hulk::mission_id, int> mission_done;
  std::map<hulk::mission_id, std::vector<hulk::task_id>> tasks_of;
  for (const auto& t : r.trace.records) {
    switch (t.what) {
      case kind::mission_released:
        tasks_of[t.mission] = t.tasks;
        break;
      case kind::task_finished:
        if (++finished[t.task] > 1) bad.push_back("task " + fleet_harness::id(t.task) + " finished twice");
        if (failed.count(t.task) != 0) bad.push_back("task " + fleet_harness::id(t.task) + " finished after it failed");
        break;
      case kind::task_failed:
        if (finished.count(t.task) != 0) bad.push_back("task " + fleet_harness::id(t.task) + " failed after it finished");
        if (!failed.emplace(t.task, t.text).second) bad.push_back("task " + fleet_harness::id(t.task) + " failed twice");
        break;
      case kind::task_reopened:
        if (finished.count(t.task) != 0) bad.push_back("task " + fleet_harness::id(t.task) + " reopened after it finished");
        break;
      case kind::mission_done:
        if (++mission_done[t.mission] > 1) bad.push_back("mission " + std::to_string(t.mission.value()) + " done twice");
        break;
      default:
        break;
    }
  }
  if (!r.all_over) bad.push_back("the run did not end: missions were still running at t=" + std::to_string(r.end_time));
  if (tasks_of.size() != r.released) bad.push_back("the trace holds " + std::to_string(tasks_of.size()) +
                                                   " releases, the runner made " + std::to_string(r.released));
  for (const auto& [m, ts] : tasks_of) {
    const std::string name = "mission " + std::to_string(m.value());
    std::string reason;
    for (hulk::task_id t : ts)
      if (failed.count(t) != 0 && reason.empty()) reason = failed[t].empty() ? "(empty)" : failed[t];
    const bool is_done = mission_done.count(m) != 0;
    if (is_done && !reason.empty()) bad.push_back(name + " is done but one of its tasks failed: " + reason);
    if (!is_done && reason.empty()) bad.push_back(name + " ended neither done nor failed");
    if (reason == "(empty)") bad.push_back(name + " failed without a reason");
    const auto rec = r.records.find(m);
    if (rec == r.records.end()) {
      bad.push_back(name + " is unknown to the coordinator");
      continue;
    }
    if ((rec->second.done < hulk::infinity) != is_done) bad.push_back(name + ": the coordinator's done disagrees");
    if (rec->second.failed != !reason.empty()) bad.push_back(name + ": the coordinator's failed disagrees");
    if (rec->second.failed && rec->second.failure_reason.empty())
      bad.push_back(name + ": the coordinator keeps no failure reason");
  }
  return bad;
}

/// Wraps a pattern: failed agents must not move (the world's positions, step by step).
struct frozen_check {
  std::map<hulk::agent_id, Eigen::Vector2d> at;
  std::vector<std::string>* bad = nullptr;
  void operator()(step_context& c) {
    for (const auto& [a, p] : at)
      if ((c.world.state(a).pos - p).norm() > 0.0) bad->push_back("failed agent " + fleet_harness::id(a) + " moved");
    for (const auto& e : c.events)
      if (e.event.kind == event_kind::agent_failed) at.emplace(e.event.agent, c.world.state(e.event.agent).pos);
  }
};

struct tally {
  std::size_t done = 0, released = 0, runs = 0, failed_missions = 0, agent_failures = 0, reopened = 0;
};

/// Runs `o` with `pattern` for `seeds` seeds from `first`, checks each run, records the rate.
template <class MakePattern>
tally run_pattern(const char* name, scenario_options o, unsigned first, unsigned seeds, MakePattern make) {
  tally t;
  for (unsigned seed = first; seed < first + seeds; ++seed) {
    o.seed = seed;
    std::vector<std::string> moved;
    frozen_check frozen{{}, &moved};
    step_hook pattern = make(seed);
    const run r = run_scenario(o, [&](step_context& c) {
      if (pattern) pattern(c);
      frozen(c);
    });
    std::vector<std::string> bad = check_faults(r);
    bad.insert(bad.end(), moved.begin(), moved.end());
    EXPECT_TRUE(bad.empty()) << name << " seed " << seed << ":\n" << lines(bad);
    for (const auto& [id, m] : r.records) {
      t.done += m.done < hulk::infinity;
      t.failed_missions += m.failed;
    }
    t.released += r.released;
    ++t.runs;
    t.reopened += r.stats.reopened;
    for (const auto& e : r.world_events) t.agent_failures += e.event.kind == event_kind::agent_failed;
  }
  const double rate = t.released == 0 ? 0.0 : static_cast<double>(t.done) / static_cast<double>(t.released);
  ::testing::Test::RecordProperty(std::string(name) + "_success_rate", std::to_string(rate));
  std::printf("fault-rate pattern=%s seeds=%zu released=%zu done=%zu failed=%zu rate=%.3f agent_failures=%zu reopened=%zu\n",
              name, t.runs, t.released, t.done, t.failed_missions, rate, t.agent_failures, t.reopened);
  return t;
}

constexpr unsigned seeds = 8 / HULK_TEST_CASE_DIVISOR + 1;

scenario_options base() {
  scenario_options o;
  o.agents = 18;
  o.missions = 3;
  o.instances = 1;
  o.release_gap = 20.0;
  o.time_limit = 500.0;
  return o;
}

TEST(CoordinatorFaults, RandomFailures) {
  scenario_options o = base();
  o.alpha = 0.3;
  const tally t = run_pattern("random", o, 100, seeds, [](unsigned) { return step_hook{}; });
  EXPECT_GT(t.agent_failures, t.runs);
}

/// The whole crew of a started task fails at once, in the step after the start (the first
/// `bursts` tasks with a crew of two or more).
TEST(CoordinatorFaults, WholeSubteamAtOnce) {
  scenario_options o = base();
  o.agents = 24;
  const tally t = run_pattern("subteam_burst", o, 200, seeds, [](unsigned seed) {
    return step_hook([left = 1 + static_cast<int>(seed % 2)](step_context& c) mutable {
      for (std::size_t i = c.first_new; i < c.trace.size() && left > 0; ++i) {
        const auto& r = c.trace[i];
        if (r.what != kind::task_started || r.agents.size() < 2) continue;
        for (hulk::agent_id a : r.agents) c.fail(a);
        --left;
      }
    });
  });
  EXPECT_GE(t.agent_failures, 2 * t.runs);
  EXPECT_GT(t.reopened, 0u) << "a crew lost at once must reopen its task";
}

/// Agents fail while they execute a subtask (engaged in the world), up to a few per run.
TEST(CoordinatorFaults, AgentMidSubtask) {
  scenario_options o = base();
  o.agents = 21;
  const tally t = run_pattern("mid_subtask", o, 300, seeds, [](unsigned seed) {
    return step_hook([rng = std::mt19937(seed), left = 4](step_context& c) mutable {
      if (left == 0) return;
      for (hulk::agent_id a{0u}; a.value() < 21; a = hulk::agent_id{a.value() + 1}) {
        const auto s = c.world.state(a);
        if (!s.alive || !s.engaged.valid() || rng() % 8 != 0) continue;
        c.fail(a);
        if (--left == 0) return;
      }
    });
  });
  EXPECT_GE(t.agent_failures, 2 * t.runs);
}

/// Every perception-capable agent (types A and B) fails: first all but one at `t0`, then the
/// last one while it executes (or 30 s later). Missions that still need perception must be
/// reported failed with a reason; those that never needed it (F(del & F cap)) must complete.
TEST(CoordinatorFaults, LastCapableAgentOfAnAction) {
  scenario_options o = base();
  o.agents = 24;
  o.missions = 4;
  o.without_perception_every = 2;
  std::size_t needs_failed = 0;
  for (unsigned seed = 400; seed < 400 + seeds; ++seed) {
    o.seed = seed;
    const int capable = o.agents / 4 + (o.agents - o.agents / 4) / 2;  // types A and B come first
    const double t0 = 10.0 + 5.0 * (seed % 4);
    std::vector<std::string> moved;
    frozen_check frozen{{}, &moved};
    bool first = false, last = false;
    const run r = run_scenario(o, [&](step_context& c) {
      const hulk::agent_id lone{static_cast<unsigned>(capable - 1)};
      if (!first && c.world.now() >= t0) {
        for (int i = 0; i + 1 < capable; ++i) c.fail(hulk::agent_id{static_cast<unsigned>(i)});
        first = true;
      } else if (first && !last && (c.world.state(lone).engaged.valid() || c.world.now() >= t0 + 30.0)) {
        c.fail(lone);
        last = true;
      }
      frozen(c);
    });
    std::vector<std::string> bad = check_faults(r);
    bad.insert(bad.end(), moved.begin(), moved.end());
    EXPECT_TRUE(bad.empty()) << "seed " << seed << ":\n" << lines(bad);
    for (const auto& [id, m] : r.records) {
      if (!r.needs_perception.at(id)) {
        EXPECT_LT(m.done, hulk::infinity) << "seed " << seed << ": mission " << id.value()
                                          << " needs no perception, yet " << m.failure_reason;
      }
      needs_failed += r.needs_perception.at(id) && m.failed;
    }
  }
  // With every perception agent gone at 25 s at the latest, some mission needing it fails.
  EXPECT_GT(needs_failed, 0u);
  tally t = run_pattern("last_capable", o, 400, seeds, [&](unsigned seed) {
    const int capable = o.agents / 4 + (o.agents - o.agents / 4) / 2;
    const double t0 = 10.0 + 5.0 * (seed % 4);
    return step_hook([capable, t0, done = false](step_context& c) mutable {
      if (done || c.world.now() < t0) return;
      for (int i = 0; i < capable; ++i) c.fail(hulk::agent_id{static_cast<unsigned>(i)});
      done = true;
    });
  });
  EXPECT_GT(t.failed_missions, 0u);
  EXPECT_LT(t.failed_missions, t.released);
}

/// Releases at the same update as another trigger: mission k > 0 is released right after a
/// step in which an agent failed (odd k) or a task finished (even k, trigger I may fire too),
/// so one update handles both; a random live agent is failed every 15 s to provide the
/// failures. A release never waits for a later trigger: each is planned at that update.
TEST(CoordinatorFaults, ReleaseAtTheSameUpdateAsAnotherTrigger) {
  scenario_options o = base();
  o.agents = 24;
  o.missions = 4;
  o.release_gap = 1e6;  // only mission 0 on the clock; the pattern releases the others
  const tally t = run_pattern("release_with_trigger", o, 500, seeds, [](unsigned seed) {
    return step_hook([rng = std::mt19937(seed), k = std::size_t{1}, next_fail = 15.0,
                      last_release = 0.0](step_context& c) mutable {
      bool failed_now = false, finished_now = false;
      for (const auto& e : c.events) failed_now = failed_now || e.event.kind == event_kind::agent_failed;
      for (std::size_t i = c.first_new; i < c.trace.size(); ++i)
        finished_now = finished_now || c.trace[i].what == kind::task_finished;
      // Even k: with a completion, or with a failure when none came for 40 s (nothing runs).
      const bool stalled = c.world.now() > last_release + 40.0;
      if ((k % 2 == 1 && failed_now) || (k % 2 == 0 && (finished_now || (stalled && failed_now)))) {
        c.release_next_now = true;
        last_release = c.world.now();
        ++k;
      }
      if (c.world.now() >= next_fail) {
        next_fail += 15.0;
        const hulk::agent_id a{static_cast<unsigned>(rng() % 24)};
        if (c.world.state(a).alive) c.fail(a);
      }
    });
  });
  EXPECT_EQ(t.released, 4 * t.runs) << "every mission was released";
}

/// Records the trace and runs `during_plan` inside every planning call (a hook of the replan).
struct reentrant_observer {
  std::vector<hulk::fleet::trace_record> records;
  std::function<void()> during_plan;
  void on_trace(const hulk::fleet::trace_record& r) { records.push_back(r); }
  template <class Problem>
  void on_planning_problem(const Problem&) {
    if (during_plan) during_plan();
  }
};
using reentrant_coordinator =
    hulk::fleet::coordinator<2, hulk::saturating_duration, hulk::straight_line_navigation, void,
                             hulk::fleet::hulk_planner, hulk::fleet::default_strategies<2>, reentrant_observer>;

hulk::fleet::mission_release<> one_task_mission(unsigned id, const std::string& name, double x) {
  hulk::fleet::mission_release<> m;
  m.id = hulk::mission_id{id};
  m.formula = "F " + name;
  hulk::fleet::fleet_task<> t;
  t.name = name;
  t.eta = hulk::saturating_duration({2.0, 3.0, 4.0});
  t.area.center = Eigen::Vector2d(x, 6.0);
  t.subtasks.push_back({1, hulk::action_id{1u}, t.area.center});
  m.tasks = {t};
  return m;
}

void register_tasks(world_t& w, const hulk::fleet::mission_release<>& m, const hulk::fleet::release_result& r) {
  for (const auto& entry : r.tasks) {
    const auto& t = *std::find_if(m.tasks.begin(), m.tasks.end(), [&](const auto& x) { return x.name == entry.first; });
    hulk::task_spec<2> spec;
    spec.name = t.name;
    spec.area = t.area;
    spec.kind = t.kind;
    spec.subtasks = t.subtasks;
    w.add_task(entry.second, spec, t.eta);
  }
}

/// Regression: a release from inside a replan (here the observer's planning hook; a planner
/// or strategy holding the coordinator could do the same) added tasks to the task graph while
/// the planner was handed entries pointing at the graph's payloads, and the replan then
/// dropped its trigger. It is refused now with a message, nothing changes, an update from
/// inside an update throws, and the mission released after the update is planned and done.
TEST(CoordinatorFaults, ReleaseFromInsideAReplanIsRefused) {
  world_t w({.seed = 3});
  std::vector<hulk::agent_id> ids;
  for (int i = 0; i < 6; ++i) ids.push_back(w.add_agent(Eigen::Vector2d(3, 3), 1.5, type_caps(i % 3)));
  reentrant_coordinator co(ids);
  const auto first = one_task_mission(0, "a", 6.0), second = one_task_mission(1, "b", 9.0);
  const auto r0 = co.release(first, 0.0);
  ASSERT_EQ(r0.status, hulk::status::optimal) << r0.message;
  register_tasks(w, first, r0);
  std::optional<hulk::fleet::release_result> inner;
  bool nested_threw = false;
  co.observer().during_plan = [&] {
    if (inner) return;
    inner = co.release(second, w.now());
    try {
      (void)co.update(w);
    } catch (const hulk::invalid_argument&) {
      nested_threw = true;
    }
  };
  auto apply = [&](const hulk::fleet::commands<2>& c) {
    for (const auto& [a, t] : c.assignments) w.assign(a, t);
    for (const auto& p : c.plans) w.set_plan(p.agent, p.entries);
  };
  apply(co.update(w));
  ASSERT_TRUE(inner.has_value()) << "the first update plans";
  EXPECT_EQ(inner->status, hulk::status::invalid_input);
  EXPECT_NE(inner->message.find("during an update"), std::string::npos) << inner->message;
  EXPECT_TRUE(nested_threw);
  EXPECT_EQ(co.graph().task_count(), 1u);
  EXPECT_EQ(co.missions().count(second.id), 0u);
  co.observer().during_plan = {};
  const auto r1 = co.release(second, w.now());
  ASSERT_EQ(r1.status, hulk::status::optimal) << r1.message;
  register_tasks(w, second, r1);
  while (w.now() < 200.0 && !co.all_missions_over()) {
    apply(co.update(w));
    (void)w.step();
  }
  ASSERT_TRUE(co.all_missions_over());
  for (const auto& [id, m] : co.missions()) EXPECT_LT(m.done, hulk::infinity) << "mission " << id.value();
  std::size_t replans = 0;
  for (const auto& t : co.observer().records) replans += t.what == kind::replan;
  EXPECT_GE(replans, 2u) << "the later release is planned at its own update";
}

}  // namespace fleet_fault_test
