// The C-MILP baselines (baseline/c_milp.hpp): the MILP optimum against brute force on tiny
// instances (both levels), the FleetPlanner semantics on seeded random problems, C-MILP-2's
// blindness to undetected subtasks, limits, malformed input, the model's size, and whole
// coordinator runs with either level as the planner (checked by the run checker).
#include <hulk/baseline/c_milp.hpp>
#include <hulk/fleet.hpp>
#include <hulk/sim.hpp>

#include <gtest/gtest.h>

#include "coordinator_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "../../../examples/common/fleet_run_checker.hpp"

// A named namespace: the files of a module binary share one unity translation unit.
namespace c_milp_test {

using hulk::action_id;
using hulk::agent_id;
using hulk::capability_set;
using hulk::task_id;
using hulk::team_id;
using hulk::baseline::c_milp_level;
using hulk::baseline::c_milp_options;
using hulk::baseline::c_milp_planner;
using task = hulk::fleet::fleet_task<>;
using agent = hulk::coordinate::agent_state<2>;
using entry = hulk::assign::task_entry<task>;
using problem = hulk::fleet::planning_problem<>;
using state = hulk::task::task_state;

struct instance {
  std::vector<agent> agents;
  std::vector<task> tasks;  // stable storage: entries point into it
  std::vector<entry> entries;
  std::vector<agent_id> unavailable;
  std::vector<hulk::assign::active_subteam> subteams;
  hulk::time_point now = 10.0;

  [[nodiscard]] problem view() const {
    problem p;
    p.now = now;
    p.num_actions = 3;
    p.tasks = entries;
    p.agents = agents;
    p.unavailable = unavailable;
    p.subteams = subteams;
    p.first_new_team = team_id{100u};
    p.eta = hulk::saturating_duration({2.0, 3.0, 4.0});
    return p;
  }
  void link() {
    for (std::size_t i = 0; i < entries.size(); ++i) entries[i].task = &tasks[i];
  }
};

capability_set type_caps(unsigned type) {
  switch (type % 3) {
    case 0: return capability_set{action_id{0u}, action_id{1u}};
    case 1: return capability_set{action_id{0u}, action_id{2u}};
    default: return capability_set{action_id{1u}, action_id{2u}};
  }
}

double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() % 1000000) / 1e6;
}
int pick(std::mt19937& rng, int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)); }

agent make_agent(unsigned id, Eigen::Vector2d at, capability_set caps, double free_at = 0.0) {
  agent a;
  a.id = agent_id{id};
  a.pos = at;
  a.free_pos = at;
  a.caps = caps;
  a.free_at = free_at;
  return a;
}

task make_task(std::mt19937& rng, int subtasks, int max_required) {
  task t;
  t.eta = hulk::saturating_duration({2.0, 3.0, 4.0});
  t.area.center = Eigen::Vector2d(uniform(rng, 2, 28), uniform(rng, 2, 22));
  for (int j = 0; j < subtasks; ++j) {
    hulk::subtask_spec<2> s;
    s.required = static_cast<std::size_t>(pick(rng, 1, max_required));
    s.action = action_id{static_cast<unsigned>(pick(rng, 0, 2))};
    s.location = t.area.center;
    t.subtasks.push_back(s);
  }
  return t;
}

