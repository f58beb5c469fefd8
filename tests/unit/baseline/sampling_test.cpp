// SAMP-1 / SAMP-2 (baseline/sampling.hpp) on hand-built and seeded random planning problems:
// the FleetPlanner semantics of every plan, determinism, brute-force optimality of the
// number of tasks started on tiny instances, SAMP-2's blindness to hidden subtasks, budgets.
#include <hulk/baseline/sampling.hpp>
#include <hulk/fleet.hpp>
#include <hulk/sim.hpp>

#include <gtest/gtest.h>

#include "coordinator_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "../../../examples/common/fleet_run_checker.hpp"

namespace sampling_test {

using hulk::action_id;
using hulk::agent_id;
using hulk::capability_set;
using hulk::task_id;
using hulk::team_id;
using hulk::baseline::sampling_level;
using hulk::baseline::sampling_options;
using hulk::baseline::sampling_planner;
using task = hulk::fleet::fleet_task<>;
using agent = hulk::coordinate::agent_state<2, void>;
using problem = hulk::fleet::planning_problem<>;
using entry = hulk::assign::task_entry<task>;

#ifdef HULK_TEST_CASE_DIVISOR
constexpr int divisor = HULK_TEST_CASE_DIVISOR;
#else
constexpr int divisor = 1;
#endif

struct instance {
  std::vector<agent> agents;
  std::vector<task> tasks;
  std::vector<entry> entries;
  std::vector<agent_id> unavailable;
  std::vector<hulk::assign::active_subteam> subteams;
  double now = 0.0;

  [[nodiscard]] problem view() const {
    problem p;
    p.now = now;
    p.num_actions = 3;
    p.tasks = entries;
    p.agents = agents;
    p.unavailable = unavailable;
    p.subteams = subteams;
    p.first_new_team = team_id{50u};
    p.eta = hulk::saturating_duration({2.0, 3.0, 4.0});
    return p;
  }
};

capability_set type_caps(int type) {
  switch (type) {
    case 0: return capability_set{action_id{0u}, action_id{1u}};
    case 1: return capability_set{action_id{0u}, action_id{2u}};
    default: return capability_set{action_id{1u}, action_id{2u}};
  }
}

struct draws {
  std::mt19937_64 rng;
  explicit draws(std::uint64_t seed) : rng(seed) {}
  double unit() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
  double in(double lo, double hi) { return lo + (hi - lo) * unit(); }
  int pick(int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1)); }
};

agent make_agent(draws& d, int i) {
  agent a;
  a.id = agent_id{i};
  a.pos = Eigen::Vector2d(d.in(1, 29), d.in(1, 24));
  a.free_pos = a.pos;
  a.caps = type_caps(d.pick(0, 2));
  a.speed = 1.5;
  if (d.unit() < 0.2) {
    a.free_at = d.in(0, 5);
    a.free_pos = Eigen::Vector2d(d.in(1, 29), d.in(1, 24));
  }
  return a;
}

task make_task(draws& d, int subtasks, int max_required) {
  task t;
  t.area.center = Eigen::Vector2d(d.in(4, 26), d.in(4, 21));
  t.eta = hulk::saturating_duration({2.0, 3.0, 4.0});
  for (int j = 0; j < subtasks; ++j) {
    hulk::subtask_spec<2> s;
    s.required = static_cast<std::size_t>(d.pick(1, max_required));
    s.action = action_id{static_cast<unsigned>(d.pick(0, 2))};
    s.location = t.area.center + Eigen::Vector2d(d.in(-2, 2), d.in(-2, 2));
    t.subtasks.push_back(s);
  }
  if (d.unit() < 0.3) {
    t.kind = hulk::task_kind::static_unknown;
    t.estimated_subtasks = static_cast<std::size_t>(d.pick(0, subtasks));  // all hidden, sometimes
  }
  return t;
}

