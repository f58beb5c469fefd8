// Invariants of Alg. 1 on random instances shaped like docs/scenario.md, with existing subteams
// and unavailable agents: the capacity update (eq. 6) and the fleet bound (eq. 7) hold;
// before- and together-relations hold in the estimated schedule; executing and finished
// tasks are never assigned; the covering formation meets every lower bound with distinct,
// usable agents, existing subteams keep their members, and each member's plan (eq. 10) is
// its subteam's sequence.
#include <gtest/gtest.h>

#include <hulk/assign.hpp>

#include <algorithm>
#include <random>

#include "../../unit/assign/fixtures.hpp"

namespace {

using namespace assign_fixture;
using hulk::assign::task_state;

TEST(AssignInvariants, RandomInstancesKeepEveryRelationAndBound) {
  std::mt19937 rng(2026);
  int checked = 0, extended = 0;
  for (int rep = 0; rep < 60; ++rep) {
    instance in = random_instance(rng, 8 + rep % 13, 20 + rep % 30, true, true);
    add_existing_subteams(rng, in);
    for (const auto& a : in.agents)
      if (rng() % 10 == 0) in.unavailable.push_back(a.id);
    hulk::assign::plan_options opt;
    opt.search.horizon = 2 + static_cast<std::size_t>(rep % 5);  // 2..6
    const auto res = hulk::assign::plan(in.view(), opt, hulk::node_limit{200000});
    if (res.subteams.empty()) continue;
    ++checked;
    const auto& a = res.chosen;
    auto row = [&](hulk::agent_id id) {
      return static_cast<std::size_t>(std::find_if(in.agents.begin(), in.agents.end(),
                                                   [&](const agent& x) { return x.id == id; }) -
                                      in.agents.begin());
    };
    auto usable = [&](hulk::agent_id id) {
      return std::find(in.unavailable.begin(), in.unavailable.end(), id) == in.unavailable.end();
    };
    hulk::capacity_vector fleet, used;
    for (const auto& ag : in.agents)
      if (usable(ag.id))
        for (std::size_t k = 0; k < 3; ++k) fleet[k] += ag.caps.contains_index(k);
    std::vector<double> start(in.entries.size(), -1), end(in.entries.size(), -1);
    std::vector<int> sub(in.entries.size(), -1);
    for (std::size_t k = 0; k < a.subteams.size(); ++k) {
      const auto& s = a.subteams[k];
      hulk::capacity_vector cap;
      for (std::size_t l = 0; l < s.tasks.size(); ++l) {
        const auto id = s.tasks[l];
        const auto& e = in.entries[id.index()];
        ASSERT_EQ(e.state, task_state::pending)
            << "rep " << rep << ": a non-pending task was assigned";
        cap = cap.max_with(hulk::assign::make_profile(*e.task, in.eta, 3).requirement);
        start[id.index()] = s.start[l];
        end[id.index()] = s.end[l];
        sub[id.index()] = static_cast<int>(k);
        EXPECT_LE(s.start[l], s.end[l]);
        if (l > 0) {
          EXPECT_LE(s.end[l - 1], s.start[l] + 1e-9) << "rep " << rep;
        }
      }
      EXPECT_EQ(cap, s.capacity) << "rep " << rep << ": eq. (6)";
      hulk::capacity_vector held = s.capacity;
      if (s.existing) {
        ++extended;
        for (const auto& x : in.subteams)
          if (x.id == s.id) {
            hulk::capacity_vector members;
            for (auto m : x.members)
              if (usable(m))
                for (std::size_t q = 0; q < 3; ++q)
                  members[q] += in.agents[row(m)].caps.contains_index(q);
            held = held.max_with(members);
          }
      }
      used += held;
    }
    EXPECT_TRUE(used.fits_in(fleet)) << "rep " << rep << ": eq. (7)";
    for (std::size_t i = 0; i < in.entries.size(); ++i) {
      if (sub[i] < 0) continue;
      const auto& e = in.entries[i];
      for (auto q : e.before) {
        const auto& p = in.entries[q.index()];
        if (p.state == task_state::executing) {
          EXPECT_GE(start[i] + 1e-9, p.expected_end);
        }
        if (p.state == task_state::pending) {
          ASSERT_GE(sub[q.index()], 0) << "rep " << rep << ": predecessor not assigned";
          EXPECT_GE(start[i] + 1e-9, end[q.index()]) << "rep " << rep;
        }
      }
      if (e.together_group >= 0)
        for (std::size_t j = 0; j < in.entries.size(); ++j)
          if (j != i && in.entries[j].together_group == e.together_group &&
              in.entries[j].state == task_state::pending) {
            ASSERT_GE(sub[j], 0) << "rep " << rep << ": together partner missing";
            EXPECT_NE(sub[j], sub[i]);
            EXPECT_NEAR(start[j], start[i], 1e-9);
          }
    }
    // Formation: lower bounds covered by distinct usable agents; existing subteams keep
    // their usable members; plans match.
    ASSERT_EQ(res.subteams.size(), a.subteams.size());
    std::vector<int> seen(in.agents.size(), 0);
    for (std::size_t k = 0; k < res.subteams.size(); ++k) {
      const auto& s = res.subteams[k];
      hulk::capacity_vector cover;
      for (const auto& m : s.members) {
        const std::size_t r = row(m.agent);
        ASSERT_LT(r, in.agents.size());
        EXPECT_TRUE(usable(m.agent)) << "rep " << rep << ": an unavailable agent was recruited";
        EXPECT_EQ(seen[r]++, 0) << "rep " << rep << ": agent in two subteams";
        for (std::size_t q = 0; q < 3; ++q) cover[q] += in.agents[r].caps.contains_index(q);
        const auto it = std::find_if(res.plans.begin(), res.plans.end(),
                                     [&](const auto& p) { return p.agent == m.agent; });
        ASSERT_NE(it, res.plans.end());
        EXPECT_EQ(it->subteam, s.schedule.id);
        EXPECT_EQ(it->tasks, s.schedule.tasks);
      }
      EXPECT_TRUE(s.schedule.capacity.fits_in(cover)) << "rep " << rep;
      if (s.schedule.existing)
        for (const auto& x : in.subteams)
          if (x.id == s.schedule.id)
            for (auto m : x.members) {
              if (usable(m)) {
                EXPECT_TRUE(std::any_of(s.members.begin(), s.members.end(),
                                        [&](const auto& y) { return y.agent == m; }));
              }
            }
    }
  }
  EXPECT_GT(checked, 30);
  EXPECT_GT(extended, 3);
}

TEST(AssignInvariants, TaskGraphAdapterFeedsTheSearch) {
  // Two missions in a task graph: a chain a -> b and a together pair {c, d}.
  hulk::task::task_graph<task> g;
  hulk::task::mission_poset m1, m2;
  m1.names = {"a", "b"};
  m1.before = {{0, 1}};
  m2.names = {"c", "d"};
  m2.together = {{0, 1}};
  std::vector<task> payload(4);
  for (std::size_t i = 0; i < 4; ++i) {
    payload[i].area.center = Eigen::Vector2d(3.0 + 5.0 * i, 4.0);
    payload[i].subtasks.push_back({1, action_id{1u}, payload[i].area.center});
  }
  const auto ids1 =
      g.add_mission(hulk::mission_id{0u}, m1, [&](std::size_t i) { return payload[i]; });
  const auto ids2 =
      g.add_mission(hulk::mission_id{1u}, m2, [&](std::size_t i) { return payload[2 + i]; });
  g.mark_executing(ids1[0]);
  const auto entries = hulk::assign::entries_from_graph(g, [](hulk::task_id) { return 7.0; });
  ASSERT_EQ(entries.size(), 4u);
  std::vector<agent> agents(6);
  for (std::size_t i = 0; i < agents.size(); ++i) {
    agents[i].id = hulk::agent_id{i};
    agents[i].caps = type_caps(2);
  }
  problem p;
  p.num_actions = 3;
  p.tasks = entries;
  p.agents = agents;
  p.eta = hulk::saturating_duration{{2, 3, 4}};
  const auto r = hulk::assign::assign_tasks(p, {.horizon = 3});
  ASSERT_EQ(r.status, hulk::status::optimal);
  EXPECT_EQ(r.best.num_tasks(), 3u);  // b after the executing a, and the pair c, d
  for (const auto& s : r.best.subteams)
    for (std::size_t l = 0; l < s.tasks.size(); ++l) {
      EXPECT_NE(s.tasks[l], ids1[0]);
      if (s.tasks[l] == ids1[1]) {
        EXPECT_GE(s.start[l], 7.0);
      }
    }
  (void)ids2;
}

}  // namespace