/// A random problem: agents of the three types (some busy until later, some unavailable, one
/// out for good), tasks with before relations by index order, some executing with a subteam,
/// an optional together pair.
instance random_problem(std::mt19937& rng, int num_agents, int num_tasks, bool rich) {
  instance in;
  for (int i = 0; i < num_agents; ++i) {
    const Eigen::Vector2d at(uniform(rng, 0, 30), uniform(rng, 0, 25));
    in.agents.push_back(make_agent(static_cast<unsigned>(i), at, type_caps(rng()),
                                   rich && rng() % 4 == 0 ? in.now + uniform(rng, 0, 8) : 0.0));
  }
  for (int m = 0; m < num_tasks; ++m) {
    in.tasks.push_back(make_task(rng, pick(rng, 1, 3), 2));
    entry e;
    e.id = task_id{static_cast<unsigned>(m)};
    in.entries.push_back(e);
  }
  if (rich) {
    for (int m = 1; m < num_tasks; ++m)
      if (rng() % 3 == 0) in.entries[static_cast<std::size_t>(m)].before.push_back(task_id{static_cast<unsigned>(pick(rng, 0, m - 1))});
    if (num_tasks >= 2 && rng() % 2 == 0) {
      in.entries[static_cast<std::size_t>(num_tasks - 1)].together_group = 7;
      in.entries[static_cast<std::size_t>(num_tasks - 2)].together_group = 7;
      in.entries[static_cast<std::size_t>(num_tasks - 1)].before.clear();
      in.entries[static_cast<std::size_t>(num_tasks - 2)].before.clear();
    }
    // Task 0 executing with a subteam of the first two agents; task 1 finished sometimes.
    in.entries[0].state = state::executing;
    in.entries[0].expected_end = in.now + uniform(rng, 0, 10);
    in.entries[0].together_group = -1;
    in.subteams.push_back({team_id{3u}, {agent_id{0u}, agent_id{1u}}, task_id{0u}});
    if (num_tasks > 1 && rng() % 3 == 0 && in.entries[1].together_group < 0) in.entries[1].state = state::finished;
    in.unavailable.push_back(agent_id{static_cast<unsigned>(num_agents - 1)});
    in.agents[static_cast<std::size_t>(num_agents - 2)].free_at = hulk::infinity;
  }
  in.link();
  return in;
}

// ---------------------------------------------------------------------------------------------
// The FleetPlanner semantics, checked on any plan (concepts.hpp, Semantic).
std::vector<std::string> violations(const instance& in, const hulk::fleet::fleet_plan& plan, c_milp_level level) {
  std::vector<std::string> bad;
  std::set<team_id> ids;
  std::set<agent_id> seen;
  std::map<task_id, std::size_t> team_of_task;
  std::set<agent_id> out(in.unavailable.begin(), in.unavailable.end());
  for (const auto& s : in.subteams) out.insert(s.members.begin(), s.members.end());
  std::map<agent_id, const agent*> by_id;
  for (const auto& a : in.agents) by_id[a.id] = &a;
  std::map<task_id, const entry*> entry_of;
  for (const auto& e : in.entries) entry_of[e.id] = &e;
  if (plan.status == hulk::status::infeasible && !plan.teams.empty()) bad.push_back("infeasible with teams");
  for (std::size_t k = 0; k < plan.teams.size(); ++k) {
    const auto& t = plan.teams[k];
    if (t.existing || !(t.id >= team_id{100u}) || !ids.insert(t.id).second) bad.push_back("bad team id");
    if (t.tasks.size() != 1 || t.start.size() != 1 || t.end.size() != 1) {
      bad.push_back("a team must hold one task with its start and end");
      continue;
    }
    hulk::capacity_vector have;
    for (agent_id a : t.members) {
      if (!seen.insert(a).second) bad.push_back("agent in two teams");
      if (out.count(a) != 0) bad.push_back("unusable or busy agent planned");
      if (!(by_id.at(a)->free_at < hulk::infinity)) bad.push_back("agent with no availability planned");
      for (std::size_t q = 0; q < 3; ++q) have[q] += by_id.at(a)->caps.contains_index(q);
    }
    const task_id m = t.tasks.front();
    const entry& e = *entry_of.at(m);
    if (e.state != state::pending) bad.push_back("task not pending");
    if (!team_of_task.emplace(m, k).second) bad.push_back("task in two teams");
    for (task_id p : e.before) {
      const entry& pe = *entry_of.at(p);
      if (pe.state == state::pending) bad.push_back("a pending predecessor is not done first");
      if (pe.state == state::executing && t.start.front() < pe.expected_end - 1e-9) bad.push_back("starts before its predecessor ends");
    }
    const std::size_t visible = e.task->subtasks.size() - (level == c_milp_level::subtasks ? e.task->estimated_subtasks : 0);
    hulk::capacity_vector need;
    for (std::size_t j = 0; j < visible; ++j) {
      const auto& s = e.task->subtasks[j];
      need[s.action.index()] = std::max<std::uint16_t>(need[s.action.index()], static_cast<std::uint16_t>(s.required));
    }
    if (!need.fits_in(have)) bad.push_back("capacity not covered");
    if (t.end.front() < t.start.front() || t.start.front() < in.now) bad.push_back("bad times");
  }
  // Together groups: planned whole, in different teams, with one start.
  std::map<int, std::vector<const entry*>> groups;
  for (const auto& e : in.entries)
    if (e.together_group >= 0 && e.state == state::pending) groups[e.together_group].push_back(&e);
  for (const auto& g : groups) {
    std::size_t planned = 0;
    std::set<double> starts;
    std::set<std::size_t> teams;
    for (const entry* e : g.second) {
      const auto it = team_of_task.find(e->id);
      if (it == team_of_task.end()) continue;
      ++planned;
      teams.insert(it->second);
      starts.insert(plan.teams[it->second].start.front());
    }
    if (planned != 0 && planned != g.second.size()) bad.push_back("together group split");
    if (teams.size() != planned) bad.push_back("together group in one team");
    if (starts.size() > 1) bad.push_back("together group with two starts");
  }
  return bad;
}