/// Random problem: before-relations by index order, a together pair, executing tasks held by
/// existing subteams, some failed agents.
instance random_instance(std::uint64_t seed, int num_agents, int num_tasks, int max_subtasks = 4, int max_required = 2,
                         bool extras = true) {
  draws d(seed);
  instance in;
  for (int i = 0; i < num_agents; ++i) in.agents.push_back(make_agent(d, i));
  for (int k = 0; k < num_tasks; ++k) in.tasks.push_back(make_task(d, d.pick(1, max_subtasks), max_required));
  for (int k = 0; k < num_tasks; ++k) {
    entry e;
    e.id = task_id{k};
    e.task = &in.tasks[static_cast<std::size_t>(k)];
    for (int b = 0; b < k; ++b)
      if (d.unit() < 0.15) e.before.push_back(task_id{b});
    in.entries.push_back(e);
  }
  if (extras && num_tasks >= 4) {
    in.entries[0].state = hulk::task::task_state::executing;
    in.entries[0].expected_end = 7.0;
    in.subteams.push_back({team_id{3u}, {agent_id{0}, agent_id{1}}, task_id{0}});
    in.entries[1].state = hulk::task::task_state::finished;
    const int a = num_tasks - 1, b = num_tasks - 2;
    in.entries[static_cast<std::size_t>(a)].before.clear();
    in.entries[static_cast<std::size_t>(b)].before.clear();
    in.entries[static_cast<std::size_t>(a)].together_group = 0;
    in.entries[static_cast<std::size_t>(b)].together_group = 0;
    for (auto& e : in.entries)  // nothing waits for a together member (keeps the order acyclic)
      std::erase_if(e.before, [&](task_id t) { return t == task_id{a} || t == task_id{b}; });
  }
  if (extras && num_agents >= 6) in.unavailable.push_back(agent_id{num_agents - 1});
  return in;
}

/// What a plan's team must cover: max n_j per action over the subtasks the level sees.
hulk::capacity_vector visible_need(const task& t, sampling_level level) {
  hulk::capacity_vector need;
  const std::size_t visible =
      level == sampling_level::subtasks ? t.subtasks.size() - std::min(t.estimated_subtasks, t.subtasks.size())
                                        : t.subtasks.size();
  for (std::size_t j = 0; j < visible; ++j) {
    const auto a = t.subtasks[j].action.index();
    need[a] = std::max<std::uint16_t>(need[a], static_cast<std::uint16_t>(t.subtasks[j].required));
  }
  return need;
}

