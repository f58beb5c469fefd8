#pragma once
/// @file
/// The data and the MILP of the C-MILP baselines (paper, Sec. V-C, baselines I and II): one
/// complete MILP per replan over the usable agents and the ready tasks (C-MILP-1: agents x
/// tasks) or their detected subtasks (C-MILP-2: agents x subtasks), built without HULK's
/// search or formation. See baseline/c_milp.hpp for the model and its simplifications.
///
/// Three steps, one function each: `check_problem` (malformed input throws, the checks the
/// assignment level makes where data enters), `make_instance` (ready tasks, usable agents,
/// arrivals, candidates, durations, big-M constants; every time is relative to `now`, so the
/// model's numbers stay small), `build_model` (the rows and columns, with the column of
/// every variable kept for reading a solution back).

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "hulk/core/action.hpp"
#include "hulk/core/agent.hpp"
#include "hulk/core/capacity.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/units.hpp"
// The assignment level's plain data (assignment_problem) and its estimate functions
// (make_profile, estimate_duration) come through fleet/problem.hpp, the only way a baseline
// may reach assign/ (include_rules.cmake; nothing of the search or of team/ formation).
#include "hulk/fleet/problem.hpp"
#include "hulk/milp/builder.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/task/duration.hpp"
#include "hulk/task/navigation.hpp"
#include "hulk/task/task_spec.hpp"