// The model's objective of a plan: W per task not started plus the makespan (relative to now).
double plan_objective(const hulk::baseline::detail::cm_instance& in, const hulk::fleet::fleet_plan& plan) {
  double z = 0.0;
  for (const auto& t : plan.teams) z = std::max(z, t.end.front() - in.now);
  return in.weight * static_cast<double>(in.tasks.size() - plan.teams.size()) + z;
}

// ---------------------------------------------------------------------------------------------
// Brute force over the same data: each candidate agent to one task or none.
double brute_force(const hulk::baseline::detail::cm_instance& in) {
  const std::size_t n = in.tasks.size(), rows = in.agents.size();
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> options(rows);  // (task, candidate)
  for (std::size_t t = 0; t < n; ++t)
    for (std::size_t c = 0; c < in.tasks[t].candidates.size(); ++c) options[in.tasks[t].candidates[c]].push_back({t, c});
  std::vector<int> choice(rows, -1);
  double best = hulk::infinity;
  // The smallest largest load over the subtask assignments of one task's members (C-MILP-2);
  // every member serves at least one subtask. Infinity when the members cannot cover.
  const auto min_load = [&](std::size_t t, const std::vector<std::size_t>& cands) {
    const auto& task = in.tasks[t];
    std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (subtask, member position)
    for (std::size_t j = 0; j < task.subtasks.size(); ++j)
      for (std::size_t k = 0; k < cands.size(); ++k)
        if (std::find(task.subtasks[j].candidates.begin(), task.subtasks[j].candidates.end(), cands[k]) !=
            task.subtasks[j].candidates.end())
          pairs.push_back({j, k});
    double out = hulk::infinity;
    for (std::size_t mask = 0; mask < (std::size_t{1} << pairs.size()); ++mask) {
      std::vector<std::size_t> served(task.subtasks.size(), 0);
      std::vector<double> load(cands.size(), 0.0);
      std::vector<char> busy(cands.size(), 0);
      for (std::size_t p = 0; p < pairs.size(); ++p)
        if ((mask >> p) & 1U) {
          ++served[pairs[p].first];
          load[pairs[p].second] += task.subtasks[pairs[p].first].duration;
          busy[pairs[p].second] = 1;
        }
      bool ok = std::all_of(busy.begin(), busy.end(), [](char b) { return b != 0; });
      for (std::size_t j = 0; j < served.size(); ++j) ok = ok && served[j] >= task.subtasks[j].required;
      if (ok) out = std::min(out, *std::max_element(load.begin(), load.end()));
    }
    return out;
  };
  const std::function<void(std::size_t)> go = [&](std::size_t r) {
    if (r < rows) {
      choice[r] = -1;
      go(r + 1);
      for (std::size_t o = 0; o < options[r].size(); ++o) {
        choice[r] = static_cast<int>(o);
        go(r + 1);
      }
      return;
    }
    std::vector<std::vector<std::size_t>> members(n);  // candidate positions
    std::vector<double> start(n);
    for (std::size_t t = 0; t < n; ++t) start[t] = in.tasks[t].ready;
    for (std::size_t a = 0; a < rows; ++a) {
      if (choice[a] < 0) continue;
      const auto [t, c] = options[a][static_cast<std::size_t>(choice[a])];
      members[t].push_back(c);
      start[t] = std::max(start[t], in.tasks[t].arrival[c]);
    }
    std::map<int, std::pair<std::size_t, std::size_t>> group;  // started, total
    std::map<int, double> group_start;
    for (std::size_t t = 0; t < n; ++t) {
      const int g = in.tasks[t].group;
      if (g < 0) continue;
      group[g].second++;
      if (!members[t].empty()) group[g].first++;
      group_start[g] = std::max(group_start[g], start[t]);
    }
    for (const auto& g : group)
      if (g.second.first != 0 && g.second.first != g.second.second) return;
    double z = 0.0;
    std::size_t started = 0;
    for (std::size_t t = 0; t < n; ++t) {
      if (members[t].empty()) continue;
      ++started;
      const auto& task = in.tasks[t];
      const double s = task.group < 0 ? start[t] : group_start[task.group];
      double length = 0.0;
      if (in.level == c_milp_level::tasks) {
        hulk::capacity_vector have;
        for (std::size_t c : members[t])
          for (std::size_t q = 0; q < 3; ++q) have[q] += in.agents[task.candidates[c]].caps.contains_index(q);
        if (!task.requirement.fits_in(have)) return;
        length = task.duration;
      } else {
        length = min_load(t, members[t]);
        if (!(length < hulk::infinity)) return;
      }
      z = std::max(z, s + length);
    }
    best = std::min(best, in.weight * static_cast<double>(n - started) + z);
  };
  go(0);
  return best;
}

