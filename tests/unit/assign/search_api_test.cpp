// The assignment search's interface: statuses, errors on malformed input, the stop
// condition (anytime), observers, unassignable tasks, and the baselines as options.
#include <gtest/gtest.h>

#include <hulk/assign.hpp>

#include <random>

#include "fixtures.hpp"

namespace {

using namespace assign_fixture;
using hulk::assign::assign_tasks;
using hulk::assign::search_options;
using hulk::assign::task_state;

instance chain_instance(int tasks, int agents) {
  std::mt19937 rng(77);
  instance in = random_instance(rng, tasks, agents, false, false);
  return in;
}

TEST(AssignApi, NothingPendingIsOptimalAndEmpty) {
  instance in = chain_instance(3, 5);
  for (auto& e : in.entries) e.state = task_state::finished;
  const auto r = assign_tasks(in.view());
  EXPECT_EQ(r.status, hulk::status::optimal);
  EXPECT_EQ(r.best.num_tasks(), 0u);
  EXPECT_TRUE(r.unassignable.empty());
  const auto p = hulk::assign::plan(in.view());
  EXPECT_EQ(p.status, hulk::status::optimal);
  EXPECT_TRUE(p.subteams.empty());
}

TEST(AssignApi, TasksBeyondTheFleetAreReportedWithTheirDependents) {
  instance in = chain_instance(3, 4);
  for (auto& e : in.entries) e.before.clear();
  in.entries[1].before = {hulk::task_id{0u}};
  // Task 0 needs more grasping agents than the fleet has.
  in.tasks[0].subtasks.push_back(
      {static_cast<std::size_t>(in.agents.size() + 1), action_id{2u}, in.tasks[0].area.center});
  const auto r = assign_tasks(in.view());
  ASSERT_EQ(r.unassignable.size(), 2u);
  EXPECT_EQ(r.unassignable[0], hulk::task_id{0u});
  EXPECT_EQ(r.unassignable[1], hulk::task_id{1u});
  EXPECT_EQ(r.status, hulk::status::optimal);
  EXPECT_EQ(r.best.num_tasks(), 1u);
}

TEST(AssignApi, MalformedInputThrows) {
  instance in = chain_instance(3, 4);
  for (auto& e : in.entries) e.before.clear();
  in.entries[0].before = {hulk::task_id{9u}};
  EXPECT_THROW((void)assign_tasks(in.view()), hulk::invalid_argument);
  in.entries[0].before = {hulk::task_id{1u}};
  in.entries[1].before = {hulk::task_id{0u}};
  EXPECT_THROW((void)assign_tasks(in.view()), hulk::graph_error);
  in.entries[1].before.clear();
  in.entries[0].together_group = 5;
  in.entries[1].together_group = 5;  // together with its predecessor
  EXPECT_THROW((void)assign_tasks(in.view()), hulk::graph_error);
  in.entries[0].together_group = in.entries[1].together_group = -1;
  in.entries[0].before.clear();
  in.entries[2].id = hulk::task_id{0u};  // duplicate id
  EXPECT_THROW((void)assign_tasks(in.view()), hulk::invalid_argument);
  in.entries[2].id = hulk::task_id{2u};
  in.agents[1].id = in.agents[0].id;  // duplicate agent id
  EXPECT_THROW((void)assign_tasks(in.view()), hulk::invalid_argument);
  in.agents[1].id = agent_id{1u};
  in.unavailable = {agent_id{77u}};  // not in the fleet
  EXPECT_THROW((void)assign_tasks(in.view()), hulk::invalid_argument);
  in.unavailable.clear();
  in.entries[0].state = task_state::executing;  // no expected end
  EXPECT_THROW((void)assign_tasks(in.view()), hulk::invalid_argument);
  in.entries[0].expected_end = 3.0;
  in.subteams = {{team_id{1u}, {agent_id{0u}}, hulk::task_id{1u}}};  // task 1 is not executing
  EXPECT_THROW((void)assign_tasks(in.view()), hulk::invalid_argument);
  in.subteams = {{team_id{1u}, {agent_id{0u}}, hulk::task_id{0u}},
                 {team_id{2u}, {agent_id{0u}}, hulk::task_id{0u}}};
  EXPECT_THROW((void)assign_tasks(in.view()), hulk::invalid_argument);  // same task, same member
  in.subteams = {
      {team_id{200u}, {agent_id{0u}}, hulk::task_id{0u}}};  // id not below first_new_team
  EXPECT_THROW((void)assign_tasks(in.view()), hulk::invalid_argument);
  in.subteams = {{team_id{1u}, {agent_id{0u}}, hulk::task_id{0u}}};
  EXPECT_NO_THROW((void)assign_tasks(in.view()));
}

struct counting {
  std::size_t expanded = 0, incumbents = 0;
  void on_node_expanded(const hulk::assign::node_expanded_event&) { ++expanded; }
  void on_incumbent(const hulk::assign::incumbent_event&) { ++incumbents; }
};
static_assert(hulk::assign::SearchObserver<counting>);

TEST(AssignApi, StopConditionReturnsTheIncumbentWithALimitStatus) {
  std::mt19937 rng(9);
  instance in = random_instance(rng, 14, 30, true, true);
  search_options opt;
  opt.horizon = 6;
  counting obs;
  const auto full = assign_tasks(in.view(), opt, hulk::never_stop{}, obs);
  ASSERT_EQ(full.status, hulk::status::optimal);
  EXPECT_EQ(obs.expanded, full.stats.nodes_expanded);
  EXPECT_GE(obs.incumbents, 1u);
  ASSERT_GT(full.stats.nodes_expanded, 8u);
  const auto early = assign_tasks(in.view(), opt, hulk::node_limit{8});
  EXPECT_EQ(early.status, hulk::status::node_limit);
  if (!early.ranked.empty()) {
    EXPECT_GE(early.best.xi, full.best.xi - 1e-12);
  }
  const auto planned = hulk::assign::plan(in.view(), {.search = opt}, hulk::node_limit{8});
  EXPECT_EQ(planned.status, hulk::status::node_limit);
}

TEST(AssignApi, SameProblemSameAnswer) {
  std::mt19937 rng(12);
  instance in = random_instance(rng, 12, 25, true, true);
  add_existing_subteams(rng, in);
  const auto a = hulk::assign::plan(in.view());
  const auto b = hulk::assign::plan(in.view());
  ASSERT_EQ(a.subteams.size(), b.subteams.size());
  EXPECT_EQ(a.chosen.xi, b.chosen.xi);
  ASSERT_EQ(a.plans.size(), b.plans.size());
  for (std::size_t i = 0; i < a.plans.size(); ++i) {
    EXPECT_EQ(a.plans[i].agent, b.plans[i].agent);
    EXPECT_EQ(a.plans[i].subteam, b.plans[i].subteam);
    EXPECT_EQ(a.plans[i].tasks, b.plans[i].tasks);
  }
}

TEST(AssignApi, GreedyAndInfiniteHorizonBaselines) {
  std::mt19937 rng(4);
  instance in = random_instance(rng, 7, 40, false, false);
  search_options greedy;
  greedy.horizon = 7;
  greedy.max_tasks_per_subteam = 1;
  const auto g = assign_tasks(in.view(), greedy);
  for (const auto& s : g.best.subteams) EXPECT_EQ(s.tasks.size(), 1u);
  search_options inf;
  inf.infinite_horizon = true;
  const auto i = assign_tasks(in.view(), inf);
  ASSERT_EQ(i.status, hulk::status::optimal);
  EXPECT_EQ(i.best.num_tasks(), in.entries.size());
  // More freedom never hurts the exact search: H = 7 over all 7 tasks equals Inf-H.
  search_options h7;
  h7.horizon = 7;
  const auto h = assign_tasks(in.view(), h7);
  EXPECT_NEAR(h.best.xi, i.best.xi, 1e-9);
  if (g.best.num_tasks() == h.best.num_tasks()) {
    EXPECT_LE(h.best.xi, g.best.xi + 1e-9);  // Greedy's leaves are among the search's
  }
}

}  // namespace
