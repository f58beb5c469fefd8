// Regression tests for the defects of issue 8 (each failed on the code before the change):
// covering semantics in plan() and in the duration estimate, infinite start times, excluded
// agents, the clock, plan() giving up after three leaves, executing tasks and existing
// subteams, and the task-graph adapter's expected ends.
#include <gtest/gtest.h>

#include <hulk/assign.hpp>
#include <hulk/task.hpp>

#include <vector>

#include "fixtures.hpp"

namespace {

using namespace assign_fixture;
using hulk::infinity;
using hulk::assign::task_state;

task one_subtask_task(Eigen::Vector2d where, unsigned action, std::size_t required = 1) {
  task t;
  t.area.center = where;
  t.subtasks.push_back({required, action_id{action}, where});
  return t;
}

instance with_tasks(std::vector<task> tasks) {
  instance in;
  in.tasks = std::move(tasks);
  for (std::size_t i = 0; i < in.tasks.size(); ++i) {
    entry e;
    e.id = task_id{i};
    e.task = &in.tasks[i];
    in.entries.push_back(e);
  }
  return in;
}

agent make_agent(unsigned id, capability_set caps, Eigen::Vector2d at) {
  agent a;
  a.id = agent_id{id};
  a.caps = caps;
  a.pos = a.free_pos = at;
  return a;
}

// Point 1: two agents capable of {a0, a1} serve a task needing 2 x a0 and 2 x a1.
TEST(AssignRegression, CoveringFormationInPlan) {
  task t;
  t.area.center = Eigen::Vector2d(3, 0);
  t.subtasks = {{2, action_id{0u}, t.area.center}, {2, action_id{1u}, t.area.center}};
  instance in = with_tasks({t});
  for (unsigned i = 0; i < 2; ++i)
    in.agents.push_back(
        make_agent(i, capability_set{action_id{0u}, action_id{1u}}, Eigen::Vector2d(0, 0)));
  const auto p = hulk::assign::plan(in.view(), {.search = {.horizon = 1}});
  ASSERT_EQ(p.status, hulk::status::optimal) << p.message;
  ASSERT_EQ(p.subteams.size(), 1u);
  EXPECT_EQ(p.subteams[0].members.size(), 2u);
  EXPECT_DOUBLE_EQ(p.subteams[0].gathered, 2.0);
}

// Point 1, estimate side: under covering a subteam of capacity (0, 3, 3) may be three
// agents who share all the task's work, one subtask at a time each.
TEST(AssignRegression, DurationEstimateFollowsTheCoveringReading) {
  task t;
  t.area.center = Eigen::Vector2d(10, 10);
  for (int j = 0; j < 3; ++j) {
    t.subtasks.push_back({1, action_id{1u}, t.area.center});
    t.subtasks.push_back({1, action_id{2u}, t.area.center});
  }
  const hulk::saturating_duration eta({2.0, 3.0, 4.0});
  hulk::capacity_vector m;
  m[1] = 3;
  m[2] = 3;
  const double tau = 0.905 * 3.0 / 1.5;
  const double work = 3 * (3.0 + tau) + 3 * (4.0 + tau);  // agent-seconds
  const auto cover =
      hulk::assign::make_profile(t, eta, 3, {}, m, hulk::team::formation_semantics::covering);
  EXPECT_NEAR(hulk::assign::estimate_duration(cover, m), work / 3.0, 1e-12);
  // Roles: six agents, delivery and grasping side by side: the grasping half decides.
  const auto roles =
      hulk::assign::make_profile(t, eta, 3, {}, m, hulk::team::formation_semantics::roles);
  EXPECT_NEAR(hulk::assign::estimate_duration(roles, m), 3 * (4.0 + tau) / 3.0, 1e-12);
}

instance three_single_tasks() {
  instance in = with_tasks(
      {one_subtask_task({3, 0}, 0), one_subtask_task({6, 0}, 0), one_subtask_task({9, 0}, 0)});
  for (unsigned i = 0; i < 3; ++i)
    in.agents.push_back(make_agent(i, capability_set{action_id{0u}}, Eigen::Vector2d(0, 0)));
  in.num_actions = 1;
  return in;
}

void expect_one_subteam_of_one(const hulk::assign::plan_result<Eigen::Vector2d>& p) {
  ASSERT_EQ(p.status, hulk::status::optimal) << p.message;
  ASSERT_EQ(p.subteams.size(), 1u);
  EXPECT_EQ(p.subteams[0].schedule.tasks.size(), 3u);
  ASSERT_EQ(p.subteams[0].members.size(), 1u);
  EXPECT_EQ(p.subteams[0].members[0].agent, agent_id{0u});
  EXPECT_LT(p.chosen.xi, infinity);
  for (double s : p.subteams[0].schedule.start) EXPECT_LT(s, infinity);
}

// Point 2: agents that never become available are never counted.
TEST(AssignRegression, InfiniteAvailabilityIsNeverCounted) {
  instance in = three_single_tasks();
  in.agents[1].free_at = infinity;
  in.agents[2].free_at = infinity;
  const auto p = hulk::assign::plan(in.view(), {.search = {.horizon = 3}});
  expect_one_subteam_of_one(p);
  const auto s = hulk::assign::assign_tasks(in.view(), {.horizon = 3});
  EXPECT_EQ(s.best.subteams.size(), 1u);
}

/// Agents 1 and 2 cannot go anywhere but where they are.
struct stuck_navigation {
  double travel_time(const agent& a, const Eigen::Vector2d& p, const Eigen::Vector2d& q) const {
    if (a.id.value() != 0 && p != q) return infinity;
    return (q - p).norm() / a.speed;
  }
};

// Point 2: ... nor are agents whose navigation model cannot take them there.
TEST(AssignRegression, UnreachableRegionsAreNeverCounted) {
  instance in = three_single_tasks();
  hulk::assign::assignment_problem<task, agent, hulk::saturating_duration, stuck_navigation> pr;
  const auto v = in.view();
  pr.num_actions = v.num_actions;
  pr.tasks = v.tasks;
  pr.agents = v.agents;
  pr.eta = v.eta;
  expect_one_subteam_of_one(hulk::assign::plan(pr, {.search = {.horizon = 3}}));
}

// Point 3: excluded agents are invisible to the search too (eq. 7, gathering, the
// progress term's N): the same answer as without them in the vector.
TEST(AssignRegression, UnavailableAgentsAreInvisibleToSearchAndFormation) {
  instance in = three_single_tasks();
  in.unavailable = {agent_id{1u}, agent_id{2u}};
  const auto p = hulk::assign::plan(in.view(), {.search = {.horizon = 3}});
  expect_one_subteam_of_one(p);
  instance alone = three_single_tasks();
  alone.agents.resize(1);
  const auto q = hulk::assign::plan(alone.view(), {.search = {.horizon = 3}});
  EXPECT_EQ(p.chosen.xi, q.chosen.xi);
  EXPECT_EQ(p.chosen.progress, q.chosen.progress);
}

// Point 4: one clock. With now = 100 and every agent free since 0, the search's start of
// the first task and formation's latest start are both 100 + travel.
TEST(AssignRegression, SearchAndFormationReadTheSameClock) {
  instance in = with_tasks({one_subtask_task({3, 0}, 0)});
  in.agents.push_back(make_agent(0, capability_set{action_id{0u}}, Eigen::Vector2d(0, 0)));
  in.num_actions = 1;
  in.now = 100.0;
  const auto p = hulk::assign::plan(in.view());
  ASSERT_EQ(p.status, hulk::status::optimal);
  ASSERT_EQ(p.subteams.size(), 1u);
  EXPECT_DOUBLE_EQ(p.subteams[0].schedule.start[0], 102.0);
  EXPECT_DOUBLE_EQ(p.subteams[0].gathered, 102.0);
  EXPECT_DOUBLE_EQ(p.formation.latest_start, 102.0);
}

// Point 5: eq. (7) allows more parallel assignments than the fleet can form (one agent able
// to do everything, three tasks of different actions): the seven leaves with two or three
// subteams are all better and all unformable; plan() must still find the formable one.
TEST(AssignRegression, PlanFindsAFormableAssignmentBehindManyUnformableOnes) {
  instance in = with_tasks(
      {one_subtask_task({3, 0}, 0), one_subtask_task({0, 3}, 1), one_subtask_task({3, 3}, 2)});
  in.agents.push_back(make_agent(0, capability_set{action_id{0u}, action_id{1u}, action_id{2u}},
                                 Eigen::Vector2d(0, 0)));
  const auto p = hulk::assign::plan(in.view(), {.search = {.horizon = 3}});
  ASSERT_EQ(p.status, hulk::status::optimal) << p.message;
  ASSERT_EQ(p.subteams.size(), 1u);
  EXPECT_EQ(p.subteams[0].schedule.tasks.size(), 3u);
  EXPECT_GT(p.stats.search.unformable, 0u);
}

// Point 6: an existing subteam executing a task is extended with the successor of its task
// (its members stay, pinned), instead of a new subteam from far away.
TEST(AssignRegression, AnExistingSubteamIsExtended) {
  instance in = with_tasks({one_subtask_task({5, 5}, 1), one_subtask_task({6, 5}, 1)});
  in.entries[0].state = task_state::executing;
  in.entries[0].expected_end = 10.0;
  in.entries[1].before = {task_id{0u}};
  const auto c = capability_set{action_id{1u}, action_id{2u}};
  in.agents = {make_agent(0, c, {5, 5}), make_agent(1, c, {5, 5}), make_agent(2, c, {28, 24})};
  in.agents[0].free_at = in.agents[1].free_at = 10.0;
  in.subteams = {{team_id{7u}, {agent_id{0u}, agent_id{1u}}, task_id{0u}}};
  const auto p = hulk::assign::plan(in.view(), {.formation = {.fill_redundancy = false}});
  ASSERT_EQ(p.status, hulk::status::optimal) << p.message;
  ASSERT_EQ(p.subteams.size(), 1u);
  const auto& s = p.subteams[0];
  EXPECT_TRUE(s.schedule.existing);
  EXPECT_EQ(s.schedule.id, team_id{7u});
  ASSERT_EQ(s.members.size(), 2u);
  for (const auto& m : s.members) EXPECT_TRUE(m.pinned);
  EXPECT_NEAR(s.schedule.start[0], 10.0 + 1.0 / 1.5, 1e-12);
  for (const auto& pl : p.plans) EXPECT_EQ(pl.subteam, team_id{7u});
}

// Point 6: members of an executing subteam are busy until its expected end even if the
// caller left their availability at 0: no agent is taken off an executing task.
TEST(AssignRegression, BusyMembersAreNotRecruitedBeforeTheirTaskEnds) {
  instance in = with_tasks({one_subtask_task({5, 5}, 1), one_subtask_task({20, 5}, 1)});
  in.entries[0].state = task_state::executing;
  in.entries[0].expected_end = 50.0;
  in.agents = {make_agent(0, capability_set{action_id{1u}}, {5, 5})};
  in.subteams = {{team_id{3u}, {agent_id{0u}}, task_id{0u}}};
  const auto p = hulk::assign::plan(in.view());
  ASSERT_EQ(p.status, hulk::status::optimal) << p.message;
  ASSERT_EQ(p.subteams.size(), 1u);
  EXPECT_NEAR(p.subteams[0].schedule.start[0], 50.0 + 15.0 / 1.5, 1e-9);
  EXPECT_NEAR(p.subteams[0].members[0].start, 50.0 + 15.0 / 1.5, 1e-9);
  EXPECT_NEAR(p.chosen.progress, 0.0, 1e-12);
}

// Point 6: the task-graph adapter needs a real estimate for executing tasks.
TEST(AssignRegression, GraphEntriesNeedARealExpectedEnd) {
  hulk::task::task_graph<task> g;
  hulk::task::mission_poset m;
  m.names = {"a", "b"};
  m.before = {{0, 1}};
  g.add_mission(hulk::mission_id{0u}, m, [](std::size_t i) {
    return one_subtask_task({double(i), 0}, 0);
  });
  g.mark_executing(task_id{0u});
  EXPECT_THROW((void)hulk::assign::entries_from_graph(g, [](task_id) { return infinity; }),
               hulk::invalid_argument);
  const auto e = hulk::assign::entries_from_graph(g, [](task_id) { return 12.0; });
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].expected_end, 12.0);
  // The successor of the executing task starts after its expected end.
  std::vector<agent> agents{make_agent(0, capability_set{action_id{0u}}, {1, 0})};
  hulk::assign::assignment_problem<task, agent> pr;
  pr.num_actions = 1;
  pr.tasks = e;
  pr.agents = agents;
  pr.eta = hulk::saturating_duration({2.0});
  const auto p = hulk::assign::plan(pr);
  ASSERT_EQ(p.subteams.size(), 1u);
  EXPECT_GE(p.subteams[0].schedule.start[0], 12.0);
}