void expect_matches_brute_force(c_milp_level level, int max_agents, int max_tasks, int max_subtasks, int cases) {
  std::mt19937 rng(level == c_milp_level::tasks ? 11u : 23u);
  int compared = 0;
  for (int k = 0; k < cases; ++k) {
    instance in = random_problem(rng, pick(rng, 3, max_agents), pick(rng, 1, max_tasks), false);
    for (auto& t : in.tasks) t.subtasks.resize(std::min(t.subtasks.size(), static_cast<std::size_t>(pick(rng, 1, max_subtasks))));
    if (k % 3 == 0 && in.entries.size() >= 2) {
      in.entries[0].together_group = 1;
      in.entries[1].together_group = 1;
    }
    in.link();
    const problem p = in.view();
    const auto data = hulk::baseline::detail::make_instance(p, level, 10);
    const double expected = brute_force(data);
    c_milp_planner<> planner(c_milp_options{.level = level, .limits = {}, .candidates_per_need = 10});
    const auto plan = planner.plan(p);
    if (data.tasks.empty()) {
      EXPECT_TRUE(plan.teams.empty());
      continue;
    }
    ++compared;
    const auto cm = hulk::baseline::detail::build_model(data);
    hulk::milp::dense_solver solver;
    const auto r = solver.solve(cm.model, {});
    ASSERT_EQ(r.status, hulk::status::optimal) << "case " << k;
    EXPECT_NEAR(r.objective, expected, 1e-6) << "case " << k;
    if (plan.teams.empty()) {
      EXPECT_NEAR(expected, data.weight * static_cast<double>(data.tasks.size()), 1e-6) << "case " << k;
    } else {
      EXPECT_EQ(plan.status, hulk::status::optimal) << "case " << k;
      EXPECT_NEAR(plan_objective(data, plan), expected, 1e-6) << "case " << k;
    }
    EXPECT_TRUE(violations(in, plan, level).empty()) << "case " << k;
  }
  EXPECT_GE(compared, cases / 2);
}

TEST(CMilp, Level1OptimumMatchesBruteForce) { expect_matches_brute_force(c_milp_level::tasks, 5, 3, 3, 40); }

TEST(CMilp, Level2OptimumMatchesBruteForce) { expect_matches_brute_force(c_milp_level::subtasks, 4, 2, 2, 40); }

// ---------------------------------------------------------------------------------------------
TEST(CMilp, PlansSatisfyTheFleetPlannerSemantics) {
  for (c_milp_level level : {c_milp_level::tasks, c_milp_level::subtasks}) {
    std::mt19937 rng(5u);
    std::size_t teams = 0;
    const int cases = 24 / HULK_TEST_CASE_DIVISOR;
    for (int k = 0; k < cases; ++k) {
      instance in = random_problem(rng, pick(rng, 6, 14), pick(rng, 3, 6), true);
      if (level == c_milp_level::subtasks)
        for (auto& t : in.tasks) t.estimated_subtasks = rng() % 3 == 0 ? t.subtasks.size() / 2 : 0;
      c_milp_planner<> planner(c_milp_options{.level = level});
      const auto plan = planner.plan(in.view());
      const auto again = planner.plan(in.view());
      const auto bad = violations(in, plan, level);
      EXPECT_TRUE(bad.empty()) << "case " << k << ": " << (bad.empty() ? "" : bad.front());
      EXPECT_TRUE(plan.status == hulk::status::optimal || plan.status == hulk::status::infeasible ||
                  plan.status == hulk::status::node_limit || plan.status == hulk::status::time_limit)
          << hulk::to_string(plan.status);
      ASSERT_EQ(plan.teams.size(), again.teams.size());
      for (std::size_t t = 0; t < plan.teams.size(); ++t) {
        EXPECT_EQ(plan.teams[t].members, again.teams[t].members);
        EXPECT_EQ(plan.teams[t].tasks, again.teams[t].tasks);
      }
      teams += plan.teams.size();
    }
    EXPECT_GT(teams, 0u);
  }
}