/// The FleetPlanner semantics (fleet/concepts.hpp) of `plan` for `in`; a failure names the rule.
void expect_semantics(const instance& in, const hulk::fleet::fleet_plan& plan, sampling_level level) {
  const problem p = in.view();
  std::map<task_id, const entry*> by_id;
  for (const auto& e : in.entries) by_id[e.id] = &e;
  std::set<agent_id> out(in.unavailable.begin(), in.unavailable.end());
  std::set<agent_id> pinned;
  for (const auto& s : in.subteams) pinned.insert(s.members.begin(), s.members.end());
  std::set<team_id> ids;
  std::set<agent_id> members;
  std::map<task_id, std::size_t> team_of;
  for (std::size_t q = 0; q < plan.teams.size(); ++q) {
    const auto& t = plan.teams[q];
    EXPECT_FALSE(t.existing);
    EXPECT_GE(t.id, p.first_new_team) << "new team ids start at first_new_team";
    EXPECT_TRUE(ids.insert(t.id).second) << "team ids distinct";
    ASSERT_EQ(t.tasks.size(), 1u);
    ASSERT_EQ(t.start.size(), 1u);
    ASSERT_EQ(t.end.size(), 1u);
    EXPECT_GE(t.start[0], p.now);
    EXPECT_GE(t.end[0], t.start[0]);
    ASSERT_FALSE(t.members.empty());
    const entry& e = *by_id.at(t.tasks[0]);
    EXPECT_EQ(e.state, hulk::task::task_state::pending) << "only pending tasks";
    EXPECT_TRUE(team_of.emplace(e.id, q).second) << "a task in at most one team";
    hulk::capacity_vector have;
    for (agent_id m : t.members) {
      EXPECT_EQ(out.count(m), 0u) << "agent " << m << " is unavailable";
      EXPECT_EQ(pinned.count(m), 0u) << "agent " << m << " belongs to an existing subteam";
      EXPECT_TRUE(members.insert(m).second) << "agent " << m << " in two teams";
      const agent& a = in.agents.at(m.index());
      EXPECT_TRUE(std::isfinite(a.free_at));
      for (std::size_t k = 0; k < hulk::max_capacity_actions; ++k)
        if (a.caps.contains_index(k)) ++have[k];
    }
    const auto need = visible_need(*e.task, level);
    EXPECT_TRUE(need.fits_in(have)) << "task " << e.id << " not covered";
    EXPECT_GT(need.total(), 0u) << "a task with nothing visible is never planned";
    for (task_id b : e.before) {
      const auto it = by_id.find(b);
      if (it == by_id.end() || it->second->state != hulk::task::task_state::pending) continue;
      ASSERT_EQ(team_of.count(b), 1u) << "pending predecessor " << b << " of " << e.id << " planned before it";
      EXPECT_LE(plan.teams[team_of.at(b)].end[0], t.start[0] + 1e-9) << "starts after its predecessor's end";
    }
  }
  // Together groups: whole, in different teams, one common start.
  std::map<int, std::vector<task_id>> groups;
  for (const auto& e : in.entries)
    if (e.state == hulk::task::task_state::pending && e.together_group >= 0) groups[e.together_group].push_back(e.id);
  for (const auto& g : groups) {
    std::size_t planned = 0;
    std::set<std::size_t> teams;
    std::set<double> starts;
    for (task_id t : g.second)
      if (team_of.count(t) != 0) {
        ++planned;
        teams.insert(team_of.at(t));
        starts.insert(plan.teams[team_of.at(t)].start[0]);
      }
    if (planned == 0) continue;
    EXPECT_EQ(planned, g.second.size()) << "together group planned whole";
    EXPECT_EQ(teams.size(), planned) << "together tasks in different teams";
    EXPECT_EQ(starts.size(), 1u) << "together tasks start together";
  }
  if (plan.teams.empty()) {
    EXPECT_NE(plan.status, hulk::status::feasible);
  }
}

bool same_plan(const hulk::fleet::fleet_plan& a, const hulk::fleet::fleet_plan& b) {
  if (a.status != b.status || a.work != b.work || a.teams.size() != b.teams.size() || a.unassignable != b.unassignable)
    return false;
  for (std::size_t q = 0; q < a.teams.size(); ++q) {
    const auto &x = a.teams[q], &y = b.teams[q];
    if (x.id != y.id || x.tasks != y.tasks || x.members != y.members || x.start != y.start || x.end != y.end)
      return false;
  }
  return true;
}

TEST(SamplingPlanner, ModelsFleetPlanner) {
  static_assert(hulk::fleet::FleetPlanner<sampling_planner>);
  static_assert(hulk::fleet::FleetPlanner<sampling_planner, problem>);
}

TEST(SamplingPlanner, RandomPlansKeepTheSemanticsAndAreDeterministic) {
  for (const auto level : {sampling_level::tasks, sampling_level::subtasks}) {
    for (std::uint64_t seed = 1; seed <= 40 / divisor; ++seed) {
      const instance in = random_instance(seed, 6 + static_cast<int>(seed % 10), 4 + static_cast<int>(seed % 6));
      const sampling_options opt{.level = level, .samples = 600, .seed = seed};
      const sampling_planner planner(opt);
      const auto plan = planner.plan(in.view());
      SCOPED_TRACE(testing::Message() << "seed " << seed << " level " << static_cast<int>(level));
      expect_semantics(in, plan, level);
      EXPECT_LE(plan.work, opt.samples);
      EXPECT_TRUE(same_plan(plan, planner.plan(in.view()))) << "same seed, same plan";
      EXPECT_TRUE(same_plan(plan, sampling_planner(opt).plan(in.view()))) << "a fresh planner, same plan";
    }
  }
}