namespace hulk::baseline {

/// What the MILP decides over: whole tasks (C-MILP-1) or detected subtasks (C-MILP-2).
enum class c_milp_level { tasks, subtasks };

namespace detail {

using task_state = hulk::task::task_state;

/// One detected subtask of a modelled task (C-MILP-2).
struct cm_subtask {
  std::size_t action = 0;
  std::size_t required = 1;
  double duration = 0.0;                ///< d_j = eta(n_j, a_j, n_j)
  std::vector<std::size_t> candidates;  ///< Positions in the task's `candidates`
};

/// One ready task the MILP may start.
struct cm_task {
  task_id id{};
  int group = -1;
  double ready = 0.0;  ///< Earliest start, relative to now (executing predecessors' ends)
  capacity_vector requirement{};
  double duration = 0.0;  ///< C-MILP-1: D_m; C-MILP-2: the sum of the d_j (a load bound)
  std::vector<cm_subtask> subtasks;     ///< C-MILP-2 only
  std::vector<std::size_t> candidates;  ///< Agent rows, increasing
  std::vector<double> arrival;          ///< Of each candidate at the region, relative to now
};

struct cm_agent {
  agent_id id{};
  capability_set caps{};
};

/// Everything the MILP is built from (see the file comment).
struct cm_instance {
  c_milp_level level = c_milp_level::tasks;
  time_point now = 0.0;
  std::size_t num_actions = 0;
  std::vector<cm_agent> agents;  ///< Plannable agents: usable and in no existing subteam
  std::vector<cm_task> tasks;    ///< Startable ready tasks, by increasing id
  std::vector<task_id> unassignable;
  std::size_t pending = 0;  ///< Pending entries of the problem
  double latest_start = 0.0;  ///< Largest ready time or candidate arrival: S_m <= this
  double horizon = 0.0;       ///< latest_start + the longest task: z <= this
  double weight = 1.0;        ///< W > horizon: one more started task beats any makespan gain
};

template <class A>
[[nodiscard]] bool agent_alive(const A& a) {
  if constexpr (requires { { a.alive } -> std::convertible_to<bool>; }) return a.alive;
  else return true;
}

/// Number of subtasks the level sees: all of them (C-MILP-1), or the detected ones, without
/// the trailing `estimated_subtasks` (C-MILP-2).
template <class T>
[[nodiscard]] std::size_t visible_subtasks(const T& task, c_milp_level level) {
  std::size_t total = 0;
  task_traits<T>::for_each_subtask(task, [&](std::size_t, std::size_t, const auto&) { ++total; });
  if (level == c_milp_level::tasks) return total;
  if constexpr (requires { { task.estimated_subtasks } -> std::convertible_to<std::size_t>; })
    return total - std::min<std::size_t>(total, task.estimated_subtasks);
  else
    return total;
}

/// Throws `hulk::invalid_argument` naming the bad field of a malformed problem: too many
/// actions, a time that is not finite, task ids missing, repeated or unknown, live tasks
/// without data, executing tasks without a finite expected end, subtasks needing 0 agents or
/// an action beyond the table, repeated agent ids, unavailable agents outside the fleet,
/// subteams with bad ids, on a task that is not executing, or sharing members.
template <class T, class A, class F, class Nav>
void check_problem(const assign::assignment_problem<T, A, F, Nav>& in) {
  const std::string where = "c_milp planner: ";
  if (in.num_actions > max_capacity_actions)
    throw invalid_argument(where + std::to_string(in.num_actions) + " actions exceed the limit of " +
                           std::to_string(max_capacity_actions));
  if (!std::isfinite(in.now)) throw invalid_argument(where + "`now` must be finite");
  std::map<task_id, task_state> state_of;
  for (const auto& e : in.tasks) {
    if (!e.id.valid()) throw invalid_argument(where + "a task entry has no id");
    if (!state_of.emplace(e.id, e.state).second)
      throw invalid_argument(where + "task id " + std::to_string(e.id.value()) + " appears twice");
    const bool live = e.state == task_state::pending || e.state == task_state::executing;
    if (live && e.task == nullptr)
      throw invalid_argument(where + "task " + std::to_string(e.id.value()) + " has no task data");
    if (e.state == task_state::executing && !std::isfinite(e.expected_end))
      throw invalid_argument(where + "executing task " + std::to_string(e.id.value()) +
                             " has no finite expected end");
    if (e.state != task_state::pending) continue;
    task_traits<T>::for_each_subtask(*e.task, [&](std::size_t n, std::size_t a, const auto&) {
      if (a >= in.num_actions)
        throw invalid_argument(where + "task " + std::to_string(e.id.value()) + " needs action " +
                               std::to_string(a) + ", beyond the " + std::to_string(in.num_actions) +
                               " actions");
      if (n == 0)
        throw invalid_argument(where + "task " + std::to_string(e.id.value()) +
                               " has a subtask needing 0 agents");
    });
  }
  for (const auto& e : in.tasks)
    for (task_id p : e.before)
      if (state_of.count(p) == 0)
        throw invalid_argument(where + "task " + std::to_string(e.id.value()) +
                               " has an unknown predecessor " +
                               (p.valid() ? std::to_string(p.value()) : std::string("(invalid)")));
  std::set<agent_id> fleet;
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    const agent_id id = agent_id_of(in.agents[i], i);
    if (!fleet.insert(id).second)
      throw invalid_argument(where + "agent id " + std::to_string(id.value()) + " appears twice");
    if (!(agent_traits<A>::max_speed(in.agents[i]) > 0.0))
      throw invalid_argument(where + "agent " + std::to_string(id.value()) + " has a non-positive speed");
  }
  for (agent_id id : in.unavailable)
    if (fleet.count(id) == 0)
      throw invalid_argument(where + "unavailable agent " + std::to_string(id.value()) +
                             " is not in the fleet");
  std::set<team_id> teams;
  std::set<agent_id> members;
  for (const auto& s : in.subteams) {
    const std::string name =
        where + "subteam " + (s.id.valid() ? std::to_string(s.id.value()) : std::string("(invalid)"));
    if (!s.id.valid() || !(s.id < in.first_new_team))
      throw invalid_argument(name + ": existing subteam ids must be valid and below first_new_team");
    if (!teams.insert(s.id).second) throw invalid_argument(name + " appears twice");
    const auto st = state_of.find(s.executing);
    if (st == state_of.end() || st->second != task_state::executing)
      throw invalid_argument(name + " does not work on an executing task");
    for (agent_id m : s.members) {
      if (fleet.count(m) == 0)
        throw invalid_argument(name + ": member " + std::to_string(m.value()) + " is not in the fleet");
      if (!members.insert(m).second)
        throw invalid_argument(name + ": member " + std::to_string(m.value()) +
                               " is in another subteam too");
    }
  }
}

/// The capacity a task needs at the level: the library's own requirement (max n_j per action,
/// `assign::make_profile`) over every subtask for C-MILP-1, the same maximum over the detected
/// subtasks for C-MILP-2.
template <class T, class F>
[[nodiscard]] capacity_vector level_requirement(const T& task, const F& eta, std::size_t num_actions,
                                                c_milp_level level) {
  if (level == c_milp_level::tasks) return assign::make_profile(task, eta, num_actions).requirement;
  capacity_vector r;
  const std::size_t visible = visible_subtasks(task, level);
  std::size_t k = 0;
  task_traits<T>::for_each_subtask(task, [&](std::size_t n, std::size_t a, const auto&) {
    if (k++ < visible)
      r[a] = std::max<capacity_vector::value_type>(r[a], static_cast<capacity_vector::value_type>(n));
  });
  return r;
}

/// The k earliest-arriving agents (ties on id) among `pool` with a finite arrival that can
/// perform `action`, appended to `chosen`.
inline void pick_earliest(const std::vector<std::pair<double, std::size_t>>& by_arrival,
                          const std::vector<cm_agent>& agents, std::size_t action, std::size_t k,
                          std::set<std::size_t>& chosen) {
  std::size_t taken = 0;
  for (const auto& [t, r] : by_arrival) {
    if (taken == k) break;
    if (!(t < infinity) || !agents[r].caps.contains_index(action)) continue;
    chosen.insert(r);
    ++taken;
  }
}

/// The instance of one replan (see the file comment). Calls `check_problem` first.
template <class T, class A, class F, class Nav>
[[nodiscard]] cm_instance make_instance(const assign::assignment_problem<T, A, F, Nav>& in, c_milp_level level,
                                        std::size_t candidates_per_need) {
  using P = position_of<A>;
  check_problem(in);
  cm_instance out;
  out.level = level;
  out.now = in.now;
  out.num_actions = in.num_actions;
  const std::set<agent_id> unavailable(in.unavailable.begin(), in.unavailable.end());
  std::set<agent_id> in_subteam;
  for (const auto& s : in.subteams) in_subteam.insert(s.members.begin(), s.members.end());
  // The usable fleet (existing subteams included: they come free later) sizes `unassignable`;
  // the plannable agents (usable, in no subteam) are the MILP's.
  capacity_vector fleet;
  std::vector<std::size_t> source;
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    const A& a = in.agents[i];
    const agent_id id = agent_id_of(a, i);
    if (unavailable.count(id) != 0 || !(agent_traits<A>::available_time(a) < infinity) || !agent_alive(a))
      continue;
    const capability_set caps = agent_traits<A>::capabilities(a);
    for (std::size_t q = 0; q < in.num_actions; ++q)
      if (caps.contains_index(q)) ++fleet[q];
    if (in_subteam.count(id) != 0) continue;
    out.agents.push_back({id, caps});
    source.push_back(i);
  }
  std::map<task_id, std::size_t> entry_of;
  for (std::size_t e = 0; e < in.tasks.size(); ++e) entry_of.emplace(in.tasks[e].id, e);
  // Ready tasks: every predecessor is not pending; executing ones delay the start.
  std::vector<std::size_t> order;
  for (std::size_t e = 0; e < in.tasks.size(); ++e)
    if (in.tasks[e].state == task_state::pending) order.push_back(e);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return in.tasks[a].id < in.tasks[b].id; });
  out.pending = order.size();
  std::map<int, bool> group_ok;  // false: some pending member cannot start now
  for (std::size_t e : order) {
    const auto& entry = in.tasks[e];
    const T& task = *entry.task;
    const auto& eta = duration_function_of(task, in.eta);
    const capacity_vector req = level_requirement(task, eta, in.num_actions, level);
    bool ready = true;
    double ready_at = 0.0;
    for (task_id p : entry.before) {
      const auto& pe = in.tasks[entry_of.at(p)];
      if (pe.state == task_state::pending) ready = false;
      if (pe.state == task_state::executing) ready_at = std::max(ready_at, pe.expected_end - in.now);
    }
    cm_task t;
    t.id = entry.id;
    t.group = entry.together_group;
    t.ready = ready_at;
    t.requirement = req;
    bool startable = ready && req.total() > 0;
    if (req.total() > 0 && !req.fits_in(fleet)) {
      out.unassignable.push_back(entry.id);
      startable = false;
    }
    if (startable) {
      // Arrivals of every plannable agent, then the candidates of each need.
      const P centre = task_traits<T>::center(task);
      std::vector<double> arrive(out.agents.size());
      std::vector<std::pair<double, std::size_t>> by_arrival;
      for (std::size_t r = 0; r < out.agents.size(); ++r) {
        const A& a = in.agents[source[r]];
        const P from = agent_traits<A>::available_position(a);
        const double free = std::max(in.now, agent_traits<A>::available_time(a));
        arrive[r] = free + hulk::travel_time(in.nav, a, from, centre) - in.now;
        by_arrival.emplace_back(arrive[r], r);
      }
      std::sort(by_arrival.begin(), by_arrival.end());
      std::set<std::size_t> chosen;
      std::vector<std::set<std::size_t>> per_subtask;
      if (level == c_milp_level::tasks) {
        for (std::size_t q = 0; q < in.num_actions; ++q)
          if (req[q] > 0) pick_earliest(by_arrival, out.agents, q, candidates_per_need * req[q], chosen);
        t.duration = assign::estimate_duration(assign::make_profile(task, eta, in.num_actions), req);
      } else {
        const std::size_t visible = visible_subtasks(task, level);
        std::size_t k = 0;
        task_traits<T>::for_each_subtask(task, [&](std::size_t n, std::size_t a, const auto&) {
          if (k++ >= visible) return;
          cm_subtask s;
          s.action = a;
          s.required = n;
          s.duration = static_cast<double>(eta(n, a, n));
          t.duration += s.duration;
          std::set<std::size_t> mine;
          pick_earliest(by_arrival, out.agents, a, candidates_per_need * n, mine);
          chosen.insert(mine.begin(), mine.end());
          per_subtask.push_back(std::move(mine));
          t.subtasks.push_back(std::move(s));
        });
      }
      t.candidates.assign(chosen.begin(), chosen.end());
      for (std::size_t r : t.candidates) t.arrival.push_back(arrive[r]);
      for (std::size_t j = 0; j < t.subtasks.size(); ++j)
        for (std::size_t c = 0; c < t.candidates.size(); ++c)
          if (per_subtask[j].count(t.candidates[c]) != 0) t.subtasks[j].candidates.push_back(c);
      // The candidates must be able to cover the task (else it cannot start now).
      if (level == c_milp_level::tasks) {
        capacity_vector have;
        for (std::size_t r : t.candidates)
          for (std::size_t q = 0; q < in.num_actions; ++q) have[q] += out.agents[r].caps.contains_index(q);
        startable = req.fits_in(have) && std::isfinite(t.duration);
      } else {
        for (const auto& s : t.subtasks) startable = startable && s.candidates.size() >= s.required && std::isfinite(s.duration);
      }
    }
    if (t.group >= 0) {
      const auto it = group_ok.emplace(t.group, true).first;
      it->second = it->second && startable;
    }
    if (startable) out.tasks.push_back(std::move(t));
  }
  // A together group starts whole or not at all.
  std::erase_if(out.tasks, [&](const cm_task& t) { return t.group >= 0 && !group_ok.at(t.group); });
  double longest = 0.0;
  for (const auto& t : out.tasks) {
    out.latest_start = std::max(out.latest_start, t.ready);
    for (double a : t.arrival) out.latest_start = std::max(out.latest_start, a);
    longest = std::max(longest, t.duration);
  }
  out.horizon = out.latest_start + longest;
  out.weight = out.horizon + 1.0;
  return out;
}

