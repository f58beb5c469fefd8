// Alg. 1 instantiated with the concept archetypes: the search and the formation use nothing
// beyond Agent, Task, DurationFunction and NavigationModel.
#include <gtest/gtest.h>

#include <hulk/assign.hpp>
#include <hulk/core/archetypes.hpp>
#include <hulk/task/archetypes.hpp>

namespace {

TEST(AssignArchetypes, PlanRunsOnArchetypes) {
  using hulk::archetypes::agent;
  using hulk::archetypes::task;
  std::vector<agent> agents(3);
  std::vector<task> tasks(3);
  for (std::size_t i = 0; i < 3; ++i) {
    agents[i].where = Eigen::Vector2d(double(i), 0.0);
    tasks[i].where = Eigen::Vector2d(0.0, 2.0 * double(i));
  }
  std::vector<hulk::assign::task_entry<task>> entries(3);
  for (std::size_t i = 0; i < 3; ++i) {
    entries[i].id = hulk::task_id{i};
    entries[i].task = &tasks[i];
  }
  entries[2].before = {hulk::task_id{0u}};
  hulk::assign::assignment_problem<task, agent, hulk::archetypes::duration_function,
                                   hulk::archetypes::navigation>
      p;
  p.num_actions = 1;
  p.tasks = entries;
  p.agents = agents;
  const auto r = hulk::assign::plan(p, {.search = {.horizon = 3}});
  ASSERT_EQ(r.status, hulk::status::optimal);
  EXPECT_EQ(r.chosen.num_tasks(), 3u);
  // Each task needs one agent of action 0; every archetype agent has it. Agents without ids
  // get their index.
  std::size_t members = 0;
  for (const auto& s : r.subteams) {
    members += s.members.size();
    for (const auto& m : s.members) EXPECT_LT(m.agent.value(), 3u);
  }
  EXPECT_GE(members, r.subteams.size());
}

}  // namespace