/// The most tasks a plan can start with fresh agents: every assignment of agents to tasks
/// (or to none), a task counted when its agents cover it, its pending predecessors are
/// counted and its together group is whole.
std::size_t brute_force_startable(const instance& in, sampling_level level) {
  std::vector<std::size_t> pending;
  for (std::size_t k = 0; k < in.entries.size(); ++k)
    if (in.entries[k].state == hulk::task::task_state::pending) pending.push_back(k);
  std::vector<std::size_t> free_agents;
  std::set<agent_id> pinned(in.unavailable.begin(), in.unavailable.end());
  for (const auto& s : in.subteams) pinned.insert(s.members.begin(), s.members.end());
  for (std::size_t i = 0; i < in.agents.size(); ++i)
    if (pinned.count(in.agents[i].id) == 0) free_agents.push_back(i);
  const std::size_t choices = pending.size() + 1;
  std::size_t combos = 1;
  for (std::size_t i = 0; i < free_agents.size(); ++i) combos *= choices;
  std::size_t best = 0;
  for (std::size_t c = 0; c < combos; ++c) {
    std::vector<hulk::capacity_vector> have(pending.size());
    std::size_t code = c;
    for (std::size_t i : free_agents) {
      const std::size_t to = code % choices;
      code /= choices;
      if (to == pending.size()) continue;
      for (std::size_t k = 0; k < hulk::max_capacity_actions; ++k)
        if (in.agents[i].caps.contains_index(k)) ++have[to][k];
    }
    std::vector<bool> in_set(pending.size());
    for (std::size_t q = 0; q < pending.size(); ++q) {
      const auto need = visible_need(*in.entries[pending[q]].task, level);
      in_set[q] = need.total() > 0 && need.fits_in(have[q]);
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t q = 0; q < pending.size(); ++q) {
        if (!in_set[q]) continue;
        bool ok = true;
        for (task_id b : in.entries[pending[q]].before)
          for (std::size_t r = 0; r < pending.size(); ++r)
            if (in.entries[pending[r]].id == b && !in_set[r]) ok = false;
        const int g = in.entries[pending[q]].together_group;
        if (g >= 0)
          for (std::size_t r = 0; r < pending.size(); ++r)
            if (in.entries[pending[r]].together_group == g && !in_set[r]) ok = false;
        if (!ok) {
          in_set[q] = false;
          changed = true;
        }
      }
    }
    best = std::max<std::size_t>(best, static_cast<std::size_t>(std::count(in_set.begin(), in_set.end(), true)));
  }
  return best;
}

TEST(SamplingPlanner, LargeBudgetStartsTheMostTasksOnTinyInstances) {
  std::size_t nontrivial = 0;
  for (const auto level : {sampling_level::tasks, sampling_level::subtasks}) {
    for (std::uint64_t seed = 100; seed < 100 + 60 / divisor; ++seed) {
      draws d(seed);
      const int agents = d.pick(2, 4), tasks = d.pick(1, 3);
      instance in = random_instance(seed, agents, tasks, 3, 2, false);
      if (tasks >= 2 && d.unit() < 0.3) {
        in.entries[0].together_group = 1;
        in.entries[1].together_group = 1;
        in.entries[1].before.clear();
        if (tasks == 3) std::erase(in.entries[2].before, task_id{0});
      }
      const auto plan = sampling_planner({.level = level, .samples = 20000 / divisor, .seed = seed}).plan(in.view());
      SCOPED_TRACE(testing::Message() << "seed " << seed << " level " << static_cast<int>(level));
      expect_semantics(in, plan, level);
      const std::size_t best = brute_force_startable(in, level);
      EXPECT_EQ(plan.teams.size(), best);
      nontrivial += best >= 2 ? 1 : 0;
    }
  }
  EXPECT_GT(nontrivial, 0u) << "some instances start several tasks";
}