// Point 8: a task's own duration function (paper eq. 1: eta_m belongs to the task) is used
// instead of the global one.
struct timed_task : task {
  hulk::saturating_duration eta{{20.0, 30.0, 40.0}};  // ten times slower than the global one
};
static_assert(hulk::Task<timed_task>);

TEST(AssignRegression, TasksCarryTheirOwnDurationFunction) {
  std::vector<timed_task> tasks(2);
  for (std::size_t i = 0; i < 2; ++i) {
    tasks[i].area.center = Eigen::Vector2d(3.0 + double(i), 0);
    tasks[i].subtasks = {{1, action_id{0u}, tasks[i].area.center}};
  }
  tasks[1].eta = hulk::saturating_duration({2.0});  // as the global one
  std::vector<hulk::assign::task_entry<timed_task>> entries(2);
  for (std::size_t i = 0; i < 2; ++i) {
    entries[i].id = task_id{i};
    entries[i].task = &tasks[i];
  }
  std::vector<agent> agents{make_agent(0, capability_set{action_id{0u}}, {0, 0}),
                            make_agent(1, capability_set{action_id{0u}}, {0, 0})};
  hulk::assign::assignment_problem<timed_task, agent> p;
  p.num_actions = 1;
  p.tasks = entries;
  p.agents = agents;
  p.eta = hulk::saturating_duration({2.0});
  const auto r = hulk::assign::assign_tasks(p, {.horizon = 2, .max_subteams = 2});
  ASSERT_EQ(r.status, hulk::status::optimal);
  double slow = 0, fast = 0;
  for (const auto& s : r.best.subteams)
    for (std::size_t l = 0; l < s.tasks.size(); ++l)
      (s.tasks[l] == task_id{0u} ? slow : fast) = s.end[l] - s.start[l];
  const double tau = 0.905 * 3.0 / 1.5;
  EXPECT_NEAR(slow, 20.0 + tau, 1e-9);
  EXPECT_NEAR(fast, 2.0 + tau, 1e-9);
}

}  // namespace
