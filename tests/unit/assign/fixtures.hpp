// Random small assignment instances shared by the assign tests.
#pragma once

#include <hulk/assign.hpp>

#include <random>
#include <vector>

namespace assign_fixture {

using hulk::action_id;
using hulk::agent_id;
using hulk::capability_set;
using hulk::task_id;
using hulk::team_id;
using agent = hulk::basic_agent<2>;
using task = hulk::task_spec<2>;
using entry = hulk::assign::task_entry<task>;
using problem = hulk::assign::assignment_problem<task, agent>;

struct instance {
  std::vector<agent> agents;
  std::vector<task> tasks;  // stable storage: entries point into it
  std::vector<entry> entries;
  std::vector<agent_id> unavailable;
  std::vector<hulk::assign::active_subteam> subteams;
  hulk::saturating_duration eta{{2.0, 3.0, 4.0}};
  std::size_t num_actions = 3;
  hulk::time_point now = 0.0;

  /// The problem view over this instance (valid while the instance lives and is unchanged).
  [[nodiscard]] problem view() const {
    problem p;
    p.now = now;
    p.num_actions = num_actions;
    p.tasks = entries;
    p.agents = agents;
    p.unavailable = unavailable;
    p.subteams = subteams;
    p.first_new_team = team_id{100u};
    p.eta = eta;
    return p;
  }
};

/// The paper's three agent types: A {perception, delivery}, B {perception, grasping},
/// C {delivery, grasping} (docs/scenario.md).
inline capability_set type_caps(int type) {
  switch (type) {
    case 0:
      return capability_set{action_id{0u}, action_id{1u}};
    case 1:
      return capability_set{action_id{0u}, action_id{2u}};
    default:
      return capability_set{action_id{1u}, action_id{2u}};
  }
}

/// `num_tasks` tasks with random before-relations (by index order, so acyclic), an optional
/// together pair, some executing and finished tasks, and `num_agents` agents.
inline instance random_instance(std::mt19937& rng, int num_tasks, int num_agents,
                                bool with_together, bool with_executing) {
  instance in;
  std::uniform_real_distribution<double> ux(1.0, 29.0), uy(1.0, 24.0), unit(0.0, 1.0);
  std::uniform_int_distribution<int> type(0, 2), nsub(1, 4), need(1, 2), act(0, 2);
  for (int i = 0; i < num_agents; ++i) {
    agent a;
    a.id = agent_id{i};
    const double x = ux(rng), y = uy(rng);
    a.pos = Eigen::Vector2d(x, y);
    a.free_pos = a.pos;
    a.caps = type_caps(type(rng));
    a.speed = unit(rng) < 0.3 ? 1.0 : 1.5;
    if (unit(rng) < 0.25) {  // busy until later, somewhere else
      a.free_at = 5.0 * unit(rng);
      const double fx = ux(rng), fy = uy(rng);
      a.free_pos = Eigen::Vector2d(fx, fy);
    }
    in.agents.push_back(a);
  }
  in.tasks.resize(static_cast<std::size_t>(num_tasks));
  for (int t = 0; t < num_tasks; ++t) {
    task& tk = in.tasks[static_cast<std::size_t>(t)];
    // (push_back, not "t" + to_string or = "t": g++ 12 -Wrestrict false positives at -O3)
    tk.name.push_back('t');
    tk.name.append(std::to_string(t));
    const double x = ux(rng), y = uy(rng);
    tk.area.center = Eigen::Vector2d(x, y);
    tk.kind = unit(rng) < 0.3 ? hulk::task_kind::static_unknown : hulk::task_kind::static_known;
    const int ns = nsub(rng);
    for (int j = 0; j < ns; ++j) {
      hulk::subtask_spec<2> s;
      s.required = static_cast<std::size_t>(need(rng));
      s.action = action_id{static_cast<unsigned>(act(rng))};
      s.location = tk.area.center;
      tk.subtasks.push_back(s);
    }
  }
  for (int t = 0; t < num_tasks; ++t) {
    entry e;
    e.id = task_id{t};
    e.task = &in.tasks[static_cast<std::size_t>(t)];
    for (int q = 0; q < t; ++q)
      if (unit(rng) < 0.3) e.before.push_back(task_id{q});
    in.entries.push_back(e);
  }
  if (with_executing) {
    // A task without predecessors may be executing or finished already.
    for (auto& e : in.entries) {
      if (!e.before.empty()) continue;
      const double u = unit(rng);
      if (u < 0.25) {
        e.state = hulk::assign::task_state::executing;
        e.expected_end = 3.0 + 10.0 * unit(rng);
      } else if (u < 0.35) {
        e.state = hulk::assign::task_state::finished;
      }
    }
  }
  if (with_together && num_tasks >= 2) {
    // Two pending tasks without a before-relation between them start together.
    for (int tries = 0; tries < 20; ++tries) {
      std::uniform_int_distribution<int> pick(0, num_tasks - 1);
      const int a = pick(rng), b = pick(rng);
      if (a == b) continue;
      auto& ea = in.entries[static_cast<std::size_t>(a)];
      auto& eb = in.entries[static_cast<std::size_t>(b)];
      if (ea.state != hulk::assign::task_state::pending ||
          eb.state != hulk::assign::task_state::pending)
        continue;
      // x depends on y, directly or through other tasks.
      auto related = [&](const entry& x, const entry& y) {
        std::vector<task_id> stack(x.before.begin(), x.before.end());
        std::vector<char> seen(in.entries.size(), 0);
        while (!stack.empty()) {
          const task_id q = stack.back();
          stack.pop_back();
          if (q == y.id) return true;
          if (seen[q.index()]) continue;
          seen[q.index()] = 1;
          for (task_id r : in.entries[q.index()].before) stack.push_back(r);
        }
        return false;
      };
      if (related(ea, eb) || related(eb, ea)) continue;
      ea.together_group = 0;
      eb.together_group = 0;
      break;
    }
  }
  return in;
}

/// Turns each executing task into an existing subteam of 1..3 of the agents (those not in
/// another subteam), busy until the task's expected end.
inline void add_existing_subteams(std::mt19937& rng, instance& in) {
  std::vector<char> used(in.agents.size(), 0);
  unsigned next = 0;
  for (const auto& e : in.entries) {
    if (e.state != hulk::assign::task_state::executing) continue;
    hulk::assign::active_subteam s;
    s.id = team_id{next++};
    s.executing = e.id;
    const int want = 1 + static_cast<int>(rng() % 3);
    for (int tries = 0; tries < 20 && static_cast<int>(s.members.size()) < want; ++tries) {
      const std::size_t i = rng() % in.agents.size();
      if (used[i]) continue;
      used[i] = 1;
      s.members.push_back(in.agents[i].id);
    }
    if (!s.members.empty()) in.subteams.push_back(s);
  }
}

}  // namespace assign_fixture