TEST(SamplingPlanner, SubtaskLevelNeverPlansATaskWithNothingDetected) {
  instance in;
  for (int i = 0; i < 6; ++i) {
    agent a;
    a.id = agent_id{i};
    a.pos = Eigen::Vector2d(i, 0);
    a.free_pos = a.pos;
    a.caps = capability_set{action_id{0u}, action_id{1u}, action_id{2u}};
    in.agents.push_back(a);
  }
  for (int k = 0; k < 3; ++k) {
    task t;
    t.area.center = Eigen::Vector2d(10 + k, 5);
    t.kind = hulk::task_kind::static_unknown;
    t.subtasks.push_back({.required = 1, .action = action_id{0u}, .location = t.area.center});
    t.subtasks.push_back({.required = 2, .action = action_id{1u}, .location = t.area.center});
    t.estimated_subtasks = k == 0 ? 2 : k == 1 ? 1 : 0;  // 0: nothing detected; 1: one detected
    in.tasks.push_back(t);
  }
  for (int k = 0; k < 3; ++k) in.entries.push_back({.id = task_id{k}, .task = &in.tasks[static_cast<std::size_t>(k)]});
  const auto two = sampling_planner({.level = sampling_level::subtasks, .samples = 3000}).plan(in.view());
  expect_semantics(in, two, sampling_level::subtasks);
  for (const auto& t : two.teams) EXPECT_NE(t.tasks[0], task_id{0}) << "task 0 has no detected subtask";
  EXPECT_EQ(two.teams.size(), 2u) << "tasks 1 and 2 with 6 agents at once";
  const auto one_detected =
      std::find_if(two.teams.begin(), two.teams.end(), [](const auto& t) { return t.tasks[0] == task_id{1}; });
  ASSERT_NE(one_detected, two.teams.end());
  EXPECT_GE(one_detected->members.size(), 1u);
  // SAMP-1 plans with the estimate: all three.
  const auto one = sampling_planner({.level = sampling_level::tasks, .samples = 3000}).plan(in.view());
  expect_semantics(in, one, sampling_level::tasks);
  EXPECT_EQ(one.teams.size(), 3u) << "6 agents able to do everything, 2 per task: all three at once";
  // Only hidden subtasks everywhere: nothing to plan, and not unassignable either.
  for (auto& t : in.tasks) t.estimated_subtasks = t.subtasks.size();
  const auto none = sampling_planner({.level = sampling_level::subtasks, .samples = 500}).plan(in.view());
  EXPECT_TRUE(none.teams.empty());
  EXPECT_TRUE(none.unassignable.empty());
  EXPECT_EQ(none.status, hulk::status::infeasible);
}

TEST(SamplingPlanner, ZeroBudgetReturnsNoTeams) {
  const instance in = random_instance(7, 10, 6);
  for (const auto level : {sampling_level::tasks, sampling_level::subtasks}) {
    const auto plan = sampling_planner({.level = level, .samples = 0}).plan(in.view());
    EXPECT_TRUE(plan.teams.empty());
    EXPECT_EQ(plan.work, 0u);
    EXPECT_NE(plan.status, hulk::status::feasible);
  }
  const auto timed = sampling_planner({.samples = 1000000, .time_limit = 0.0}).plan(in.view());
  EXPECT_TRUE(timed.teams.empty());
  EXPECT_EQ(timed.status, hulk::status::time_limit);
}

TEST(SamplingPlanner, NothingPendingIsOptimalAndEmpty) {
  instance in = random_instance(3, 5, 2, 2, 1, false);
  for (auto& e : in.entries) e.state = hulk::task::task_state::finished;
  const auto plan = sampling_planner().plan(in.view());
  EXPECT_EQ(plan.status, hulk::status::optimal);
  EXPECT_TRUE(plan.teams.empty());
}

TEST(SamplingPlanner, TasksBeyondTheFleetAreUnassignable) {
  instance in = random_instance(5, 4, 2, 1, 1, false);
  in.tasks[1].subtasks = {{.required = 9, .action = action_id{2u}, .location = in.tasks[1].area.center}};
  for (const auto level : {sampling_level::tasks, sampling_level::subtasks}) {
    const auto plan = sampling_planner({.level = level, .samples = 500}).plan(in.view());
    expect_semantics(in, plan, level);
    EXPECT_EQ(plan.unassignable, std::vector<task_id>{task_id{1}});
  }
}