/// The MILP with the column of each variable (npos where a variable does not exist).
struct cm_model {
  milp::model model;
  std::vector<std::size_t> y, start;       ///< Per task
  std::vector<std::vector<std::size_t>> x;  ///< C-MILP-1: [task][candidate]
  std::vector<std::vector<std::size_t>> w;  ///< C-MILP-2: [task][candidate]
  std::vector<std::vector<std::vector<std::size_t>>> xs;  ///< C-MILP-2: [task][subtask][candidate]
  std::size_t z = 0;
};

inline constexpr std::size_t no_column = static_cast<std::size_t>(-1);

/// Rows shared by both levels: y and S of a together group are equal, and each agent is in at
/// most one task (`member[t][c]` its membership column in task t).
inline void add_common_rows(const cm_instance& in, const cm_model& cm, const std::vector<std::vector<std::size_t>>& member,
                            milp::model_builder& b) {
  std::map<int, std::size_t> first_of_group;
  for (std::size_t t = 0; t < in.tasks.size(); ++t) {
    if (in.tasks[t].group < 0) continue;
    const auto it = first_of_group.emplace(in.tasks[t].group, t).first;
    if (it->second == t) continue;
    const std::size_t f = it->second;
    b.add_row(0.0, {{cm.y[t], 1.0}, {cm.y[f], -1.0}}, 0.0, "together_y");
    b.add_row(0.0, {{cm.start[t], 1.0}, {cm.start[f], -1.0}}, 0.0, "together_s");
  }
  std::vector<std::vector<milp::term>> of_agent(in.agents.size());
  for (std::size_t t = 0; t < in.tasks.size(); ++t)
    for (std::size_t c = 0; c < in.tasks[t].candidates.size(); ++c)
      of_agent[in.tasks[t].candidates[c]].push_back({member[t][c], 1.0});
  for (const auto& terms : of_agent)
    if (terms.size() > 1) b.add_row(-infinity, terms, 1.0, "one_task");
}