TEST(CMilp, TeamIdsFollowTaskIdsAndUnassignableTasksAreReported) {
  instance in;
  for (unsigned i = 0; i < 4; ++i) in.agents.push_back(make_agent(i, Eigen::Vector2d(i, 0), type_caps(0)));
  std::mt19937 rng(3u);
  for (unsigned m = 0; m < 3; ++m) {
    task t = make_task(rng, 1, 1);
    t.subtasks[0].action = action_id{0u};
    t.subtasks[0].required = m == 1 ? 9 : 1;  // task 1 needs more than the fleet has
    in.tasks.push_back(t);
    entry e;
    e.id = task_id{2 - m};  // ids in reverse storage order
    in.entries.push_back(e);
  }
  in.link();
  for (c_milp_level level : {c_milp_level::tasks, c_milp_level::subtasks}) {
    const auto plan = c_milp_planner<>(c_milp_options{.level = level}).plan(in.view());
    EXPECT_EQ(plan.status, hulk::status::optimal);
    ASSERT_EQ(plan.unassignable, std::vector<task_id>{task_id{1u}});
    ASSERT_EQ(plan.teams.size(), 2u);
    EXPECT_EQ(plan.teams[0].id, team_id{100u});
    EXPECT_EQ(plan.teams[0].tasks, std::vector<task_id>{task_id{0u}});
    EXPECT_EQ(plan.teams[1].id, team_id{101u});
    EXPECT_EQ(plan.teams[1].tasks, std::vector<task_id>{task_id{2u}});
    EXPECT_TRUE(violations(in, plan, level).empty());
  }
}

// ---------------------------------------------------------------------------------------------
TEST(CMilp, Level2NeverPlansATaskWithoutDetectedSubtasks) {
  instance in;
  for (unsigned i = 0; i < 9; ++i) in.agents.push_back(make_agent(i, Eigen::Vector2d(i, 1), type_caps(i)));
  std::mt19937 rng(9u);
  for (unsigned m = 0; m < 3; ++m) {
    task t = make_task(rng, 2, 2);
    t.kind = hulk::task_kind::static_unknown;
    in.tasks.push_back(t);
    entry e;
    e.id = task_id{m};
    in.entries.push_back(e);
  }
  in.tasks[0].estimated_subtasks = 2;  // nothing detected: invisible
  in.tasks[1].estimated_subtasks = 1;  // one detected
  in.tasks[2].estimated_subtasks = 0;
  in.tasks[1].subtasks[1].required = 5;  // the estimate alone would need more agents
  in.tasks[1].subtasks[1].action = action_id{0u};
  in.link();
  const auto level2 = c_milp_planner<>(c_milp_options{.level = c_milp_level::subtasks}).plan(in.view());
  EXPECT_EQ(level2.status, hulk::status::optimal);
  std::set<task_id> planned;
  for (const auto& t : level2.teams) planned.insert(t.tasks.front());
  EXPECT_EQ(planned.count(task_id{0u}), 0u);
  EXPECT_EQ(planned.count(task_id{1u}), 1u);
  EXPECT_EQ(planned.count(task_id{2u}), 1u);
  EXPECT_TRUE(violations(in, level2, c_milp_level::subtasks).empty());
  EXPECT_TRUE(level2.unassignable.empty());
  // C-MILP-1 sees the estimates: it plans task 0 as well.
  const auto level1 = c_milp_planner<>(c_milp_options{.level = c_milp_level::tasks}).plan(in.view());
  std::set<task_id> planned1;
  for (const auto& t : level1.teams) planned1.insert(t.tasks.front());
  EXPECT_EQ(planned1.count(task_id{0u}), 1u);
  EXPECT_TRUE(violations(in, level1, c_milp_level::tasks).empty());
  // Nothing detected anywhere: infeasible, no teams.
  for (auto& t : in.tasks) t.estimated_subtasks = t.subtasks.size();
  const auto none = c_milp_planner<>(c_milp_options{.level = c_milp_level::subtasks}).plan(in.view());
  EXPECT_EQ(none.status, hulk::status::infeasible);
  EXPECT_TRUE(none.teams.empty());
}

