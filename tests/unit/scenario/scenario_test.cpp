// The plain-data scenario and its helpers: initial_fleet (dense ids, capabilities, speeds,
// agents spread evenly over the bases), type_of_agent, eta, find_action, make_task_spec,
// counts and the task-kind spelling.
#include <hulk/scenario.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

namespace scenario_test {

hulk::scenario::scenario paper() { return hulk::scenario::generate({}); }

}  // namespace scenario_test

using namespace scenario_test;
using hulk::action_id;
using hulk::agent_id;
using hulk::capability_set;

TEST(ScenarioFleet, DenseIdsTypesAndCapabilities) {
  const auto s = paper();
  const auto agents = hulk::scenario::initial_fleet(s);
  ASSERT_EQ(agents.size(), 80u);
  const capability_set a{action_id{0u}, action_id{1u}};
  const capability_set b{action_id{0u}, action_id{2u}};
  const capability_set c{action_id{1u}, action_id{2u}};
  for (std::size_t i = 0; i < agents.size(); ++i) {
    EXPECT_EQ(agents[i].id, agent_id{i});
    EXPECT_EQ(agents[i].speed, 1.5);
    EXPECT_EQ(agents[i].free_at, 0.0);
    EXPECT_EQ(agents[i].free_pos, agents[i].pos);
    const std::size_t type = hulk::scenario::type_of_agent(s, agent_id{i});
    EXPECT_EQ(type, i < 20 ? 0u : i < 50 ? 1u : 2u);
    EXPECT_EQ(agents[i].caps, type == 0 ? a : type == 1 ? b : c);
  }
  EXPECT_THROW((void)hulk::scenario::type_of_agent(s, agent_id{80u}), hulk::invalid_argument);
}

TEST(ScenarioFleet, SpreadEvenlyOverTheBases) {
  const auto s = paper();
  const auto agents = hulk::scenario::initial_fleet(s);
  // [base][type]
  std::size_t on[2][3] = {};
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const std::size_t base = agents[i].pos == s.bases[0] ? 0 : 1;
    ASSERT_EQ(agents[i].pos, s.bases[base]);
    ++on[base][hulk::scenario::type_of_agent(s, agent_id{i})];
  }
  for (std::size_t base = 0; base < 2; ++base) {
    EXPECT_EQ(on[base][0], 10u);
    EXPECT_EQ(on[base][1], 15u);
    EXPECT_EQ(on[base][2], 15u);
  }
  hulk::scenario::scenario odd = s;
  odd.fleet = {{"X", {"delivery"}, 1.0, 7}};
  odd.bases.push_back(Eigen::Vector2d(15.0, 12.0));
  std::size_t per_base[3] = {};
  for (const auto& ag : hulk::scenario::initial_fleet(odd))
    for (std::size_t k = 0; k < 3; ++k) per_base[k] += ag.pos == odd.bases[k];
  EXPECT_EQ(per_base[0], 3u);
  EXPECT_EQ(per_base[1], 2u);
  EXPECT_EQ(per_base[2], 2u);
}

TEST(ScenarioData, EtaIsTheSaturatingDurationOfTheScenario) {
  const auto eta = hulk::scenario::eta(paper());
  EXPECT_DOUBLE_EQ(eta(2, 1, 4), 3.0 * (0.5 + 0.5 * 2.0 / 4.0));
  EXPECT_DOUBLE_EQ(eta(1, 0, 1), 2.0);
  EXPECT_DOUBLE_EQ(eta(3, 2, 3), 4.0);
  EXPECT_EQ(eta(3, 2, 2), hulk::infinity);
}

TEST(ScenarioData, ActionsAndTaskSpecs) {
  const auto s = paper();
  EXPECT_EQ(hulk::scenario::find_action(s, "grasping"), action_id{2u});
  EXPECT_FALSE(hulk::scenario::find_action(s, "flying").has_value());
  const auto& t = s.missions[0].tasks[0];
  const hulk::task_spec<2> spec = hulk::scenario::make_task_spec(s, t);
  EXPECT_EQ(spec.name, t.name);
  EXPECT_EQ(spec.area.center, t.center);
  EXPECT_EQ(spec.area.radius, t.radius);
  EXPECT_EQ(spec.kind, t.kind);
  ASSERT_EQ(spec.subtasks.size(), t.subtasks.size());
  for (std::size_t k = 0; k < t.subtasks.size(); ++k) {
    EXPECT_EQ(spec.subtasks[k].required, t.subtasks[k].required);
    EXPECT_EQ(spec.subtasks[k].action, *hulk::scenario::find_action(s, t.subtasks[k].action));
    EXPECT_EQ(spec.subtasks[k].location, t.subtasks[k].location);
  }
  auto broken = t;
  broken.subtasks[0].action = "flying";
  EXPECT_THROW((void)hulk::scenario::make_task_spec(s, broken), hulk::invalid_argument);
}

TEST(ScenarioData, Counts) {
  const auto s = paper();
  const auto c = hulk::scenario::counts(s);
  std::size_t tasks = 0, subtasks = 0, unknown = 0, dynamic = 0;
  for (const auto& m : s.missions)
    for (const auto& t : m.tasks) {
      ++tasks;
      subtasks += t.subtasks.size();
      unknown += t.kind == hulk::task_kind::static_unknown;
      dynamic += t.kind == hulk::task_kind::dynamic_known;
    }
  EXPECT_EQ(c.missions, 4u);
  EXPECT_EQ(c.agents, 80u);
  EXPECT_EQ(c.tasks, tasks);
  EXPECT_EQ(c.subtasks, subtasks);
  EXPECT_EQ(c.unknown_tasks, unknown);
  EXPECT_EQ(c.dynamic_tasks, dynamic);
  EXPECT_EQ(dynamic * 3, tasks);
}

TEST(ScenarioData, TaskKindSpelling) {
  for (auto k : {hulk::task_kind::static_known, hulk::task_kind::static_unknown,
                 hulk::task_kind::dynamic_known})
    EXPECT_EQ(hulk::scenario::parse_task_kind(hulk::scenario::to_string(k)), k);
  EXPECT_FALSE(hulk::scenario::parse_task_kind("static").has_value());
}

TEST(ScenarioData, DefaultsAreTheDocumentedNumbers) {
  const hulk::scenario::scenario s;
  EXPECT_EQ(s.world.width, 30.0);
  EXPECT_EQ(s.world.height, 25.0);
  EXPECT_EQ(s.world.dt, 0.1);
  EXPECT_EQ(s.world.time_limit, 600.0);
  EXPECT_EQ(s.world.sensing_radius, 2.0);
  EXPECT_EQ(s.world.target_speed, 0.5);
  EXPECT_EQ(s.releases.mean, 30.0);
  EXPECT_EQ(s.releases.sd, 10.0);
  EXPECT_EQ(s.releases.min_gap, 5.0);
  EXPECT_EQ(s.method.horizon, 6u);
  EXPECT_EQ(s.method.failure_window, 300.0);
  EXPECT_EQ(s.duration_floor, 0.5);
  ASSERT_EQ(s.bases.size(), 2u);
  EXPECT_EQ(s.bases[0], Eigen::Vector2d(3.0, 3.0));
  EXPECT_EQ(s.bases[1], Eigen::Vector2d(27.0, 22.0));
}