/// The MILP of the instance (baseline/c_milp.hpp lists its rows).
[[nodiscard]] inline cm_model build_model(const cm_instance& in) {
  milp::model_builder b("c_milp");
  cm_model cm;
  const double smax = in.latest_start;
  const std::size_t n = in.tasks.size();
  cm.y.resize(n);
  cm.start.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    cm.y[t] = b.add_variable({.upper = 1.0, .cost = -in.weight, .integer = true});
    cm.start[t] = b.add_variable({.lower = in.tasks[t].ready, .upper = smax});
  }
  cm.z = b.add_variable({.upper = in.horizon, .cost = 1.0});
  b.set_offset(in.weight * static_cast<double>(n));
  std::vector<std::vector<std::size_t>> member(n);
  for (std::size_t t = 0; t < n; ++t) {
    const cm_task& task = in.tasks[t];
    const std::size_t k = task.candidates.size();
    for (std::size_t c = 0; c < k; ++c) member[t].push_back(b.add_variable({.upper = 1.0, .integer = true}));
    // Membership implies the start (aggregated: sum_i member_i <= k y, the same on binaries
    // with one row instead of k), and the start waits for every member's arrival.
    {
      std::vector<milp::term> terms;
      for (std::size_t c = 0; c < k; ++c) terms.push_back({member[t][c], 1.0});
      terms.push_back({cm.y[t], -static_cast<double>(k)});
      b.add_row(-infinity, terms, 0.0, "member_started");
    }
    for (std::size_t c = 0; c < k; ++c) {
      const double late = task.arrival[c] - task.ready;
      if (late > 0.0) b.add_row(task.ready, {{cm.start[t], 1.0}, {member[t][c], -late}}, infinity, "arrival");
    }
    if (in.level == c_milp_level::tasks) {
      for (std::size_t q = 0; q < in.num_actions; ++q) {
        if (task.requirement[q] == 0) continue;
        std::vector<milp::term> terms;
        for (std::size_t c = 0; c < k; ++c)
          if (in.agents[task.candidates[c]].caps.contains_index(q)) terms.push_back({member[t][c], 1.0});
        terms.push_back({cm.y[t], -static_cast<double>(task.requirement[q])});
        b.add_row(0.0, terms, infinity, "coverage");
      }
      // z >= S + D - (smax + D)(1 - y).
      const double big = smax + task.duration;
      b.add_row(-smax, {{cm.z, 1.0}, {cm.start[t], -1.0}, {cm.y[t], -big}}, infinity, "makespan");
    } else {
      std::vector<std::vector<std::size_t>> xs(task.subtasks.size(), std::vector<std::size_t>(k, no_column));
      for (std::size_t j = 0; j < task.subtasks.size(); ++j) {
        const cm_subtask& s = task.subtasks[j];
        std::vector<milp::term> cover;
        for (std::size_t c : s.candidates) {
          xs[j][c] = b.add_variable({.upper = 1.0, .integer = true});
          cover.push_back({xs[j][c], 1.0});
        }
        cover.push_back({cm.y[t], -static_cast<double>(s.required)});
        b.add_row(0.0, cover, infinity, "coverage");
      }
      // Serving implies working in the task (aggregated per agent: sum_j x_ij <= J_i w_im).
      for (std::size_t c = 0; c < k; ++c) {
        std::vector<milp::term> terms;
        for (std::size_t j = 0; j < task.subtasks.size(); ++j)
          if (xs[j][c] != no_column) terms.push_back({xs[j][c], 1.0});
        terms.push_back({member[t][c], -static_cast<double>(terms.size())});
        b.add_row(-infinity, terms, 0.0, "serves_in_task");
      }
      // Per-agent load: z >= S + sum_j d_j x_ij - smax (1 - w); smax suffices as the big M
      // because x_ij = 0 when w = 0 and S <= smax.
      for (std::size_t c = 0; c < k; ++c) {
        std::vector<milp::term> terms{{cm.z, 1.0}, {cm.start[t], -1.0}, {member[t][c], -smax}};
        for (std::size_t j = 0; j < task.subtasks.size(); ++j)
          if (xs[j][c] != no_column) terms.push_back({xs[j][c], -task.subtasks[j].duration});
        b.add_row(-smax, terms, infinity, "load");
      }
      cm.xs.push_back(std::move(xs));
    }
  }
  add_common_rows(in, cm, member, b);
  if (in.level == c_milp_level::tasks)
    cm.x = std::move(member);
  else
    cm.w = std::move(member);
  cm.model = b.build();
  return cm;
}

}  // namespace detail
}  // namespace hulk::baseline