// ---------------------------------------------------------------------------------------------
TEST(CMilp, LimitsAreHonoured) {
  std::mt19937 rng(17u);
  for (c_milp_level level : {c_milp_level::tasks, c_milp_level::subtasks}) {
    instance in = random_problem(rng, 24, 8, false);
    for (auto& t : in.tasks) t.subtasks.resize(3, t.subtasks.front());
    in.link();
    c_milp_planner<> tiny(c_milp_options{.level = level, .limits = {.node_limit = 1}});
    const auto plan = tiny.plan(in.view());
    EXPECT_TRUE(plan.status == hulk::status::node_limit || plan.status == hulk::status::optimal)
        << hulk::to_string(plan.status);
    EXPECT_LE(plan.work, 1u);
    EXPECT_TRUE(violations(in, plan, level).empty());
    if (plan.status != hulk::status::node_limit) continue;
    c_milp_planner<> clock(c_milp_options{.level = level, .limits = {.time_limit = 1e-9}});
    const auto timed = clock.plan(in.view());
    EXPECT_TRUE(timed.status == hulk::status::time_limit || timed.status == hulk::status::optimal)
        << hulk::to_string(timed.status);
    EXPECT_TRUE(violations(in, timed, level).empty());
  }
}

TEST(CMilp, NodeLimitReturnsALimitStatus) {
  // Enough tasks competing for the same agents that the root cannot settle it.
  std::mt19937 rng(29u);
  bool limited = false;
  for (int k = 0; k < 6 && !limited; ++k) {
    instance in = random_problem(rng, 30, 10, false);
    c_milp_planner<> tiny(c_milp_options{.level = c_milp_level::tasks, .limits = {.node_limit = 1}});
    const auto plan = tiny.plan(in.view());
    ASSERT_TRUE(plan.status == hulk::status::node_limit || plan.status == hulk::status::optimal)
        << hulk::to_string(plan.status);
    limited = plan.status == hulk::status::node_limit;
    EXPECT_TRUE(violations(in, plan, c_milp_level::tasks).empty());
  }
  EXPECT_TRUE(limited);
}

// ---------------------------------------------------------------------------------------------
TEST(CMilp, MalformedProblemsThrow) {
  std::mt19937 rng(1u);
  instance in = random_problem(rng, 5, 2, false);
  c_milp_planner<> planner;
  in.agents[1].id = in.agents[0].id;
  EXPECT_THROW((void)planner.plan(in.view()), hulk::invalid_argument);
  in.agents[1].id = agent_id{1u};
  in.entries[1].before.push_back(task_id{42u});
  EXPECT_THROW((void)planner.plan(in.view()), hulk::invalid_argument);
  in.entries[1].before.clear();
  in.unavailable.push_back(agent_id{77u});
  EXPECT_THROW((void)planner.plan(in.view()), hulk::invalid_argument);
  in.unavailable.clear();
  in.tasks[0].subtasks[0].required = 0;
  EXPECT_THROW((void)planner.plan(in.view()), hulk::invalid_argument);
  in.tasks[0].subtasks[0].required = 1;
  EXPECT_NO_THROW((void)planner.plan(in.view()));
}

TEST(CMilp, EmptyAndUnstartableProblems) {
  instance in;
  in.agents.push_back(make_agent(0, Eigen::Vector2d(0, 0), type_caps(0)));
  const auto empty = c_milp_planner<>().plan(in.view());
  EXPECT_EQ(empty.status, hulk::status::optimal);
  EXPECT_TRUE(empty.teams.empty());
  std::mt19937 rng(2u);
  in.tasks.push_back(make_task(rng, 1, 1));
  in.tasks[0].subtasks[0].action = action_id{0u};
  in.entries.push_back(entry{.id = task_id{0u}});
  in.link();
  in.unavailable.push_back(agent_id{0u});
  const auto none = c_milp_planner<>().plan(in.view());
  EXPECT_EQ(none.status, hulk::status::infeasible);
  EXPECT_TRUE(none.teams.empty());
  EXPECT_EQ(none.unassignable, std::vector<task_id>{task_id{0u}});
}