TEST(SamplingPlanner, MalformedProblemsThrow) {
  instance in = random_instance(9, 5, 3, 2, 1, false);
  in.entries[2].id = task_id{0};
  EXPECT_THROW((void)sampling_planner().plan(in.view()), hulk::invalid_argument);
  instance nulled = random_instance(9, 5, 3, 2, 1, false);
  nulled.entries[1].task = nullptr;
  EXPECT_THROW((void)sampling_planner().plan(nulled.view()), hulk::invalid_argument);
  instance agents = random_instance(9, 5, 3, 2, 1, false);
  agents.agents[3].id = agent_id{1};
  EXPECT_THROW((void)sampling_planner().plan(agents.view()), hulk::invalid_argument);
  instance zero = random_instance(9, 5, 3, 2, 1, false);
  zero.tasks[0].subtasks[0].required = 0;
  EXPECT_THROW((void)sampling_planner().plan(zero.view()), hulk::invalid_argument);
}

// The default budget on a problem of the paper's size (80 agents, 30 tasks, ~16 subtasks
// each): the time per call is printed; under the sanitizers a smaller budget runs.
TEST(SamplingPlanner, PaperSizedProblemWithTheDefaultBudget) {
  const instance in = random_instance(2024, 80, 30, 30, 3);
  for (const auto level : {sampling_level::tasks, sampling_level::subtasks}) {
    sampling_options opt{.level = level};
    opt.samples /= static_cast<std::size_t>(divisor * divisor);
    const auto t0 = std::chrono::steady_clock::now();
    const auto plan = sampling_planner(opt).plan(in.view());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ sampling ] level %d, %zu samples, 80 agents, 30 tasks: %.3f s, %zu teams (%s)\n",
                static_cast<int>(level), plan.work, s, plan.teams.size(), plan.message.c_str());
    expect_semantics(in, plan, level);
    EXPECT_FALSE(plan.teams.empty());
  }
}

/// One mission of the paper's template (deliver, then survey, capture after the survey) per
/// instance, on a 16-agent fleet, run to its end by the coordinator with the sampler as its
/// planner; the run checker (capacity, ordering, non-preemption, acceptance) must pass.
std::vector<std::string> run_with_sampler(sampling_level level, std::uint64_t seed, std::size_t& done,
                                          std::size_t& total) {
  draws d(seed);
  hulk::sim::world<> w({.seed = seed});
  fleet_harness::run_facts facts;
  std::vector<agent_id> ids;
  for (int i = 0; i < 16; ++i) {
    const auto caps = type_caps(i % 3);
    const auto id = w.add_agent(i % 2 == 0 ? Eigen::Vector2d(3, 3) : Eigen::Vector2d(27, 22), 1.5, caps);
    ids.push_back(id);
    facts.agents[id] = caps;
  }
  const auto rel = baseline_test::template_mission(2, [&](const std::string&) {
    task t = make_task(d, d.pick(1, 3), 2);
    t.kind = hulk::task_kind::static_known;
    t.estimated_subtasks = 0;
    return t;
  });
  return baseline_test::run_mission(sampling_planner({.level = level, .samples = 2000, .seed = seed}), w, ids, facts,
                                    rel, [](const task& t) { return visible_need(t, sampling_level::tasks); }, done,
                                    total);
}

TEST(SamplingPlanner, DrivesTheCoordinatorThroughAValidRun) {
  for (const auto level : {sampling_level::tasks, sampling_level::subtasks}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      std::size_t done = 0, total = 0;
      const auto bad = run_with_sampler(level, seed, done, total);
      SCOPED_TRACE(testing::Message() << "seed " << seed << " level " << static_cast<int>(level));
      for (const auto& b : bad) ADD_FAILURE() << b;
      EXPECT_GT(total, 0u);
      EXPECT_EQ(done, total) << "known subtasks only: every task is done";
    }
  }
}

}  // namespace sampling_test