// The model stays small on a Table-I-sized replan: 80 agents, 10 ready tasks.
TEST(CMilp, ModelSizeOnAPaperSizedReplan) {
  std::mt19937 rng(31u);
  instance in = random_problem(rng, 80, 10, false);
  for (auto& t : in.tasks) t.subtasks.resize(static_cast<std::size_t>(pick(rng, 3, 6)), t.subtasks.front());
  for (auto& t : in.tasks)
    for (auto& s : t.subtasks) {
      s.action = action_id{static_cast<unsigned>(pick(rng, 0, 2))};
      s.required = static_cast<std::size_t>(pick(rng, 1, 3));
    }
  in.link();
  for (c_milp_level level : {c_milp_level::tasks, c_milp_level::subtasks}) {
    const auto data = hulk::baseline::detail::make_instance(in.view(), level, 3);
    const auto cm = hulk::baseline::detail::build_model(data);
    std::size_t candidates = 0;
    for (const auto& t : data.tasks) candidates += t.candidates.size();
    EXPECT_EQ(data.tasks.size(), 10u);
    EXPECT_LE(cm.model.num_cols(), level == c_milp_level::tasks ? 600 : 1200);
    EXPECT_LE(cm.model.num_rows(), level == c_milp_level::tasks ? 1000 : 2500);
    EXPECT_LE(candidates, 10u * 3u * 9u);
    // The default budget (2000 nodes, 2 s): under ASan + UBSan (HULK_TEST_CASE_DIVISOR > 1)
    // the 2 s pass before the first incumbent, so only the Release run requires teams.
    const auto plan = c_milp_planner<>(c_milp_options{.level = level}).plan(in.view());
    EXPECT_TRUE(violations(in, plan, level).empty());
    EXPECT_TRUE(plan.status == hulk::status::optimal || plan.status == hulk::status::time_limit ||
                plan.status == hulk::status::node_limit)
        << hulk::to_string(plan.status);
    if (HULK_TEST_CASE_DIVISOR == 1) {
      EXPECT_FALSE(plan.teams.empty()) << hulk::to_string(plan.status) << " " << plan.message << " cols " << cm.model.num_cols() << " rows " << cm.model.num_rows() << " work " << plan.work;
    }
  }
}

// ---------------------------------------------------------------------------------------------
/// Two instances of the paper's mission template (known subtasks) on a 16-agent fleet, run to
/// the end by the coordinator with the C-MILP planner (a node budget only, so the run does not
/// depend on the machine's load); the run checker must pass.
std::vector<std::string> run_with_c_milp(c_milp_level level, unsigned seed, std::size_t& done, std::size_t& total) {
  std::mt19937 rng(seed);
  hulk::sim::world<> w({.seed = seed});
  fleet_harness::run_facts facts;
  std::vector<agent_id> ids;
  for (unsigned i = 0; i < 16; ++i) {
    const auto caps = type_caps(i);
    const auto id = w.add_agent(i % 2 == 0 ? Eigen::Vector2d(3, 3) : Eigen::Vector2d(27, 22), 1.5, caps);
    ids.push_back(id);
    facts.agents[id] = caps;
  }
  const auto rel = baseline_test::template_mission(2, [&](const std::string&) { return make_task(rng, pick(rng, 1, 3), 2); });
  auto need = [](const task& t) {
    hulk::capacity_vector n;
    for (const auto& s : t.subtasks)
      n[s.action.index()] = std::max<std::uint16_t>(n[s.action.index()], static_cast<std::uint16_t>(s.required));
    return n;
  };
  return baseline_test::run_mission(c_milp_planner<>(c_milp_options{.level = level, .limits = {.node_limit = 200}}), w,
                                    ids, facts, rel, need, done, total);
}

TEST(CMilp, DrivesTheCoordinatorThroughAValidRun) {
  for (const auto level : {c_milp_level::tasks, c_milp_level::subtasks}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      std::size_t done = 0, total = 0;
      const auto bad = run_with_c_milp(level, seed, done, total);
      SCOPED_TRACE(testing::Message() << "seed " << seed << " level " << static_cast<int>(level));
      for (const auto& b : bad) ADD_FAILURE() << b;
      EXPECT_GT(total, 0u);
      EXPECT_EQ(done, total) << "known subtasks only: every task is done";
    }
  }
}

}  // namespace c_milp_test
